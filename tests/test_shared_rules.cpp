// The jobs written once for the whole tree (issue 25): the join and number printers
// (io/text.h), the fixed-point classifier with its one tolerance (symbolic/analysis/analysis.h) and
// the demodulator (numeric/envelope.h) and the TeX namer (symbolic/print/tex_names.h). Each test pins the rule, so that a change of the
// tolerance, the digits or the window fails here before it changes an output elsewhere.
#include "io/text.h"
#include "numeric/envelope.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/print/tex_names.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace {

using secular::FixedPointType;
using cd = std::complex<double>;

TEST(Text, JoinPutsTheSeparatorOnlyAfterSomethingWritten) {
    EXPECT_EQ(secular::text::join({"a", "b", "c"}), "a, b, c");
    EXPECT_EQ(secular::text::join({"a", "b"}, " + "), "a + b");
    EXPECT_EQ(secular::text::join({}), "");
    // The rule of the seven copies it replaces: an empty first item writes no separator.
    EXPECT_EQ(secular::text::join({"", "b"}), "b");
}

TEST(Text, NumberIsPrintfG) {
    EXPECT_EQ(secular::text::number(0.1234567), "0.123457");  // 6 digits by default
    EXPECT_EQ(secular::text::number(12345.678, 3), "1.23e+04");
    EXPECT_EQ(secular::text::number(1e-7, 3), "1e-07");
    EXPECT_EQ(secular::text::number(2.0, 17), "2");
    EXPECT_EQ(secular::text::number(0.1, 17), "0.10000000000000001");
    EXPECT_EQ(secular::text::number(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(secular::text::finite_number(std::numeric_limits<double>::infinity(), 3), "nan");
    EXPECT_EQ(secular::text::finite_number(-std::numeric_limits<double>::quiet_NaN(), 3), "nan");
    EXPECT_EQ(secular::text::finite_number(0.5, 3), "0.5");
}

FixedPointType planar(double trace, double det) { return secular::fixed_point_type(secular::planar_eigenvalues(trace, det)); }

TEST(FixedPointType, OneToleranceRelativeToTheEigenvalues) {
    EXPECT_EQ(secular::fixed_point_tolerance, 1e-9);
    // Eigenvalues +-i with a real part of 5e-11 and 5e-9: a centre within the tolerance, a
    // focus beyond it (the figures' old rule, 1e-12, called the first a focus; 1e-7 would
    // call the second a centre).
    EXPECT_EQ(planar(1e-10, 1), FixedPointType::centre);
    EXPECT_EQ(planar(1e-8, 1), FixedPointType::unstable_focus);
    EXPECT_EQ(planar(-1e-8, 1), FixedPointType::stable_focus);
    // Relative: eigenvalues +-1e6 i, a real part of 5e-5 is within 1e-9 * (1 + 1e6).
    EXPECT_EQ(planar(1e-4, 1e12), FixedPointType::centre);
    EXPECT_EQ(planar(1e-2, 1e12), FixedPointType::unstable_focus);
    // Absolute near zero: a vanishing Jacobian is degenerate, not a node.
    EXPECT_EQ(planar(-1e-10, 0), FixedPointType::degenerate);
}

TEST(FixedPointType, TheRuleFromTheEigenvalues) {
    EXPECT_EQ(planar(0, -1), FixedPointType::saddle);
    EXPECT_EQ(planar(0, 1), FixedPointType::centre);
    EXPECT_EQ(planar(-3, 2), FixedPointType::stable_node);    // -1, -2
    EXPECT_EQ(planar(3, 2), FixedPointType::unstable_node);   // 1, 2
    EXPECT_EQ(planar(-2, 1), FixedPointType::stable_node);    // a double root: a node
    EXPECT_EQ(planar(-1, 1), FixedPointType::stable_focus);
    EXPECT_EQ(planar(-1, 0), FixedPointType::degenerate);     // 0, -1: a circle of fixed points
    EXPECT_EQ(planar(1, 0), FixedPointType::unstable_node);   // 0, 1: unstable all the same
    // Any dimension: a centre pair beside decaying directions, and a saddle among them.
    const std::vector<cd> centre{{-1, 0}, {-2, 0}, {0, 1}, {0, -1}};
    EXPECT_EQ(secular::fixed_point_type(centre), FixedPointType::centre);
    const std::vector<cd> saddle{{-1, 0}, {2, 0}, {0, 1}, {0, -1}};
    EXPECT_EQ(secular::fixed_point_type(saddle), FixedPointType::saddle);
    EXPECT_EQ(secular::is_stable(planar(-1, 1)), std::optional<bool>(true));
    EXPECT_EQ(secular::is_stable(planar(0, 1)), std::nullopt);
    EXPECT_EQ(secular::to_string(planar(-1, 1)), "stable focus");
}

TEST(Demodulator, PeriodAveragesGiveTheAmplitudeAndDropTheHarmonics) {
    // q = 2|A| cos(w t + phi) + a third harmonic, 32 samples a period: Z averaged over a
    // period is A (scale 2) to rounding; the harmonic averages out exactly.
    const double w = 1.7, a = 0.3, phi = 0.4;
    const int per = 32;
    const double h = 2 * std::numbers::pi / w / per;
    std::vector<cd> z;
    for (int i = 0; i <= 3 * per; ++i) {
        const double t = i * h;
        const double q = 2 * a * std::cos(w * t + phi) + 0.1 * std::cos(3 * w * t);
        const double dq = -2 * a * w * std::sin(w * t + phi) - 0.3 * w * std::sin(3 * w * t);
        z.push_back(secular::numeric::slow_phasor(t, q, dq, w, 2.0));
    }
    const auto avg = secular::numeric::period_averages(z, per);
    ASSERT_EQ(avg.size(), z.size() - per);  // centred at samples per/2 .. n-1-per/2
    for (const auto& v : avg) {
        EXPECT_NEAR(v.real(), a * std::cos(phi), 1e-13);
        EXPECT_NEAR(v.imag(), a * std::sin(phi), 1e-13);
    }
    EXPECT_TRUE(secular::numeric::period_averages(std::vector<cd>(per), per).empty());
}

TEST(TexNames, OneLetterTableTwoSubscriptConventions) {
    EXPECT_EQ(secular::tex_letter("sigma"), "\\sigma");
    EXPECT_EQ(secular::tex_letter("Omega"), "\\Omega");
    EXPECT_EQ(secular::tex_letter("eps"), "\\varepsilon");
    EXPECT_EQ(secular::tex_letter("x"), "x");
    // Labels and verdicts: braced subscripts, the spec's tex: first, perturbations, _s.
    EXPECT_EQ(secular::tex_name("kappa4"), "\\kappa_{4}");
    EXPECT_EQ(secular::tex_name("sigma", {{"sigma", "\\tilde\\sigma"}}), "\\tilde\\sigma");
    EXPECT_EQ(secular::tex_name("dchi"), "\\delta \\chi");
    EXPECT_EQ(secular::tex_name("dAr"), "\\delta A_r");
    EXPECT_EQ(secular::tex_name("theta_s"), "\\theta^*");
    EXPECT_EQ(secular::tex_name("delta1"), "\\delta_{1}");
    // Inside printed expressions (derive's golden LaTeX): one digit unbraced, underscores named.
    EXPECT_EQ(secular::tex_symbol_name("kappa4"), "\\kappa_4");
    EXPECT_EQ(secular::tex_symbol_name("omega12"), "\\omega_{12}");
    EXPECT_EQ(secular::tex_symbol_name("phi_A"), "\\phi_{A}");
    EXPECT_EQ(secular::tex_symbol_name("delta1_A"), "{\\delta_1}_{A}");
    EXPECT_EQ(secular::tex_symbol_name("eps"), "\\varepsilon");
}

}  // namespace
