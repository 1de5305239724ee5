// The multiple-scales engine: spec -> amplitude equations and corrections.
//
// Order by order in epsilon it substitutes the expansion, splits the forcing into fast
// harmonics, removes the secular (resonant and near-resonant) ones by solvability
// conditions, and solves for the corrections that feed the next order. Self-checks
// after each order (conjugate symmetry, vanishing secular terms) throw EngineError.
#pragma once

#include "symbolic/derivation.h"
#include "symbolic/spec.h"

namespace secular {

// How mixed slow derivatives are reduced (symbolic/jets.h, docs/higher-orders.md).
enum class MixedDerivatives {
    ordered,             // each order of the derivations as the chain rule composes them (consistent)
    lowest_scale_first,  // D_j D_k A as D_k g_j for j < k, the classical reduction: wrong at
                         // order three and beyond where the flows do not commute; kept to show
                         // that the engine's reconstitution check catches it
};

struct DeriveOptions {
    bool self_checks = true;  // conjugate symmetry, secular-term removal and the reconstituted
                              // equation of motion after each order
    // The reconstitution check alone (a part of self_checks): off only to time or show the
    // classical reduction, which fails it.
    bool reconstitution_check = true;
    MixedDerivatives mixed = MixedDerivatives::ordered;
};

// Throws InputError/ExpansionError for specs the method cannot handle, EngineError on
// an internal inconsistency.
Derivation derive(const Spec& spec, const DeriveOptions& options = {});

}  // namespace secular
