// `compare` (numeric/compare.h): the generated code against the paper's printed equations
// (paper/handwritten/). Tests that can fail: a hand-written function with a deliberate
// error, defined here, must be flagged; names that do not match are reported, not compared.
#include "shell.h"
#include "numeric/compare.h"
#include "numeric/generated_registry.h"
#include "paper/handwritten/paper_adapters.h"
#include "paper/handwritten/paper_equations.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <cstdio>
#include <memory>
#include <string>

namespace {

using secular::handwritten::FixedInput;
using secular::handwritten::HandwrittenFunction;
using secular::numeric::CompareOptions;

const secular::generated::GeneratedSystem& system_named(const char* name) {
    const auto* s = secular::generated::find_generated_system(name);
    if (s == nullptr) throw std::runtime_error(std::string("no generated system ") + name);
    return *s;
}

CompareOptions quick(std::size_t points = 2000) {
    CompareOptions o;
    o.points = points;
    o.timing_rounds = 1;
    return o;
}

constexpr std::string_view duffing_parameters[] = {"eps", "delta1"};
constexpr std::string_view duffing_full[] = {"u", "diff(u,t)"};

// eq:pendulum with the cubic coefficient changed from 1 to 1.01.
void wrong_pendulum(double t, const double* y, double* dydt, const double* p) {
    const double eps = p[0], delta = eps * p[1], u = y[0];
    dydt[0] = y[1];
    dydt[1] = -(1 + delta - eps * std::cos(2 * t)) * u + 1.01 * u * u * u;
}
// eq:pendulum with the forcing frequency changed by one part in 10^9: still caught.
void nearly_right_pendulum(double t, const double* y, double* dydt, const double* p) {
    const double eps = p[0], delta = eps * p[1], u = y[0];
    dydt[0] = y[1];
    dydt[1] = -(1 + delta - eps * std::cos(2 * (1 + 1e-9) * t)) * u + u * u * u;
}

constexpr std::string_view sliding_parameters[] = {"eps", "eta", "kappa3", "kappa4"};
constexpr std::string_view sliding_autonomous[] = {"Re(D)", "Im(D)"};
// eq:formenormaleD with kappa = 3 kappa4 - 40 kappa3^2 (the /3 dropped).
void wrong_formenormaleD(double, const double* d, double* out, const double* p) {
    const std::complex<double> i{0, 1}, D{d[0], d[1]};
    const double eta = p[1], kappa = 3 * p[3] - 40 * p[2] * p[2];
    const auto dD = i * (0.5 - eta) * D + i * kappa * std::norm(D) * D + i * std::conj(D) / 2.0;
    out[0] = dD.real();
    out[1] = dD.imag();
}

HandwrittenFunction entry(std::string_view system, std::string_view function, std::span<const std::string_view> parameters,
                          std::span<const std::string_view> inputs, secular::handwritten::Evaluate f) {
    return {.system = system,
            .function = function,
            .label = "test",
            .printed = "test",
            .mapping = "test",
            .parameters = parameters,
            .inputs = inputs,
            .fixed = {},
            .evaluate = f};
}

TEST(Compare, FlagsAHandWrittenFunctionWithAWrongCoefficient) {
    const auto r = secular::numeric::compare_function(system_named("parametric_duffing"),
                                                      entry("parametric_duffing", "full_rhs", duffing_parameters, duffing_full, &wrong_pendulum),
                                                      quick());
    EXPECT_TRUE(r.problem.empty()) << r.problem;
    EXPECT_FALSE(r.agree);
    EXPECT_GT(r.max_rel_diff, 1e-4);
    EXPECT_EQ(r.points, 2000u);
    // The worst point is recorded, with both values.
    ASSERT_EQ(r.worst_generated.size(), 2u);
    EXPECT_NE(r.worst_generated[1], r.worst_handwritten[1]);
}

TEST(Compare, FlagsAnErrorOfOnePartInAThousandMillion) {
    const auto r = secular::numeric::compare_function(
        system_named("parametric_duffing"), entry("parametric_duffing", "full_rhs", duffing_parameters, duffing_full, &nearly_right_pendulum),
        quick());
    EXPECT_FALSE(r.agree) << r.max_rel_diff;
    EXPECT_GT(r.max_rel_diff, 1e-11);
}

TEST(Compare, FlagsAWrongKappaInTheNormalForm) {
    auto o = quick();
    o.parameter_ranges = {{0.05, 0.2}, {0, 1}, {-0.5, 0.5}, {-0.2, 0.8}};
    const auto r = secular::numeric::compare_function(
        system_named("dimer_sliding"),
        entry("dimer_sliding", "slow_autonomous_rhs", sliding_parameters, sliding_autonomous, &wrong_formenormaleD), o);
    EXPECT_FALSE(r.agree);
    EXPECT_GT(r.max_rel_diff, 1e-3);
}

TEST(Compare, ReportsNamesThatDoNotMatchInsteadOfComparing) {
    constexpr std::string_view other_parameters[] = {"eps", "delta"};
    constexpr std::string_view other_inputs[] = {"v", "diff(v,t)"};
    const auto& s = system_named("parametric_duffing");
    auto r = secular::numeric::compare_function(s, entry("parametric_duffing", "full_rhs", other_parameters, duffing_full, &wrong_pendulum),
                                                quick(10));
    EXPECT_FALSE(r.agree);
    EXPECT_NE(r.problem.find("parameters"), std::string::npos) << r.problem;
    r = secular::numeric::compare_function(s, entry("parametric_duffing", "full_rhs", duffing_parameters, other_inputs, &wrong_pendulum),
                                           quick(10));
    EXPECT_FALSE(r.agree);
    EXPECT_NE(r.problem.find("inputs"), std::string::npos) << r.problem;
    r = secular::numeric::compare_function(s, entry("parametric_duffing", "no_such_rhs", duffing_parameters, duffing_full, &wrong_pendulum),
                                           quick(10));
    EXPECT_FALSE(r.agree);
    EXPECT_NE(r.problem.find("no_such_rhs"), std::string::npos) << r.problem;
}

// The real comparison, as `secular compare` runs it (fewer points): which printed equations
// agree with the engine's.
TEST(Compare, ThePaperSystems) {
    for (const char* name : {"parametric_duffing", "dimer_well", "dimer_sliding"}) {
        SCOPED_TRACE(name);
        auto o = quick(3000);
        o.parameters = {0.1};
        const auto& s = system_named(name);
        for (std::size_t i = 1; i < s.parameters.size(); ++i) o.parameters.push_back(0.3);
        o.initial.assign(s.full().dimension(), 0.0);
        for (std::size_t i = 0; i < o.initial.size(); i += 2) o.initial[i] = 0.05;
        if (std::string(name) == "dimer_sliding") o.initial[1] = 1;  // sliding at unit speed
        o.t_end = 20;
        const auto c = secular::numeric::compare(s, secular::handwritten::paper_functions(), o);
        ASSERT_FALSE(c.functions.empty());
        for (const auto& f : c.functions) {
            EXPECT_TRUE(f.problem.empty()) << f.name << ": " << f.problem;
            EXPECT_TRUE(f.agree) << f.label << " (" << f.name << "): " << f.max_rel_diff;
            EXPECT_GT(f.ns_generated, 0);
            EXPECT_GT(f.ns_handwritten, 0);
        }
        ASSERT_FALSE(c.integrations.empty());
        EXPECT_EQ(c.integrations.front().name, "full_rhs");
        for (const auto& r : c.integrations) {
            EXPECT_TRUE(r.problem.empty()) << r.problem;
            EXPECT_LT(r.max_rel_diff, 1e-8) << r.name;
        }
        const auto j = secular::numeric::to_json(c);
        ASSERT_TRUE(j.contains("functions"));
        for (const auto& f : j["functions"]) {
            for (const char* key : {"name", "agree", "max_rel_diff", "points", "ns_generated", "ns_handwritten", "label"}) {
                EXPECT_TRUE(f.contains(key)) << key;
            }
        }
        EXPECT_TRUE(j["findings"].empty());
    }
}

TEST(Compare, EveryHandWrittenFunctionHasALabelAndAMapping) {
    for (const auto& h : secular::handwritten::paper_functions()) {
        EXPECT_TRUE(h.label.starts_with("eq:") || h.label.starts_with("fig:")) << h.label;
        EXPECT_FALSE(h.printed.empty()) << h.label;
        EXPECT_FALSE(h.mapping.empty()) << h.label;
        EXPECT_NE(secular::generated::find_generated_system(h.system), nullptr) << h.system;
    }
}

// exam_: eq:formenormaleB's kappa and A0, as printed.
TEST(Handwritten, PrintedConstants) {
    EXPECT_DOUBLE_EQ(secular::handwritten::kappa_formenormaleB(0.5, 1.0), 3 - 40 * 0.25 / 3);
    EXPECT_DOUBLE_EQ(secular::handwritten::A0_sliding(0.1), 0.99);
    const auto w = secular::handwritten::condinitadim(0.1, 0, 0, -0.1, 0.1);  // eq:valeps: eps = sqrt(0.02)/2
    EXPECT_DOUBLE_EQ(w.N, 0.5);
    EXPECT_DOUBLE_EQ(w.chi0, 0.5);
    EXPECT_DOUBLE_EQ(w.phi0, 0);
    EXPECT_DOUBLE_EQ(w.psi0, std::numbers::pi / 2);
}

#ifdef SECULAR_EXE
// stdout and stderr together, or stdout alone (JSON; stderr has the notes on compiled code).
std::string run(const std::string& args, int& status, bool with_stderr = true) {
    const std::string command = std::string(SECULAR_EXE) + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
    const secular::test::ShellRun shell = secular::test::run_shell(command);
    status = shell.status;
    return shell.out;
}

TEST(CompareCli, JsonForASpec) {
    int status = -1;
    const std::string out = run("compare derivations/dimer_well.yaml --format json", status, false);
    ASSERT_EQ(status, 0) << out;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["system"], "dimer_well");
    EXPECT_GE(j["points"].get<int>(), 10000);
    ASSERT_FALSE(j["functions"].empty());
    EXPECT_EQ(j["functions"][0]["name"], "full_rhs");
    EXPECT_EQ(j["functions"][0]["label"], "eq:FuscoExact");
    EXPECT_FALSE(j["integrations"].empty());
}

TEST(CompareCli, BadInputGetsStatusTwo) {
    int status = -1;
    std::string out = run("compare derivations/no_such.yaml", status);
    EXPECT_EQ(status, 2) << out;
    EXPECT_NE(out.find("no such file"), std::string::npos) << out;
    // Any spec gets its generated code (compiled at run time); what a spec beyond the paper
    // lacks is the other side, hand-written functions.
    out = run("compare tests/specs/textbook/van_der_pol.yaml", status);
    EXPECT_EQ(status, 2) << out;
    EXPECT_NE(out.find("no hand-written functions"), std::string::npos) << out;
}

TEST(CodegenCli, WritesTheFiles) {
    int status = -1;
    const std::string dir = testing::TempDir() + "secular_codegen_cli";
    const std::string out = run("codegen derivations/parametric_duffing.yaml -o " + dir, status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find("generated_parametric_duffing.h"), std::string::npos) << out;
    FILE* f = std::fopen((dir + "/generated_parametric_duffing.cpp").c_str(), "r");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
    std::string bad = run("codegen tests/specs/bad/unknown_symbol.yaml -o " + dir, status);
    EXPECT_EQ(status, 2) << bad;
}
#endif

}  // namespace
