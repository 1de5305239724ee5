// Fast harmonics: the base frequency, and the split of an expression into Laurent
// monomials in z (and the rotor drifts P), with slow coefficients.
#pragma once

#include "symbolic/algebra/frequencies.h"  // rational_gcd
#include "symbolic/engine/scales.h"

#include <ginac/ginac.h>

#include <map>
#include <vector>

namespace secular {


// Exponents of one monomial: each z_j (one per generator), each rotor drift P, and T0.
struct HarmonicKey {
    std::vector<int> z;      // one per generator
    std::vector<int> drift;  // one per rotor
    int t0 = 0;
    auto operator<=>(const HarmonicKey&) const = default;
};

// Sum of coefficient * prod z_j^key.z[j] * prod P^key.drift * T0^key.t0, coefficients free of z, P, T0.
using HarmonicSum = std::map<HarmonicKey, GiNaC::ex>;

// Splits an expression (expanded inside) into harmonics. Throws EngineError if a
// non-integral power of z, P or T0 appears, or one of them inside a function.
HarmonicSum split_harmonics(const GiNaC::ex& e, const Scales& scales);

// The monomial prod z_j^k.z[j] * prod P^k.drift * T0^k.t0.
GiNaC::ex harmonic_monomial(const HarmonicKey& key, const Scales& scales);

// The exact frequency of a harmonic: sum z_j*wb_j + sum drift_r*(A0_r - r0_r).
GiNaC::ex harmonic_frequency(const HarmonicKey& key, const Scales& scales);

}  // namespace secular
