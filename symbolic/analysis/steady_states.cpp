// Steady states of damped, forced and self-excited slow flows: the reconstituted flow of every
// order, limit cycles with their frequency, the frequency response (relation, backbone, peak,
// folds) and the fixed points of a forced flow found numerically from it.
#include "symbolic/analysis/analysis.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/analysis/polynomial_system.h"
#include "symbolic/engine/reconstitution.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace secular {

using GiNaC::ex;

namespace {

// A number evaluated from doubles, rounded to a double again (real and imaginary parts): evalf
// sums the terms in GiNaC's hash order, so its last digits, beyond a double's, varied from run
// to run; they carry nothing the doubles put in.
ex to_double_number(const ex& e) {
    const ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return v;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(v);
    const double im = n.imag().to_double();
    return GiNaC::numeric(n.real().to_double()) + (im == 0 ? ex(0) : GiNaC::numeric(im) * GiNaC::I);
}

}  // namespace

namespace {

// "a", or "a_u" when the spec already has a symbol a.
GiNaC::realsymbol amplitude_symbol(const Spec& spec, const std::string& coordinate) {
    const bool taken = spec.symbols.contains("a");
    const std::string name = taken ? "a_" + coordinate : "a";
    return GiNaC::realsymbol(name, taken ? "a_{" + coordinate + "}" : "a");
}

// Every symbol of e set to the spec's certify value (eps to the first of its list); the names
// without a value are returned in `missing`.
GiNaC::exmap certify_values(const Spec& spec, const ex& e, const std::set<std::string>& keep, std::vector<std::string>& missing,
                            std::map<std::string, ex>& used) {
    GiNaC::exmap m;
    std::set<std::string> seen;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        const std::string name = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
        if (keep.count(name) || !seen.insert(name).second) continue;
        if (name == spec.small_name && spec.certify && !spec.certify->eps.empty()) {
            const ex v = GiNaC::numeric(spec.certify->eps.front());
            m[*it] = v;
            used[name] = v;
            continue;
        }
        if (spec.certify) {
            const auto p = spec.certify->parameters.find(name);
            if (p != spec.certify->parameters.end()) {
                ex v = p->second;
                if (spec.certify->eps.size() > 0) v = v.subs(spec.small() == GiNaC::numeric(spec.certify->eps.front()));
                v = GiNaC::evalf(v);
                m[*it] = v;
                used[name] = v;
                continue;
            }
        }
        missing.push_back(name);
    }
    return m;
}

double to_double(const ex& e) {
    const ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nan("");
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (std::abs(n.imag().to_double()) > 1e-12 * (1 + std::abs(n.real().to_double()))) return std::nan("");
    return n.real().to_double();
}

// The factors of a polynomial that hold the given symbol (drops constants and, with `drop`,
// pure powers of it: the trivial solution R = 0 is not a response).
ex factors_with(const ex& e, const GiNaC::realsymbol& x, bool drop_powers, const SolveLimits& limits = {}) {
    if (e.expand().degree(x) > limits.max_degree) {
        // Not factored (SolveLimits): only the power of x taken out, the rest left to the solver.
        const ex p = e.expand();
        return drop_powers ? (p / pow(x, p.ldegree(x))).expand() : p;
    }
    const ex f = GiNaC::factor(e.expand());
    auto keep = [&](const ex& factor) {
        if (!factor.has(x)) return false;
        if (drop_powers) {
            const ex base = GiNaC::is_a<GiNaC::power>(factor) ? factor.op(0) : factor;
            if (base.is_equal(x)) return false;
        }
        return true;
    };
    if (GiNaC::is_a<GiNaC::mul>(f)) {
        ex out = 1;
        for (std::size_t i = 0; i < f.nops(); ++i) {
            if (keep(f.op(i))) out *= f.op(i);
        }
        return out.expand();
    }
    return keep(f) ? f.expand() : ex(1);
}

// A positive root among candidates, judged at sample values of the other symbols (the spec's
// certify values where it has them, else 1).
bool positive_at_samples(const Spec& spec, const ex& e) {
    std::vector<std::string> missing;
    std::map<std::string, ex> used;
    ex v = e.subs(certify_values(spec, e, {}, missing, used));
    GiNaC::exmap ones;
    for (GiNaC::const_preorder_iterator it = v.preorder_begin(); it != v.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) ones[*it] = 1;
    }
    const double x = to_double(v.subs(ones));
    return std::isfinite(x) && x > 0;
}

// The multiple m of the phase in every trig argument of the equations (theta = m phi), 0 if
// the phase does not enter.
int phase_multiple(const std::vector<ex>& equations, const GiNaC::realsymbol& phi) {
    int g = 0;
    for (const auto& e : equations) {
        for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::function>(*it) || !it->op(0).has(phi)) continue;
            const ex m = it->op(0).diff(phi);
            if (!GiNaC::is_a<GiNaC::numeric>(m) || !GiNaC::ex_to<GiNaC::numeric>(m).is_integer()) return -1;
            g = std::gcd(g, std::abs(GiNaC::ex_to<GiNaC::numeric>(m).to_int()));
        }
    }
    return g;
}

// One amplitude whose polar flow is free of its phase: dR = f(R), dphi = g(R).
bool phase_invariant(const PolarForm& polar) {
    return polar.radius.size() == 1 && polar.states.empty() && !polar.equations[0].rhs.has(polar.phase[0]) &&
           !polar.equations[1].rhs.has(polar.phase[0]);
}

bool explicit_time(const SlowFlow& flow) {
    for (const auto& a : flow.amps) {
        if (a.rhs.has(flow.T)) return true;
    }
    return false;
}

}  // namespace

WholeFlow whole_flow(const Derivation& d, const SlowFlow& flow) {
    WholeFlow out;
    const auto equations = reconstitute(d);
    std::vector<ex> publics;
    for (const auto& info : d.amplitudes) {
        if (!info.rotor) publics.push_back(info.symbol);
    }
    SlowFlow whole = flow;
    for (auto& amp : whole.amps) {
        for (const auto& eq : equations) {
            if (eq.amplitude != amp.name) continue;
            if (eq.timescale != flow.timescale) {
                out.note = amp.name + " moves first on T" + std::to_string(eq.timescale) + ", not on the flow's T" +
                           std::to_string(flow.timescale);
                out.orders = 0;
                return out;
            }
            amp.rhs = flow.internal(eq.rhs, publics).expand();
            out.orders = std::max(out.orders, eq.orders);
        }
    }
    out.flow = std::move(whole);
    return out;
}

ReconstitutedFlow reconstituted_flow(const Spec& spec, const Derivation& d, const SlowFlow& flow, const WholeFlow& summed) {
    ReconstitutedFlow out;
    if (!flow.states.empty()) {
        out.note = "the flow has real states (" + flow.state_names() + "), whose own orders are not reconstituted";
        return out;
    }
    if (!summed.note.empty()) {
        out.note = summed.note;
        return out;
    }
    const SlowFlow& whole = summed.flow;
    out.orders = summed.orders;
    out.flow = whole;
    out.flow.notes.clear();
    out.frame = find_rotating_frame(whole);
    if (out.frame.needed && !out.frame.found) {
        out.note = "no rotating frame makes the reconstituted flow autonomous";
        out.autonomous = whole;
    } else {
        out.autonomous = out.frame.needed ? apply_frame(whole, out.frame) : whole;
    }
    out.polar = polar_form(out.autonomous);
    // The frequency of each circle R = const of a phase-invariant flow: d(phase)/dt = w +
    // eps^j dphi/dT_j, with R = a/scale.
    if (phase_invariant(out.polar) && !out.frame.needed && out.polar.equations[0].rhs.is_zero()) {
        const auto scale = physical_scale(spec, d, whole.amps[0].name);
        if (scale) {
            const GiNaC::realsymbol a = amplitude_symbol(spec, scale->coordinate);
            const ex rate = out.polar.equations[1].rhs.subs(out.polar.radius[0] == a / scale->scale);
            out.frequency = (scale->frequency + pow(d.small, flow.timescale) * rate).expand();
            out.amplitude_symbol = a;
            out.coordinate = scale->coordinate;
        }
    }
    return out;
}

std::vector<LimitCycle> limit_cycles(const Spec& spec, const Derivation& d, const Analysis& analysis, const SolveLimits& limits,
                                     std::vector<std::string>* unsolved) {
    std::vector<LimitCycle> out;
    const PolarForm& polar = analysis.polar;
    if (analysis.frame.needed || !phase_invariant(polar) || explicit_time(analysis.autonomous)) return out;
    const GiNaC::realsymbol R = polar.radius[0];
    const ex f = polar.equations[0].rhs;
    if (f.is_zero()) return out;  // every circle invariant: a centre family, no isolated cycle
    const auto scale = physical_scale(spec, d, analysis.flow.amps[0].name);
    if (!scale) return out;
    const ex reduced = factors_with(f.normal().numer(), R, true, limits);
    if (!reduced.has(R)) return out;
    const auto sols = solve_polynomials({reduced}, {R}, limits);
    // The cycles it could not solve for are said, not dropped.
    if (unsolved) {
        for (const auto& u : sols.unsolved) unsolved->push_back("the roots " + R.get_name() + " > 0 of " + u);
    }
    const ReconstitutedFlow& whole = analysis.reconstituted;
    const bool reconstituted = whole.orders > 1 && phase_invariant(whole.polar) && !whole.frame.needed;
    for (const auto& s : sols.solutions) {
        const ex r0 = s.values.at(R);
        if (!positive_at_samples(spec, r0)) continue;
        LimitCycle c;
        c.radius = r0;
        c.conditions = s.conditions;
        c.exponent = f.diff(R).subs(R == r0).normal();
        const double exponent = to_double(c.exponent);
        if (std::isfinite(exponent) && exponent != 0) {
            c.stable = exponent < 0;
        } else if (!GiNaC::is_a<GiNaC::numeric>(c.exponent)) {
            // Signs that depend on the parameters: decided at the samples where possible.
            c.stable = positive_at_samples(spec, -c.exponent) ? std::optional<bool>(true)
                       : positive_at_samples(spec, c.exponent) ? std::optional<bool>(false) : std::nullopt;
        }
        c.amplitude[scale->coordinate] = (scale->scale * r0).normal();
        const int j = analysis.autonomous.timescale;
        const ex& eps = d.small;
        ex radius = r0;
        ex rate = polar.equations[1].rhs;
        ex growth = f;  // dR/dT of the flow the cycle is taken from
        c.orders = 1;
        if (reconstituted) {
            try {
                const ex whole_f = whole.polar.equations[0].rhs.subs(whole.polar.radius[0] == R);
                radius = implicit_series(whole_f, R, eps, r0, whole.orders);
                rate = whole.polar.equations[1].rhs.subs(whole.polar.radius[0] == R);
                growth = whole_f;
                c.orders = whole.orders;
            } catch (const ExpansionError&) {
                radius = r0;  // not a simple root: the first scale only
            }
        }
        c.radius_series = radius.expand();
        // The exponent through every order carried: f'(R(eps), eps) to eps^(orders-1).
        c.exponent_series = c.orders == 1 ? c.exponent
                                          : GiNaC::series_to_poly(growth.diff(R).subs(R == radius).series(eps == 0, c.orders)).expand();
        // w + eps^j rate(R(eps), eps), to eps^(j + orders - 1).
        const ex omega = scale->frequency + pow(eps, j) * rate.subs(R == radius);
        c.frequency = GiNaC::series_to_poly(omega.series(eps == 0, j + c.orders)).expand();
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<FrequencyResponse> frequency_responses(const Spec& spec, const Derivation& d, const Analysis& analysis, const SolveLimits& limits) {
    std::vector<FrequencyResponse> out;
    const PolarForm& polar = analysis.polar;
    if (polar.radius.size() != 1 || !polar.states.empty() || explicit_time(analysis.autonomous)) return out;
    const GiNaC::realsymbol R = polar.radius[0];
    const GiNaC::realsymbol phi = polar.phase[0];
    const ex P1 = polar.equations[0].rhs;
    const ex P2 = (polar.equations[1].rhs * R).expand();
    const int m = phase_multiple({P1, P2}, phi);
    if (m <= 0) return out;  // free of the phase: limit cycles or a centre family, not a response
    FrequencyResponse r;
    // The detuning: the parameter of the rotating frame, else the tongue's.
    std::set<std::string> candidates;
    if (analysis.frame.needed) {
        for (const auto& w : analysis.frame.omega) {
            for (GiNaC::const_preorder_iterator it = w.preorder_begin(); it != w.preorder_end(); ++it) {
                if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name() != spec.small_name)
                    candidates.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
            }
        }
    }
    if (candidates.empty() && !spec.tongues.empty()) candidates.insert(spec.tongues.front().parameter);
    if (candidates.size() != 1) return out;
    r.parameter = *candidates.begin();
    const auto scale = physical_scale(spec, d, analysis.flow.amps[0].name);
    if (!scale) return out;
    r.coordinate = scale->coordinate;
    r.amplitude_scale = scale->scale;
    const GiNaC::realsymbol a = amplitude_symbol(spec, scale->coordinate);
    r.amplitude_symbol = a;
    r.amplitude = a.get_name();

    // theta = m phi: the equations are polynomials in C = cos theta, S = sin theta; where they
    // are linear in (C, S), C^2 + S^2 = 1 eliminates the phase.
    const GiNaC::realsymbol theta("theta_fr"), C("C_fr"), S("S_fr");
    auto poly = [&](const ex& e) { return trig_to_polynomial(e.subs(phi == theta / m), theta, C, S); };
    const ex p1 = poly(P1), p2 = poly(P2);
    auto linear = [&](const ex& p) { return p.degree(C) <= 1 && p.degree(S) <= 1 && p.coeff(C, 1).coeff(S, 1).is_zero(); };
    if (!linear(p1) || !linear(p2)) {
        r.note = "the fixed-point equations are not linear in cos and sin of the phase: no relation eliminated";
        out.push_back(std::move(r));
        return out;
    }
    const ex a11 = p1.coeff(C, 1), a12 = p1.coeff(S, 1), b1 = -p1.coeff(C, 0).coeff(S, 0);
    const ex a21 = p2.coeff(C, 1), a22 = p2.coeff(S, 1), b2 = -p2.coeff(C, 0).coeff(S, 0);
    const ex det = (a11 * a22 - a12 * a21).normal();
    if (det.is_zero()) {
        r.note = "the phase cannot be eliminated: the fixed-point equations are degenerate in it";
        out.push_back(std::move(r));
        return out;
    }
    const ex c = ((b1 * a22 - a12 * b2) / det).normal();
    const ex s = ((a11 * b2 - b1 * a21) / det).normal();
    r.phase_multiple = m;
    r.cos_phase = c;
    r.sin_phase = s;
    const ex in_R = factors_with((c * c + s * s - 1).normal().numer(), R, true, limits);
    if (!in_R.has(R)) return out;  // a linear flow: no nonzero steady state off the tongue's edges
    ex rel = in_R.subs(R == a / r.amplitude_scale).normal().numer().expand();
    rel = factors_with(rel, a, true, limits);
    // A canonical sign: the highest power of a with a positive numeric factor.
    const ex lead = rel.lcoeff(a);
    if (GiNaC::is_a<GiNaC::numeric>(lead)) {
        rel = (rel / lead).expand();
    } else if (canonical_sign(lead) < 0) {  // a symbolic one: its last term in canonical order positive
        rel = (-rel).expand();
    }
    r.relation = rel;

    const auto parameter = symbol_named(rel, r.parameter);
    if (!parameter) {
        r.note = "the relation does not depend on " + r.parameter;
        out.push_back(std::move(r));
        return out;
    }
    const GiNaC::realsymbol p = GiNaC::ex_to<GiNaC::realsymbol>(*parameter);
    // Scaled so that the detuning's highest power has a unit number in front (N&M's form
    // mu^2 a^2 + (sigma a - 3/8 alpha a^3)^2 = k^2/4 expands with sigma^2 a^2).
    // (The part free of eps for a reconstituted flow: the first order's scaling.)
    const ex unit = rel.subs(d.small == 0).expand().lcoeff(p).expand().subs(a == 1);
    if (GiNaC::is_a<GiNaC::numeric>(unit) && !unit.is_zero()) rel = (rel / unit).expand();
    r.relation = rel;
    // The backbone: where the relation is stationary in the detuning (the peak of each
    // amplitude's response); the peak where it meets the relation.
    const auto backbone = solve_polynomials({rel.diff(p)}, {p}, limits);
    if (backbone.solutions.size() == 1 && backbone.unsolved.empty()) {
        r.backbone = backbone.solutions.front().values.at(p).expand();
        const ex on = factors_with(rel.subs(p == r.backbone).normal().numer(), a, true, limits);
        if (on.has(a)) {
            const auto peaks = solve_polynomials({on}, {a}, limits);
            for (const auto& sol : peaks.solutions) {
                const ex ap = sol.values.at(a);
                if (!positive_at_samples(spec, ap)) continue;
                r.peak_amplitude = ap;
                r.peak_parameter = r.backbone.subs(a == ap).normal();
                break;
            }
        }
    }
    if (r.backbone.is_zero()) {
        r.note = "no backbone: d relation/d " + r.parameter + " = 0 has no single root in " + r.parameter;
    } else if (r.peak_amplitude.is_zero()) {
        r.note = "no peak: the relation has no positive root on the backbone (an undamped response grows along it)";
    }

    // The folds at the spec's values: relation = 0 = d relation/d a, the parameter eliminated.
    std::vector<std::string> missing;
    const GiNaC::exmap values = certify_values(spec, rel, {r.parameter, r.amplitude}, missing, r.at);
    if (!missing.empty()) {
        std::string names;
        for (const auto& n : missing) names += (names.empty() ? "" : ", ") + n;
        r.note += std::string(r.note.empty() ? "" : "; ") + "folds not computed: no certify value for " + names;
        r.at.clear();
    } else {
        const ex F = rel.subs(values).expand();
        const ex Fa = F.diff(a).expand();
        const int sylvester = F.degree(p) + Fa.degree(p);
        const bool small = sylvester <= limits.max_sylvester;
        if (!small) {
            r.note += std::string(r.note.empty() ? "" : "; ") + "folds not computed: a resultant of size " + std::to_string(sylvester) +
                      " would be needed, beyond the solver's bound of " + std::to_string(limits.max_sylvester);
        }
        if (small && limits.check) limits.check();
        const ex res = small ? GiNaC::resultant(F, Fa, p).expand() : ex(0);
        for (const double a0 : small ? numeric_real_roots(res, a) : std::vector<double>{}) {
            if (a0 <= 1e-12) continue;
            for (const double p0 : numeric_real_roots(F.subs(a == a0), p)) {
                const double fa = to_double(Fa.subs(GiNaC::exmap{{a, a0}, {p, p0}}));
                const double size = 1 + std::abs(to_double(F.diff(p).subs(GiNaC::exmap{{a, a0}, {p, p0}})));
                if (std::abs(fa) > 1e-6 * size * (1 + a0)) continue;
                bool seen = false;
                for (const auto& fold : r.folds) seen = seen || (std::abs(fold.parameter - p0) < 1e-9 && std::abs(fold.amplitude - a0) < 1e-9);
                if (!seen) r.folds.push_back({p0, a0});
            }
        }
        std::sort(r.folds.begin(), r.folds.end(), [](const Fold& x, const Fold& y) { return x.parameter < y.parameter; });
    }
    out.push_back(std::move(r));
    return out;
}

void refine_response(const Spec& spec, const FrequencyResponse& first, FrequencyResponse& r) {
    if (r.relation.is_zero() || first.relation.is_zero()) return;
    std::vector<std::string> missing;
    std::map<std::string, ex> used;
    const GiNaC::realsymbol a = GiNaC::ex_to<GiNaC::realsymbol>(r.amplitude_symbol);
    const GiNaC::exmap values = certify_values(spec, r.relation, {r.parameter, r.amplitude}, missing, used);
    const auto parameter = symbol_named(r.relation, r.parameter);
    if (!missing.empty() || !parameter) return;
    const GiNaC::realsymbol p = GiNaC::ex_to<GiNaC::realsymbol>(*parameter);
    const ex F = r.relation.subs(values).expand();
    const ex Fa = F.diff(a), Fp = F.diff(p);
    // Newton on (F, G) from (a0, p0); false where it does not settle.
    auto newton = [&](const ex& G, double& av, double& pv) {
        const ex J[2][2] = {{Fa, Fp}, {G.diff(a), G.diff(p)}};
        for (int k = 0; k < 40; ++k) {
            const GiNaC::exmap at{{a, av}, {p, pv}};
            const double f0 = to_double(F.subs(at)), f1 = to_double(G.subs(at));
            const double j00 = to_double(J[0][0].subs(at)), j01 = to_double(J[0][1].subs(at));
            const double j10 = to_double(J[1][0].subs(at)), j11 = to_double(J[1][1].subs(at));
            const double jdet = j00 * j11 - j01 * j10;
            if (!std::isfinite(jdet) || jdet == 0) return false;
            const double da = (j11 * f0 - j01 * f1) / jdet, dp = (-j10 * f0 + j00 * f1) / jdet;
            av -= da;
            pv -= dp;
            if (std::hypot(da, dp) < 1e-13 * (1 + std::abs(av) + std::abs(pv))) return av > 0 && std::isfinite(pv);
        }
        return false;
    };
    // The first order's peak and folds at the same values (eps is not in them) are the starts.
    std::vector<std::string> unused;
    std::map<std::string, ex> ignored;
    const GiNaC::exmap first_values = certify_values(spec, first.peak_amplitude + first.peak_parameter, {}, unused, ignored);
    std::string peak_note;
    if (!first.peak_amplitude.is_zero()) {
        const double a1 = to_double(first.peak_amplitude.subs(first_values)), p1 = to_double(first.peak_parameter.subs(first_values));
        double av = a1, pv = p1;
        if (std::isfinite(av) && std::isfinite(pv) && newton(Fp, av, pv)) {
            r.peak_amplitude = to_double_number(GiNaC::numeric(av));
            r.peak_parameter = to_double_number(GiNaC::numeric(pv));
        } else {
            peak_note = "; no peak: Newton from the first order's (" + r.amplitude + " = " + to_string(to_double_number(GiNaC::numeric(a1))) + ", " +
                        r.parameter + " = " + to_string(to_double_number(GiNaC::numeric(p1))) + ") did not settle (the corrections are not small here)";
        }
    }
    r.folds.clear();
    for (const auto& f : first.folds) {
        double av = f.amplitude, pv = f.parameter;
        if (newton(Fa, av, pv)) r.folds.push_back({pv, av});
    }
    r.at.clear();
    for (const auto& [k, v] : used) r.at[k] = v;
    r.note = "the peak and the folds at " + std::string(r.at.empty() ? "the certify values" : "these values") +
             ", by Newton from the first order's (no closed-form backbone to this order)";
    if (first.peak_amplitude.is_zero()) r.note += "; no peak: the first order has none to start from";
    r.note += peak_note;
}

std::vector<FixedPoint> numeric_fixed_points(const Spec& spec, const Analysis& analysis, const FrequencyResponse& response) {
    std::vector<FixedPoint> out;
    if (response.relation.is_zero() || analysis.polar.radius.size() != 1) return out;
    std::vector<std::string> missing;
    std::map<std::string, ex> used;
    const GiNaC::realsymbol a = GiNaC::ex_to<GiNaC::realsymbol>(response.amplitude_symbol);
    const GiNaC::exmap values = certify_values(spec, response.relation, {response.amplitude}, missing, used);
    if (!missing.empty()) return out;
    const GiNaC::realsymbol R = analysis.polar.radius[0];
    const GiNaC::realsymbol phi = analysis.polar.phase[0];
    // The polar equations at the same values (with eps, for an eps-scaled amplitude).
    std::map<std::string, ex> more;
    GiNaC::exmap all = values;
    for (const auto& eq : analysis.polar.equations) {
        for (const auto& [k, v] : certify_values(spec, eq.rhs, {R.get_name(), phi.get_name()}, missing, more)) all[k] = v;
    }
    if (!missing.empty()) return out;
    const ex scale = response.amplitude_scale.subs(all);
    const ex f = analysis.polar.equations[0].rhs.subs(all);
    const ex g = analysis.polar.equations[1].rhs.subs(all);
    const ex J[2][2] = {{f.diff(R), f.diff(phi)}, {g.diff(R), g.diff(phi)}};
    for (const double a0 : numeric_real_roots(response.relation.subs(values), a)) {
        if (a0 <= 1e-12) continue;
        const ex r0 = to_double_number(a0 / scale);
        // The phase from the linear solve that eliminated it: cos and sin of m*phi at R = r0.
        const GiNaC::exmap on{{R, r0}};
        double t = std::atan2(to_double(response.sin_phase.subs(all).subs(on)), to_double(response.cos_phase.subs(all).subs(on))) /
                   response.phase_multiple;
        t = std::remainder(t, 2 * M_PI);
        const GiNaC::exmap at{{R, r0}, {phi, t}};
        if (std::hypot(to_double(f.subs(at)), to_double(g.subs(at))) > 1e-8 * (1 + to_double(r0))) continue;
        FixedPoint fp;
        fp.values[R.get_name()] = r0;
        fp.values[phi.get_name()] = GiNaC::numeric(t);
        fp.values[response.amplitude] = GiNaC::numeric(a0);
        GiNaC::matrix j(2, 2);
        for (int x = 0; x < 2; ++x) {
            for (int y = 0; y < 2; ++y) j(x, y) = to_double_number(J[x][y].subs(at));
        }
        fp.jacobian = j;
        fp.trace = GiNaC::evalf(j(0, 0) + j(1, 1));
        fp.determinant = GiNaC::evalf(j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0));
        set_stability(fp, fp.determinant);
        for (auto& e : fp.eigenvalues) e = GiNaC::evalf(e);
        fp.classification = to_string(fp.type);
        for (const auto& [k, v] : used) fp.at[k] = v;
        for (const auto& [k, v] : more) fp.at[k] = v;
        out.push_back(std::move(fp));
    }
    return out;
}

}  // namespace secular
