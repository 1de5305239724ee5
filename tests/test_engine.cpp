// Unit-level behaviour of the multiple-scales engine (symbolic/engine/multiple_scales.h) on small
// specs written inline: what it rejects and how it says so, its self-checks, rotors without an
// initial rate, rational base frequencies, and the reality of the corrections.
//
// Can these tests fail? Tried by hand while writing them (then reverted):
//  - RationalBaseFrequency with the expected "-I*k/2 - I*p*conjugate(A)/2" changed to
//    "-I*k/2 - I*p*A/2" fails and prints derived, expected and the difference
//    "(1/2*I)*p*A-(1/2*I)*p*conjugate(A)";
//  - SecularTermsWithoutTimeScale expecting the harmonic "exp(-I*T0)" fails, printing the
//    engine's message, which names exp(I*T0);
//  - ConjugateSlowPhase with exp(I*sigma*T1) for exp(-I*sigma*T1) in the A^2 term fails;
//  - is_real() is itself checked on a complex expression in EngineCorrections.AreReal.
#include "derivation_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <typeinfo>

namespace {

using secular::test::derive_file;
using secular::test::derive_text;
using secular::test::has_equation;
using secular::test::parse;
using secular::test::same_expression;

// The message of the exception of type Error that `run` throws; a failure otherwise.
template <class Error>
std::string error_of(const std::function<void()>& run) {
    try {
        run();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected " << typeid(Error).name() << ", got " << typeid(e).name() << ": " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected " << typeid(Error).name() << ", nothing was thrown";
    return {};
}

// Loads the spec (which must load), then derives; returns the derivation error's message.
template <class Error>
std::string derive_error(const std::string& yaml) {
    const secular::Spec spec = secular::parse_spec(yaml, "inline.yaml");
    return error_of<Error>([&] { (void)secular::derive(spec); });
}

testing::AssertionResult mentions(const std::string& message, const std::string& part) {
    if (message.find(part) != std::string::npos) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "the message does not mention \"" << part << "\":\n  " << message;
}

// A spec of one oscillator u = u0 + eps*u1, its mode u0 of amplitude A.
struct OneMode {
    std::string name{};
    std::string parameters{};  // "k, sigma"; none when empty
    std::string equation{};    // the right-hand side of u'' = ...
    std::string timescales = "T0, T1";
    std::string frequency = "1";
};

std::string spec_text(const OneMode& m) {
    return "\nname: " + m.name + "\n" + (m.parameters.empty() ? "" : "parameters: [" + m.parameters + "]\n") +
           "equations:\n  u: \"" + m.equation + "\"\n"
           "expansion:\n  u: \"u0 + eps*u1\"\n"
           "timescales: [" + m.timescales + "]\n"
           "leading:\n  u0: {oscillator: " + m.frequency + ", amplitude: A}\n";
}

bool is_exp(const GiNaC::ex& e) {
    return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "exp";
}

// exp(x)^n -> exp(n*x) and exp(x)*exp(y) -> exp(x + y), arguments expanded, so that
// exp(x)^(-1) and exp(-x) compare equal. Apply to an expanded expression.
struct CombineExps : GiNaC::map_function {
    GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (GiNaC::is_a<GiNaC::power>(e) && is_exp(e.op(0))) {
            return GiNaC::exp((e.op(1) * e.op(0).op(0)).expand());
        }
        if (is_exp(e)) return GiNaC::exp(e.op(0).expand());
        if (!GiNaC::is_a<GiNaC::mul>(e)) return e.map(*this);
        GiNaC::ex argument = 0;
        GiNaC::ex rest = 1;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const GiNaC::ex f = (*this)(e.op(i));
            if (is_exp(f)) {
                argument += f.op(0);
            } else {
                rest *= f;
            }
        }
        return rest * GiNaC::exp(argument.expand());
    }
};

GiNaC::ex combine_exps(const GiNaC::ex& e) {
    CombineExps combine;
    return combine(e.expand()).expand();
}

// e equals its complex conjugate (GiNaC: A <-> conjugate(A), I -> -I, real symbols fixed).
testing::AssertionResult is_real(const GiNaC::ex& e) {
    const GiNaC::ex difference = combine_exps(e.conjugate() - e);
    if (difference.is_zero()) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "not real: " << e << "\n  conjugate minus itself: " << difference;
}

// (a) Duffing with the T1 scale left out: the cubic term is secular at order eps and nothing
// can absorb it. The message names the coordinate, the order and the harmonic.
TEST(EngineRejects, SecularTermsWithoutTimeScale) {
    const std::string message = derive_error<secular::ExpansionError>(
        spec_text({.name = "duffing_gap", .equation = "-u - eps*u^3", .timescales = "T0, T2"}));
    EXPECT_TRUE(mentions(message, "equation for u"));
    EXPECT_TRUE(mentions(message, "order eps"));
    EXPECT_TRUE(mentions(message, "exp(I*T0)"));
    EXPECT_TRUE(mentions(message, "timescales"));
}

// (b) A leading frequency that does not solve the order-one equation, from the bad-spec file...
TEST(EngineRejects, WrongLeadingFrequencyFile) {
    const auto spec = secular::load_spec(secular::test::source_path("tests/specs/bad/wrong_frequency.yaml"));
    std::string message;
    try {
        (void)secular::derive(spec);
        ADD_FAILURE() << "wrong_frequency.yaml derived without error";
    } catch (const secular::InputError& e) {
        message = e.what();
        EXPECT_GT(e.where().line, 0) << message;
        EXPECT_TRUE(mentions(e.where().file, "wrong_frequency.yaml"));
    }
    EXPECT_TRUE(mentions(message, "frequency 2"));
    EXPECT_TRUE(mentions(message, "u0"));
}

// ...and inline: u'' = -u declared as an oscillator of frequency 2.
TEST(EngineRejects, WrongLeadingFrequencyInline) {
    const std::string message =
        derive_error<secular::InputError>(spec_text({.name = "wrong_frequency", .equation = "-u", .frequency = "2"}));
    EXPECT_TRUE(mentions(message, "inline.yaml"));
    EXPECT_TRUE(mentions(message, "frequency 2"));
    EXPECT_TRUE(mentions(message, "order-one equation"));
}

// (c) Linear coupling at order one: x'' = -x + y, y'' = -y + x; x0 and y0 are not modes.
TEST(EngineRejects, LinearCouplingAtOrderOne) {
    const std::string message = derive_error<secular::ExpansionError>(R"yaml(
name: coupled
equations:
  x: "-x + y"
  y: "-y + x"
expansion:
  x: "x0 + eps*x1"
  y: "y0 + eps*y1"
timescales: [T0, T1]
leading:
  x0: {oscillator: 1, amplitude: A}
  y0: {oscillator: 1, amplitude: B}
)yaml");
    EXPECT_TRUE(mentions(message, "equation for x"));
    EXPECT_TRUE(mentions(message, "y0"));
    EXPECT_TRUE(mentions(message, "coupled at order one"));
}

// (d) Forcing detuned at order eps, cos((1 + eps sigma) t), with no T1 to carry exp(I sigma T1).
TEST(EngineRejects, DetunedForcingWithoutT1) {
    const std::string message = derive_error<secular::InputError>(spec_text(
        {.name = "detuned", .parameters = "k, sigma", .equation = "-u + eps*k*cos((1 + eps*sigma)*t)", .timescales = "T0, T2"}));
    EXPECT_TRUE(mentions(message, "inline.yaml"));
    EXPECT_TRUE(mentions(message, "T1"));
    EXPECT_TRUE(mentions(message, "detuned"));
}

// (e) Every order above the leading one reports the self-checks it passed: secular terms gone
// and corrections real always, conjugate symmetry where amplitude equations were found. (The
// leading order's report lists none, although the engine checks the order-one operator there.)
TEST(EngineSelfChecks, EveryOrderListsItsChecks) {
    for (const char* file : {"tests/specs/textbook/duffing_fifth_order.yaml", "derivations/dimer_sliding.yaml",
                             "derivations/dimer_well.yaml", "tests/specs/textbook/parametric_duffing_third_order.yaml"}) {
        SCOPED_TRACE(file);
        const auto d = derive_file(file);
        ASSERT_FALSE(d.derivation.orders.empty());
        // The order of the leading unknowns: the first order that solves something.
        std::size_t first = 0;
        while (first < d.derivation.orders.size() && d.derivation.orders[first].solved.empty()) ++first;
        ASSERT_LT(first, d.derivation.orders.size());
        // The order-one operator of every leading unknown is checked where it stands.
        EXPECT_EQ(d.derivation.orders[first].checks.front().rfind("order-one equation of ", 0), 0u);
        for (std::size_t i = first + 1; i < d.derivation.orders.size(); ++i) {
            const auto& order = d.derivation.orders[i];
            SCOPED_TRACE("order eps^" + secular::test::str(order.eps_power));
            auto listed = [&](const char* check) {
                return std::find(order.checks.begin(), order.checks.end(), check) != order.checks.end();
            };
            EXPECT_FALSE(order.checks.empty());
            // Wherever an unknown is solved there are secular terms to remove and a correction to check.
            if (!order.solved.empty()) {
                EXPECT_TRUE(listed("secular terms vanish with the amplitude equations"));
                EXPECT_TRUE(listed("corrections are real"));
            }
            EXPECT_GE(order.seconds, 0.0);
        }
        // Conjugate symmetry is checked at each order that produced amplitude equations: at least
        // one per slow time scale with an equation (one per order for a single oscillator).
        std::size_t symmetric = 0;
        for (const auto& order : d.derivation.orders) {
            symmetric += static_cast<std::size_t>(std::count(order.checks.begin(), order.checks.end(),
                                                             "conjugate symmetry of the amplitude equations"));
        }
        std::set<int> scales;
        for (const auto& eq : d.derivation.equations) scales.insert(eq.timescale);
        EXPECT_GE(symmetric, scales.size());
        if (d.derivation.amplitudes.size() == 1) {
            EXPECT_EQ(symmetric, d.derivation.equations.size());
        }
    }
}

// ...and lists nothing when the self-checks are off: the list reflects what was run.
TEST(EngineSelfChecks, NoneListedWhenDisabled) {
    const auto spec = secular::load_spec(secular::test::source_path("tests/specs/textbook/duffing_second_order.yaml"));
    secular::DeriveOptions options;
    options.self_checks = false;
    const auto d = secular::derive(spec, options);
    for (const auto& order : d.orders) EXPECT_TRUE(order.checks.empty()) << order.checks.front();
    ASSERT_TRUE(has_equation(d, "A", 2));
}

// (f) A rotor without initial rate: X0 = A0 T0 with A0 free, so the harmonics A0 +- 1/2 of
// cos(x) sin(y) are never resonant with the mode 1/2: no slow phase factor, no rotor rate,
// dB/dT2 = 0, and the rate equations dA0/dT1 = dA0/dT2 = 0 (the mean of sin(A0 T0) vanishes).
// By hand: Y3'' + Y3/4 = -cos(A0 T0) Y1, so
// Y3 = B exp(I(A0 + 1/2)T0)/(2(A0 + A0^2)) - B exp(I(1/2 - A0)T0)/(2(A0 - A0^2)) + c.c.
// (exponents written expanded, as the engine keeps them: exp() arguments are not expanded
// by (a - b).expand()).
const char* const rotor_spec = R"yaml(
name: rotor_free
equations:
  x: "-eps^2*sin(x)"
  y: "-y/4 - eps^2*cos(x)*sin(y)"
expansion:
  x: "X0 + eps^2*X2"
  y: "eps*Y1 + eps^3*Y3"
timescales: [T0, T1, T2]
leading:
  X0: {rotor: A0}
  Y1: {oscillator: 1/2, amplitude: B}
)yaml";

TEST(EngineRotor, WithoutInitialRateDerives) {
    const auto d = derive_text(rotor_spec);
    for (int k : {1, 2}) {
        ASSERT_TRUE(has_equation(d.derivation, "A0", k));
        EXPECT_TRUE(same_expression(d.derivation.equation("A0", k)->rhs, 0)) << "dA0/dT" << k;
        ASSERT_TRUE(has_equation(d.derivation, "B", k));
        EXPECT_TRUE(same_expression(d.derivation.equation("B", k)->rhs, 0)) << "dB/dT" << k;
    }
    EXPECT_TRUE(d.derivation.rotor_rates.empty());
    ASSERT_EQ(d.derivation.amplitudes.size(), 2U);
    EXPECT_TRUE(d.derivation.amplitudes[0].rotor);
    const auto* y3 = secular::test::find_correction(d.derivation, "Y3");
    ASSERT_NE(y3, nullptr);
    const GiNaC::ex expected = parse(
        "B*exp(I*A0*T0 + I*T0/2)/(2*(A0 + A0^2)) - B*exp(-I*A0*T0 + I*T0/2)/(2*(A0 - A0^2))"
        " + conjugate(B)*exp(-I*A0*T0 - I*T0/2)/(2*(A0 + A0^2)) - conjugate(B)*exp(I*A0*T0 - I*T0/2)/(2*(A0 - A0^2))",
        d.symbols);
    EXPECT_TRUE(same_expression(y3->value, expected));
}

// The same system with the initial rate 1 (as the sliding dimer): now A0 = 1 - eps^2 and the
// harmonic A0 - 1/2 of cos(x) sin(y) is near-resonant, dB/dT2 = I/2 conj(B) exp(-I T2).
TEST(EngineRotor, InitialRateMakesNearResonance) {
    std::string yaml = rotor_spec;
    const std::string plain = "{rotor: A0}";
    yaml.replace(yaml.find(plain), plain.size(), "{rotor: A0, initial: {value: 0, rate: 1}}");
    const auto d = derive_text(yaml);
    ASSERT_TRUE(has_equation(d.derivation, "B", 2));
    EXPECT_TRUE(same_expression(d.derivation.equation("B", 2)->rhs, parse("I/2*conjugate(B)*exp(-I*T2)", d.symbols)));
    ASSERT_EQ(d.derivation.rotor_rates.size(), 1U);
    EXPECT_TRUE(same_expression(d.derivation.rotor_rates[0].expansion, parse("1 - eps^2", d.symbols)));
}

// (g) Rational frequencies: a mode of frequency 1/2, forcing at 1/2 (resonant), 3/2 (not) and a
// parametric term cos(t) u (resonant through conj(A)); base frequency 1/2. By hand, at order eps
// with E = exp(I T0/2): u1'' + u1/4 = -I dA/dT1 E + (k/2 + p/2 conj(A)) E
//   + (h/2 + p/2 A) E^3 + c.c., so dA/dT1 = -I k/2 - I p conj(A)/2 and
// u1 = (h/2 + p A/2) E^3/(1/4 - 9/4) + c.c. = -(h + p A)/4 E^3 + c.c.
TEST(EngineHarmonics, RationalBaseFrequency) {
    const auto d = derive_text(spec_text({.name = "half",
                                          .parameters = "k, h, p",
                                          .equation = "-u/4 + eps*(k*cos(t/2) + h*cos(3*t/2) + p*cos(t)*u)",
                                          .frequency = "1/2"}));
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    const auto& eq = *d.derivation.equation("A", 1);
    EXPECT_TRUE(same_expression(eq.rhs, parse("-I*k/2 - I*p*conjugate(A)/2", d.symbols)));
    EXPECT_TRUE(same_expression(eq.natural_factor, GiNaC::I));  // 2 I w with w = 1/2
    const auto* u1 = secular::test::find_correction(d.derivation, "u1");
    ASSERT_NE(u1, nullptr);
    EXPECT_TRUE(same_expression(
        u1->value, parse("-(h + p*A)/4*exp(3/2*I*T0) - (h + p*conjugate(A))/4*exp(-3/2*I*T0)", d.symbols)));
}

// u'' + u = eps k cos((3 + eps s) t): by hand u1 = -k/16 exp(I s T1) exp(3 I T0) + c.c.
const std::string detuned_nonresonant_spec =
    spec_text({.name = "detuned_nonresonant", .parameters = "k, s", .equation = "-u + eps*k*cos((3 + eps*s)*t)"});

// (h) The corrections are real functions of the physical time: each equals its conjugate
// (after exp(x)^n -> exp(n x), see DISABLED_PublishedSlowFactorsAreExponentials).
TEST(EngineCorrections, AreReal) {
    for (const char* file : {"tests/specs/textbook/van_der_pol.yaml", "tests/specs/textbook/forced_duffing.yaml",
                             "tests/specs/textbook/internal_resonance.yaml", "tests/specs/textbook/pendulum.yaml",
                             "tests/specs/textbook/parametric_duffing_third_order.yaml",
                             "derivations/dimer_sliding.yaml", "derivations/dimer_well.yaml"}) {
        SCOPED_TRACE(file);
        const auto d = derive_file(file);
        EXPECT_FALSE(d.derivation.corrections.empty());
        for (const auto& c : d.derivation.corrections) EXPECT_TRUE(is_real(c.value)) << c.unknown;
    }
    // With a detuned, non-resonant forcing the correction carries a slow phase factor.
    const auto forced = derive_text(detuned_nonresonant_spec);
    const auto* u1 = secular::test::find_correction(forced.derivation, "u1");
    ASSERT_NE(u1, nullptr);
    EXPECT_TRUE(is_real(u1->value));
    // The check itself can fail: half of a real harmonic is not real.
    const auto d = derive_file("tests/specs/textbook/van_der_pol.yaml");
    EXPECT_FALSE(is_real(parse("I/8*A^3*exp(3*I*T0)", d.symbols)));
}

// A resonant term with a conjugate slow phase: u'' + u = eps k cos((1 + eps sigma) t) u^2.
// By hand, the forcing at exp(I T0) is k A conj(A) exp(I sigma T1) + k/2 A^2 exp(-I sigma T1),
// so dA/dT1 = -I/2 k A conj(A) exp(I sigma T1) - I/4 k A^2 exp(-I sigma T1). Compared after
// combining exponentials: the engine publishes exp(2 I sigma T1) exp(I sigma T1)^(-1) for the
// first phase (see DISABLED_PublishedSlowFactorsAreExponentials).
const std::string combination_spec =
    spec_text({.name = "combination", .parameters = "k, sigma", .equation = "-u + eps*k*cos((1 + eps*sigma)*t)*u^2"});

TEST(EngineHarmonics, ConjugateSlowPhase) {
    const auto d = derive_text(combination_spec);
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    const GiNaC::ex expected =
        parse("-I/2*k*A*conjugate(A)*exp(I*sigma*T1) - I/4*k*A^2*exp(-I*sigma*T1)", d.symbols);
    EXPECT_TRUE(same_expression(combine_exps(d.derivation.equation("A", 1)->rhs), combine_exps(expected)));
}

// Pins a presentation bug reported to the engine's owner (disabled until fixed): slow phase
// factors of the corrections are published as exp(I*T1*s)^(-1) instead of exp(-I*T1*s), so
// the public expressions are not in the documented form and GiNaC's conjugate() does not
// recognise them as real without rewriting.
TEST(EngineCorrections, PublishedSlowFactorsAreExponentials) {
    const auto d = derive_text(detuned_nonresonant_spec);
    const auto* u1 = secular::test::find_correction(d.derivation, "u1");
    ASSERT_NE(u1, nullptr);
    EXPECT_FALSE(u1->value.has(GiNaC::pow(GiNaC::exp(GiNaC::wild(0)), GiNaC::wild(1)))) << u1->value;
    EXPECT_TRUE(same_expression(
        u1->value, parse("-k/16*exp(I*s*T1)*exp(3*I*T0) - k/16*exp(-I*s*T1)*exp(-3*I*T0)", d.symbols)));
    EXPECT_TRUE((u1->value.conjugate() - u1->value).expand().is_zero()) << "conjugate(u1) - u1 does not vanish";
    const auto c = derive_text(combination_spec);
    ASSERT_TRUE(has_equation(c.derivation, "A", 1));
    const GiNaC::ex rhs = c.derivation.equation("A", 1)->rhs;
    EXPECT_FALSE(rhs.has(GiNaC::pow(GiNaC::exp(GiNaC::wild(0)), GiNaC::wild(1)))) << rhs;
}

// The leading solutions are the declared modes: A exp(I w T0) + c.c., and A0 T0 for a rotor.
TEST(EngineResult, LeadingSolutions) {
    const auto d = derive_file("derivations/dimer_sliding.yaml");
    ASSERT_EQ(d.derivation.leading_solutions.count("Y1"), 1U);
    EXPECT_TRUE(same_expression(d.derivation.leading_solutions.at("Y1"),
                                parse("B*exp(I*T0/2) + conjugate(B)*exp(-I*T0/2)", d.symbols)));
    ASSERT_EQ(d.derivation.leading_solutions.count("X0"), 1U);
    EXPECT_TRUE(same_expression(d.derivation.leading_solutions.at("X0"), parse("A0*T0", d.symbols)));
}

}  // namespace
