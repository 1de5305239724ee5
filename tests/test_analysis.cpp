// The analysis of slow flows (symbolic/analysis/analysis.h) on the paper's systems and on
// textbook systems with known answers: tongues, frames, invariants, fixed points.
#include "symbolic/analysis/analysis.h"
#include "symbolic/algebra/expression_reader.h"
#include "symbolic/print/analysis_printers.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/multiple_scales.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace {

using GiNaC::ex;
using secular::Analysis;
using secular::Invariant;

Analysis analyze_file(const std::string& relative) {
    const secular::Spec spec = secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/" + relative);
    return secular::analyze(spec, secular::derive(spec));
}

// Parses an expression in the symbols occurring in `context` (and nothing else).
ex parse_like(const std::string& text, const ex& context) {
    GiNaC::symtab table;
    for (GiNaC::const_preorder_iterator it = context.preorder_begin(); it != context.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) table[GiNaC::ex_to<GiNaC::symbol>(*it).get_name()] = *it;
    }
    return secular::read_expression_adding(text, table);
}

void expect_same(const ex& derived, const std::string& expected) {
    const ex e = parse_like(expected, derived);
    EXPECT_TRUE((derived - e).expand().normal().is_zero()) << "derived " << derived << "\nexpected " << e;
}

TEST(Analysis, ParametricDuffingTongueAndFixedPoints) {
    // The paper's eq:stabAzero and sec:mathieuamplitude.
    const Analysis a = analyze_file("derivations/parametric_duffing.yaml");
    ASSERT_EQ(a.tongues.size(), 1u);
    EXPECT_EQ(a.tongues[0].about, "trivial state");
    expect_same(a.tongues[0].lower, "-1/2");
    expect_same(a.tongues[0].upper, "1/2");
    EXPECT_FALSE(a.frame.needed);
    // The origin and two pairs: centres on the imaginary axis, saddles on the real axis.
    ASSERT_EQ(a.fixed_points.size(), 5u);
    int centres = 0;
    int saddles = 0;
    for (const auto& fp : a.fixed_points) {
        if (fp.classification.rfind("centre", 0) == 0) ++centres;
        if (fp.classification.rfind("saddle (", 0) == 0) ++saddles;
    }
    EXPECT_EQ(centres, 2);
    EXPECT_EQ(saddles, 2);
    // The polar form is the paper's eq:equaparametric.
    ASSERT_EQ(a.polar.equations.size(), 2u);
    expect_same(a.polar.equations[0].rhs, "-R/4*sin(2*phi)");
    expect_same(a.polar.equations[1].rhs, "delta1/2 - 1/4*cos(2*phi) - 3/2*R^2");
}

TEST(Analysis, DimerWellReducedFormInvariantsAndPartialTongue) {
    const Analysis a = analyze_file("derivations/dimer_well.yaml");
    ASSERT_TRUE(a.reduced.has_chi);
    // eq:equaamplchi with N kept: dchi = -N/2 chi (1 - chi) sin(theta).
    expect_same(a.reduced.chi_equations[0].rhs, "-N/2*chi*(1-chi)*sin(theta)");
    expect_same(a.reduced.chi_equations[1].rhs, "2*Kt + N/2*(2*chi-1)*(1+cos(theta))");
    ASSERT_EQ(a.invariants.size(), 2u);
    for (const auto& inv : a.invariants) EXPECT_TRUE(inv.conserved) << inv.name;
    ASSERT_EQ(a.tongues.size(), 1u);
    EXPECT_EQ(a.tongues[0].about, "B = 0");
    expect_same(a.tongues[0].lower, "0");
    expect_same(a.tongues[0].upper, "a0^2/2");
}

TEST(Analysis, SlidingDimerNeedsTheRotatingFrameOfThePaper) {
    // eq:formenormaleB -> eq:formenormaleD: B = D exp(-I T2/2).
    const Analysis a = analyze_file("derivations/dimer_sliding.yaml");
    ASSERT_TRUE(a.frame.needed);
    ASSERT_TRUE(a.frame.found);
    expect_same(a.frame.omega[0], "-1/2");
    EXPECT_EQ(a.frame.new_names[0], "D");
    ASSERT_EQ(a.tongues.size(), 1u);
    expect_same(a.tongues[0].lower, "0");
    expect_same(a.tongues[0].upper, "1");
    // A0 is constant on T1 and T2: no real state, the analysis of the paper's expansion.
    EXPECT_TRUE(a.flow.states.empty());
    EXPECT_TRUE(a.fixed_points_skipped.empty());
    EXPECT_EQ(a.fixed_points.size(), 5u);
    ASSERT_EQ(a.invariants.size(), 1u);
    EXPECT_EQ(a.invariants[0].name, "H");
}

const Invariant* invariant(const Analysis& a, const std::string& name) {
    for (const auto& inv : a.invariants) {
        if (inv.name == name) return &inv;
    }
    return nullptr;
}

TEST(Analysis, SlidingPhaseFlowCarriesTheRotorStatesAsRealStates) {
    // X0 = T0 + Theta(T2): Theta and Theta_T2 move on T2, with dTheta/dT2 = Theta_T2 and
    // dTheta_T2/dT2 = I/4 (exp(-I Theta) B^2 - c.c.).
    const Analysis a = analyze_file("derivations/dimer_sliding_phase.yaml");
    ASSERT_EQ(a.flow.timescale, 2);
    ASSERT_EQ(a.flow.amps.size(), 1u);
    ASSERT_EQ(a.flow.states.size(), 2u);
    EXPECT_EQ(a.flow.states[0].name, "Theta");
    EXPECT_EQ(a.flow.states[1].name, "Theta_T2");
    EXPECT_FALSE(a.flow.amplitudes_closed());
    const ex theta = a.flow.states[0].symbol;
    const ex p = a.flow.states[1].symbol;
    EXPECT_TRUE((a.flow.states[0].rhs - p).is_zero());
    expect_same(a.flow.states[1].rhs, "I/4*(exp(-I*Theta)*B^2 - exp(I*Theta)*Bb^2)");
    // The derivative along the flow moves Theta: d/dT2 exp(I*Theta) = I*Theta_T2*exp(I*Theta).
    EXPECT_TRUE((a.flow.derivative(exp(GiNaC::I * theta)) - GiNaC::I * p * exp(GiNaC::I * theta)).expand().is_zero());
    // The polar form carries the states: dTheta_T2/dT2 = -R^2/2 sin(2 phi - Theta).
    ASSERT_EQ(a.polar.states.size(), 2u);
    expect_same(a.polar.states[1].rhs, "-R^2/2*sin(2*phi - Theta)");
    // Fixed points of B alone would freeze Theta: skipped, said so.
    EXPECT_TRUE(a.fixed_points.empty());
    EXPECT_FALSE(a.fixed_points_skipped.empty());
    for (const auto& note : a.flow.notes) EXPECT_EQ(note.find("left out of the analysis"), std::string::npos) << note;
}

TEST(Analysis, SlidingPhaseTongueIsNotComputedWithThetaFrozen) {
    // A tongue of B alone would freeze Theta: a note from analyze, an error from find_tongue.
    secular::Spec spec = secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/derivations/dimer_sliding_phase.yaml");
    secular::TongueRequest request;
    request.parameter = "eta";
    spec.tongues.push_back(request);
    const Analysis a = secular::analyze(spec, secular::derive(spec));
    EXPECT_TRUE(a.tongues.empty());
    bool noted = false;
    for (const auto& note : a.flow.notes) noted = noted || note.rfind("tongue in eta not computed", 0) == 0;
    EXPECT_TRUE(noted);
    EXPECT_THROW(secular::find_tongue(a.flow, request), secular::ExpansionError);
}

TEST(Analysis, SlidingPhaseInvariantsAreTheMomentumAndTheEnergyNotH) {
    const Analysis a = analyze_file("derivations/dimer_sliding_phase.yaml");
    // H of the B equation depends on Theta, which moves: rejected.
    EXPECT_EQ(invariant(a, "H"), nullptr);
    bool rejected = false;
    for (const auto& note : a.flow.notes) rejected = rejected || note.rfind("the candidate H ", 0) == 0;
    EXPECT_TRUE(rejected);
    ASSERT_EQ(a.invariants.size(), 2u);
    const Invariant* P = invariant(a, "P");
    const Invariant* K = invariant(a, "K");
    ASSERT_NE(P, nullptr);
    ASSERT_NE(K, nullptr);
    // dTheta_T2/dT2 = -(1/2) d|B|^2/dT2.
    expect_same(P->expression, "Theta_T2 + B*Bb/2");
    // K = Theta_T2^2/2 - H, H the Hamiltonian of the B equation at fixed Theta.
    expect_same(K->expression, "Theta_T2^2/2 + 1/4*B^2*exp(-I*Theta) + 1/4*Bb^2*exp(I*Theta) - eta*B*Bb"
                               " - 20/3*kappa3^2*B^2*Bb^2 + 3/2*kappa4*B^2*Bb^2");
    for (const auto& inv : a.invariants) {
        EXPECT_TRUE(inv.conserved) << inv.name;
        EXPECT_TRUE(secular::is_conserved(a.autonomous, inv.expression)) << inv.name;
        // Real, as constants of motion of a real flow must be.
        EXPECT_TRUE((a.autonomous.conjugate(inv.expression) - inv.expression).expand().is_zero()) << inv.name;
    }
}

TEST(Analysis, CorruptedSlidingPhaseFlowFailsTheInvariantCheck) {
    const Analysis a = analyze_file("derivations/dimer_sliding_phase.yaml");
    const Invariant* P = invariant(a, "P");
    const Invariant* K = invariant(a, "K");
    ASSERT_NE(P, nullptr);
    ASSERT_NE(K, nullptr);
    // The equation of Theta_T2 with the wrong sign, and with a wrong factor.
    for (const ex& factor : {ex(-1), ex(2)}) {
        secular::SlowFlow bad = a.autonomous;
        bad.states[1].rhs = (factor * bad.states[1].rhs).expand();
        EXPECT_FALSE(secular::is_conserved(bad, P->expression)) << factor;
        EXPECT_FALSE(secular::is_conserved(bad, K->expression)) << factor;
        // Whatever the ansatz finds on the corrupted flow is checked on it, and is neither P nor K.
        for (const auto& inv : secular::find_invariants(bad)) {
            if (!inv.conserved) continue;
            EXPECT_TRUE(secular::is_conserved(bad, inv.expression)) << inv.name;
            EXPECT_FALSE((inv.expression - P->expression).expand().is_zero());
            EXPECT_FALSE((inv.expression - K->expression).expand().is_zero());
        }
    }
    // A term that no energy accounts for (eta |B|^2 in dTheta_T2/dT2): nothing is conserved.
    secular::SlowFlow broken = a.autonomous;
    const auto& B = broken.amps[0];
    ex eta;
    for (GiNaC::const_preorder_iterator it = B.rhs.preorder_begin(); it != B.rhs.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name() == "eta") eta = *it;
    }
    ASSERT_FALSE(eta.is_zero());
    broken.states[1].rhs = (broken.states[1].rhs + eta * B.a * B.ab).expand();
    for (const auto& inv : secular::find_invariants(broken)) EXPECT_FALSE(inv.conserved) << inv.name << " = " << inv.expression;
    // Theta frozen (the old analysis): H passes, which is why the states must be in the flow.
    secular::SlowFlow frozen = a.autonomous;
    frozen.states.clear();
    bool h_frozen = false;
    for (const auto& inv : secular::find_invariants(frozen)) h_frozen = h_frozen || (inv.name == "H" && inv.conserved);
    EXPECT_TRUE(h_frozen);
    EXPECT_FALSE(secular::is_conserved(a.autonomous, K->expression - pow(a.autonomous.states[1].symbol, 2) / 2));
}

// The trace of the monodromy matrix of u'' + (delta + 2 eps cos 2t) u = 0 over one
// period pi (classical RK4, fine enough for |trace| - 2 to resolve the tongue).
double monodromy_trace(double delta, double eps) {
    constexpr int steps = 4000;
    const double h = M_PI / steps;
    double trace = 0;
    for (int column = 0; column < 2; ++column) {
        double y[2] = {column == 0 ? 1.0 : 0.0, column == 0 ? 0.0 : 1.0};
        double t = 0;
        auto f = [&](double tt, const double* v, double* dv) {
            dv[0] = v[1];
            dv[1] = -(delta + 2 * eps * std::cos(2 * tt)) * v[0];
        };
        for (int i = 0; i < steps; ++i) {
            double k1[2], k2[2], k3[2], k4[2], tmp[2];
            f(t, y, k1);
            for (int j = 0; j < 2; ++j) tmp[j] = y[j] + h / 2 * k1[j];
            f(t + h / 2, tmp, k2);
            for (int j = 0; j < 2; ++j) tmp[j] = y[j] + h / 2 * k2[j];
            f(t + h / 2, tmp, k3);
            for (int j = 0; j < 2; ++j) tmp[j] = y[j] + h * k3[j];
            f(t + h, tmp, k4);
            for (int j = 0; j < 2; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
            t += h;
        }
        trace += y[column];
    }
    return trace;
}

TEST(Analysis, MathieuSecondTongueNeedsSecondOrderAndMatchesFloquet) {
    // Abramowitz & Stegun 20.2.25: -1/12 < delta2 < 5/12 (see the spec's header).
    const Analysis a = analyze_file("tests/specs/textbook/mathieu_second_tongue.yaml");
    ASSERT_EQ(a.flow.timescale, 2);  // dA/dT1 = 0: the flow is on T2
    ASSERT_EQ(a.tongues.size(), 1u);
    expect_same(a.tongues[0].lower, "-1/12");
    expect_same(a.tongues[0].upper, "5/12");
    // Second route: Floquet multipliers of the full equation at small eps.
    const double eps = 0.05;
    auto unstable = [&](double d2) { return std::abs(monodromy_trace(4 + eps * eps * d2, eps)) > 2; };
    EXPECT_TRUE(unstable(0.0));
    EXPECT_TRUE(unstable(0.35));
    EXPECT_FALSE(unstable(-0.2));
    EXPECT_FALSE(unstable(0.55));
}

TEST(Analysis, DuffingHasAHamiltonianAndAPhaseSymmetryVanDerPolHasNeither) {
    const Analysis duffing = analyze_file("tests/specs/textbook/duffing_second_order.yaml");
    ASSERT_EQ(duffing.invariants.size(), 2u);  // H and |A|^2
    for (const auto& inv : duffing.invariants) EXPECT_TRUE(inv.conserved);
    // Van der Pol has the phase symmetry but no Hamiltonian: its Noether candidate
    // |A|^2 is rejected by the derivative check.
    const Analysis vdp = analyze_file("tests/specs/textbook/van_der_pol.yaml");
    EXPECT_TRUE(vdp.invariants.empty());
    bool rejected = false;
    for (const auto& note : vdp.flow.notes) rejected = rejected || note.find("not conserved") != std::string::npos;
    EXPECT_TRUE(rejected);
}

TEST(Analysis, TheInvariantCheckCatchesAWrongInvariant) {
    // The check that validates every invariant: a wrong candidate is not conserved.
    const Analysis a = analyze_file("derivations/parametric_duffing.yaml");
    ASSERT_FALSE(a.invariants.empty());
    const ex h = a.invariants[0].expression;
    const auto& amp = a.autonomous.amps[0];
    const ex wrong = h + amp.a * amp.ab * amp.a * amp.ab / 10;  // a changed |A|^4 coefficient
    EXPECT_TRUE(a.autonomous.derivative(h).normal().is_zero());
    EXPECT_FALSE(a.autonomous.derivative(wrong).normal().is_zero());
}

}  // namespace

namespace {

double at(const GiNaC::ex& e, const std::map<std::string, double>& values) {
    GiNaC::exmap m;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) m[*it] = values.at(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
    }
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
}

TEST(Analysis, TheDampedMathieuTongueClosesAtMuEqualsFOverFour) {
    // Nayfeh & Mook 5.4.2: unstable where delta1^2 < F^2/4 - 4 mu^2 (the linearisation's trace
    // is -2 mu; before, a damped tongue was refused).
    const Analysis a = analyze_file("tests/specs/textbook/damped_mathieu.yaml");
    ASSERT_EQ(a.tongues.size(), 1u);
    const auto& t = a.tongues[0];
    EXPECT_EQ(secular::to_string(t.trace), "-2*mu");
    for (const double mu : {0.0, 0.1, 0.2}) {
        const double edge = 0.5 * std::sqrt(1 - 16 * mu * mu);
        EXPECT_NEAR(at(t.lower, {{"F", 1.0}, {"mu", mu}}), -edge, 1e-12) << mu;
        EXPECT_NEAR(at(t.upper, {{"F", 1.0}, {"mu", mu}}), edge, 1e-12) << mu;
    }
}

TEST(Analysis, ATraceThatDependsOnTheTongueParameterIsNoTongue) {
    // Damping proportional to the detuning: det = 0 alone does not bound the instability.
    const secular::Spec spec = secular::parse_spec(
        "name: odd\nparameters: [delta1]\nequations:\n  u: \"-2*eps*delta1*diff(u,t) - (1 + eps*delta1 - eps*cos(2*t))*u\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: 1, amplitude: A}\n"
        "analysis:\n  tongue: {parameter: delta1}\n",
        "odd.yaml");
    EXPECT_THROW((void)secular::analyze(spec, secular::derive(spec)), secular::ExpansionError);
}

}  // namespace
