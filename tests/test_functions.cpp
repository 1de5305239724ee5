// More functions in the equations of motion (issue 22, part 5): sinh, cosh, tanh, log and
// quotients of the coordinates, Taylor-expanded as far as the order requires, as sin, cos and
// exp are. Each is checked against the same spec written as its polynomial Taylor truncation
// (the amplitude equations and the corrections must be identical), most against a known answer
// too; what has no expansion is refused with the file, the line and the reason.
//
// Before the change the loader refused sinh, cosh, tanh and log ("unknown function"); of the
// quotients of a small coordinate, u/(1+u^2) gave an amplitude equation with GiNaC's Order(1)
// in it (exit 0, a wrong answer) and u*sqrt(1+u^2) an internal error (exit 3), both from
// GiNaC's series().
//
// Known answers: for u'' + u + a3 u^3 + a5 u^5 = 0 with u = sqrt(eps)(u0 + eps u1 + eps^2 u2)
// (Nayfeh & Mook 1979, sec. 4.1.1, carried one order further),
//   dA/dT1 = 3/2 I a3 |A|^2 A,  dA/dT2 = I (5 a5 - 15/16 a3^2) |A|^4 A,
// which gives the pendulum's frequency 1 - a^2/16 + a^4/1024 (tests/specs/textbook/
// sinh_oscillator.yaml derives it independently); for u'' + u + a2 u^2 + a3 u^3 = 0 with
// u = eps(u0 + eps u1 + eps^2 u2) (Nayfeh & Mook 1979, sec. 4.1.2: omega = 1 + (9 a3 - 10 a2^2)
// a^2/24 with a = 2 |A|),  dA/dT1 = 0,  dA/dT2 = I (9 a3 - 10 a2^2)/6 |A|^2 A.
//
// Can these tests fail? Tried by hand (then reverted): with the sinh truncation written
// -u - u^3/6 - u^5/60, SinhOscillator fails with "difference: -(1/24*I)*A^3*conjugate(A)^2"
// in the second-order equation.
#include "derivation_checks.h"
#include "shell.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/engine/multiple_scales.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using secular::test::Derived;
using secular::test::derive_file;
using secular::test::derive_text;
using secular::test::has_equation;
using secular::test::parse;
using secular::test::same_expression;
using secular::test::str;

const fs::path source_dir = SECULAR_SOURCE_DIR;

// A one-coordinate spec: u'' = rhs, u = expansion, with the given time scales and parameters.
std::string spec_text(const std::string& rhs, const std::string& expansion, const std::string& timescales, const std::string& parameters = "") {
    return "name: functions\nparameters: [" + parameters + "]\nequations:\n  u: \"" + rhs + "\"\nexpansion:\n  u: \"" + expansion +
           "\"\ntimescales: [" + timescales + "]\nleading:\n  u0: {oscillator: 1, amplitude: A}\n";
}

const std::string small_sqrt2 = "sqrt(eps)*(u0 + eps*u1 + eps^2*u2)";  // cubic and quintic terms, to second order
const std::string small_eps2 = "eps*(u0 + eps*u1 + eps^2*u2)";         // quadratic and cubic terms, to second order

// The amplitude equations and corrections of `a` and `b` are the same (b's read in a's symbols).
void expect_same_derivation(const Derived& a, const Derived& b) {
    ASSERT_EQ(a.derivation.equations.size(), b.derivation.equations.size());
    for (const auto& eq : b.derivation.equations) {
        SCOPED_TRACE("d" + eq.amplitude + "/dT" + std::to_string(eq.timescale));
        ASSERT_TRUE(has_equation(a.derivation, eq.amplitude, eq.timescale));
        EXPECT_TRUE(same_expression(a.derivation.equation(eq.amplitude, eq.timescale)->rhs, parse(str(eq.rhs), a.symbols)));
    }
    ASSERT_EQ(a.derivation.corrections.size(), b.derivation.corrections.size());
    for (const auto& c : b.derivation.corrections) {
        SCOPED_TRACE("correction " + c.unknown);
        const auto* mine = secular::test::find_correction(a.derivation, c.unknown);
        ASSERT_NE(mine, nullptr);
        EXPECT_TRUE(same_expression(mine->value, parse(str(c.value), a.symbols)));
    }
}

void expect_equation(const Derived& d, int timescale, const std::string& rhs) {
    SCOPED_TRACE("dA/dT" + std::to_string(timescale));
    ASSERT_TRUE(has_equation(d.derivation, "A", timescale));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", timescale)->rhs, parse(rhs, d.symbols)));
}

// u'' + sinh(u) = 0: by u -> I u the pendulum, omega = 1 + a^2/16 + a^4/1024 (the spec's comment).
TEST(Functions, SinhOscillator) {
    const Derived d = derive_file("tests/specs/textbook/sinh_oscillator.yaml");
    EXPECT_EQ(d.derivation.equations.size(), 2U);
    expect_equation(d, 1, "I/4*A^2*conjugate(A)");    // Duffing, cubic coefficient 1/6: 3/2 I (1/6)
    expect_equation(d, 2, "I/64*A^3*conjugate(A)^2");  // 5/120 - 15/16 (1/36) = 1/64
    expect_same_derivation(d, derive_text(spec_text("-u - u^3/6 - u^5/120", small_sqrt2, "T0, T1, T2")));
}

struct Truncation {
    const char* name;
    const char* function;    // the right-hand side as written
    const char* polynomial;  // its Taylor truncation, by hand
    const std::string* expansion;
    const char* parameters;
    const char* dA_dT1;  // known answers ("" : none given)
    const char* dA_dT2;
};

void PrintTo(const Truncation& t, std::ostream* out) { *out << t.name; }

class FunctionTruncation : public ::testing::TestWithParam<Truncation> {};

TEST_P(FunctionTruncation, DerivesWhatItsPolynomialTruncationDerives) {
    const Truncation& t = GetParam();
    const Derived f = derive_text(spec_text(t.function, *t.expansion, "T0, T1, T2", t.parameters));
    expect_same_derivation(f, derive_text(spec_text(t.polynomial, *t.expansion, "T0, T1, T2", t.parameters)));
    if (*t.dA_dT1 != '\0') expect_equation(f, 1, t.dA_dT1);
    if (*t.dA_dT2 != '\0') expect_equation(f, 2, t.dA_dT2);
}

INSTANTIATE_TEST_SUITE_P(
    Functions, FunctionTruncation,
    ::testing::Values(
        // a3 = 1/2, a5 = 1/24: 5/24 - 15/64 = -5/192.
        Truncation{"cosh", "-u*cosh(u)", "-u - u^3/2 - u^5/24", &small_sqrt2, "", "3/4*I*A^2*conjugate(A)", "-5/192*I*A^3*conjugate(A)^2"},
        // a3 = -1/3, a5 = 2/15: 2/3 - 5/48 = 9/16.
        Truncation{"tanh", "-tanh(u)", "-u + u^3/3 - 2*u^5/15", &small_sqrt2, "", "-1/2*I*A^2*conjugate(A)", "9/16*I*A^3*conjugate(A)^2"},
        // a2 = -1/2, a3 = 1/3: (3 - 5/2)/6 = 1/12.
        Truncation{"log", "-log(1 + u)", "-u + u^2/2 - u^3/3 + u^4/4", &small_eps2, "", "0", "1/12*I*A^2*conjugate(A)"},
        // a2 = -1, a3 = 1: (9 - 10)/6 = -1/6.
        Truncation{"reciprocal", "1/(1 + u) - 1", "-u + u^2 - u^3 + u^4", &small_eps2, "", "0", "-1/6*I*A^2*conjugate(A)"},
        // a2 = -3/2, a3 = 2: (18 - 45/2)/6 = -3/4.
        Truncation{"inverse_square", "((1 + u)^(-2) - 1)/2", "-u + 3/2*u^2 - 2*u^3 + 5/2*u^4", &small_eps2, "", "0",
                   "-3/4*I*A^2*conjugate(A)"},
        // a3 = -1, a5 = 1: 5 - 15/16 = 65/16. Was Order(1) in dA/dT1.
        Truncation{"rational", "-u/(1 + u^2)", "-u + u^3 - u^5", &small_sqrt2, "", "-3/2*I*A^2*conjugate(A)", "65/16*I*A^3*conjugate(A)^2"},
        // a3 = 1/2, a5 = -1/8: -5/8 - 15/64 = -55/64. Was an internal error.
        Truncation{"sqrt", "-u*sqrt(1 + u^2)", "-u - u^3/2 + u^5/8", &small_sqrt2, "", "3/4*I*A^2*conjugate(A)", "-55/64*I*A^3*conjugate(A)^2"},
        // A quotient in the damping, of a derivative and a coordinate, with a parameter.
        Truncation{"damping", "-u - eps*mu*diff(u,t)/(1 + u^2)", "-u - eps*mu*diff(u,t)*(1 - u^2 + u^4)", &small_sqrt2, "mu", "", ""},
        // A log about 2, not 1: log(2) enters the amplitude equation.
        Truncation{"log_about_two", "-u - eps*u*log(2 + u)", "-u - eps*u*(log(2) + u/2 - u^2/8)", &small_eps2, "", "I/2*log(2)*A", ""},
        // About a point other than 0: the series' constants tanh(1), sqrt(2) stay exact.
        Truncation{"tanh_about_one", "-u - eps*u*tanh(1 + u)", "-u - eps*u*(tanh(1) + (1 - tanh(1)^2)*u)", &small_eps2, "", "", ""},
        Truncation{"sqrt_about_two", "-u - eps*u*sqrt(2 + u)", "-u - eps*u*(sqrt(2) + u/(2*sqrt(2)))", &small_eps2, "", "", ""},
        // A function of the velocity: a smooth friction law.
        Truncation{"tanh_of_velocity", "-u - eps*tanh(diff(u,t))", "-u - eps*(diff(u,t) - diff(u,t)^3/3)", &small_sqrt2, "", "-1/2*A", ""},
        // Nested: sinh of a quotient, tanh of a log, a quotient of cosh.
        Truncation{"nested", "-sinh(u/(1 + u)) - eps*tanh(log(1 + u))*diff(u,t)^2/cosh(u)", "-(u - u^2 + u^3) - u^3/6 - eps*u*diff(u,t)^2",
                   &small_eps2, "", "", ""}),
    [](const auto& p) { return std::string(p.param.name); });

// --- refusals: what has no expansion, each with its exact message

struct Refusal {
    const char* file;  // in tests/specs/bad/functions/
    const char* message;
};

void PrintTo(const Refusal& r, std::ostream* out) { *out << r.file; }

class FunctionRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(FunctionRefusal, RefusedWithTheFileTheLineAndTheReason) {
    const fs::path path = source_dir / "tests/specs/bad/functions" / GetParam().file;
    try {
        (void)secular::derive(secular::load_spec(path));
        FAIL() << path << " derived without error";
    } catch (const secular::InputError& e) {
        EXPECT_EQ(std::string(e.what()), path.string() + ":5:6: " + GetParam().message);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Functions, FunctionRefusal,
    ::testing::Values(
        Refusal{"log_of_small.yaml", "the equation for u has log(u), whose argument vanishes with eps once the expansion is substituted: "
                                     "log has no Taylor series about 0, so no expansion in powers of eps"},
        Refusal{"log_of_eps.yaml", "the equation for u has log(eps), whose argument vanishes with eps once the expansion is substituted: "
                                   "log has no Taylor series about 0, so no expansion in powers of eps"},
        Refusal{"log_negative.yaml", "in the equation for u: the argument of log(-1+u) is -1 at rest (the coordinates, their derivatives and "
                                     "eps at 0), which is not positive: log is real for a positive argument only; write log(a + x) as "
                                     "log(a) + log(1 + x/a), with a new parameter in place of log(a)"},
        Refusal{"quotient_of_small.yaml", "the equation for u has a negative power of a coordinate that is small (it vanishes with eps once "
                                          "expanded): no expansion in powers of eps (terms of negative order, or a negative power of the "
                                          "leading-order solution)"},
        Refusal{"quotient_of_zero.yaml", "cannot evaluate in the equation for u: power::eval(): division by zero"}),
    [](const auto& p) { return fs::path(p.param.file).stem().string(); });

// The term is printed in GiNaC's order, which follows the binary's layout: read in this process.
TEST(Functions, LogOfAParameterIsRefusedAsNotProvablyReal) {
    const fs::path path = source_dir / "tests/specs/bad/functions/log_parameter.yaml";
    try {
        (void)secular::load_spec(path);
        FAIL() << path << " loaded without error";
    } catch (const secular::InputError& e) {
        const GiNaC::realsymbol alpha("alpha"), u("u");
        EXPECT_EQ(std::string(e.what()), path.string() + ":5:6: in the equation for u: the argument of " + str(log(alpha + u)) +
                                             " is alpha at rest (the coordinates, their derivatives and eps at 0), which is not positive for "
                                             "every real value of alpha (parameters are real, of either sign): log is real for a positive "
                                             "argument only; write log(a + x) as log(a) + log(1 + x/a), with a new parameter in place of log(a)");
    }
}

// A function of an order-one coordinate has no expansion in eps: refused as before, the message
// naming the term (its sum printed in the layout's order).
TEST(Functions, AFunctionOfAnOrderOneCoordinateIsRefusedAsBefore) {
    for (const auto& [file, head] : {std::pair<const char*, const char*>{"sinh_of_coordinate.yaml", "sinh("}, {"quotient_of_coordinate.yaml", "(1+"}}) {
        SCOPED_TRACE(file);
        try {
            (void)secular::derive(secular::load_spec(source_dir / "tests/specs/bad/functions" / file));
            FAIL() << file << " derived without error";
        } catch (const secular::ExpansionError& e) {
            EXPECT_EQ(e.where().line, 5);
            EXPECT_EQ(e.where().column, 6);
            const std::string what = e.what();
            const std::string prefix = std::string("in the equation for u at order eps: the term ") + head;
            const std::string suffix =
                " (z = exp(i w T0)) is a non-polynomial function of the leading-order solution (an order-one coordinate inside sqrt, a "
                "negative or fractional power, exp or a trigonometric function of it): it has no expansion in powers of the small "
                "parameter; scale the coordinate so that it is small, or write the term as a polynomial";
            EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
            ASSERT_GE(what.size(), suffix.size());
            EXPECT_EQ(what.substr(what.size() - suffix.size()), suffix) << what;
        }
    }
}

// --- end to end: the command line on these specs

using secular::test::CliRun;

fs::path scratch(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::temp_directory_path() / ("secular_test_functions_" + std::string(info->name()) + "_" + purpose);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

CliRun secular_cli(const std::string& args) { return secular::test::run_cli(SECULAR_EXE, args, source_dir, scratch("run") / "stderr.txt", 120); }

const char* const sinh_spec = "tests/specs/textbook/sinh_oscillator.yaml";

TEST(FunctionsCli, DerivesInEveryFormat) {
    for (const char* format : {"text", "latex", "json", "sympy", "mathematica", "maple"}) {
        const CliRun r = secular_cli(std::string("derive ") + sinh_spec + " --format " + format);
        EXPECT_EQ(r.status, 0) << format << ": " << r.err;
        EXPECT_FALSE(r.out.empty()) << format;
    }
    const CliRun json = secular_cli(std::string("derive ") + sinh_spec + " --format json");
    const auto j = nlohmann::json::parse(json.out);
    EXPECT_EQ(j.at("amplitude_equations").size(), 2U);
    const CliRun text = secular_cli(std::string("derive ") + sinh_spec);
    EXPECT_NE(text.out.find("2*I*dA/dT2 = -1/32*A^3*conjugate(A)^2"), std::string::npos) << text.out;
    // A constant of the Taylor series (log(2), cosh(1)) reaches each export in its own spelling.
    const fs::path spec = scratch("spec") / "constants.yaml";
    std::ofstream(spec) << spec_text("-u - eps*u*log(2 + u) - eps*diff(u,t)*cosh(1 + u)", "eps*(u0 + eps*u1)", "T0, T1");
    const std::pair<const char*, const char*> spellings[] = {
        {"text", "cosh(1)"}, {"latex", "\\ln(2)"}, {"sympy", "log(2)"}, {"mathematica", "Cosh[1]"}, {"maple", "ln(2)"}};
    for (const auto& [format, word] : spellings) {
        const CliRun r = secular_cli("derive " + secular::test::quoted(spec.string()) + " --format " + format);
        EXPECT_EQ(r.status, 0) << format << ": " << r.err;
        EXPECT_NE(r.out.find(word), std::string::npos) << format << ":\n" << r.out;
    }
}

TEST(FunctionsCli, RefusalsExitWithStatusTwo) {
    const CliRun r = secular_cli("derive tests/specs/bad/functions/log_of_small.yaml");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "tests/specs/bad/functions/log_of_small.yaml:5:6: the equation for u has log(u), whose argument vanishes with eps once "
                     "the expansion is substituted: log has no Taylor series about 0, so no expansion in powers of eps\n");
    const CliRun order_one = secular_cli("derive tests/specs/bad/functions/sinh_of_coordinate.yaml");
    EXPECT_EQ(order_one.status, 2) << order_one.err;
    EXPECT_EQ(order_one.err.rfind("tests/specs/bad/functions/sinh_of_coordinate.yaml:5:6: cannot expand: in the equation for u at order eps: "
                                  "the term sinh(",
                                  0),
              0U)
        << order_one.err;
}

TEST(FunctionsCli, CodegenWritesTheFunctionsAndQuotientsInCxx) {
    const fs::path dir = scratch("code");
    const fs::path spec = dir / "all.yaml";
    std::ofstream(spec) << spec_text("-u/(1 + u^2) - eps*mu*diff(u,t)/(1 + u)^2 + eps*(cosh(u) - 1)*tanh(u) - eps*log(1 + u)*sinh(u)/(2 + u)",
                                     "sqrt(eps)*(u0 + eps*u1)", "T0, T1", "mu");
    const CliRun r = secular_cli("codegen " + secular::test::quoted(spec.string()) + " -o " + secular::test::quoted((dir / "out").string()));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string code = secular::test::slurp(dir / "out" / "generated_functions.cpp");
    for (const char* call : {"std::sinh(", "std::cosh(", "std::tanh(", "std::log("}) EXPECT_NE(code.find(call), std::string::npos) << call;
}

// A constant of the Taylor series in the slow flow (cosh(1) in the damping), through the
// continuation's evaluator: a softening Duffing oscillator (u/(1+u^2)) under primary resonance.
TEST(FunctionsCli, ResponseEvaluatesTheSeriesConstants) {
    const fs::path spec = scratch("spec") / "response.yaml";
    std::ofstream(spec) << spec_text("-u - eps*2*mu*diff(u,t)*cosh(1 + u) - u^3/(1 + u^2) + eps^(3/2)*k*cos((1 + eps*sigma)*t)",
                                     "sqrt(eps)*(u0 + eps*u1)", "T0, T1", "mu, k, sigma");
    const CliRun r = secular_cli("response " + secular::test::quoted(spec.string()) + " --parameter sigma --range -1:2 --set mu=0.1 --set k=0.3 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("folds").size(), 2U) << r.out;
}

// The full equation with sinh integrated, and the amplitude equations certified against it: the
// error with the phase falls at the expected order 2 (measured 1.92), the modulus faster.
TEST(FunctionsCli, SinhOscillatorCertifiesAndSimulates) {
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path json = scratch("certify") / "certify.json";
    const CliRun r = secular_cli(std::string("certify ") + sinh_spec + " --strict --json " + secular::test::quoted(json.string()));
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(secular::test::slurp(json));
    EXPECT_EQ(j.at("verdict").get<std::string>(), "certified") << r.out;
    EXPECT_EQ(j.at("expected_order").get<double>(), 2.0);
    EXPECT_NEAR(j.at("phase_fitted_order").get<double>(), 2.0, 0.2);
    EXPECT_GT(j.at("fitted_order").get<double>(), 2.0);

    // From u = 2 sqrt(0.1), at rest, to t = 300: the final state of an independent RK4 (step 1e-3).
    const CliRun sim = secular_cli(std::string("simulate ") + sinh_spec);
    EXPECT_EQ(sim.status, 0) << sim.err;
    const auto s = nlohmann::json::parse(sim.out);
    EXPECT_NEAR(s.at("final").at("u").get<double>(), 0.5913396175, 1e-8);
    EXPECT_NEAR(s.at("final").at("diff(u,t)").get<double>(), 0.2313449847, 1e-8);
    unsetenv("XDG_CACHE_HOME");
}

}  // namespace
