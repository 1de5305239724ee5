// symbolic/algebra/radicals.h: exact zero tests with radicals of the parameters, and the polar form of
// a flow whose frequency is such a radical (symbolic/algebra/positive_parameters.h).
#include "derivation_checks.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/algebra/radicals.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using GiNaC::ex;

// (1+2k)^(3/2) - sqrt(1+2k) - 2k sqrt(1+2k) is 0, which normal() alone does not see: it takes
// (1+2k)^(3/2) for a symbol of its own (the test of the helper's reason to exist: it fails if
// vanishes() is normal().is_zero()). The reconstitution check of the symbolic-k pendula at
// eps^(5/2) left this numerator over, and certify refused the right derivation.
TEST(Radicals, ASquareRootAgainstItsInverse) {
    const GiNaC::realsymbol k("k");
    const ex e = pow(1 + 2 * k, ex(3) / 2) - sqrt(1 + 2 * k) - 2 * k * sqrt(1 + 2 * k);
    EXPECT_FALSE(e.normal().is_zero());
    EXPECT_TRUE(secular::vanishes(e));
}

TEST(Radicals, PowersOfTheRadicalReduceModuloItsSquare) {
    const GiNaC::realsymbol k("k"), m("m");
    const ex s = sqrt(1 + 2 * k);
    // s^3 = (1 + 2k) s, s^(-3) = s / (1 + 2k)^2, and a second, independent radical.
    EXPECT_TRUE(secular::vanishes(pow(1 + 2 * k, ex(3) / 2) - (1 + 2 * k) * s));
    EXPECT_TRUE(secular::vanishes(pow(1 + 2 * k, ex(-3) / 2) - s / pow(1 + 2 * k, 2)));
    EXPECT_TRUE(secular::vanishes(s * sqrt(m) / (k + 2 * k * k) - sqrt(m) / (k * s)));
    // A cube root: c^2 / c^(-1) = c^3 = k.
    EXPECT_TRUE(secular::vanishes(pow(k, ex(2) / 3) / pow(k, ex(-1) / 3) - k));
}

// The squares out of the roots (take_squares_out_of_roots), for printing closed forms: the
// absorber's pitchfork threshold as the solver gives it, and as a reader would write it.
TEST(Radicals, SquaresComeOutOfTheRootsOfAClosedForm) {
    const GiNaC::realsymbol a1("a1"), mu1("mu1"), mu2("mu2"), sigma("sigma"), F("F");
    const ex threshold = ex(1) / 2 * pow(a1, -2) *
                         sqrt(1024 * a1 * a1 * mu1 * mu1 * mu2 * mu2 + 1024 * a1 * a1 * mu1 * mu1 * sigma * sigma +
                              256 * a1 * a1 * mu2 * mu2 * sigma * sigma + 256 * a1 * a1 * pow(sigma, 4));
    EXPECT_EQ(secular::to_string(secular::take_squares_out_of_roots(threshold)), "8*abs(a1)^(-1)*sqrt((4*mu1^2+sigma^2)*(mu2^2+sigma^2))");
    EXPECT_EQ(secular::to_string(secular::take_squares_out_of_roots(sqrt(F * F / (mu2 * mu2 + sigma * sigma)) / 4)),
              "1/4*(mu2^2+sigma^2)^(-1/2)*abs(F)");
    // Nothing to take out: unchanged.
    const ex plain = sqrt(1 + 2 * mu1) + mu2;
    EXPECT_TRUE(secular::take_squares_out_of_roots(plain).is_equal(plain));
}

// The same value for every real value of the symbols, of either sign, and on either side of a
// root's branch cut (sqrt(N/D) is not sqrt(N)/sqrt(D) for N > 0 > D: the rest stays one root).
TEST(Radicals, TakingSquaresOutKeepsTheValueForEverySign) {
    const GiNaC::realsymbol x("x"), y("y"), z("z");
    const std::vector<ex> cases{
        sqrt(4 * x * x * y),
        pow(x * x * pow(y, 3), ex(-1) / 2),
        sqrt(ex(9) / 4 * (x * x + y * y)) * pow(x, -2),
        pow(x, -2) * sqrt(x * x * z) * y,
        sqrt(-4 * x * x),
        sqrt(x * x * y / (z * z * (1 + y))),
        sqrt(ex(8) / 27 * pow(x + y, 2) * z) + sqrt(x * x),
        sqrt(12 * pow(x, 4) * pow(y, 3) / (18 * z)),
    };
    const std::vector<double> values{-2.5, -1.3, -0.3, 0.7, 1.9};
    for (const auto& e : cases) {
        const ex t = secular::take_squares_out_of_roots(e);
        for (const double vx : values) {
            for (const double vy : values) {
                for (const double vz : values) {
                    const GiNaC::exmap at{{x, vx}, {y, vy}, {z, vz}};
                    const ex before = e.subs(at).evalf(), after = t.subs(at).evalf();
                    const ex d = abs(before - after).evalf();
                    ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(d)) << e << " -> " << t;
                    EXPECT_LT(GiNaC::ex_to<GiNaC::numeric>(d).to_double(), 1e-12 * (1 + GiNaC::ex_to<GiNaC::numeric>(abs(before).evalf()).to_double()))
                        << e << " -> " << t << " at x = " << vx << ", y = " << vy << ", z = " << vz;
                }
            }
        }
    }
}

TEST(Radicals, WhatIsNotZeroIsNot) {
    const GiNaC::realsymbol k("k"), m("m");
    EXPECT_FALSE(secular::vanishes(sqrt(1 + 2 * k) - 1));
    EXPECT_FALSE(secular::vanishes(sqrt(1 + 2 * k) - sqrt(1 + 2 * m)));
    EXPECT_FALSE(secular::vanishes(1 / sqrt(1 + 2 * k) - sqrt(1 + 2 * k)));
    EXPECT_FALSE(secular::vanishes(pow(k, ex(1) / 3) - sqrt(k)));
    EXPECT_TRUE(secular::vanishes(ex(0)));
    EXPECT_FALSE(secular::vanishes(k));
}

// Roots of one base whose degrees have an lcm beyond any int (97 89 83 79 73 = 4.1e9) are not
// reduced (the reduction would keep 4e9 coefficients, and the degree does not fit an int), so
// not taken for zero even where the expression is; a root of degree 97 is reduced.
TEST(Radicals, RootsOfHugeDegreeAreNotDecided) {
    const GiNaC::realsymbol k("k");
    ex huge = 0;
    for (const int d : {97, 89, 83, 79, 73}) huge += pow(1 + k, ex(1) / d);
    const ex zero = pow(1 + 2 * k, ex(3) / 2) - sqrt(1 + 2 * k) - 2 * k * sqrt(1 + 2 * k);
    EXPECT_FALSE(secular::vanishes(huge * zero));
    EXPECT_TRUE(secular::vanishes(pow(1 + k, ex(1) / 97) * zero));
}

// The polar form of the symbolic-k pendula: R_B' = -mu R_B, phi_B' = -(R_A^2/2 + R_B^2/4)/sqrt(1+2k).
// GiNaC's parts of (1+2k)^(-1/2) for a real k are abs(1+2k)^(-1/2) cos(1/2 atan2(0, 1+2k)):
// R_B' carried sin(-1/2 atan2(0, 1+2k)) terms before.
TEST(Radicals, ThePolarFormOfARadicalFrequencyHasNoArgument) {
    const secular::Spec spec = secular::load_spec(std::filesystem::path(SECULAR_SOURCE_DIR) / "tests/specs/modes/coupled_pendula_symbolic.yaml");
    const secular::Analysis a = secular::analyze(spec, secular::derive(spec));
    ASSERT_EQ(a.polar.equations.size(), 4U);
    const ex k = spec.symbols.at("k"), mu = spec.symbols.at("mu");
    const ex RA = a.polar.radius[0], RB = a.polar.radius[1];
    EXPECT_TRUE(secular::vanishes(a.polar.equations[2].rhs + mu * RB)) << a.polar.equations[2].rhs;
    EXPECT_TRUE(secular::vanishes(a.polar.equations[3].rhs + (RA * RA / 2 + RB * RB / 4) / sqrt(1 + 2 * k))) << a.polar.equations[3].rhs;
}

// The symbolic-k pendula to second order, every self-check of every order passing (the
// reconstitution check refused it at eps^(5/2) before), and at k = 8/9 the amplitude equations
// of the rational twin (tests/specs/textbook/coupled_pendula.yaml) term by term.
TEST(Radicals, ThePendulaWithASymbolicStiffnessToSecondOrderAreTheRationalOnesAtKEqualsEightNinths) {
    const std::string body = R"yaml(
equations:
  u: "-sin(u) - K*(u - v) - 2*eps*mu*diff(u,t)"
  v: "-sin(v) - K*(v - u) - 2*eps*mu*diff(v,t)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1 + eps^2*u2)"
  v: "sqrt(eps)*(v0 + eps*v1 + eps^2*v2)"
timescales: [T0, T1, T2]
leading: {modes: [A, B]}
)yaml";
    auto with = [&](const std::string& parameters, const std::string& K) {
        std::string text = "name: pendula\nparameters: " + parameters + body;
        for (std::size_t at = text.find('K'); at != std::string::npos; at = text.find('K', at + K.size())) text.replace(at, 1, K);
        return secular::test::derive_text(text);
    };
    const auto symbolic = with("[mu, k]", "k");
    const auto rational = with("[mu]", "8/9");
    const ex k = symbolic.spec.symbols.at("k");
    for (const std::string amplitude : {"A", "B"}) {
        for (int T = 1; T <= 2; ++T) {
            ASSERT_TRUE(secular::test::has_equation(symbolic.derivation, amplitude, T));
            ASSERT_TRUE(secular::test::has_equation(rational.derivation, amplitude, T));
            const ex s = symbolic.derivation.equation(amplitude, T)->rhs.subs(k == ex(8) / 9);
            // The same names in both (A, B, mu): compare as text-free expressions by parsing one in the other's table.
            const ex r = secular::test::parse(secular::to_string(rational.derivation.equation(amplitude, T)->rhs), symbolic.symbols);
            EXPECT_TRUE(secular::vanishes(s - r)) << "d" << amplitude << "/dT" << T << ": " << s << " against " << r;
        }
    }
}

}  // namespace
