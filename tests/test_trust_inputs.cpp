// Issue 21, part 5 (inputs and limits): natural inputs that gave internal errors (sqrt of a
// parameter, exp(-1/mu) in the generated code, a claim that divides by zero), limit cycles
// dropped without a word, and an analysis with no time or size bound (a (1 - u^100) damping:
// 24 GB, SIGTERM ignored). Each test failed before its fix (docs/reliability.md).
#include "shell.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/analysis/polynomial_system.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

namespace {

namespace fs = std::filesystem;
using secular::test::quoted;
using secular::test::run_shell;
using secular::test::ShellRun;

std::string spec_path(const std::string& name) { return std::string(SECULAR_SOURCE_DIR) + "/tests/specs/trust/" + name; }

// `secular ARGS`, stderr joined to stdout; killed after a minute (the old analysis of vdp_u100
// ran for ten and took 24 GB).
ShellRun secular_run(const std::string& args) {
    return run_shell("timeout -s KILL " + std::to_string(secular::test::scaled_seconds(60)) + " " + std::string(SECULAR_EXE) + " " + args + " 2>&1");
}

// Its stdout alone, for JSON: a slow run (a sanitized build) prints progress on stderr.
ShellRun secular_stdout(const std::string& args) {
    return run_shell("timeout -s KILL " + std::to_string(secular::test::scaled_seconds(60)) + " " + std::string(SECULAR_EXE) + " " + args + " 2>/dev/null");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The vdp spec with `damping` for its (1 - u^2), parsed.
std::string damped(const std::string& damping) {
    return "name: d\nparameters: [mu, alpha]\nequations:\n  u: \"-u + eps*" + damping +
           "*diff(u,t)\"\nexpansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: 1, amplitude: A}\n";
}

// N19: sqrt(mu) of a real parameter is not real for mu < 0: refused at the equation's line with
// the way out (derive and analyze: exit 2), where the engine's conjugate-symmetry self-check
// reported an internal error (exit 3).
TEST(TrustInputs, SqrtOfAParameterIsRefusedAtItsLine) {
    for (const std::string command : {"derive", "analyze"}) {
        const ShellRun r = secular_run(command + " " + quoted(spec_path("sqrt_parameter.yaml")));
        EXPECT_EQ(r.status, 2) << command << ": " << r.out;
        EXPECT_TRUE(contains(r.out, "sqrt_parameter.yaml:8:")) << r.out;
        EXPECT_TRUE(contains(r.out, "sqrt(mu) is not real for every real value of mu")) << r.out;
        EXPECT_TRUE(contains(r.out, "make the real quantity itself a parameter")) << r.out;
        EXPECT_FALSE(contains(r.out, "internal error")) << r.out;
    }
}

TEST(TrustInputs, PowersRealOnlyForSomeParametersAreRefused) {
    for (const std::string damping : {"mu^mu", "alpha^(-mu)", "sqrt(mu + u^2)", "(1 + alpha)^(1/3)"}) {
        try {
            (void)secular::parse_spec(damped(damping), "d.yaml");
            ADD_FAILURE() << damping << " was accepted";
        } catch (const secular::InputError& e) {
            EXPECT_EQ(e.where().line, 4) << damping;
            EXPECT_TRUE(contains(e.what(), "is not real for every real value of")) << damping << ": " << e.what();
        }
    }
    // Real, but GiNaC's conjugate() cannot show it: refused too, saying so.
    try {
        (void)secular::parse_spec(damped("sqrt(1 + mu^2)"), "d.yaml");
        ADD_FAILURE() << "sqrt(1 + mu^2) was accepted";
    } catch (const secular::InputError& e) {
        EXPECT_TRUE(contains(e.what(), "may be real for every real value of mu, but not provably")) << e.what();
    }
    // Real for every real value: accepted (sqrt(1 + u) is 1 + u/2 + ... about u = 0).
    for (const std::string damping : {"exp(-1/mu)", "sqrt(2)*mu", "sqrt(1 + u)", "mu^2"}) {
        EXPECT_NO_THROW((void)secular::parse_spec(damped(damping), "d.yaml")) << damping;
    }
}

// N22: exp(-1/mu) is real; the reconstruction of u carries exp(3*I*t - 1/mu) and its conjugate,
// whose imaginary parts must cancel (cos(-3*t) against cos(3*t) did not: exit 3 in certify).
TEST(TrustInputs, ExpOfAParameterGivesRealGeneratedCode) {
    const secular::Spec spec = secular::load_spec(spec_path("exp_parameter.yaml"));
    const secular::Derivation d = secular::derive(spec);
    secular::codegen::Model m;
    ASSERT_NO_THROW(m = secular::codegen::build_model(spec, d));
    EXPECT_FALSE(m.reconstruct.empty());
}

// N24: a claim whose definitions divide by zero fails, with the reason; the claims file goes on
// (the second claim, without the typo, is verified), exit 0.
TEST(TrustInputs, AClaimThatDividesByZeroFails) {
    const fs::path json = fs::temp_directory_path() / "trust_div0.json";
    const ShellRun r = secular_run("verify " + quoted(spec_path("div0/div0.claims.yaml")) + " --no-certify --json " + quoted(json.string()));
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_FALSE(contains(r.out, "internal error")) << r.out;
    const auto j = nlohmann::json::parse(secular::test::slurp(json));
    fs::remove(json);
    std::map<std::string, nlohmann::json> by_label;
    for (const auto& c : j.at("claims")) by_label[c.at("label").get<std::string>()] = c;
    EXPECT_TRUE(j.at("errors").empty()) << j.at("errors");
    ASSERT_EQ(by_label.count("t:minus"), 1u) << j.dump(1);
    EXPECT_EQ(by_label["t:minus"].at("verdict"), "fails");
    EXPECT_TRUE(contains(by_label["t:minus"].at("detail").get<std::string>(), "division by zero")) << by_label["t:minus"];
    // The claim as the paper prints it, verified after it (a centre, not the node it says: a finding).
    ASSERT_EQ(by_label.count("t:plus"), 1u);
    EXPECT_TRUE(contains(by_label["t:plus"].at("detail").get<std::string>(), "a centre")) << by_label["t:plus"];
}

// N21: the limit cycle of a (1 - u^6) damping, R^6 = 1/5 (a binomial), is found; stable.
TEST(TrustInputs, BinomialLimitCycleIsSolved) {
    const ShellRun r = secular_stdout("analyze " + quoted(spec_path("vdp_u6.yaml")) + " --format json");
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("limit_cycles").size(), 1u) << j.dump(1);
    const auto& c = j.at("limit_cycles")[0];
    EXPECT_EQ(c.at("stable"), true);
    EXPECT_EQ(c.at("radius").get<std::string>(), "1/5*5^(5/6)") << c;  // 5^(-1/6), GiNaC's form
    EXPECT_TRUE(c.at("conditions").empty()) << c;
    EXPECT_TRUE(j.at("unsolved").empty()) << j.at("unsolved");
}

TEST(TrustInputs, BinomialRootsBySign) {
    const GiNaC::realsymbol x("x"), c("c");
    auto roots = [&](const GiNaC::ex& p) { return secular::solve_polynomials({p}, {x}).solutions.size(); };
    EXPECT_EQ(roots(pow(x, 6) - 5), 2u);   // +-5^(1/6)
    EXPECT_EQ(roots(pow(x, 6) + 5), 0u);   // none real
    EXPECT_EQ(roots(pow(x, 5) + 32), 1u);  // -2
    EXPECT_EQ(roots(pow(x, 7) - c), 2u);   // c^(1/7) where c >= 0, -(-c)^(1/7) where c <= 0
    const auto minus_two = secular::solve_polynomials({pow(x, 5) + 32}, {x});
    ASSERT_EQ(minus_two.solutions.size(), 1u);
    EXPECT_TRUE((minus_two.solutions[0].values.at(x) + 2).is_zero()) << minus_two.solutions[0].values.at(x);
}

// N21: a limit cycle the solver cannot solve for (a cubic in R^2) is reported, with its
// equation, in the text and in the JSON (`unsolved`); it was dropped without a word.
TEST(TrustInputs, UnsolvedLimitCycleIsReported) {
    const ShellRun r = secular_stdout("analyze " + quoted(spec_path("vdp_cubic_in_square.yaml")) + " --format json");
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j.at("limit_cycles").empty());
    bool found = false;
    for (const auto& u : j.at("unsolved")) {
        if (u.at("stage") == "limit_cycles" && contains(u.at("detail").get<std::string>(), "R^6")) found = true;
    }
    EXPECT_TRUE(found) << j.at("unsolved");
    const ShellRun text = secular_run("analyze " + quoted(spec_path("vdp_cubic_in_square.yaml")));
    EXPECT_TRUE(contains(text.out, "Not solved")) << text.out;
    EXPECT_TRUE(contains(text.out, "limit_cycles: the roots R > 0 of")) << text.out;
}

// N23: a (1 - u^100) damping: the solver's bounds keep the analysis short (it took 24 GB and
// was killed after 683 s, in the factoring of the Cartesian fixed points' equations of degree
// 101). The limit cycle, a binomial, is found; the trivial state is still there.
TEST(TrustInputs, DegreeHundredAnalysisIsBoundedAndSaysWhatItLeft) {
    const auto start = std::chrono::steady_clock::now();
    const ShellRun r = secular_stdout("analyze " + quoted(spec_path("vdp_u100.yaml")) + " --format json");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.status, 0) << r.out.substr(0, 2000);
    EXPECT_LT(seconds, secular::test::scaled_seconds(30));
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("limit_cycles").size(), 1u);
    EXPECT_EQ(j.at("limit_cycles")[0].at("stable"), true);
    EXPECT_FALSE(j.at("fixed_points").empty());  // the trivial state
}

// N23: the analysis' time limit: past it, exit 2 naming the stage and the option.
TEST(TrustInputs, AnalysisTimeLimitStopsWithTheOption) {
    const auto start = std::chrono::steady_clock::now();
    const ShellRun r = secular_run("analyze " + quoted(spec_path("vdp_u6.yaml")) + " --max-analysis-seconds 0.000001");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "vdp_u6.yaml:7:")) << r.out;  // the equations
    EXPECT_TRUE(contains(r.out, "the analysis stopped in")) << r.out;
    EXPECT_TRUE(contains(r.out, "--max-analysis-seconds")) << r.out;
    EXPECT_LT(seconds, secular::test::scaled_seconds(10));
    const ShellRun bad = secular_run("analyze " + quoted(spec_path("vdp_u6.yaml")) + " --max-analysis-seconds -1");
    EXPECT_EQ(bad.status, 2) << bad.out;
    // No limit: the analysis completes.
    EXPECT_EQ(secular_run("analyze " + quoted(spec_path("vdp_u6.yaml")) + " --max-analysis-seconds 0").status, 0);
}

}  // namespace
