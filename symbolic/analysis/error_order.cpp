#include "symbolic/analysis/error_order.h"

#include "symbolic/engine/multiple_scales.h"
#include "symbolic/analysis/slow_flow.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <sstream>

namespace secular {

using GiNaC::numeric;

Spec extend_expansion(const Spec& spec) {
    Spec out = spec;
    // The step of the spec's time scales: a spec that leaves out the odd scales (its
    // expansion moves only on even ones, as a rotor phase Theta(T2) does) keeps leaving them
    // out; inserting T1 there would make the new order's Theta_T1 terms secular with nothing
    // to remove them. Each coordinate is then carried at least one step further.
    int step = 0;
    for (const int k : spec.timescales) step = std::gcd(step, k);
    if (step == 0) step = 1;
    // The finest gap of any expansion: a coordinate expanded in steps of eps^2 can still be
    // forced at the odd orders in between by another coordinate expanded in steps of eps
    // (the rotor of the sliding dimer by its oscillator), so its extension gets those too.
    numeric fine = 1;
    bool have_gap = false;
    for (const auto& coord : spec.coordinates) {
        const auto& terms = coord.expansion;
        for (std::size_t i = 1; i < terms.size(); ++i) {
            const numeric gap = terms[i].power - terms[i - 1].power;
            if (!have_gap || gap < fine) fine = gap;
            have_gap = true;
        }
    }
    const auto slow_phase_rotor = [&](const Coordinate& coord) {
        for (const auto& mode : spec.leading) {
            if (mode.unknown == coord.expansion.front().unknown && !mode.phase.empty()) return true;
        }
        return false;
    };
    // The relative order (power above the leading one) each coordinate is carried to.
    std::vector<numeric> reach(out.coordinates.size());
    numeric top = 0;  // the largest, over the coordinates that are not slow-phase rotors
    for (std::size_t c = 0; c < out.coordinates.size(); ++c) {
        const auto& terms = out.coordinates[c].expansion;
        // One more term at the gap of the last two (or the finest gap for a one-term
        // expansion), and at least one step of the time scales.
        numeric gap = terms.size() >= 2 ? terms.back().power - terms[terms.size() - 2].power : fine;
        if (step > 1 && gap < step) gap = step;
        reach[c] = terms.back().power - terms.front().power + gap;
        if (!slow_phase_rotor(out.coordinates[c]) && reach[c] > top) top = reach[c];
    }
    for (std::size_t c = 0; c < out.coordinates.size(); ++c) {
        auto& terms = out.coordinates[c].expansion;
        // A slow phase is carried no further than the oscillators: beyond, its mean gives
        // mixed derivatives of the phase (d2 Theta/dT2 dT4 at eps^6), which the engine does
        // not solve for; the amplitudes' next scale is found without them.
        const numeric limit = slow_phase_rotor(out.coordinates[c]) && top > 0 && reach[c] > top ? top : reach[c];
        const numeric first = terms.front().power;
        const std::string stem = terms.back().unknown + "_next";
        int added = 0;
        for (numeric p = terms.back().power + fine; p - first <= limit; p += fine) {
            terms.push_back({added == 0 ? stem : stem + std::to_string(added + 1), p});
            ++added;
        }
        if (terms.back().power - first > top) top = terms.back().power - first;
    }
    std::set<int> scales(out.timescales.begin(), out.timescales.end());
    // Relative orders are integers or half-integers; round up.
    const int kmax = (top.is_integer() ? top : GiNaC::iquo(top.numer(), top.denom()) + 1).to_int();
    for (int k = step; k <= kmax; k += step) scales.insert(k);
    out.timescales.assign(scales.begin(), scales.end());
    return out;
}

PredictedOrder predict_error_order(const Spec& spec, const Derivation& derivation, const DeriveOptions& options) {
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
        extended = derive(longer, options);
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
