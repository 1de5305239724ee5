// Floquet charts (numeric/floquet.h): known answers (constant coefficient, Liouville), the
// first Mathieu tongue against the amplitude equation at small eps and against its next
// order, the sliding dimer's exact tongue edges, agreement with the specs' linearisation,
// and a wrong tongue that the check must reject.
#include "numeric/floquet.h"
#include "paper/floquet_families.h"

#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace fl = secular::floquet;

namespace {

constexpr double pi = std::numbers::pi;

// Cells of a chart, away from the asymptotic edges by `margin` (relative to the tongue's
// width), whose stability disagrees with lower(eps) < p < upper(eps).
long disagreements(const fl::Chart& ch, double (*lower)(double), double (*upper)(double), double eps_max, double margin) {
    long bad = 0;
    for (std::size_t j = 0; j < ch.eps.size(); ++j) {
        const double e = ch.eps[j];
        if (e <= 0 || e > eps_max) continue;
        const double lo = lower(e), hi = upper(e), w = hi - lo;
        for (std::size_t i = 0; i < ch.p.size(); ++i) {
            const double p = ch.p[i];
            const bool inside = p > lo + margin * w && p < hi - margin * w;
            const bool outside = p < lo - margin * w || p > hi + margin * w;
            if (inside && !ch.unstable(i, j)) ++bad;
            if (outside && ch.unstable(i, j)) ++bad;
        }
    }
    return bad;
}

double half_eps_lower(double e) { return -e / 2; }
double half_eps_upper(double e) { return e / 2; }
double wrong_lower(double e) { return -e; }  // a tongue twice too wide
double wrong_upper(double e) { return e; }

}  // namespace

TEST(Floquet, ConstantCoefficientKnownAnswer) {
    // y'' + w^2 y = 0 over P: tr M = 2 cos(w P), det M = 1.
    fl::Column c;
    c.period = 2.0;
    c.steps = 400;
    c.q0.assign(2 * c.steps + 1, 0.81);
    c.slope = 0;
    const fl::Monodromy m = fl::monodromy(c, 0);
    EXPECT_NEAR(m.trace(), 2 * std::cos(0.9 * 2.0), 1e-10);
    EXPECT_NEAR(m.determinant(), 1, 1e-10);
    EXPECT_NEAR(m.m[1], std::sin(0.9 * 2.0) / 0.9, 1e-10);
}

TEST(Floquet, MathieuMonodromyHasUnitDeterminant) {
    const fl::Family f = secular::paper::mathieu_family();
    for (double eps : {0.1, 0.5, 1.0}) {
        const fl::Column c = f.column(eps, 512);
        for (double delta : {-0.5, 0.0, 0.3}) EXPECT_NEAR(fl::monodromy(c, delta).determinant(), 1, 1e-9) << eps << " " << delta;
    }
}

// The chart reproduces the amplitude equation's tongue -eps/2 < delta < eps/2 at small eps:
// unstable inside, stable outside (a margin of 15% of the width around the edges).
TEST(Floquet, MathieuFirstTongueAtSmallEps) {
    fl::ChartOptions o;
    o.p_min = -0.12;
    o.p_max = 0.12;
    o.eps_min = 0;
    o.eps_max = 0.2;
    o.n_p = 61;
    o.n_eps = 21;
    o.steps = 256;
    const fl::Chart ch = fl::compute_chart(secular::paper::mathieu_family(), o);
    EXPECT_EQ(disagreements(ch, half_eps_lower, half_eps_upper, 0.2, 0.15), 0);
    // A wrong tongue (twice too wide) is caught: the check can fail.
    EXPECT_GT(disagreements(ch, wrong_lower, wrong_upper, 0.2, 0.15), 50);
}

// The exact edges depart from +-eps/2 by -eps^2/32 (the Mathieu characteristic values
// a1, b1 = 1 +- q - q^2/8 + ..., q = eps/2).
TEST(Floquet, MathieuEdgesNextOrder) {
    const fl::Family f = secular::paper::mathieu_family();
    for (double eps : {0.1, 0.2, 0.4}) {
        const fl::Column c = f.column(eps, 512);
        const auto [lo, hi] = fl::tongue_edges(c, 0.0, eps / 40, eps, 50);
        const double q = eps / 2;
        EXPECT_NEAR(lo, -q - q * q / 8 + q * q * q / 64, 2 * std::pow(q, 4)) << eps;
        EXPECT_NEAR(hi, q - q * q / 8 - q * q * q / 64, 2 * std::pow(q, 4)) << eps;
    }
}

TEST(Floquet, MathieuGrowthRateMatchesTheAmplitudeEquation) {
    // At delta = 0 the amplitude equation grows as exp(T1/4): mu/eps -> 1/4.
    const fl::Column c = secular::paper::mathieu_family().column(0.01, 512);
    const double mu = std::log(fl::max_multiplier(fl::monodromy(c, 0).trace())) / c.period;
    EXPECT_NEAR(mu / 0.01, 0.25, 1e-3);
}

// y = sin(x/2) solves the linearised sliding dimer at eta = 0, y = cos(x/2) at eta = 1
// (both antiperiodic: multipliers -1), so the tongue 0 < eta < 1 is exact for every eps.
TEST(Floquet, SlidingDimerTongueEdgesAreExact) {
    const fl::Family f = secular::paper::sliding_dimer_family();
    for (double eps : {0.1, 0.3, 0.45}) {
        const fl::Column c = f.column(eps, 512);
        EXPECT_NEAR(fl::monodromy(c, 0.0).trace(), -2, 1e-8) << eps;
        EXPECT_NEAR(fl::monodromy(c, 1.0).trace(), -2, 1e-8) << eps;
        EXPECT_TRUE(fl::unstable_trace(fl::monodromy(c, 0.5).trace())) << eps;
        EXPECT_FALSE(fl::unstable_trace(fl::monodromy(c, -0.1).trace())) << eps;
        EXPECT_FALSE(fl::unstable_trace(fl::monodromy(c, 1.1).trace())) << eps;
    }
    // The growth rate at eta = 1/2 in T2 = eps^2 tau: sqrt(eta (1 - eta)) = 1/2.
    const fl::Column c = f.column(0.02, 512);
    EXPECT_NEAR(std::log(fl::max_multiplier(fl::monodromy(c, 0.5).trace())) / c.period / (0.02 * 0.02), 0.5, 2e-3);
    // No sliding solution over the top when 4 eps^2 >= 1.
    EXPECT_TRUE(std::isnan(f.column(0.5, 64).period));
}

TEST(Floquet, ChartIsTheSameOnOneOrTwoThreads) {
    fl::ChartOptions o;
    o.p_min = -0.5;
    o.p_max = 1.5;
    o.eps_max = 0.4;
    o.n_p = 17;
    o.n_eps = 9;
    o.steps = 128;
    o.threads = 1;
    const fl::Chart a = fl::compute_chart(secular::paper::sliding_dimer_family(), o);
    o.threads = 2;
    const fl::Chart b = fl::compute_chart(secular::paper::sliding_dimer_family(), o);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (std::size_t k = 0; k < a.trace.size(); ++k) {
        if (std::isnan(a.trace[k])) EXPECT_TRUE(std::isnan(b.trace[k]));
        else EXPECT_EQ(a.trace[k], b.trace[k]) << k;
    }
}

// The hand-written Hill coefficients are the specs' equations linearised: d(rhs)/dq at the
// basic state, compared at random points.
TEST(Floquet, FamiliesAreTheSpecsLinearised) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    {
        const secular::Spec s = secular::load_spec(SECULAR_SOURCE_DIR "/derivations/parametric_duffing.yaml");
        const auto& u = s.coordinate("u");
        const GiNaC::ex q = -u.rhs.diff(s.symbols.at("u")).subs(s.symbols.at("u") == 0);
        const fl::Family f = secular::paper::mathieu_family();
        for (int k = 0; k < 5; ++k) {
            const double eps = 0.5 + 0.4 * U(rng), d1 = U(rng);
            const fl::Column c = f.column(eps, 64);
            const int node = 2 * (k * 7 % 64) + 1;  // a midpoint node
            const double t = 0.5 * c.period / c.steps * node;
            const GiNaC::ex v = GiNaC::evalf(q.subs(GiNaC::lst{s.symbols.at("t") == t, s.small() == eps, s.symbols.at("delta1") == d1}));
            EXPECT_NEAR(GiNaC::ex_to<GiNaC::numeric>(v).to_double(), c.q0[node] + c.slope * eps * d1, 1e-12);
        }
    }
    {
        const secular::Spec s = secular::load_spec(SECULAR_SOURCE_DIR "/derivations/dimer_sliding.yaml");
        const auto& y = s.coordinate("y");
        const auto& x = s.coordinate("x");
        const GiNaC::ex Y = s.symbols.at("y"), X = s.symbols.at("x");
        const GiNaC::ex q = -y.rhs.diff(GiNaC::ex_to<GiNaC::symbol>(Y)).subs(Y == 0);
        const GiNaC::ex fx = x.rhs.subs(Y == 0);
        for (int k = 0; k < 5; ++k) {
            const double eps = 0.2 + 0.1 * U(rng), eta = U(rng), xv = pi * U(rng);
            const GiNaC::lst at{X == xv, s.small() == eps, s.symbols.at("eta") == eta, s.symbols.at("kappa3") == 0.3,
                                s.symbols.at("kappa4") == 0.2};
            const double qv = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(q.subs(at))).to_double();
            const double fv = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(fx.subs(at))).to_double();
            EXPECT_NEAR(qv, 0.25 - eta * eps * eps + eps * eps * std::cos(xv), 1e-12);
            EXPECT_NEAR(fv, -eps * eps * std::sin(xv), 1e-12);
        }
    }
}

// The chart of any spec (numeric/floquet_system.h) on its code compiled at run time, against
// the paper's hand-typed Hill family and against the amplitude equations.
#include "numeric/floquet_system.h"
#include "numeric/jit/compiled_system.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"

namespace {

secular::numeric::CompiledSystem compiled_duffing() {
    const secular::Spec spec = secular::load_spec(SECULAR_SOURCE_DIR "/derivations/parametric_duffing.yaml");
    return secular::numeric::CompiledSystem::load(spec, [&spec] { return secular::codegen::build_model(spec, secular::derive(spec)); });
}

TEST(SpecFloquet, AgreesWithTheHandTypedMathieuFamily) {
    // u'' + (1 + eps delta1 - eps cos 2t) u = 0 both ways: the spec linearised about u = 0, and
    // the family of the paper's wing with delta = eps delta1.
    const auto code = compiled_duffing();
    const auto family = secular::paper::mathieu_family();
    for (const auto& [eps, delta1] : std::vector<std::pair<double, double>>{{0.2, 0.3}, {0.2, 0.7}, {0.4, -0.45}, {0.1, 0.0}}) {
        const secular::floquet::Multipliers m =
            secular::floquet::multipliers(code.system().full(), {eps, delta1}, {0, 0}, std::numbers::pi, 512);
        const double trace = fl::monodromy(family.column(eps, 512), eps * delta1).trace();
        EXPECT_NEAR(m.max_abs, fl::max_multiplier(trace), 1e-9) << "eps " << eps << ", delta1 " << delta1;
        EXPECT_NEAR(m.determinant, 1, 1e-9) << "Liouville: no damping, det = 1";
        EXPECT_EQ(m.orbit_gap, 0) << "u = 0 is a solution";
    }
}

TEST(SpecFloquet, TheCentreGrowsAtTheAmplitudeEquationsRate) {
    // 2i A' = -delta1 A + conj(A)/2 grows like exp(T1/4) at delta1 = 0: exponent eps/4.
    const auto code = compiled_duffing();
    for (const double eps : {0.02, 0.01}) {
        const auto m = secular::floquet::multipliers(code.system().full(), {eps, 0.0}, {0, 0}, std::numbers::pi, 256);
        EXPECT_NEAR(m.exponent / eps, 0.25, 0.02 * 0.25) << eps;
    }
    // Outside the tongue the trivial state is stable (|lambda| = 1, a centre of the map).
    const auto outside = secular::floquet::multipliers(code.system().full(), {0.02, 1.0}, {0, 0}, std::numbers::pi, 256);
    EXPECT_NEAR(outside.max_abs, 1, 1e-9);
}

}  // namespace
