// The analysis of slow flows (symbolic/analysis.h) on the paper's systems and on
// textbook systems with known answers: tongues, frames, invariants, fixed points.
#include "symbolic/analysis.h"
#include "symbolic/multiple_scales.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using GiNaC::ex;
using secular::Analysis;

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
    GiNaC::parser reader(table);
    return reader(text);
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
