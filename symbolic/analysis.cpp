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
    // vanishes are constants of motion.
    for (auto& inv : find_invariants(out.autonomous)) {
        if (inv.conserved) {
            out.invariants.push_back(std::move(inv));
        } else {
            out.flow.notes.push_back("the candidate " + inv.name + " (" + inv.origin + ") is not conserved: rejected");
        }
    }
    bool autonomous = true;
    for (const auto& a : out.autonomous.amps) autonomous = autonomous && !a.rhs.has(out.autonomous.T);
    if (autonomous) {
        if (out.autonomous.amps.size() == 1) {
            out.fixed_points = fixed_points(cartesian(out.autonomous), {});
        } else if (out.reduced.has_chi) {
            // On the invariant N = 1, as the paper normalises it (its App. B).
            std::vector<RealEquation> sys = out.reduced.chi_equations;
            for (auto& eq : sys) eq.rhs = eq.rhs.subs(out.reduced.norm == 1);
            out.fixed_points = fixed_points(sys, {out.reduced.theta});
        }
    }
    for (const auto& request : spec.tongues) out.tongues.push_back(find_tongue(out.flow, request));
    return out;
}

}  // namespace secular
