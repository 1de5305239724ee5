// Known answers: the engine's amplitude equations for textbook systems (tests/specs/textbook/,
// tests/specs/engine/) and for the paper's three systems (derivations/), compared exactly
// with the result as printed in the source, typed here as a GiNaC expression.
//
// Each test names its source. Expected right-hand sides are parsed in the derivation's own
// symbols (amplitude A, conjugate(A) written literally, parameters, T0.., eps) by a strict
// parser, so a misspelt name is an error rather than a fresh symbol.
//
// Can these tests fail? Tried by hand (then reverted): in Paper.DimerSliding, kappa written
// 3 kappa4 - 40/9 kappa3^2 fails with "difference: -(80/9*I)*conjugate(B)*kappa3^2*B^2";
// in DuffingSecondOrder, conjugate(B) for conjugate(A) fails with the strict parser's
// 'symbol "B" not found'.
#include "derivation_checks.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using secular::test::Derived;
using secular::test::derive_file;
using secular::test::has_equation;
using secular::test::parse;
using secular::test::same_expression;

// d<amplitude>/dT<timescale> = rhs.
struct Expected {
    std::string amplitude;
    int timescale;
    std::string rhs;
};

// plain: rhs is dA/dTk itself; natural: rhs is natural_factor * dA/dTk (2 I w dA/dTk for an
// oscillator of frequency w), the way the sources print amplitude equations.
enum class Form { plain, natural };

// Every expected equation is derived and equal; no other equation is derived.
void expect_equations(const Derived& d, Form form, const std::vector<Expected>& expected) {
    EXPECT_EQ(d.derivation.equations.size(), expected.size())
        << "the number of amplitude equations of " << d.derivation.name << " differs";
    for (const auto& e : expected) {
        SCOPED_TRACE("d" + e.amplitude + "/dT" + std::to_string(e.timescale) + " of " + d.derivation.name);
        ASSERT_TRUE(has_equation(d.derivation, e.amplitude, e.timescale));
        const auto& eq = *d.derivation.equation(e.amplitude, e.timescale);
        const GiNaC::ex derived = form == Form::natural ? eq.natural_factor * eq.rhs : eq.rhs;
        EXPECT_TRUE(same_expression(derived, parse(e.rhs, d.symbols)));
    }
}

void expect_correction(const Derived& d, const std::string& unknown, const std::string& expected) {
    SCOPED_TRACE("correction " + unknown + " of " + d.derivation.name);
    const auto* c = secular::test::find_correction(d.derivation, unknown);
    ASSERT_NE(c, nullptr) << "no correction " << unknown;
    EXPECT_TRUE(same_expression(c->value, parse(expected, d.symbols)));
}

// Nayfeh 1981, Introduction to Perturbation Techniques, sec. 6.1.3: u'' + 2 eps mu u' + u = 0,
// a = a0 exp(-mu eps t), i.e. dA/dT1 = -mu A.
TEST(Textbook, DampedLinearOscillator) {
    expect_equations(derive_file("tests/specs/textbook/damped_linear.yaml"), Form::plain, {{"A", 1, "-mu*A"}});
}

// Nayfeh 1981, sec. 6.2.1; Nayfeh & Mook 1979, sec. 4.1: u'' + u + eps u^3 = 0,
// omega = 1 + 3/8 eps a^2 - 15/256 eps^2 a^4 with A = a/2 exp(I beta).
TEST(Textbook, DuffingSecondOrder) {
    expect_equations(derive_file("tests/specs/textbook/duffing_second_order.yaml"), Form::plain,
                     {{"A", 1, "3/2*I*A^2*conjugate(A)"}, {"A", 2, "-15/16*I*A^3*conjugate(A)^2"}});
}

// Nayfeh 1981, sec. 6.2.1 for the first two orders. The third to fifth are the frequency
// series omega = 1 + 3/8 e a^2 - 15/256 e^2 a^4 + 123/8192 e^3 a^6 - 921/262144 e^4 a^8
// + 579/2097152 e^5 a^10 (a the amplitude of the first harmonic, |A| = a/2), which the
// independent SymPy implementation reproduces (test_sympy_crosscheck, DuffingFifthOrder).
TEST(Textbook, DuffingFifthOrder) {
    expect_equations(derive_file("tests/specs/textbook/duffing_fifth_order.yaml"), Form::plain,
                     {{"A", 1, "3/2*I*A^2*conjugate(A)"},
                      {"A", 2, "-15/16*I*A^3*conjugate(A)^2"},
                      {"A", 3, "123/128*I*A^4*conjugate(A)^3"},
                      {"A", 4, "-921/1024*I*A^5*conjugate(A)^4"},
                      {"A", 5, "579/2048*I*A^6*conjugate(A)^5"}});
}

// Nayfeh & Mook 1979, sec. 4.1.4: u'' + u = eps (-2 mu u' - alpha u^3 + k cos((1 + eps sigma) t)),
// 2 I (dA/dT1 + mu A) + 3 alpha |A|^2 A - k/2 exp(I sigma T1) = 0.
TEST(Textbook, ForcedDuffingPrimaryResonance) {
    expect_equations(derive_file("tests/specs/textbook/forced_duffing.yaml"), Form::natural,
                     {{"A", 1, "-2*I*mu*A - 3*alpha*A^2*conjugate(A) + k/2*exp(I*sigma*T1)"}});
}

// Nayfeh & Mook 1979, sec. 6.5: x'' + x = eps a1 x y, y'' + 4 y = eps a2 x^2 (2:1 internal
// resonance): 2 I dA/dT1 = a1 conj(A) B, 4 I dB/dT1 = a2 A^2.
TEST(Textbook, InternalResonanceTwoToOne) {
    expect_equations(derive_file("tests/specs/textbook/internal_resonance.yaml"), Form::natural,
                     {{"A", 1, "a1*conjugate(A)*B"}, {"B", 1, "a2*A^2"}});
}

// Nayfeh 1981, sec. 6.2.2: u'' + sin u = 0, omega = 1 - a^2/16 with a = 2 eps |A|.
TEST(Textbook, Pendulum) {
    expect_equations(derive_file("tests/specs/textbook/pendulum.yaml"), Form::plain,
                     {{"A", 2, "-1/4*I*A^2*conjugate(A)"}});
}

// Nayfeh 1981, sec. 6.1.4: u'' + u = eps (1 - u^2) u', limit cycle a = 2.
TEST(Textbook, VanDerPol) {
    expect_equations(derive_file("tests/specs/textbook/van_der_pol.yaml"), Form::plain,
                     {{"A", 1, "A/2 - A^2*conjugate(A)/2"}});
}

// The van der Pol limit cycle to second order (Nayfeh 1973, Perturbation Methods): a = 2 and
// omega = 1 - eps^2/16. On the cycle |A| = 1, conj(A) = 1/A: dA/dT1 = 0, dA/dT2 = -I/16 A.
// The full equations off the cycle are checked against SymPy (test_sympy_crosscheck).
TEST(Textbook, VanDerPolLimitCycleFrequency) {
    const Derived d = derive_file("tests/specs/engine/van_der_pol_second_order.yaml");
    const GiNaC::ex A = d.symbols.at("A");
    const GiNaC::exmap on_cycle{{GiNaC::conjugate(A), 1 / A}};
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    ASSERT_TRUE(has_equation(d.derivation, "A", 2));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", 1)->rhs.subs(on_cycle), 0));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", 2)->rhs.subs(on_cycle), parse("-I/16*A", d.symbols)));
}

// Nayfeh & Mook 1979, free oscillations with quadratic and cubic nonlinearities:
// u'' + w0^2 u + alpha2 u^2 + alpha3 u^3 = 0 (w0 = 2 here), dA/dT1 = 0 and
// 2 I w0 dA/dT2 + (9 alpha3 w0^2 - 10 alpha2^2)/(3 w0^2) A^2 conj(A) = 0.
TEST(Textbook, QuadraticAndCubicNonlinearities) {
    expect_equations(derive_file("tests/specs/engine/quadratic_cubic.yaml"), Form::natural,
                     {{"A", 1, "0"}, {"A", 2, "-(9*alpha3*4 - 10*alpha2^2)/(3*4)*A^2*conjugate(A)"}});
}

// The paper's parametric Duffing to third order (benchmark spec). No printed source beyond the
// first order (eq:amplitudeparametric); the second and third orders are checked against the
// independent SymPy implementation in test_sympy_crosscheck (ParametricDuffing*).
TEST(Textbook, ParametricDuffingThirdOrderLeadingEquation) {
    const Derived d = derive_file("tests/specs/textbook/parametric_duffing_third_order.yaml");
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    const auto& eq = *d.derivation.equation("A", 1);
    EXPECT_TRUE(same_expression(eq.natural_factor * eq.rhs,
                                parse("-delta1*A + conjugate(A)/2 + 3*A^2*conjugate(A)", d.symbols)));
    EXPECT_TRUE(has_equation(d.derivation, "A", 2));
    EXPECT_TRUE(has_equation(d.derivation, "A", 3));
}

// The paper, eq:amplitudeparametric (after Kidachi & Ikeda 1997):
// 2 I dA/dT1 = -delta1 A + conj(A)/2 + 3 |A|^2 A.
TEST(Paper, ParametricDuffing) {
    expect_equations(derive_file("derivations/parametric_duffing.yaml"), Form::natural,
                     {{"A", 1, "-delta1*A + conjugate(A)/2 + 3*A^2*conjugate(A)"}});
}

// The paper, eq:Amplitude (dimer in a well, soft bond K = eps^2 Kt):
// 2 I dA/dT2 = |A|^2 A/2 + |B|^2 A + B^2 conj(A)/2,
// 2 I dB/dT2 = -2 Kt B + |B|^2 B/2 + |A|^2 B + A^2 conj(B)/2.
TEST(Paper, DimerWell) {
    expect_equations(derive_file("derivations/dimer_well.yaml"), Form::natural,
                     {{"A", 2, "A^2*conjugate(A)/2 + B*conjugate(B)*A + B^2*conjugate(A)/2"},
                      {"B", 2, "-2*Kt*B + B^2*conjugate(B)/2 + A*conjugate(A)*B + A^2*conjugate(B)/2"}});
}

// The paper, eq:formenormaleB and sec:sliding (sliding dimer, eps^2 = 1/V0^2):
// dB/dT1 = 0, dB/dT2 = -I eta B + I kappa |B|^2 B + I/2 conj(B) exp(-I T2) with
// kappa = 3 kappa4 - 40/3 kappa3^2 (from Y2 fed back at third order), the rotor rate
// A0 = 1 - eps^2 fixed by the initial rate 1, and the corrections X1 = 0,
// X2 = sin(A0 T0)/A0^2, Y2 = 8 kappa3 |B|^2 - 4/3 kappa3 (B^2 exp(I T0) + c.c.).
TEST(Paper, DimerSliding) {
    const Derived d = derive_file("derivations/dimer_sliding.yaml");
    expect_equations(d, Form::plain,
                     {{"A0", 1, "0"},
                      {"A0", 2, "0"},
                      {"B", 1, "0"},
                      {"B", 2,
                       "-I*eta*B + I*(3*kappa4 - 40/3*kappa3^2)*B^2*conjugate(B) + I/2*conjugate(B)*exp(-I*T2)"}});
    ASSERT_EQ(d.derivation.rotor_rates.size(), 1U);
    EXPECT_EQ(d.derivation.rotor_rates[0].amplitude, "A0");
    EXPECT_TRUE(same_expression(d.derivation.rotor_rates[0].expansion, parse("1 - eps^2", d.symbols)));
    expect_correction(d, "X1", "0");
    expect_correction(d, "X2", "(exp(I*A0*T0) - exp(-I*A0*T0))/(2*I*A0^2)");
    expect_correction(d, "Y2", "8*kappa3*B*conjugate(B) - 4/3*kappa3*(B^2*exp(I*T0) + conjugate(B)^2*exp(-I*T0))");
}

}  // namespace
