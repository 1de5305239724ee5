#include "symbolic/error_order.h"

#include "symbolic/multiple_scales.h"
#include "symbolic/slow_flow.h"

#include <set>
#include <sstream>

namespace secular {

using GiNaC::numeric;

Spec extend_expansion(const Spec& spec) {
    Spec out = spec;
    numeric top = 0;  // the largest relative order of an expansion, once extended
    for (auto& coord : out.coordinates) {
        auto& terms = coord.expansion;
        // The gap of the last two terms, or 1 for a one-term expansion.
        const numeric gap = terms.size() >= 2 ? terms.back().power - terms[terms.size() - 2].power : numeric(1);
        std::string name = terms.back().unknown + "_next";
        terms.push_back({name, terms.back().power + gap});
        const numeric span = terms.back().power - terms.front().power;
        if (span > top) top = span;
    }
    // Every integer time scale up to the new relative order.
    std::set<int> scales(out.timescales.begin(), out.timescales.end());
    // Relative orders are integers or half-integers; round up.
    const int kmax = (top.is_integer() ? top : GiNaC::iquo(top.numer(), top.denom()) + 1).to_int();
    for (int k = 1; k <= kmax; ++k) scales.insert(k);
    out.timescales.assign(scales.begin(), scales.end());
    return out;
}

PredictedOrder predict_error_order(const Spec& spec, const Derivation& derivation) {
    PredictedOrder out;
    const SlowFlow flow = slow_flow(derivation);
    out.flow_timescale = flow.timescale;
    out.last_included = spec.timescales.back();
    // The scales the spec already carries (their equations are part of the reconstituted flow).
    std::set<int> included;
    for (const auto& eq : derivation.equations) included.insert(eq.timescale);
    // Carry the expansion further until an omitted scale moves the amplitudes (symmetries
    // often make the next one vanish, as in the odd expansions of the dimer in a well).
    Spec longer = spec;
    int vanished_up_to = spec.timescales.back();  // every scale up to this one is known
    for (int attempt = 0; attempt < 3 && out.next_timescale == 0; ++attempt) {
    longer = extend_expansion(longer);
    Derivation extended;
    try {
        extended = derive(longer);
    } catch (const ExpansionError& err) {
        if (attempt == 0) throw;
        out.next_timescale = vanished_up_to + 1;
        out.order = out.next_timescale - out.flow_timescale;
        out.lower_bound = true;
        out.reason = "every omitted scale up to T" + std::to_string(vanished_up_to) +
                     " vanishes; carrying the expansion further fails (" + err.what() + ")";
        return out;
    }
    vanished_up_to = longer.timescales.back();
    for (const auto& eq : extended.equations) {
        bool rotor = false;
        for (const auto& info : extended.amplitudes) rotor = rotor || (info.name == eq.amplitude && info.rotor);
        if (rotor || eq.rhs.is_zero() || included.count(eq.timescale)) continue;
        if (out.next_timescale == 0 || eq.timescale < out.next_timescale) {
            out.next_timescale = eq.timescale;
            std::ostringstream os;
            os << "carried one order further, d" << eq.amplitude << "/dT" << eq.timescale << " = " << eq.rhs;
            out.reason = os.str();
        }
    }
    }
    if (out.next_timescale == 0) {
        out.reason = "no nonzero amplitude equation one order further";
        out.order = 0;
        return out;
    }
    out.order = out.next_timescale - out.flow_timescale;
    return out;
}

}  // namespace secular
