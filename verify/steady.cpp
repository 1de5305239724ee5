// Claims about steady states of damped, forced and self-excited flows: the stability of a
// fixed point or limit cycle, a frequency-response relation, a limit cycle's amplitude,
// stability and frequency. Each is decided against analyze's own results (symbolic/
// steady_states.cpp), never by re-deriving them here.
#include "symbolic/analysis/polynomial_system.h"
#include "verify/internal.h"

#include <cmath>
#include <optional>
#include <regex>

namespace secular::verify_detail {

using GiNaC::ex;

namespace {

// "name = value" entries of a `point` list.
std::vector<std::pair<std::string, ClaimText>> point_entries(Context& c, const ClaimField& field) {
    std::vector<std::pair<std::string, ClaimText>> out;
    std::vector<ClaimText> items = field.list;
    if (field.shape == ClaimField::Shape::scalar) items.push_back(field.scalar);
    for (const auto& item : items) {
        const Relation rel = split_relation(item.text);
        if (rel.parts.size() != 2 || rel.ops.front() != "=") c.bad(item.where, "a point reads 'name = value', got '" + item.text + "'");
        out.push_back({rel.parts[0], ClaimText{rel.parts[1], item.where}});
    }
    return out;
}

std::string yes_no(const std::optional<bool>& b) { return !b ? "undecided" : (*b ? "stable" : "unstable"); }

std::optional<bool> stated_stability(Context& c, const ClaimText& t) {
    if (t.text == "stable" || t.text == "true") return true;
    if (t.text == "unstable" || t.text == "false") return false;
    c.bad(t.where, "expected 'stable' or 'unstable', got '" + t.text + "'");
}

// A number as written, "0.1505" or "1.5e-3": half a unit of its last digit; none for an
// expression (2*sqrt(eps)*0.00816), which is compared to 1e-6.
std::optional<double> written_tolerance(const std::string& text) {
    static const std::regex decimal(R"(\s*[-+]?(\d+)(\.(\d*))?([eE]([-+]?\d+))?\s*)");
    std::smatch m;
    if (!std::regex_match(text, m, decimal)) return std::nullopt;
    const int decimals = m[3].matched ? static_cast<int>(m[3].length()) : 0;
    const int exponent = m[5].matched ? std::stoi(m[5].str()) : 0;
    return 0.5 * std::pow(10.0, exponent - decimals);
}

// How a stated value meets a derived one: equal as expressions, or as numbers (a point found
// numerically) at the precision the claim writes them (the digits analyze prints are enough),
// with the distance, to name the nearest point when none matches.
struct ValueMatch {
    bool equal = false;
    std::optional<double> distance;   // numbers only
    double tolerance = 0;
    bool written = false;             // tolerance from the digits written
};

ValueMatch same_value(Context& c, const ex& derived, const ClaimText& stated_text) {
    const ex stated = c.parse(stated_text);
    const ex d = c.pool.canon(derived);
    ValueMatch m;
    if (GiNaC::is_a<GiNaC::numeric>(d) && !GiNaC::ex_to<GiNaC::numeric>(d).is_rational()) {
        const auto s = evaluate(c.with_definitions(stated), c.sampler.point(c.pool, stated, 0));
        const double x = GiNaC::ex_to<GiNaC::numeric>(d).to_double();
        m.tolerance = 1e-6 * (1 + std::abs(x));
        if (const auto t = written_tolerance(stated_text.text); t && *t > m.tolerance) {
            m.tolerance = *t * (1 + 1e-9);  // the rounding of the last digit itself
            m.written = true;
        }
        if (s) m.distance = std::abs(s->real() - x);
        m.equal = m.distance && *m.distance <= m.tolerance;
        return m;
    }
    m.equal = test_equal(d, c.with_definitions(stated), c.pool, c.sampler).zero;
    return m;
}

// A derived value as analyze prints it: a number found numerically to 6 digits.
std::string shown_value(Context& c, const ex& value) {
    const ex v = c.pool.canon(value);
    if (GiNaC::is_a<GiNaC::numeric>(v) && !GiNaC::ex_to<GiNaC::numeric>(v).is_rational() && GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        return number(GiNaC::ex_to<GiNaC::numeric>(v).to_double(), 6);
    return c.text(v);
}

// "compared at the precision written: a = 0.1505 +- 5e-05" for the values that needed it.
std::string precision_note(const std::vector<std::pair<std::string, ValueMatch>>& matches,
                           const std::vector<std::pair<std::string, ClaimText>>& entries) {
    std::vector<std::string> items;
    for (std::size_t i = 0; i < matches.size() && i < entries.size(); ++i) {
        if (matches[i].second.written) items.push_back(entries[i].first + " = " + entries[i].second.text + " +- " + number(matches[i].second.tolerance / (1 + 1e-9), 2));
    }
    return items.empty() ? "" : " Compared at the precision written (half a unit of the last digit): " + join(items, ", ") + ".";
}

// The stability of a planar point whose signs depend on the parameters, at the claim's sample
// points: stable where trace < 0 < det, unstable where det < 0 or trace > 0.
std::optional<bool> sampled_stability(Context& c, const FixedPoint& fp, std::string& detail) {
    const ex tr = c.pool.canon(fp.trace), det = c.pool.canon(fp.determinant);
    int stable = 0, unstable = 0, n = 0;
    for (int k = 0; k < 40; ++k) {
        const GiNaC::exmap at = c.sampler.point(c.pool, GiNaC::lst{tr, det}, 300 + k);
        const auto t = evaluate(tr, at), d = evaluate(det, at);
        if (!t || !d) continue;
        ++n;
        if (t->real() < 0 && d->real() > 0) ++stable;
        if (d->real() < 0 || t->real() > 0) ++unstable;
    }
    detail = "trace " + c.text(tr) + ", det " + c.text(det) + ": stable at " + std::to_string(stable) + " and unstable at " +
             std::to_string(unstable) + " of " + std::to_string(n) + " sample points of the claim's ranges";
    if (n > 0 && stable == n) return true;
    if (n > 0 && unstable == n) return false;
    return std::nullopt;
}

const LimitCycle* cycle_of_amplitude(Context& c, const std::string& coordinate, const ClaimText& amplitude) {
    for (const auto& cycle : c.analysis.limit_cycles) {
        const auto it = cycle.amplitude.find(coordinate);
        if (it != cycle.amplitude.end() && same_value(c, it->second, amplitude).equal) return &cycle;
    }
    return nullptr;
}

std::string cycles_text(Context& c, const std::string& coordinate) {
    std::vector<std::string> items;
    for (const auto& cycle : c.analysis.limit_cycles) {
        const auto it = cycle.amplitude.find(coordinate);
        if (it != cycle.amplitude.end()) items.push_back("amplitude " + c.text(c.pool.canon(it->second)) + " (" + yes_no(cycle.stable) + ")");
    }
    return items.empty() ? "no limit cycle" : join(items, ", ");
}

std::string coordinate_of(Context& c) {
    if (const ClaimField* f = c.claim.field("coordinate")) return f->scalar.text;
    return c.spec.coordinates.front().name;
}

// The stated amplitude of "a = expr" (the left side only names it).
ClaimText amplitude_text(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    const Relation rel = split_relation(st.text);
    if (rel.parts.size() != 2 || rel.ops.front() != "=") c.bad(st.where, "a limit cycle reads 'a = amplitude', got '" + st.text + "'");
    return ClaimText{rel.parts[1], st.where};
}

}  // namespace

ClaimVerdict check_stability(Context& c) {
    const std::optional<bool> stated = stated_stability(c, c.claim.statement.front());
    if (const ClaimField* cyc = c.claim.field("cycle")) {
        const Relation rel = split_relation(cyc->scalar.text);
        if (rel.parts.size() != 2) c.bad(cyc->where, "cycle reads 'a = amplitude'");
        const std::string coordinate = coordinate_of(c);
        const LimitCycle* cycle = cycle_of_amplitude(c, coordinate, ClaimText{rel.parts[1], cyc->where});
        if (!cycle) return make_verdict(c, Verdict::fails, cycles_text(c, coordinate), "", "no limit cycle of that amplitude of " + coordinate + " in the derived flow.");
        const std::string detail = "the limit cycle's exponent d(dR/dT)/dR = " + c.text(c.pool.canon(cycle->exponent)) + ".";
        return make_verdict(c, cycle->stable == stated ? Verdict::holds : Verdict::fails, yes_no(cycle->stable), "", detail);
    }
    const ClaimField* pf = c.claim.field("point");
    if (!pf) c.bad(c.claim.location, "a stability claim names its `point` (a fixed point) or its `cycle` (a limit cycle)");
    const auto entries = point_entries(c, *pf);
    // The matching point nearest to the stated values (at a coarse precision several may
    // match), and otherwise the nearest point, named in the verdict.
    const FixedPoint* best = nullptr;
    std::vector<std::pair<std::string, ValueMatch>> best_matches;
    double best_distance = INFINITY;
    const FixedPoint* nearest = nullptr;
    double nearest_distance = INFINITY;
    for (const auto& fp : c.analysis.fixed_points) {
        bool match = true;
        double distance = 0;
        std::vector<std::pair<std::string, ValueMatch>> matches;
        for (const auto& [name, value] : entries) {
            const auto it = fp.values.find(name);
            if (it == fp.values.end()) {
                match = false;
                distance = INFINITY;
                continue;
            }
            const ValueMatch m = same_value(c, it->second, value);
            matches.emplace_back(name, m);
            match = match && m.equal;
            distance = m.distance ? std::max(distance, *m.distance) : (m.equal ? distance : INFINITY);
        }
        if (distance < nearest_distance) {
            nearest_distance = distance;
            nearest = &fp;
        }
        if (match && (best == nullptr || distance < best_distance)) {
            best = &fp;
            best_distance = distance;
            best_matches = matches;
        }
    }
    if (const FixedPoint* found = best) {
        const FixedPoint& fp = *found;
        std::optional<bool> derived = fp.stable;
        std::string detail = "the " + to_string(fp.type) + " of the derived flow";
        if (!fp.at.empty()) {
            std::vector<std::string> at;
            for (const auto& [k, v] : fp.at) at.push_back(k + " = " + c.text(v));
            detail += " at " + join(at, ", ");
        }
        if (!derived) {
            std::string sampled;
            derived = sampled_stability(c, fp, sampled);
            detail += "; " + sampled;
        }
        std::vector<std::string> eig;
        for (const auto& e : fp.eigenvalues) eig.push_back(c.text(c.pool.canon(e)));
        detail += "; eigenvalues " + join(eig, ", ") + "." + precision_note(best_matches, entries);
        return make_verdict(c, derived && derived == stated ? Verdict::holds : Verdict::fails, yes_no(derived), "", detail);
    }
    std::string detail = "no fixed point of the derived flow (secular analyze) has these values";
    if (nearest != nullptr && std::isfinite(nearest_distance)) {
        std::vector<std::string> values;
        for (const auto& [name, value] : nearest->values) values.push_back(name + " = " + shown_value(c, value));
        detail += "; the nearest is the " + to_string(nearest->type) + " at " + join(values, ", ") + " (" + yes_no(nearest->stable) +
                  "), at a distance " + number(nearest_distance, 3) + " from the stated values";
    } else if (!c.analysis.fixed_points.empty()) {
        std::vector<std::string> points;
        for (const auto& fp : c.analysis.fixed_points) {
            std::vector<std::string> values;
            for (const auto& [name, value] : fp.values) values.push_back(name + " = " + shown_value(c, value));
            points.push_back("(" + join(values, ", ") + ")");
        }
        detail += "; its fixed points are " + join(points, ", ");
    } else {
        detail += "; it has none";
    }
    return make_verdict(c, Verdict::fails, "not a fixed point", "", detail + ".");
}

ClaimVerdict check_frequency_response(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    if (c.analysis.frequency_response.empty() || c.analysis.frequency_response.front().relation.is_zero()) {
        const std::string why = c.analysis.frequency_response.empty() ? "the derived flow has no phase to eliminate (not forced), or more than one amplitude"
                                                                      : c.analysis.frequency_response.front().note;
        return make_verdict(c, Verdict::fails, "no frequency response", "", why + ".");
    }
    const FrequencyResponse& r = c.analysis.frequency_response.front();
    const std::string name = c.claim.has("amplitude") ? c.claim.text("amplitude").text : "a";
    const std::string parameter = c.claim.has("parameter") ? c.claim.text("parameter").text : r.parameter;
    if (parameter != r.parameter) {
        return make_verdict(c, Verdict::fails, "in " + r.parameter, "", "the derived response is in the detuning " + r.parameter + ", not " + parameter + ".");
    }
    const ex a = c.parse(name, st.where);
    const ex p = c.parse(parameter, st.where);
    const auto rel = c.relation(st);
    if (rel.parts.size() != 2 || rel.ops.front() != "=") c.bad(st.where, "a frequency response reads 'lhs = rhs' in the amplitude and the detuning");
    const ex stated = c.with_definitions(rel.parts[0] - rel.parts[1]).expand();
    const ex derived = c.pool.canon(r.relation.subs(r.amplitude_symbol == a)).expand();
    const std::string shown = c.text(derived) + " = 0";
    const std::string where = "the phase eliminated from the derived fixed points, " + r.amplitude + " = " + c.text(c.pool.canon(r.amplitude_scale)) +
                              "*R the amplitude of " + r.coordinate;
    // The same relation up to a factor free of the amplitude and the detuning.
    const ex ratio = (stated / derived).normal();
    if (!ratio.has(a) && !ratio.has(p) && !test_zero(ratio, c.pool, c.sampler).zero) {
        return make_verdict(c, Verdict::holds, shown, "", where + "; the stated relation is the derived one times " + c.text(ratio) + ".");
    }
    // The same curve (a factor that does not vanish there): on the derived curve, solved for
    // the detuning at sampled amplitudes and parameters, the stated relation vanishes.
    const GiNaC::realsymbol q("q_detuning");
    int checked = 0;
    for (int k = 0; k < 8; ++k) {
        GiNaC::exmap at = c.sampler.point(c.pool, GiNaC::lst{stated, derived}, 500 + k);
        at.erase(p);
        const ex curve = derived.subs(at).subs(p == q);
        for (const double root : numeric_real_roots(curve, q)) {
            GiNaC::exmap on = at;
            on[p] = exact_number(GiNaC::numeric(root));
            const auto v = evaluate(stated, on);
            double size = 0;
            for (std::size_t i = 0; GiNaC::is_a<GiNaC::add>(stated) && i < stated.nops(); ++i) {
                const auto t = evaluate(stated.op(i), on);
                if (t) size = std::max(size, std::abs(*t));
            }
            if (!v || std::abs(*v) > 1e-8 * (1 + size)) {
                return make_verdict(c, Verdict::fails, shown, "",
                                    where + "; at " + c.text(a) + " = " + number(evaluate(a, on).value_or(0).real()) + ", " + parameter + " = " +
                                        number(root) + " on the derived curve the stated relation is " + number(v.value_or(NAN).real()) + ", not 0.");
            }
            ++checked;
        }
    }
    if (checked == 0) return make_verdict(c, Verdict::fails, shown, "", where + "; not proportional, and no sampled point of the derived curve to compare on.");
    return make_verdict(c, Verdict::holds, shown, "", where + "; the same curve (checked at " + std::to_string(checked) + " of its points), not proportional.");
}

ClaimVerdict check_limit_cycle(Context& c) {
    const std::string coordinate = coordinate_of(c);
    const LimitCycle* cycle = cycle_of_amplitude(c, coordinate, amplitude_text(c));
    if (!cycle) {
        return make_verdict(c, Verdict::fails, cycles_text(c, coordinate), "", "no limit cycle of that amplitude of " + coordinate + " in the derived flow.");
    }
    std::vector<std::string> problems;
    std::string detail = "a limit cycle of the derived flow, R = " + c.text(c.pool.canon(cycle->radius)) + ", exponent " +
                         c.text(c.pool.canon(cycle->exponent));
    const ex frequency = c.pool.canon(cycle->frequency);
    std::string shown = "amplitude " + c.text(c.pool.canon(cycle->amplitude.at(coordinate))) + ", " + yes_no(cycle->stable) + ", frequency " +
                        c.text(frequency);
    if (const ClaimField* s = c.claim.field("stable")) {
        if (stated_stability(c, s->scalar) != cycle->stable) problems.push_back("it is " + yes_no(cycle->stable));
    }
    if (const ClaimField* f = c.claim.field("frequency")) {
        const ex stated = c.with_definitions(c.parse(f->scalar)).expand();
        const ex eps = c.parse(c.spec.small_name, f->where);
        if (!test_equal(frequency, stated, c.pool, c.sampler).zero) {
            // A claim to fewer orders than carried: compared to its own order.
            const int n = stated.degree(eps);
            const ex truncated = GiNaC::series_to_poly(frequency.series(eps == 0, n + 1)).expand();
            if (n < frequency.degree(eps) && test_equal(truncated, stated, c.pool, c.sampler).zero) {
                detail += "; the frequency agrees to " + c.text(pow(eps, n)) + " (the spec carries " + std::to_string(cycle->orders) + " slow scales)";
            } else {
                problems.push_back("its frequency is " + c.text(frequency) + " (from " + std::to_string(cycle->orders) + " slow scales)");
            }
        }
    }
    if (!problems.empty()) return make_verdict(c, Verdict::fails, shown, "", detail + "; " + join(problems, "; ") + ".");
    return make_verdict(c, Verdict::holds, shown, "", detail + ".");
}

}  // namespace secular::verify_detail
