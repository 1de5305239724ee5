#include "symbolic/analysis/analysis.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/reconstitution.h"
#include "io/interrupt.h"

#include <chrono>
#include <iomanip>
#include <optional>
#include <sstream>

namespace secular {

using GiNaC::ex;

namespace {

// A single amplitude in Cartesian form A = x + I y: regular at A = 0, unlike polar.
std::vector<RealEquation> cartesian(const SlowFlow& flow) {
    std::vector<RealEquation> out;
    if (flow.amps.size() != 1) return out;
    const auto& a = flow.amps.front();
    const GiNaC::realsymbol x("x"), y("y");
    const ex f = a.rhs.subs(GiNaC::exmap{{a.a, x + GiNaC::I * y}, {a.ab, x - GiNaC::I * y}}, GiNaC::subs_options::no_pattern).expand();
    out.push_back({"x", x, flow.positive.real_part(f).expand()});
    out.push_back({"y", y, flow.positive.imag_part(f).expand()});
    return out;
}

// The tongue of the reconstituted flow (`summed`, whole_flow), edge by edge from the first-order ones.
void reconstituted_tongue(const Derivation& d, const WholeFlow& summed, const TongueRequest& request, Tongue& t) {
    if (!summed.note.empty()) return;  // an amplitude moves first on another scale
    const SlowFlow& whole = summed.flow;
    const int orders = summed.orders;
    if (orders < 2) return;
    try {
        TongueRequest bare = request;
        bare.parameter.clear();  // the determinant only: its roots are series in eps
        const Tongue r = find_tongue(whole, bare);
        const auto parameter = symbol_named(r.determinant, request.parameter);
        if (!parameter) {
            t.series_note = "the reconstituted flow's determinant does not depend on " + request.parameter;
            return;
        }
        const ex p = *parameter;
        if (r.trace.has(p)) {
            t.series_note = "the reconstituted flow's trace " + to_string(r.trace) + " depends on " + request.parameter;
            return;
        }
        t.lower_series = implicit_series(r.determinant, p, d.small, t.lower, orders).expand();
        t.upper_series = implicit_series(r.determinant, p, d.small, t.upper, orders).expand();
        t.orders = orders;
    } catch (const ExpansionError& e) {
        t.series_note = std::string("not found to higher order: ") + e.what();
    }
}

// The steady states of the reconstituted flow of one amplitude, as analyze() finds those of the
// first-order flow: the frequency response (the phase eliminated) and the fixed points from it
// at the certify values.
void reconstituted_steady_states(const Spec& spec, const Derivation& d, Analysis& out, const SolveLimits& solve) {
    ReconstitutedFlow& r = out.reconstituted;
    if (r.orders < 2 || (r.frame.needed && !r.frame.found) || r.autonomous.amps.size() != 1 || !r.autonomous.states.empty()) return;
    for (const auto& a : r.autonomous.amps) {
        if (a.rhs.has(r.autonomous.T)) return;
    }
    Analysis view;  // the first-order stages, run on the reconstituted flow
    view.flow = r.flow;
    view.frame = r.frame;
    view.autonomous = r.autonomous;
    view.polar = r.polar;
    // Not in closed form: the Cartesian equations with eps in them run the solver for minutes
    // (forced Duffing to T2, the parametric Duffing oscillator to T3); the frequency response
    // finds them at the certify values.
    // Nothing factored nor solved in closed form, no resultant (bounds of 0): the relation with eps
    // in it is large; factoring it tripled the analysis of the superharmonic Duffing oscillator to
    // T2 (2.3 s to 7.2 s), and the roots of its resultants moved from run to run. The peak and
    // the folds come from the first order's by Newton instead.
    SolveLimits numeric_only = solve;
    numeric_only.max_degree = 0;
    numeric_only.max_sylvester = 0;
    r.frequency_response = frequency_responses(spec, d, view, numeric_only);
    if (r.frequency_response.size() == 1 && out.frequency_response.size() == 1) {
        refine_response(spec, out.frequency_response.front(), r.frequency_response.front());
    }
    if (!r.frequency_response.empty()) r.fixed_points = numeric_fixed_points(spec, view, r.frequency_response.front());
}

}  // namespace

Analysis analyze(const Spec& spec, const Derivation& derivation, const AnalyzeLimits& limits) {
    Analysis out;
    const auto started = std::chrono::steady_clock::now();
    std::string stage = "the slow flow";
    // Between stages and the solver's steps: a signal, and the time limit (AnalyzeLimits).
    const SourceLocation where = spec.coordinates.empty() ? SourceLocation{spec.file, 0, 0} : spec.coordinates.front().rhs_where;
    auto check = [&] {
        io::check_interrupted();
        if (!(limits.max_seconds > 0)) return;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (seconds <= limits.max_seconds) return;
        std::ostringstream os;
        os << std::fixed << std::setprecision(1) << "the analysis stopped in " << stage << ": it has taken " << seconds
           << " s, more than the limit of " << std::defaultfloat << limits.max_seconds
           << " s (--max-analysis-seconds; 0: no limit): raise the limit, or simplify the equations";
        throw ExpansionError(where, os.str());
    };
    SolveLimits solve = limits.solve;
    solve.check = check;
    auto record = [&](const std::string& what, const std::vector<std::string>& left) {
        for (const auto& u : left) out.unsolved.push_back({what, u});
    };
    out.flow = slow_flow(derivation);
    stage = "the rotating frame";
    check();
    out.frame = find_rotating_frame(out.flow);
    out.autonomous = (out.frame.needed && out.frame.found) ? apply_frame(out.flow, out.frame) : out.flow;
    stage = "the polar form";
    check();
    out.polar = polar_form(out.autonomous);
    out.reduced = reduce_phases(out.autonomous, out.polar);
    stage = "the constants of motion";
    check();
    // Candidates come from structure; only those whose derivative along the flow
    // (with its real states, when it has some) vanishes are constants of motion.
    const std::string states = out.autonomous.state_names();
    for (auto& inv : find_invariants(out.autonomous)) {
        if (inv.conserved) {
            out.invariants.push_back(std::move(inv));
        } else {
            out.flow.notes.push_back("the candidate " + inv.name + " (" + inv.origin + ") is not conserved" +
                                     (states.empty() ? std::string() : " along the full flow, with " + states + " moving") +
                                     ": rejected");
        }
    }
    // Fixed points and tongues of the amplitudes alone would freeze the real states the
    // amplitudes' equations depend on: not computed then.
    stage = "the fixed points";
    check();
    const bool closed = out.autonomous.amplitudes_closed();
    bool autonomous = true;
    for (const auto& a : out.autonomous.amps) autonomous = autonomous && !a.rhs.has(out.autonomous.T);
    for (const auto& s : out.autonomous.states) autonomous = autonomous && !s.rhs.has(out.autonomous.T);
    if (!closed) {
        out.fixed_points_skipped = "the amplitude equations depend on the real states " + states +
                                   ", which move: the fixed points of the amplitudes alone would freeze them";
    } else if (autonomous) {
        if (out.autonomous.amps.size() == 1) {
            std::vector<std::string> left;
            out.fixed_points = fixed_points(cartesian(out.autonomous), {}, solve, &left);
            // A flow free of its phase has circles of Cartesian fixed points, which the solver
            // leaves (van der Pol): they are the limit cycles' roots R > 0, solved or reported there.
            const PolarForm& p = out.polar;
            const bool circles = p.radius.size() == 1 && p.states.empty() && !p.equations[0].rhs.has(p.phase[0]) &&
                                 !p.equations[1].rhs.has(p.phase[0]);
            if (!circles) record("fixed_points", left);
        } else if (out.reduced.has_chi) {
            // On the invariant N = 1, as the paper normalises it (its App. B).
            std::vector<RealEquation> sys = out.reduced.chi_equations;
            for (auto& eq : sys) eq.rhs = eq.rhs.subs(out.reduced.norm == 1);
            std::vector<std::string> left;
            out.fixed_points = fixed_points(sys, {out.reduced.theta}, solve, &left);
            record("fixed_points", left);
        } else if (out.autonomous.amps.size() > 1) {
            out.fixed_points = multi_amplitude_fixed_points(spec, derivation, out.autonomous, out.polar, out.fixed_points_skipped);
            out.pitchforks = pitchforks(spec, derivation, out.autonomous, solve);
        }
    } else {
        out.fixed_points_skipped = "the slow flow depends on the slow time in every rotating frame the engine finds: it has no fixed points";
    }
    // The reconstitution, done once when first needed: the tongues' series and the
    // reconstituted flow both stand on it (out.flow does not change in between).
    std::optional<WholeFlow> whole_once;
    const auto whole = [&]() -> const WholeFlow& {
        if (!whole_once) whole_once = whole_flow(derivation, out.flow);
        return *whole_once;
    };
    stage = "the tongues";
    check();
    for (const auto& request : spec.tongues) {
        if (!out.flow.amplitudes_closed()) {
            out.flow.notes.push_back("tongue in " + request.parameter + " not computed: the amplitude equations depend on the real states " +
                                     out.flow.state_names() + ", which move (a linearisation of the amplitudes alone would freeze them)");
            continue;
        }
        try {
            out.tongues.push_back(find_tongue(out.flow, request));
        } catch (const ExpansionError& e) {
            throw TongueError(request.where, e.what());
        }
        reconstituted_tongue(derivation, whole(), request, out.tongues.back());
    }
    // Steady states beyond the conservative case: limit cycles, the frequency response of a
    // forced flow, and its fixed points where they have no closed form.
    stage = "the reconstituted flow";
    check();
    if (closed) out.reconstituted = reconstituted_flow(spec, derivation, out.flow, whole());
    if (closed && autonomous && out.autonomous.amps.size() == 1) {
        stage = "the limit cycles";
        check();
        std::vector<std::string> left;
        out.limit_cycles = limit_cycles(spec, derivation, out, solve, &left);
        record("limit_cycles", left);
        stage = "the frequency response";
        check();
        out.frequency_response = frequency_responses(spec, derivation, out, solve);
        stage = "the fixed points at the certify values";
        check();
        if (out.fixed_points.empty() && !out.frequency_response.empty()) {
            out.fixed_points = numeric_fixed_points(spec, out, out.frequency_response.front());
            // Found from the relation instead ("no closed form" says so): the solver's leftovers are not news.
            if (!out.fixed_points.empty()) {
                std::erase_if(out.unsolved, [](const Unsolved& u) { return u.stage == "fixed_points"; });
            }
            if (out.fixed_points.empty() && out.fixed_points_skipped.empty())
                out.fixed_points_skipped = "no closed form, and no certify values of every parameter to find them numerically";
        }
        stage = "the steady states of the reconstituted flow";
        check();
        reconstituted_steady_states(spec, derivation, out, solve);
    }
    check();
    return out;
}

}  // namespace secular
