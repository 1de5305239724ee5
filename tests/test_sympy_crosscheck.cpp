// The engine against an independent implementation of the method of multiple scales in SymPy
// (tests/sympy/multiple_scales.py: d/dt composed as one operator on truncated series along
// the reconstituted flow dA/dt = sum eps^k g_k; no code shared with symbolic/, which reduces
// derivative placeholders instead).
//
// For each single-coordinate spec the script is run on the same equation, expansion and time
// scales, and every amplitude equation and every correction must agree exactly. The script
// writes Abar for the conjugate amplitude; it is read as conjugate(A).
//
// Skipped (GTEST_SKIP) when /usr/bin/python3 or its sympy is missing. The whole file takes
// about 12 s (most of it importing sympy, once per run).
#include "shell.h"
#include "derivation_checks.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using secular::test::Derived;
using secular::test::same_expression;

const char* const python = "/usr/bin/python3";

using secular::test::quoted;

// Why the cross-check cannot run here, or nothing (probed once).
std::optional<std::string> sympy_missing() {
    static const std::optional<std::string> why = []() -> std::optional<std::string> {
        if (!std::filesystem::exists(python)) return std::string(python) + " is not installed";
        const std::string probe = std::string(python) + " -c 'import sympy' >/dev/null 2>&1";
        if (std::system(probe.c_str()) != 0) return std::string("sympy is not importable by ") + python;
        return std::nullopt;
    }();
    return why;
}

struct SympyRun {
    int status = -1;
    std::string command;
    std::string out;
    std::string err;
};

SympyRun run_script(const std::vector<std::string>& args) {
    SympyRun run;
    const auto err_file =
        std::filesystem::temp_directory_path() / ("secular_sympy_" + std::to_string(::getpid()) + ".err");
    run.command = std::string(python) + " " + quoted(secular::test::source_path("tests/sympy/multiple_scales.py"));
    for (const auto& a : args) run.command += " " + quoted(a);
    const secular::test::ShellRun shell = secular::test::run_shell(run.command + " 2>" + quoted(err_file.string()));
    run.status = shell.status;
    run.out = shell.out;
    run.err = secular::test::slurp(err_file);
    std::filesystem::remove(err_file);
    return run;
}

// The script's arguments for a spec with one coordinate u = mu^a (u0 + mu^d u1 + ...),
// eps = mu^d, expanded in whole powers of eps.
std::vector<std::string> script_arguments(const secular::Spec& spec) {
    const auto& c = spec.coordinates.at(0);
    const auto& lead = spec.leading.at(0);
    const GiNaC::numeric d = c.expansion.front().power.denom();
    // argparse reads a value such as -sinh(u) (a leading '-', no space) as an option: a space first.
    const std::string rhs = !c.rhs_text.empty() && c.rhs_text[0] == '-' && c.rhs_text.find(' ') == std::string::npos ? " " + c.rhs_text : c.rhs_text;
    std::vector<std::string> args{"--rhs", rhs, "--omega", secular::test::str(lead.frequency),
                                  "--a", secular::test::str(c.expansion.front().power * d),
                                  "--d", secular::test::str(d),
                                  "--orders", std::to_string(c.expansion.size() - 1)};
    std::string scales;
    for (int k : spec.timescales) scales += (scales.empty() ? "" : ",") + std::to_string(k);
    args.insert(args.end(), {"--timescales", scales});
    std::string params;
    for (const auto& p : spec.parameters) params += (params.empty() ? "" : ",") + p;
    if (!params.empty()) args.insert(args.end(), {"--parameters", params});
    return args;
}

// Runs the script (by default on the spec's own system) and compares every equation and correction.
void crosscheck(const Derived& d, std::vector<std::string> args = {}) {
    if (auto why = sympy_missing()) GTEST_SKIP() << "SymPy cross-check skipped: " << *why;
    const auto& spec = d.spec;
    ASSERT_EQ(spec.coordinates.size(), 1U) << "the SymPy implementation handles one coordinate";
    ASSERT_EQ(spec.leading.at(0).kind, secular::ModeKind::oscillator);
    const auto& expansion = spec.coordinates[0].expansion;
    for (std::size_t j = 1; j < expansion.size(); ++j) {
        ASSERT_TRUE(expansion[j].power - expansion[j - 1].power == GiNaC::numeric(1))
            << "the expansion is not in whole powers of eps";
    }
    ASSERT_EQ(d.derivation.amplitudes.size(), 1U);
    const auto& amplitude = d.derivation.amplitudes[0];

    if (args.empty()) args = script_arguments(spec);
    const SympyRun run = run_script(args);
    ASSERT_EQ(run.status, 0) << "the SymPy script failed; reproduce with\n  " << run.command << "\n" << run.err;
    nlohmann::json result;
    try {
        result = nlohmann::json::parse(run.out);
    } catch (const std::exception& e) {
        FAIL() << "the SymPy script's output is not JSON (" << e.what() << "):\n" << run.out;
    }
    SCOPED_TRACE("SymPy: " + run.command);

    GiNaC::symtab symbols = d.symbols;
    symbols["A"] = amplitude.symbol;
    symbols["Abar"] = GiNaC::conjugate(amplitude.symbol);

    const auto& equations = result.at("amplitude_equations");
    EXPECT_EQ(equations.size(), d.derivation.equations.size()) << "number of amplitude equations";
    for (const auto& eq : equations) {
        const std::string timescale = eq.at("timescale");
        const int k = std::stoi(timescale.substr(1));
        SCOPED_TRACE("d" + amplitude.name + "/d" + timescale);
        ASSERT_TRUE(secular::test::has_equation(d.derivation, amplitude.name, k));
        EXPECT_TRUE(same_expression(d.derivation.equation(amplitude.name, k)->rhs,
                                    secular::test::parse(eq.at("rhs"), symbols)));
    }
    const auto& corrections = result.at("corrections");
    EXPECT_EQ(corrections.size(), d.derivation.corrections.size()) << "number of corrections";
    for (const auto& [name, value] : corrections.items()) {
        const std::size_t j = std::stoul(name.substr(1));  // u<j>: the j-th term of the expansion
        ASSERT_LT(j, expansion.size());
        const std::string& unknown = expansion[j].unknown;
        SCOPED_TRACE("correction " + unknown + " (SymPy " + name + ")");
        const auto* c = secular::test::find_correction(d.derivation, unknown);
        ASSERT_NE(c, nullptr);
        EXPECT_TRUE(same_expression(c->value, secular::test::parse(value.get<std::string>(), symbols)));
    }
}

// Nayfeh 1981, sec. 6.2.1: u'' + u + eps u^3 = 0 to second order.
TEST(SympyCrosscheck, DuffingSecondOrder) {
    crosscheck(secular::test::derive_file("tests/specs/textbook/duffing_second_order.yaml"));
}

TEST(SympyCrosscheck, VanDerPol) { crosscheck(secular::test::derive_file("tests/specs/textbook/van_der_pol.yaml")); }

TEST(SympyCrosscheck, DampedLinear) {
    crosscheck(secular::test::derive_file("tests/specs/textbook/damped_linear.yaml"));
}

// Damping through u' at second order: the elimination of d2A/dT1^2 with a non-conservative dA/dT1.
TEST(SympyCrosscheck, VanDerPolSecondOrder) {
    crosscheck(secular::test::derive_file("tests/specs/engine/van_der_pol_second_order.yaml"));
}

// A rational frequency (3/2), a cubic in u' (Rayleigh), a quadratic term and u^2 u' at eps^2.
TEST(SympyCrosscheck, RayleighRationalFrequency) {
    crosscheck(secular::test::derive_text(R"yaml(
name: rayleigh
parameters: [b, c]
equations:
  u: "-9/4*u + eps*(diff(u,t) - diff(u,t)^3/3 + b*u^2) - eps^2*c*u^2*diff(u,t)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 3/2, amplitude: A}
)yaml"));
}

// Quadratic and cubic terms at w0 = 2: the quadratic one acts through u2 fed back at eps^3.
TEST(SympyCrosscheck, QuadraticAndCubic) {
    crosscheck(secular::test::derive_file("tests/specs/engine/quadratic_cubic.yaml"));
}

// The paper's parametric Duffing, u = sqrt(eps)(u0 + eps u1 + eps^2 u2), T0..T2: the equation
// dA/dT2 is printed nowhere; this is its independent check.
TEST(SympyCrosscheck, ParametricDuffingSecondOrder) {
    crosscheck(secular::test::derive_text(R"yaml(
name: parametric_duffing_second_order
parameters: [delta1]
equations:
  u: "-(1 + eps*delta1 - eps*cos(2*t))*u + u^3"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1 + eps^2*u2)"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
)yaml"));
}

// The benchmark systems: third order of the parametric Duffing, fifth order of the Duffing.
TEST(SympyCrosscheck, ParametricDuffingThirdOrder) {
    crosscheck(secular::test::derive_file("tests/specs/textbook/parametric_duffing_third_order.yaml"));
}

TEST(SympyCrosscheck, DuffingFifthOrder) {
    crosscheck(secular::test::derive_file("tests/specs/textbook/duffing_fifth_order.yaml"));
}

// Flows that do not commute: the order-1 flow of the Mathieu equation couples A to conj(A),
// the order-2 one rotates A, and the mixed derivatives decide every order from the third.
TEST(SympyCrosscheck, MathieuFirstTongueFourthOrder) {
    crosscheck(secular::test::derive_text(R"yaml(
name: mathieu_first_tongue_fourth_order
parameters: [delta1, F]
equations:
  u: "-(1 + eps*delta1 - eps*F*cos(2*t))*u"
expansion:
  u: "u0 + eps*u1 + eps^2*u2 + eps^3*u3 + eps^4*u4"
timescales: [T0, T1, T2, T3, T4]
leading:
  u0: {oscillator: 1, amplitude: A}
)yaml"));
}

// The van der Pol growth (order 1) and its amplitude-dependent frequency (order 2) do not commute.
TEST(SympyCrosscheck, VanDerPolThirdOrder) {
    crosscheck(secular::test::derive_file("tests/specs/textbook/van_der_pol_third_order.yaml"));
}

// sinh, tanh, cosh, log and quotients (issue 22, part 5): the script takes SymPy's own Taylor
// series of the right-hand side, the engine its truncated series about the state at rest.
TEST(SympyCrosscheck, SinhOscillator) {
    crosscheck(secular::test::derive_file("tests/specs/textbook/sinh_oscillator.yaml"));
}

TEST(SympyCrosscheck, FunctionsAndQuotients) {
    crosscheck(secular::test::derive_text(R"yaml(
name: functions
parameters: [mu]
equations:
  u: "-u - eps*mu*diff(u,t)/(1 + u^2) + eps*log(1 + u)*u - tanh(u)*u^2/cosh(u) + sqrt(1 + u)*u^3"
expansion:
  u: "eps*(u0 + eps*u1 + eps^2*u2)"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
)yaml"));
}

// Hard forcing at second order: the subharmonic resonance (Nayfeh & Mook 1979, sec. 4.1.5)
// without detuning, the forced part -K/16 (e^{3 i T0} + c.c.) of u0 fed through u1 into dA/dT2;
// the script adds it to its own u0 from its order-one residual (--hard).
TEST(SympyCrosscheck, SubharmonicHardForcingSecondOrder) {
    const auto d = secular::test::derive_text(R"yaml(
name: subharmonic_second_order
parameters: [mu, alpha, K]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + alpha*u^3) + K*cos(3*t)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
)yaml");
    auto args = script_arguments(d.spec);
    args.emplace_back("--hard");
    crosscheck(d, args);
}

// The comparison can fail: the script run on a Duffing with twice the cubic coefficient
// disagrees with the engine's Duffing, equation by equation.
TEST(SympyCrosscheck, DetectsADifferentSystem) {
    if (auto why = sympy_missing()) GTEST_SKIP() << "SymPy cross-check skipped: " << *why;
    const auto d = secular::test::derive_file("tests/specs/textbook/duffing_second_order.yaml");
    auto args = script_arguments(d.spec);
    ASSERT_EQ(args.at(0), "--rhs");
    args.at(1) = "-u - 2*eps*u^3";
    testing::TestPartResultArray failures;
    {
        const testing::ScopedFakeTestPartResultReporter intercept(
            testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
        crosscheck(d, args);
    }
    std::string messages;
    for (int i = 0; i < failures.size(); ++i) messages += failures.GetTestPartResult(i).message() + std::string("\n");
    // dA/dT1, dA/dT2, u1 and u2 all differ.
    EXPECT_EQ(failures.size(), 4) << messages;
    EXPECT_NE(messages.find("dA/dT1"), std::string::npos) << messages;
    EXPECT_NE(messages.find("dA/dT2"), std::string::npos) << messages;
}

}  // namespace
