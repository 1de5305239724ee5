// Frequencies beyond the rationals (symbolic/algebra/frequencies.h, docs/spec.md): the generators of a
// set of frequencies, the textbook cases with a symbolic and an irrational frequency against
// their known answers, exactly, their certification, the refusals, and the near-resonance of
// the values the numerical commands give.
#include "derivation_checks.h"

#include "study/certification.h"
#include "study/study.h"
#include "symbolic/algebra/frequencies.h"
#include "symbolic/engine/resonances.h"
#include "symbolic/algebra/ginac_util.h"

#include <gtest/gtest.h>

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using secular::test::derive_file;
using secular::test::derive_text;
using secular::test::has_equation;
using secular::test::parse;
using secular::test::same_expression;

// The natural form natural_factor * dA/dTk of a derived equation against the known one.
::testing::AssertionResult natural(const secular::test::Derived& d, const std::string& amplitude, int k, const std::string& expected) {
    if (!has_equation(d.derivation, amplitude, k)) return has_equation(d.derivation, amplitude, k);
    const auto& eq = *d.derivation.equation(amplitude, k);
    return same_expression(eq.natural_factor * eq.rhs, parse(expected, d.symbols));
}

// --- the generators

TEST(FrequencyBasis, RationalFrequenciesHaveTheirGcdAsTheOneGenerator) {
    const auto b = secular::frequency_basis({numeric(1), numeric(3, 2), numeric(0)}, {});
    ASSERT_EQ(b.generators.size(), 1U);
    EXPECT_TRUE(b.generators[0].is_equal(numeric(1, 2)));
    EXPECT_EQ(b.exponents, (std::vector<std::vector<numeric>>{{2}, {3}, {0}}));
}

TEST(FrequencyBasis, RadicalsInCanonicalFormShareAGenerator) {
    // sqrt(8) = 2 sqrt(2); sqrt(6) and sqrt(2)*sqrt(3) are one radical.
    const auto b = secular::frequency_basis({sqrt(ex(8)), sqrt(ex(2)), sqrt(ex(6)), sqrt(ex(2)) * sqrt(ex(3)) / 2}, {});
    ASSERT_EQ(b.generators.size(), 2U);
    EXPECT_TRUE(same_expression(b.generators[0], sqrt(ex(2))));
    EXPECT_TRUE(same_expression(b.generators[1], sqrt(ex(6)) / 2));
    EXPECT_EQ(b.exponents, (std::vector<std::vector<numeric>>{{2, 0}, {1, 0}, {0, 2}, {0, 1}}));
}

TEST(FrequencyBasis, IndependentGeneratorsForOneAndSqrt2AndASymbol) {
    const GiNaC::realsymbol w0("w0");
    const auto b = secular::frequency_basis({numeric(1), sqrt(ex(2)), 1 + sqrt(ex(2)), 3 * w0 / 2, w0}, {w0});
    ASSERT_EQ(b.generators.size(), 3U);
    EXPECT_TRUE(same_expression(b.generators[0], 1));
    EXPECT_TRUE(same_expression(b.generators[1], sqrt(ex(2))));
    EXPECT_TRUE(same_expression(b.generators[2], w0 / 2));
    EXPECT_EQ(b.exponents[2], (std::vector<numeric>{1, 1, 0}));
    EXPECT_EQ(b.exponents[3], (std::vector<numeric>{0, 0, 3}));
}

TEST(FrequencyBasis, ParametersAreTakenPositive) {
    // sqrt(w0^2) is w0 for w0 > 0: one generator.
    const GiNaC::realsymbol w0("w0");
    const auto b = secular::frequency_basis({w0, sqrt(pow(w0, 2)) * 2}, {w0});
    ASSERT_EQ(b.generators.size(), 1U);
    EXPECT_EQ(b.exponents, (std::vector<std::vector<numeric>>{{1}, {2}}));
}

TEST(FrequencyBasis, AnUndecidableRelationIsRefusedWithTheRelationFound) {
    try {
        secular::frequency_basis({sqrt(ex(2)) + sqrt(ex(3)), sqrt(5 + 2 * sqrt(ex(6)))}, {});
        FAIL() << "no refusal";
    } catch (const secular::FrequencyError& e) {
        EXPECT_EQ(e.index(), 1U);
        EXPECT_NE(std::string(e.what()).find("numerically sqrt(2)+sqrt(3)-sqrt(5+2*sqrt(6)) = 0"), std::string::npos) << e.what();
    }
    // Two functions of the parameters with a linear relation over the reals: refused too.
    const GiNaC::realsymbol k("k");
    EXPECT_THROW(secular::frequency_basis({sqrt(1 + k), sqrt(2 + 2 * k)}, {k}), secular::FrequencyError);
}

TEST(FrequencyBasis, PositiveFrequency) {
    const GiNaC::realsymbol k("k");
    const GiNaC::realsymbol m("m");
    for (ex f : {ex(sqrt(ex(2))), ex(3 * sqrt(ex(5)) / 2), ex(sqrt(k / m)), ex(sqrt(1 + 2 * k)), ex(k)}) {
        EXPECT_FALSE(secular::positive_frequency(f, {k, m})) << f;
    }
    ex negative = k - 1;
    EXPECT_EQ(secular::positive_frequency(negative, {k}).value_or(""),
              "is not positive for every positive value of its parameters (at k = 1/2 it is -1/2)");
}

// --- the textbook cases

// tests/specs/textbook/duffing_symbolic_w0.yaml (its comment derives the answer by hand):
// 2 I w0 (A' + mu A) + 3 alpha A^2 conj(A) = 0.
TEST(SymbolicFrequency, DampedDuffingWithW0) {
    const auto d = derive_file("tests/specs/textbook/duffing_symbolic_w0.yaml");
    EXPECT_TRUE(natural(d, "A", 1, "-2*I*w0*mu*A - 3*alpha*A^2*conjugate(A)"));
    EXPECT_EQ(secular::to_string(d.derivation.amplitudes.at(0).frequency), "w0");
}

// Undamped, to second order: u'' + w0^2 u = -eps alpha u^3. Rescaling time by w0 turns it into
// u'' + u = -eps (alpha/w0^2) u^3, whose second order is dA/dT2' = -15/16 I (alpha/w0^2)^2 A^3
// conj(A)^2 (Nayfeh 1981, sec. 6.2.1, with alpha = w0 = 1); T2' = w0 T2 gives the w0^-3.
TEST(SymbolicFrequency, DuffingWithW0ToSecondOrder) {
    const auto d = derive_text(
        "name: duffing_w0\nparameters: [w0, alpha]\nequations:\n  u: \"-w0^2*u - eps*alpha*u^3\"\n"
        "expansion:\n  u: \"u0 + eps*u1 + eps^2*u2\"\ntimescales: [T0, T1, T2]\nleading:\n  u0: {oscillator: w0, amplitude: A}\n");
    ASSERT_TRUE(has_equation(d.derivation, "A", 2));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", 1)->rhs, parse("3/2*I*alpha/w0*A^2*conjugate(A)", d.symbols)));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", 2)->rhs, parse("-15/16*I*alpha^2/w0^3*A^3*conjugate(A)^2", d.symbols)));
}

// sqrt(k/m) as written: u'' + (k/m) u = -eps u^3, 2 I sqrt(k/m) A' = -3 A^2 conj(A). The
// parameters are positive in a frequency; GiNaC simplifies sqrt(k/m)*k^(-1/2)*sqrt(m) to 1 only
// for positive symbols, so the comparison substitutes them.
TEST(SymbolicFrequency, SqrtOfARatioOfParameters) {
    const auto d = derive_text(
        "name: spring\nparameters: [k, m]\nequations:\n  u: \"-k/m*u - eps*u^3\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: sqrt(k/m), amplitude: A}\n");
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    const auto& eq = *d.derivation.equation("A", 1);
    const GiNaC::exmap positive{{d.symbols.at("k"), GiNaC::possymbol("k")}, {d.symbols.at("m"), GiNaC::possymbol("m")}};
    EXPECT_TRUE(same_expression((eq.natural_factor * eq.rhs).subs(positive), parse("-3*A^2*conjugate(A)", d.symbols)));
    EXPECT_EQ(secular::to_string(eq.natural_factor), "(2*I)*sqrt(k*m^(-1))");
}

// tests/specs/textbook/coupled_one_sqrt2.yaml: the cross-Kerr terms, nothing else resonant.
TEST(IrrationalFrequency, CoupledOscillatorsOfFrequenciesOneAndSqrt2) {
    const auto d = derive_file("tests/specs/textbook/coupled_one_sqrt2.yaml");
    EXPECT_TRUE(natural(d, "A", 1, "-3*alpha*A^2*conjugate(A) - 2*beta*A*B*conjugate(B)"));
    EXPECT_TRUE(natural(d, "B", 1, "-3*gamma*B^2*conjugate(B) - 2*beta*A*conjugate(A)*B"));
    EXPECT_TRUE(same_expression(d.derivation.equation("B", 1)->natural_factor, parse("2*I*sqrt(2)", d.symbols)));
}

// tests/specs/textbook/internal_resonance_symbolic.yaml: 2 I w A' = a1 conj(A) B,
// 4 I w B' = -4 w sigma B + a2 A^2.
TEST(SymbolicFrequency, InternalResonanceWrittenAsADetuning) {
    const auto d = derive_file("tests/specs/textbook/internal_resonance_symbolic.yaml");
    EXPECT_TRUE(natural(d, "A", 1, "a1*conjugate(A)*B"));
    EXPECT_TRUE(natural(d, "B", 1, "-4*w*sigma*B + a2*A^2"));
}

// Without the detuning the two symbolic frequencies w1, w2 are independent: no coupling term
// survives at order eps (x y has no part at w1 or w2 unless w2 = 2 w1 identically).
TEST(SymbolicFrequency, DistinctSymbolicFrequenciesDoNotResonate) {
    const auto d = derive_text(
        "name: two\nparameters: [w1, w2, a1, a2]\nequations:\n  x: \"-w1^2*x + eps*a1*x*y\"\n  y: \"-w2^2*y + eps*a2*x^2\"\n"
        "expansion:\n  x: \"x1 + eps*x2\"\n  y: \"y1 + eps*y2\"\ntimescales: [T0, T1]\n"
        "leading:\n  x1: {oscillator: w1, amplitude: A}\n  y1: {oscillator: w2, amplitude: B}\n");
    EXPECT_TRUE(natural(d, "A", 1, "0"));
    EXPECT_TRUE(natural(d, "B", 1, "0"));
}

// The primary resonance of the forced Duffing oscillator (Nayfeh & Mook 1979, sec. 4.1.4) with
// a symbolic frequency, the forcing detuned from it: 2 I w0 (A' + mu A) + 3 alpha A^2 conj(A)
// - k/2 exp(I sigma T1) = 0 (w0 = 1 is tests/specs/textbook/forced_duffing.yaml).
TEST(SymbolicFrequency, ForcedDuffingPrimaryResonanceWithW0) {
    const auto d = derive_text(
        "name: forced\nparameters: [w0, mu, alpha, k, sigma]\n"
        "equations:\n  u: \"-w0^2*u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos((w0 + eps*sigma)*t))\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: w0, amplitude: A}\n");
    EXPECT_TRUE(natural(d, "A", 1, "-2*I*w0*mu*A - 3*alpha*A^2*conjugate(A) + k/2*exp(I*sigma*T1)"));
}

// The same at frequency sqrt(2), forced at sqrt(2) + eps sigma: 2 sqrt(2) I (A' + mu A) + ... .
TEST(IrrationalFrequency, ForcedDuffingPrimaryResonanceAtSqrt2) {
    const auto d = derive_text(
        "name: forced\nparameters: [mu, alpha, k, sigma]\n"
        "equations:\n  u: \"-2*u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos((sqrt(2) + eps*sigma)*t))\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: sqrt(2), amplitude: A}\n");
    EXPECT_TRUE(natural(d, "A", 1, "-2*I*sqrt(2)*mu*A - 3*alpha*A^2*conjugate(A) + k/2*exp(I*sigma*T1)"));
}

// A forcing at 1 + sqrt(2) on oscillators 1 and sqrt(2): resonant with neither alone, but its
// product with the other mode's conjugate is (quadratic coupling x*y: combination resonance
// 1 + sqrt(2) - sqrt(2) = 1), exactly as over the integers.
TEST(IrrationalFrequency, CombinationOfGeneratorsResonatesExactly) {
    const auto d = derive_text(
        "name: combination\nparameters: [k]\n"
        "equations:\n  x: \"-x + eps*k*y*cos((1 + sqrt(2))*t)\"\n  y: \"-2*y\"\n"
        "expansion:\n  x: \"x0 + eps*x1\"\n  y: \"y0 + eps*y1\"\ntimescales: [T0, T1]\n"
        "leading:\n  x0: {oscillator: 1, amplitude: A}\n  y0: {oscillator: sqrt(2), amplitude: B}\n");
    // y0 cos((1+sqrt(2)) T0) holds conj(B)/2 exp(I T0): 2 I A' = k conj(B)/2.
    EXPECT_TRUE(natural(d, "A", 1, "k/2*conjugate(B)"));
}

// --- refusals the engine makes (the loader's: test_spec_loader's bad specs)

TEST(FrequencyRefusals, UndecidableIndependenceNamesTheLineAndTheRelation) {
    try {
        derive_file("tests/specs/bad/frequency_undecidable.yaml");
        FAIL() << "derived";
    } catch (const secular::InputError& e) {
        EXPECT_EQ(e.where().line, 16);
        EXPECT_NE(std::string(e.what()).find("cannot decide whether the frequencies are independent over the integers: their parts sqrt(2), "
                                             "sqrt(3) and sqrt(5+2*sqrt(6)) may satisfy a relation with integer coefficients"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("numerically sqrt(2)+sqrt(3)-sqrt(5+2*sqrt(6)) = 0 (to 12 digits)"), std::string::npos) << e.what();
    }
}

// --- near-resonance of the values

// A forcing at frequency 1 against an oscillator of frequency w0: exact for symbolic w0, but
// w0 = 1.001 makes the divisor w0^2 - 1 small, and w0 = 1 zero.
TEST(NearResonance, TheValuesOfSymbolicFrequenciesAreChecked) {
    const auto d = derive_text(
        "name: forced\nparameters: [w0, f]\nequations:\n  u: \"-w0^2*u + eps*(f*cos(t) - u^3)\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: w0, amplitude: A}\n");
    EXPECT_TRUE(d.derivation.warnings.empty());
    ASSERT_FALSE(d.derivation.divisors.empty());
    EXPECT_TRUE(secular::near_resonances(d.derivation.divisors, {{"w0", 1.5}, {"f", 1}}).empty());
    const auto near = secular::near_resonances(d.derivation.divisors, {{"w0", 1.001}, {"f", 1}});
    ASSERT_EQ(near.size(), 1U);
    EXPECT_NE(near[0].find("inline.yaml:4:6: in the equation for u at order eps: the harmonic exp(I*T0) (frequency 1 = 1) is near resonance "
                           "with the frequency w0 = 1.001 at these parameter values: its small divisor w^2 - omega^2 = 0.002"),
              std::string::npos)
        << near[0];
    EXPECT_EQ(secular::near_resonances(d.derivation.divisors, {{"w0", 1.0}, {"f", 1}}).size(), 1U);
}

// Irrational numbers are judged at once: sqrt(2) forced at 1.414 (divisor 2 - 1.414^2 =
// 0.000604) gets the engine's own warning in the derivation.
TEST(NearResonance, AnIrrationalFrequencyNearAForcingIsWarnedAtDerive) {
    const auto d = derive_text(
        "name: near\nparameters: [f]\nequations:\n  u: \"-2*u + eps*(f*cos(1414/1000*t) - u^3)\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: sqrt(2), amplitude: A}\n");
    ASSERT_EQ(d.derivation.warnings.size(), 1U);
    EXPECT_NE(d.derivation.warnings[0].find("the harmonic exp((707/500*I)*T0) is near resonance with the frequency sqrt(2): its small divisor "
                                            "w^2 - omega^2 = 151/250000 (0.000604)"),
              std::string::npos)
        << d.derivation.warnings[0];
}

// --- certification against the full equations

std::string certify_verdict(const std::string& spec) {
    const auto study = secular::Study::load(secular::test::source_path(spec));
    const auto outcome = secular::certify(study, {});
    return outcome.json.at("verdict").get<std::string>();
}

TEST(FrequencyCertify, DuffingWithW0Certifies) { EXPECT_EQ(certify_verdict("tests/specs/textbook/duffing_symbolic_w0.yaml"), "certified"); }

// sqrt(k/m) with k = 4.5, m = 2 is w0 = 1.5: the radical is evaluated by the generated code at
// run time, and the certification is the symbolic-w0 oscillator's to rounding (an error in the
// parts of sqrt(k/m), its argument atan2(0, k/m) before, would change or refuse it).
TEST(FrequencyCertify, SqrtOfKOverMCertifiesAsW0Does) {
    const auto radical = secular::certify(secular::Study::load(secular::test::source_path("tests/specs/textbook/duffing_sqrt_km.yaml")), {});
    const auto w0 = secular::certify(secular::Study::load(secular::test::source_path("tests/specs/textbook/duffing_symbolic_w0.yaml")), {});
    ASSERT_EQ(radical.json.at("verdict").get<std::string>(), "certified");
    const auto& a = radical.json.at("runs");
    const auto& b = w0.json.at("runs");
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double ea = a[i].at("phase_error").get<double>(), eb = b[i].at("phase_error").get<double>();
        EXPECT_NEAR(ea, eb, 1e-9 * eb) << "eps = " << a[i].at("eps");
    }
}

// The two pendula with a symbolic stiffness: modes 1 and sqrt(1 + 2k), k = 0.6 (an irrational
// second frequency); refused at the frequency before (no generated code held the radical's parts).
TEST(FrequencyCertify, PendulaWithASymbolicStiffnessCertify) {
    EXPECT_EQ(certify_verdict("tests/specs/modes/coupled_pendula_symbolic.yaml"), "certified");
}

TEST(FrequencyCertify, OneAndSqrt2Certifies) { EXPECT_EQ(certify_verdict("tests/specs/textbook/coupled_one_sqrt2.yaml"), "certified"); }

// certify evaluates the divisors at its parameter values: w0 = 1.004 against the forcing cos(t).
TEST(FrequencyCertify, ANearResonanceOfTheValuesIsWarned) {
    const auto study = secular::Study::load(secular::test::source_path("tests/specs/warnings/symbolic_near_resonance.yaml"));
    EXPECT_TRUE(study.derivation().warnings.empty());
    const auto outcome = secular::certify(study, {});
    ASSERT_EQ(outcome.warnings.size(), 1U);
    EXPECT_NE(outcome.warnings[0].find("symbolic_near_resonance.yaml:7:6: in the equation for u at order eps: the harmonic exp(I*T0) (frequency 1 = 1) "
                                       "is near resonance with the frequency w0 = 1.004 at these parameter values: its small divisor w^2 - omega^2 = 0.00802"),
              std::string::npos)
        << outcome.warnings[0];
}

}  // namespace
