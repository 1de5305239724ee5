// The slow flow: a system dA_j/dT = f_j(A, conj(A), T) of complex amplitudes, as the
// analysis sees it. Each amplitude and its conjugate are independent real symbols, so
// that polynomial manipulations (monomials, derivatives, integration) are plain.
#pragma once

#include "symbolic/algebra/trig_forms.h"  // the flow's users rewrite between these forms
#include "symbolic/engine/derivation.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace secular {

struct SlowAmplitude {
    std::string name;          // A
    GiNaC::realsymbol a;       // A
    GiNaC::realsymbol ab;      // conj(A)
    GiNaC::ex weight;          // symplectic weight 2*w: weight * I * dA/dT = dH/dconj(A)
    GiNaC::ex rhs;             // dA/dT = rhs, in a, ab, parameters, T
};

// A real state of the flow besides the amplitudes: a slow rotor phase Theta and its
// rate Theta_T2 (X0 = T0 + Theta(T2)), with d(state)/dT = rhs. The symbol is the
// derivation's own (a real symbol), used as is in the amplitudes' equations.
struct SlowState {
    std::string name;  // Theta, Theta_T2
    GiNaC::ex symbol;  // a realsymbol
    GiNaC::ex rhs;     // in the internal amplitude symbols, the states, parameters, T
};

struct SlowFlow {
    std::vector<SlowAmplitude> amps;
    // Real states that move at the flow's order (their rhs is not zero). Rotor rates
    // constant at that order are not states: they enter the equations as parameters.
    std::vector<SlowState> states;
    GiNaC::realsymbol T;       // the slow time of the flow
    int timescale = 1;         // k of T_k
    std::vector<std::string> notes;  // what was left out (other time scales, rotor rates)
    PositiveParameters positive;     // the derivation's

    [[nodiscard]] GiNaC::ex conjugate(const GiNaC::ex& e) const;  // a <-> ab, I -> -I
    // d e/dT along the flow: explicit T dependence, the amplitudes and the real states.
    [[nodiscard]] GiNaC::ex derivative(const GiNaC::ex& e) const;
    // Whether the amplitudes' equations are free of the real states (then the amplitudes
    // alone are a closed system: fixed points, tongues and frames of them make sense).
    [[nodiscard]] bool amplitudes_closed() const;
    // "Theta, Theta_T2" (empty without states).
    [[nodiscard]] std::string state_names() const;
    [[nodiscard]] int index(const std::string& name) const;  // -1 if absent
    // From public form (complex symbol A, conjugate(A)) to a, ab, and back.
    [[nodiscard]] GiNaC::ex internal(const GiNaC::ex& e, const std::vector<GiNaC::ex>& public_symbols) const;
    [[nodiscard]] GiNaC::ex to_public(const GiNaC::ex& e) const;
};

// The flow at the first slow time scale where an oscillator amplitude moves. A rotor
// state (a slow phase, its rate) whose equation at that scale is not zero is a real
// state of the flow; rotor rates that are constant at that order are left out, and
// those that vary on another scale are left out with a note.
SlowFlow slow_flow(const Derivation& d);

// A_j = D_j exp(I*omega_j*T), chosen to remove the explicit T dependence.
struct RotatingFrame {
    std::vector<GiNaC::ex> omega;        // one per amplitude (0 where none is needed)
    std::vector<std::string> new_names;  // D for B, ... (same name where omega = 0)
    bool found = false;                  // false: no frame makes the flow autonomous
    bool needed = false;
};

// Finds the frame (a linear system in omega from the phases of the monomials) and
// rewrites the flow in it; throws nothing, `found` says whether it worked.
RotatingFrame find_rotating_frame(const SlowFlow& flow);
SlowFlow apply_frame(const SlowFlow& flow, const RotatingFrame& frame);

// Terms of an expanded polynomial in the amplitudes: exponents of a_j and ab_j.
struct Monomial {
    std::vector<int> a;
    std::vector<int> ab;
    GiNaC::ex coeff;  // free of the amplitudes
};
std::vector<Monomial> monomials(const GiNaC::ex& e, const SlowFlow& flow);

// The linear part of e in the given amplitudes: its terms of degree one in them and their
// conjugates together (the linearisation about the state where they vanish).
GiNaC::ex linear_part(const GiNaC::ex& e, const std::vector<const SlowAmplitude*>& amps);

}  // namespace secular
