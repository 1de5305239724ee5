// The order in epsilon at which the amplitude equations of a spec should err, found by
// carrying the expansion one order further: if the flow is on T_k and the first slow
// time scale left out with a nonzero equation is T_k', the amplitudes drift by
// eps^k' * t = eps^(k'-k) over the horizon t ~ eps^-k.
#pragma once

#include "symbolic/engine/derivation.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <string>

namespace secular {

struct PredictedOrder {
    int flow_timescale = 1;   // k: the first slow scale of the flow
    int last_included = 1;    // the last slow scale of the spec's own expansion
    int next_timescale = 0;   // k': first omitted scale with a nonzero equation (0: none found)
    GiNaC::numeric order;     // k' - k
    bool lower_bound = false; // the expansion could not be carried to k': order is at least this
    std::string reason;       // in words, with the equation found
};

// The spec carried one term further in every coordinate (the same gap as its last two
// terms) with the time scales that needs. Throws what derive() throws.
Spec extend_expansion(const Spec& spec);

// The longer expansions are derived with `options` (its limits, its self-checks).
PredictedOrder predict_error_order(const Spec& spec, const Derivation& derivation, const DeriveOptions& options = {});

}  // namespace secular
