// Orders three and beyond where the slow flows do not commute (docs/higher-orders.md).
//
// Measured against exact numbers, not against another multiple-scales tool:
// - the Mathieu equation's first tongue, from the reconstituted flow carried to T1..T5,
//   against the Mathieu series (Abramowitz & Stegun 20.2.25) coefficient by coefficient and
//   against the characteristic value b1(q) computed by Hill's method (an Eigen
//   eigenvalue of the truncated tridiagonal recurrence), converging as eps^order;
// - the van der Pol cycle's Floquet exponent, from the reconstituted flow at orders 1..3,
//   against the exponent of the full equations' cycle (Liouville: the trace of the
//   variational equation averaged over one period);
// - the engine's reconstitution check, which fails on the classical reduction.
#include "derivation_checks.h"
#include "van_der_pol_cycle.h"

#include "numeric/floquet.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/engine/reconstitution.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using GiNaC::ex;
using secular::test::vdp_cycle_exponent;

secular::Derivation derive_with(const std::string& relative, secular::MixedDerivatives mixed, bool checks) {
    secular::DeriveOptions options;
    options.mixed = mixed;
    options.self_checks = checks;
    return secular::derive(secular::load_spec(secular::test::source_path(relative)), options);
}

// The reconstituted dA/dT1 of a single-amplitude derivation through T_upto, with conjugate(A)
// written as the plain symbol Ab (so that the linear part's coefficients can be read off).
ex flow_in(const secular::Derivation& d, int upto, const GiNaC::symbol& ab) {
    const auto r = secular::reconstitute(d, upto);
    EXPECT_EQ(r.size(), 1U);
    const ex A = d.amplitudes.front().symbol;
    return r.front().rhs.subs(GiNaC::conjugate(A) == ab, GiNaC::subs_options::no_pattern).expand();
}

// e with its symbols replaced by the symbols of the same name in `like` (two derivations
// make symbols of their own).
ex renamed(const ex& e, const ex& like) {
    std::map<std::string, ex> by_name;
    for (GiNaC::const_preorder_iterator it = like.preorder_begin(); it != like.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) by_name.emplace(GiNaC::ex_to<GiNaC::symbol>(*it).get_name(), *it);
    }
    GiNaC::exmap m;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        if (auto f = by_name.find(GiNaC::ex_to<GiNaC::symbol>(*it).get_name()); f != by_name.end()) m[*it] = f->second;
    }
    return e.subs(m, GiNaC::subs_options::no_pattern);
}

// The parameter called `name` in e (a failure if it has none).
ex parameter(const ex& e, const std::string& name) {
    if (auto symbol = secular::symbol_named(e, name)) return *symbol;
    ADD_FAILURE() << "no symbol " << name << " in " << e;
    return GiNaC::symbol(name);
}

// ---------------------------------------------------------------------------------------
// The Mathieu equation u'' + (1 + eps delta1 - eps F cos 2t) u = 0.

// dA/dT1 = i alpha A + i beta conj(A) with alpha, beta real: the trivial state is unstable
// where beta^2 > alpha^2, and the edge near delta1 = -s F/2 is alpha = s beta.
struct MathieuFlow {
    ex alpha, beta;
    ex eps, delta1, F;
};

MathieuFlow mathieu_flow(const secular::Derivation& d, int upto) {
    GiNaC::symbol ab("Ab");
    const ex g = flow_in(d, upto, ab);
    const ex A = d.amplitudes.front().symbol;
    MathieuFlow m;
    m.alpha = (g.coeff(A, 1).coeff(ab, 0) / GiNaC::I).expand();
    m.beta = (g.coeff(ab, 1).coeff(A, 0) / GiNaC::I).expand();
    EXPECT_FALSE(m.alpha.has(GiNaC::I)) << m.alpha;
    EXPECT_FALSE(m.beta.has(GiNaC::I)) << m.beta;
    m.eps = d.small;
    m.delta1 = parameter(g, "delta1");
    m.F = parameter(g, "F");
    return m;
}

// The root of alpha = s beta in delta1 near -s F/2 at numeric eps and F (Newton).
double edge_root(const MathieuFlow& m, int s, double eps, double F) {
    const ex P = (m.alpha - s * m.beta).subs(GiNaC::lst{m.eps == eps, m.F == F}).expand();
    const ex dP = P.diff(GiNaC::ex_to<GiNaC::symbol>(m.delta1));
    double x = -s * F / 2;
    for (int i = 0; i < 60; ++i) {
        const double p = GiNaC::ex_to<GiNaC::numeric>(P.subs(m.delta1 == x).evalf()).to_double();
        const double dp = GiNaC::ex_to<GiNaC::numeric>(dP.subs(m.delta1 == x).evalf()).to_double();
        const double step = p / dp;
        x -= step;
        if (std::abs(step) < 1e-16 * (1 + std::abs(x))) break;
    }
    return x;
}

// The exact edges by Hill's method: u = sum B_(2k+1) sin((2k+1)t) (or cos) solves the
// Mathieu equation u'' + (a - 2q cos 2t) u = 0 where a is an eigenvalue of the symmetric
// tridiagonal matrix diag(1 -/+ q, 9, 25, ...) with q off the diagonal; b1 (sin) is the lower
// edge, a1 (cos) the upper. Here a = 1 + eps delta1, q = eps F/2.
double hill_edge(int s, double eps, double F) {
    const int n = 40;
    const double q = eps * F / 2;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) M(k, k) = (2.0 * k + 1) * (2.0 * k + 1);
    M(0, 0) += s > 0 ? -q : q;
    for (int k = 0; k + 1 < n; ++k) M(k, k + 1) = M(k + 1, k) = q;
    const double a = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()(0);
    return (a - 1) / eps;
}

constexpr const char* mathieu = "tests/specs/textbook/mathieu_first_tongue.yaml";

// Through T5 the reconstituted tongue, as `secular analyze` gives it from the spec's
// `analysis: tongue`, is the Mathieu series, b1 and a1, term by term.
TEST(MathieuFirstTongue, EdgesAreTheMathieuSeriesThroughEpsToTheFourth) {
    const auto spec = secular::load_spec(secular::test::source_path(mathieu));
    const auto d = secular::derive(spec);
    const auto a = secular::analyze(spec, d);
    ASSERT_EQ(a.tongues.size(), 1U);
    const auto& t = a.tongues.front();
    EXPECT_EQ(t.orders, 5) << t.series_note;
    const ex F = parameter(t.lower_series, "F");
    const ex& e = d.small;
    for (int s : {1, -1}) {
        SCOPED_TRACE(s > 0 ? "lower edge (b1)" : "upper edge (a1)");
        // A&S 20.2.25 with q = eps F / 2, divided by eps.
        const ex expected = -s * F / 2 - e * pow(F, 2) / 32 + s * pow(e, 2) * pow(F, 3) / 512 -
                            pow(e, 3) * pow(F, 4) / 24576 - s * 11 * pow(e, 4) * pow(F, 5) / 1179648;
        EXPECT_TRUE(secular::test::same_expression(s > 0 ? t.lower_series : t.upper_series, expected));
    }
    // The first-order edges stay as they were.
    EXPECT_TRUE(secular::test::same_expression(t.lower, -F / 2));
}

// Hill's method agrees with the Floquet monodromy of the full equation (RK4), so the
// convergence below is against the equation's own tongue.
TEST(MathieuFirstTongue, HillEdgesAreFloquetEdges) {
    const double eps = 0.2;
    const double F = 2;
    const int steps = 4000;
    secular::floquet::Column column = secular::floquet::unfilled_column(eps, steps, eps);
    column.period = M_PI;
    for (int k = 0; k <= 2 * steps; ++k) column.q0[static_cast<std::size_t>(k)] = 1 - eps * F * std::cos(2 * (k * M_PI / (2 * steps)));
    for (int s : {1, -1}) {
        const double edge = hill_edge(s, eps, F);
        // On the edge the multipliers are -1 (a pi-antiperiodic solution): tr M = -2.
        EXPECT_NEAR(secular::floquet::monodromy(column, edge).trace(), -2, 1e-9) << "s = " << s;
        EXPECT_LT(secular::floquet::monodromy(column, edge + s * 1e-3).trace(), -2) << "inside the tongue";
        EXPECT_GT(secular::floquet::monodromy(column, edge - s * 1e-3).trace(), -2) << "on the stable side";
    }
}

struct Convergence {
    std::array<std::array<double, 2>, 5> error{};  // [order-1][eps index]
    std::array<double, 2> eps{0.1, 0.05};
    [[nodiscard]] double slope(int order) const {
        const auto& e = error[static_cast<std::size_t>(order - 1)];
        return std::log(e[0] / e[1]) / std::log(eps[0] / eps[1]);
    }
};

Convergence tongue_errors(const secular::Derivation& d, int s, double F) {
    Convergence c;
    for (int order = 1; order <= 5; ++order) {
        const MathieuFlow m = mathieu_flow(d, order);
        for (std::size_t i = 0; i < 2; ++i) {
            c.error[static_cast<std::size_t>(order - 1)][i] =
                std::abs(edge_root(m, s, c.eps[i], F) - hill_edge(s, c.eps[i], F));
        }
    }
    return c;
}

// The edge of the reconstituted flow carried to T_N is off the exact edge by O(eps^N):
// the fitted order of the error is N at every order, and the errors fall with N.
TEST(MathieuFirstTongue, EdgesConvergeToTheExactEdgesAsEpsToTheOrder) {
    const auto d = derive_with(mathieu, secular::MixedDerivatives::ordered, true);
    const double F = 2;
    for (int s : {1, -1}) {
        SCOPED_TRACE(s > 0 ? "lower edge" : "upper edge");
        const Convergence c = tongue_errors(d, s, F);
        for (int order = 1; order <= 5; ++order) {
            const auto& e = c.error[static_cast<std::size_t>(order - 1)];
            std::printf("  %s edge, order %d: error %.3e (eps = 0.1), %.3e (eps = 0.05), fitted order %.2f\n",
                        s > 0 ? "lower" : "upper", order, e[0], e[1], c.slope(order));
            EXPECT_NEAR(c.slope(order), order, 0.35) << "order " << order;
            if (order > 1) {
                EXPECT_LT(e[1], 0.2 * c.error[static_cast<std::size_t>(order - 2)][1]) << "order " << order;
            }
        }
    }
}

// The classical reduction (D2 D1 A taken as D1 D2 A) stops converging at order 3: this is the
// failure the ordered derivations fix, and the check below would have caught.
TEST(MathieuFirstTongue, TheClassicalReductionStallsAtOrderThree) {
    const auto d = derive_with(mathieu, secular::MixedDerivatives::lowest_scale_first, false);
    const Convergence c = tongue_errors(d, 1, 2);
    EXPECT_NEAR(c.slope(2), 2, 0.35);
    for (int order = 3; order <= 5; ++order) {
        EXPECT_LT(c.slope(order), 2.5) << "order " << order;
        EXPECT_GT(c.error[static_cast<std::size_t>(order - 1)][1], 0.5 * c.error[1][1]) << "order " << order;
    }
}

// ---------------------------------------------------------------------------------------
// The engine's reconstitution check.

TEST(ReconstitutionCheck, CatchesTheClassicalReduction) {
    try {
        (void)derive_with(mathieu, secular::MixedDerivatives::lowest_scale_first, true);
        FAIL() << "the classical reduction passed the engine's self-checks";
    } catch (const secular::EngineError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("reconstitution check"), std::string::npos) << what;
        EXPECT_NE(what.find("at order eps^3"), std::string::npos) << what;
    }
    EXPECT_THROW((void)derive_with("tests/specs/textbook/van_der_pol_third_order.yaml",
                                   secular::MixedDerivatives::lowest_scale_first, true),
                 secular::EngineError);
}

// Where the flows commute (or the order-1 flow is trivial) both reductions agree term by
// term, and the check passes on the classical one: it is not a check of the method's name.
TEST(ReconstitutionCheck, CommutingFlowsAreUnchanged) {
    for (const char* spec : {"tests/specs/textbook/duffing_fifth_order.yaml", "tests/specs/textbook/pendulum.yaml",
                             "tests/specs/textbook/mathieu_second_tongue.yaml",
                             "tests/specs/textbook/duffing_second_order.yaml", "derivations/dimer_well.yaml",
                             "derivations/parametric_duffing.yaml", "derivations/dimer_sliding.yaml",
                             "derivations/dimer_sliding_phase.yaml"}) {
        SCOPED_TRACE(spec);
        const auto ordered = derive_with(spec, secular::MixedDerivatives::ordered, true);
        const auto classical = derive_with(spec, secular::MixedDerivatives::lowest_scale_first, true);
        ASSERT_EQ(ordered.equations.size(), classical.equations.size());
        for (std::size_t i = 0; i < ordered.equations.size(); ++i) {
            const ex& a = ordered.equations[i].rhs;
            EXPECT_TRUE(secular::test::same_expression(a, renamed(classical.equations[i].rhs, a)))
                << ordered.equations[i].amplitude << " T" << ordered.equations[i].timescale;
        }
        ASSERT_EQ(ordered.corrections.size(), classical.corrections.size());
        for (std::size_t i = 0; i < ordered.corrections.size(); ++i) {
            const ex& a = ordered.corrections[i].value;
            EXPECT_TRUE(secular::test::same_expression(a, renamed(classical.corrections[i].value, a)))
                << ordered.corrections[i].unknown;
        }
    }
}

// Listed with the other self-checks, at every order beyond the first.
TEST(ReconstitutionCheck, ListedAtEveryOrder) {
    const auto d = derive_with(mathieu, secular::MixedDerivatives::ordered, true);
    int listed = 0;
    for (const auto& order : d.orders) {
        for (const auto& check : order.checks) listed += check.find("composed along the slow flows") != std::string::npos;
    }
    EXPECT_EQ(listed, 5);
}

// ---------------------------------------------------------------------------------------
// The van der Pol cycle: u'' + u = eps (1 - u^2) u'.


// The exponent of the reconstituted flow's cycle: with A = x real (the flow is invariant under
// rotations), d|A|^2/dt = eps h(x), h = 2 x Re G(x); the cycle is Re G(x*) = 0, and the
// exponent eps dh/d(x^2) = eps h'(x*) / (2 x*).
double flow_cycle_exponent(const secular::Derivation& d, int upto, double eps) {
    GiNaC::symbol ab("Ab");
    GiNaC::realsymbol x("x");
    const ex A = d.amplitudes.front().symbol;
    const ex g = flow_in(d, upto, ab).subs(GiNaC::lst{A == x, ab == x, d.small == eps});
    const ex re = ((g + g.conjugate()) / 2).expand();  // x real
    const ex dre = re.diff(x);
    double r = 1;
    for (int i = 0; i < 60; ++i) {
        const double v = GiNaC::ex_to<GiNaC::numeric>(re.subs(x == r).evalf()).to_double();
        const double dv = GiNaC::ex_to<GiNaC::numeric>(dre.subs(x == r).evalf()).to_double();
        r -= v / dv;
    }
    const ex h = (2 * x * re).expand();
    return eps * GiNaC::ex_to<GiNaC::numeric>(h.diff(x).subs(x == r).evalf()).to_double() / (2 * r);
}

// The cycle's exponent from the flow through T_N is off by O(eps^(N+1)) at least (the exponent
// is itself O(eps); exactly -eps - eps^3/16 + O(eps^5)): the third order removes the eps^3 error
// (with the classical reduction the error grew from order 2 to order 3, 6.2e-5 to 3.8e-4 at
// eps = 0.1).
TEST(VanDerPolCycle, FloquetExponentConvergesAtEveryOrder) {
    const auto d = derive_with("tests/specs/textbook/van_der_pol_third_order.yaml", secular::MixedDerivatives::ordered, true);
    const auto classical =
        derive_with("tests/specs/textbook/van_der_pol_third_order.yaml", secular::MixedDerivatives::lowest_scale_first, false);
    const std::array<double, 2> eps{0.1, 0.05};
    std::array<std::array<double, 2>, 3> error{};
    std::array<double, 2> classical_error{};
    for (std::size_t i = 0; i < 2; ++i) {
        const double exact = vdp_cycle_exponent(eps[i]);
        for (int order = 1; order <= 3; ++order) {
            error[static_cast<std::size_t>(order - 1)][i] = std::abs(flow_cycle_exponent(d, order, eps[i]) - exact);
        }
        classical_error[i] = std::abs(flow_cycle_exponent(classical, 3, eps[i]) - exact);
        std::printf("  eps = %.2f: exact exponent %.10f\n", eps[i], exact);
    }
    for (int order = 1; order <= 3; ++order) {
        const auto& e = error[static_cast<std::size_t>(order - 1)];
        const double slope = std::log(e[0] / e[1]) / std::log(eps[0] / eps[1]);
        std::printf("  order %d: error %.3e (eps = 0.1), %.3e (eps = 0.05), fitted order %.2f\n", order, e[0], e[1], slope);
        EXPECT_GT(slope, order + 0.6) << "order " << order;
    }
    // The order-2 flow only turns the phase (it leaves the exponent as it is); the third order
    // removes the eps^3 error.
    EXPECT_LT(error[2][1], 0.01 * error[1][1]);
    std::printf("  classical order 3: error %.3e (eps = 0.1), %.3e (eps = 0.05)\n", classical_error[0], classical_error[1]);
    EXPECT_GT(classical_error[1], 2 * error[1][1]) << "the classical third order is worse than the second";
}

}  // namespace
