#include "symbolic/analysis.h"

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
    out.push_back({"x", x, f.real_part().expand()});
    out.push_back({"y", y, f.imag_part().expand()});
    return out;
}

}  // namespace

Analysis analyze(const Spec& spec, const Derivation& derivation) {
    Analysis out;
    out.flow = slow_flow(derivation);
    out.frame = find_rotating_frame(out.flow);
    out.autonomous = (out.frame.needed && out.frame.found) ? apply_frame(out.flow, out.frame) : out.flow;
    out.polar = polar_form(out.autonomous);
    out.reduced = reduce_phases(out.autonomous, out.polar);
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
    const bool closed = out.autonomous.amplitudes_closed();
    bool autonomous = true;
    for (const auto& a : out.autonomous.amps) autonomous = autonomous && !a.rhs.has(out.autonomous.T);
    for (const auto& s : out.autonomous.states) autonomous = autonomous && !s.rhs.has(out.autonomous.T);
    if (!closed) {
        out.fixed_points_skipped = "the amplitude equations depend on the real states " + states +
                                   ", which move: the fixed points of the amplitudes alone would freeze them";
    } else if (autonomous) {
        if (out.autonomous.amps.size() == 1) {
            out.fixed_points = fixed_points(cartesian(out.autonomous), {});
        } else if (out.reduced.has_chi) {
            // On the invariant N = 1, as the paper normalises it (its App. B).
            std::vector<RealEquation> sys = out.reduced.chi_equations;
            for (auto& eq : sys) eq.rhs = eq.rhs.subs(out.reduced.norm == 1);
            out.fixed_points = fixed_points(sys, {out.reduced.theta});
        }
    }
    for (const auto& request : spec.tongues) {
        if (!out.flow.amplitudes_closed()) {
            out.flow.notes.push_back("tongue in " + request.parameter + " not computed: the amplitude equations depend on the real states " +
                                     out.flow.state_names() + ", which move (a linearisation of the amplitudes alone would freeze them)");
            continue;
        }
        out.tongues.push_back(find_tongue(out.flow, request));
    }
    return out;
}

}  // namespace secular
