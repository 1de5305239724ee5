// Reconstitution: the amplitude equations of all slow time scales as one flow.
//
// The engine finds dA/dT_k = g_k for each slow scale T_k; along a solution T_k = eps^k t,
// so dA/dt = sum_k eps^k g_k. On the first scale T_j of the amplitude this is
//   dA/dT_j = sum_k eps^(k-j) g_k,   T_k = eps^(k-j) T_j in any explicit slow time,
// the flow whose fixed points, tongues and frequencies hold to the order carried (the
// derivations D_k compose in order in the engine, so this sum is consistent at every order;
// docs/higher-orders.md).
#pragma once

#include "symbolic/engine/derivation.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace secular {

struct ReconstitutedEquation {
    std::string amplitude;   // A
    int timescale = 1;       // j of T_j, the first scale on which the amplitude moves
    GiNaC::ex rhs;           // dA/dT_j, in the printing symbols, eps and T_j
    int orders = 0;          // how many equations were summed
};

// One equation per amplitude that moves, in the order of Derivation::amplitudes. `upto`
// limits the scales summed (k <= upto; -1: all).
std::vector<ReconstitutedEquation> reconstitute(const Derivation& d, int upto = -1);

// The root of F(x, eps) = 0 that is x0 at eps = 0, as a series x0 + c1 eps + ... + c_(n-1)
// eps^(n-1), coefficient by coefficient; throws ExpansionError where x0 is not a simple root.
GiNaC::ex implicit_series(const GiNaC::ex& F, const GiNaC::ex& x, const GiNaC::ex& eps, const GiNaC::ex& x0, int n);

}  // namespace secular
