// The symbols of a multiple-scales expansion, shared by the engine's modules.
//
// Fast time dependence is carried by Laurent monomials in z = exp(I*wb*T0) (wb the base
// frequency dividing every leading and forcing frequency) and, per rotor, by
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
    int z_power = 0;             // exp(I*r0*T0) = z^z_power
    // X0 = r0*T0 + offset + phase(T1, ...) instead: exp(I*X0) = z^z_power exp(I*(offset + phase)),
    // the phase a slow real unknown (no P, no A0).
    bool slow_phase = false;
    GiNaC::realsymbol phase;
};

struct Scales {
    GiNaC::possymbol mu{"mu"};   // eps = mu^d, so that every power in the expansion is integral
    int d = 1;
    GiNaC::numeric wb;           // base frequency
    GiNaC::realsymbol z{"z"};    // exp(I*wb*T0)
    std::vector<int> timescales;              // k of each Tk (front() == 0)
    std::vector<GiNaC::realsymbol> T;         // the symbol of each time scale, same order
    std::vector<RotorSymbols> rotors;

    [[nodiscard]] const GiNaC::realsymbol& T0() const { return T.front(); }
    // Position of T_k in `timescales`, or -1.
    [[nodiscard]] int position_of(int k) const;
};

}  // namespace secular
