// Closed-form potentials (symbolic/analysis/potential.h): -dV/dq = f, V(0) = 0, checked here
// independently by differentiation and by evaluation at random points.
#include "symbolic/analysis/potential.h"
#include "symbolic/analysis/slow_flow.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace {

using GiNaC::ex;

double value(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

// -dV/dq_i - f_i at random points, the largest in absolute value.
double worst_residual(const ex& v, const std::vector<ex>& f, const std::vector<ex>& q, const GiNaC::exmap& fixed = {}) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-3, 3);
    double worst = 0;
    for (int n = 0; n < 20; ++n) {
        GiNaC::exmap at = fixed;
        for (const auto& s : q) at[s] = uni(rng);
        for (std::size_t i = 0; i < q.size(); ++i) {
            worst = std::max(worst, std::abs(value((-v.diff(GiNaC::ex_to<GiNaC::symbol>(q[i])) - f[i]).subs(at, GiNaC::subs_options::no_pattern))));
        }
    }
    return worst;
}

TEST(Potential, PendulumAndDuffing) {
    const GiNaC::realsymbol u("u"), eps("eps");
    const auto pendulum = secular::closed_form_potential({-sin(u)}, {u});
    ASSERT_TRUE(pendulum);
    EXPECT_TRUE((*pendulum - (1 - cos(u))).expand().is_zero()) << *pendulum;
    const auto duffing = secular::closed_form_potential({-u - eps * pow(u, 3)}, {u});
    ASSERT_TRUE(duffing);
    EXPECT_TRUE((*duffing - (pow(u, 2) / 2 + eps * pow(u, 4) / 4)).expand().is_zero()) << *duffing;
}

TEST(Potential, PolynomialTimesTrigonometric) {
    const GiNaC::realsymbol q("q");
    const ex f = pow(q, 2) * sin(2 * q) + 3 * q * cos(q / 2) - exp(-q);
    const auto v = secular::closed_form_potential({f}, {q});
    ASSERT_TRUE(v);
    EXPECT_LT(worst_residual(*v, {f}, {q}), 1e-12) << *v;
    EXPECT_NEAR(value(v->subs(q == 0)), 0, 1e-15);
    // Hyperbolic terms.
    const ex g = -sinh(q) + q * cosh(2 * q);
    const auto w = secular::closed_form_potential({g}, {q});
    ASSERT_TRUE(w);
    EXPECT_LT(worst_residual(*w, {g}, {q}), 1e-12) << *w;
}

TEST(Potential, ThePapersDimers) {
    for (const char* name : {"dimer_well", "dimer_sliding"}) {
        const secular::Spec spec = secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/derivations/" + name + ".yaml");
        std::vector<ex> f;
        std::vector<ex> q;
        for (const auto& c : spec.coordinates) {
            f.push_back(c.rhs);
            q.push_back(spec.symbols.at(c.name));
        }
        const auto v = secular::closed_form_potential(f, q);
        ASSERT_TRUE(v) << name;
        GiNaC::exmap fixed;
        for (const auto& p : spec.parameters) fixed[spec.symbols.at(p)] = 0.37;
        fixed[spec.small()] = 0.21;
        EXPECT_LT(worst_residual(*v, f, q, fixed), 1e-12) << name << ": " << *v;
        GiNaC::exmap zero = fixed;
        for (const auto& s : q) zero[s] = 0;
        EXPECT_NEAR(value(v->subs(zero, GiNaC::subs_options::no_pattern)), 0, 1e-14) << name;
    }
}

TEST(Potential, RefusesWhatIsNotAGradientOrNotIntegrable) {
    const GiNaC::realsymbol x("x"), y("y");
    // A rotation: curl 2, no potential.
    EXPECT_FALSE(secular::closed_form_potential({y, -x}, {x, y}));
    // A gradient whose antiderivative is a logarithm: not of the supported form.
    EXPECT_FALSE(secular::closed_form_potential({-x / (1 + pow(x, 2))}, {x}));
    EXPECT_FALSE(secular::antiderivative(sqrt(x), x));
}

TEST(Potential, AntiderivativeDifferentiatesBack) {
    const GiNaC::realsymbol q("q"), a("a");
    const ex e = pow(q, 3) * exp(a * q) + sin(q) * cos(3 * q);
    const auto F = secular::antiderivative(e, q);
    ASSERT_TRUE(F);
    GiNaC::exmap at{{a, 0.7}};
    for (double x : {-1.3, 0.2, 2.5}) {
        at[q] = x;
        EXPECT_NEAR(value(F->diff(q).subs(at)), value(e.subs(at)), 1e-12);
    }
}

}  // namespace
