// The symbols of a multiple-scales expansion, shared by the engine's modules.
//
// Fast time dependence is carried by Laurent monomials in z_j = exp(I*wb_j*T0), one per
// generator of the frequencies (symbolic/algebra/frequencies.h: independent over the integers; with
// rational frequencies alone one, wb_0 their gcd, z_0 printed z) and, per rotor, by
// P = exp(I*(A0 - r0)*T0), the slow drift of the rotor phase away from its order-one rate
// r0. An explicit T0 only comes from a rotor X0 = A0*T0 and must cancel.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace secular {

struct RotorSymbols {
    std::string amplitude;       // A0
    GiNaC::realsymbol rate;      // A0, the slow rate (real)
    GiNaC::realsymbol drift;     // P = exp(I*(A0 - r0)*T0)
    GiNaC::numeric r0;           // order-one rate (0 when no initial rate is given)
    bool has_rate = false;       // near-resonances through P are recognised only with a rate
    GiNaC::ex offset;            // X0 = A0*T0 + offset
    std::vector<int> z_power;    // exp(I*r0*T0) = prod_j z_j^z_power[j]
    // X0 = r0*T0 + offset + phase(T1, ...) instead: exp(I*X0) = z^z_power exp(I*(offset + phase)),
    // the phase a slow real unknown (no P, no A0).
    bool slow_phase = false;
    GiNaC::realsymbol phase;
};

struct Scales {
    GiNaC::possymbol mu{"mu"};   // eps = mu^d, so that every power in the expansion is integral
    int d = 1;
    std::vector<GiNaC::ex> wb;          // base frequency of each generator (positive)
    std::vector<GiNaC::realsymbol> z;   // exp(I*wb[j]*T0), same order
    std::vector<int> timescales;              // k of each Tk (front() == 0)
    std::vector<GiNaC::realsymbol> T;         // the symbol of each time scale, same order
    std::vector<RotorSymbols> rotors;
    // Every leading, rotor and forcing frequency met (expanded), with its integer exponents over
    // the generators (frequency = sum_j n[j]*wb[j]); callers bound them (harmonic_number).
    std::vector<std::pair<GiNaC::ex, std::vector<GiNaC::numeric>>> exponents;

    [[nodiscard]] const GiNaC::realsymbol& T0() const { return T.front(); }
    // Position of T_k in `timescales`, or -1.
    [[nodiscard]] int position_of(int k) const;
    // The exponents of a frequency met by make_scales (nullptr if it was not).
    [[nodiscard]] const std::vector<GiNaC::numeric>* exponents_of(const GiNaC::ex& frequency) const;
};

}  // namespace secular
