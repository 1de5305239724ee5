// `secular compare SPEC --handwritten FILE.cpp` (study/handwritten_compare.h): a user's own right-hand
// sides, in tests/specs/handwritten/, against the generated code. The right ones agree; each
// wrong one (a sign, a missing term, a parameter in the wrong slot) is caught, naming the
// function, with a large difference; a file the compiler refuses, or that defines neither
// function, is bad input (exit 2) with the reason.
#include "shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using secular::test::quoted;

using secular::test::CliRun;

// From the source tree (the specs' paths are relative to it); stderr apart.
CliRun secular_run(const std::string& args, const std::string& environment = "") {
    const fs::path err_file = fs::temp_directory_path() /
                              ("secular_test_handwritten_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".err");
    return secular::test::run_cli(SECULAR_EXE, args, SECULAR_SOURCE_DIR, err_file, 0, environment);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const std::string duffing = "compare tests/specs/textbook/forced_duffing.yaml --handwritten tests/specs/handwritten/";

nlohmann::json json_of(const std::string& file, int expected_status = 0) {
    const CliRun r = secular_run(duffing + file + " --format json");
    EXPECT_EQ(r.status, expected_status) << r.err;
    return nlohmann::json::parse(r.out);
}

const nlohmann::json& function(const nlohmann::json& j, const std::string& name) {
    for (const auto& f : j.at("functions"))
        if (f.at("name") == name) return f;
    throw std::runtime_error("no function " + name + " in " + j.dump());
}

TEST(Handwritten, RightForcedDuffingAgreesWithDesignKeys) {
    const auto j = json_of("forced_duffing.cpp");
    EXPECT_EQ(j.at("agree"), true) << j.dump(2);
    ASSERT_EQ(j.at("functions").size(), 2u);
    for (const char* name : {"secular_full_rhs", "secular_slow_rhs"}) {
        const auto& f = function(j, name);
        EXPECT_EQ(f.at("agree"), true) << name;
        EXPECT_LT(f.at("max_rel_diff").get<double>(), 1e-12) << name;
        // 10000 random points and 400 along the generated trajectory.
        EXPECT_EQ(f.at("points").get<int>(), 10400) << name;
        EXPECT_EQ(f.at("trajectory_points").get<int>(), 400) << name;
        EXPECT_LT(f.at("trajectory_max_rel_diff").get<double>(), 1e-12) << name;
        EXPECT_GT(f.at("ns_generated").get<double>(), 0) << name;
        EXPECT_GT(f.at("ns_handwritten").get<double>(), 0) << name;
        // The worst point: its state and t.
        ASSERT_TRUE(f.contains("where")) << name;
        EXPECT_TRUE(f.at("where").contains("t")) << name;
        EXPECT_TRUE(f.at("where").at("state").is_object()) << name;
        EXPECT_TRUE(f.at("where").at("parameters").contains("alpha")) << name;
    }
    EXPECT_TRUE(function(j, "secular_full_rhs").at("where").at("state").contains("diff(u,t)"));
    EXPECT_TRUE(function(j, "secular_slow_rhs").at("where").at("state").contains("Re(A)"));
    EXPECT_TRUE(function(j, "secular_slow_rhs").at("where").contains("T1"));
    // Both integrated side by side from certify.initial, to the same final state.
    ASSERT_EQ(j.at("integrations").size(), 2u);
    for (const auto& r : j.at("integrations")) EXPECT_LT(r.at("max_rel_diff").get<double>(), 1e-9) << r.dump();
}

TEST(Handwritten, RightVanDerPolAgreesAndStrictIsZero) {
    const CliRun r = secular_run("compare tests/specs/textbook/van_der_pol.yaml --handwritten tests/specs/handwritten/van_der_pol.cpp --strict");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "Agree: every function compared agrees")) << r.out;
    EXPECT_TRUE(contains(r.out, "secular_full_rhs    yes")) << r.out;
    EXPECT_TRUE(contains(r.out, "secular_slow_rhs    yes")) << r.out;
}

TEST(Handwritten, WrongSignIsCaughtInTheFullRhs) {
    const auto j = json_of("wrong_sign.cpp");
    EXPECT_EQ(j.at("agree"), false);
    ASSERT_EQ(j.at("functions").size(), 1u);
    const auto& f = function(j, "secular_full_rhs");
    EXPECT_EQ(f.at("agree"), false);
    EXPECT_GT(f.at("max_rel_diff").get<double>(), 0.1);
    EXPECT_GT(f.at("trajectory_max_rel_diff").get<double>(), 0.01);  // on the states the system visits too
    // --strict: exit 1, with the function named in the text.
    const CliRun strict = secular_run(duffing + "wrong_sign.cpp --strict");
    EXPECT_EQ(strict.status, 1) << strict.err;
    EXPECT_TRUE(contains(strict.out, "secular_full_rhs    NO")) << strict.out;
    EXPECT_TRUE(contains(strict.out, "worst at t = ")) << strict.out;
}

TEST(Handwritten, MissingTermIsCaughtInTheSlowRhsOnly) {
    const auto j = json_of("missing_term.cpp");
    EXPECT_EQ(j.at("agree"), false);
    EXPECT_EQ(function(j, "secular_full_rhs").at("agree"), true);
    const auto& f = function(j, "secular_slow_rhs");
    EXPECT_EQ(f.at("agree"), false);
    EXPECT_GT(f.at("max_rel_diff").get<double>(), 0.1);
}

TEST(Handwritten, ParameterInTheWrongSlotIsCaught) {
    // alpha read from k's slot: alpha = k = 1 in certify, the random points draw them apart.
    const auto j = json_of("wrong_slot.cpp");
    const auto& f = function(j, "secular_full_rhs");
    EXPECT_EQ(f.at("agree"), false);
    EXPECT_GT(f.at("max_rel_diff").get<double>(), 0.01);
    const auto& w = f.at("where").at("parameters");
    EXPECT_NE(w.at("alpha").get<double>(), w.at("k").get<double>());
}

TEST(Handwritten, SetAndEpsAreHeld) {
    const CliRun r = secular_run(duffing + "forced_duffing.cpp --format json --set alpha=0.7 --set 'k=2*eps' --eps 0.05");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("agree"), true);
    for (const auto& p : j.at("parameters")) {
        const std::string name = p.at("name");
        const bool held = name == "alpha" || name == "k" || name == "eps";
        EXPECT_EQ(p.at("held"), held) << name;
        if (name == "alpha") {
            EXPECT_DOUBLE_EQ(p.at("lo").get<double>(), 0.7);
        }
        if (name == "k") {
            EXPECT_DOUBLE_EQ(p.at("hi").get<double>(), 0.1);
        }
    }
    EXPECT_DOUBLE_EQ(function(j, "secular_full_rhs").at("where").at("parameters").at("eps").get<double>(), 0.05);
    const CliRun bad = secular_run(duffing + "forced_duffing.cpp --set beta=1");
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_TRUE(contains(bad.err, "unknown parameter 'beta'")) << bad.err;
}

TEST(Handwritten, TwoCoordinatesInDesignsLayout) {
    // y = (x, y, x', y') in the file, (x, x', y, y') in the generated code: reordered, agree.
    const std::string spec = "compare tests/specs/textbook/internal_resonance.yaml --format json --handwritten tests/specs/handwritten/";
    const CliRun right = secular_run(spec + "internal_resonance.cpp");
    ASSERT_EQ(right.status, 0) << right.err;
    const auto j = nlohmann::json::parse(right.out);
    EXPECT_EQ(j.at("agree"), true) << j.dump(2);
    EXPECT_EQ(function(j, "secular_full_rhs").at("layout"), "x, y, diff(x,t), diff(y,t)");
    EXPECT_EQ(function(j, "secular_full_rhs").at("trajectory_points"), 0);  // no certify section
    // The generated order in the file instead of design.md's: caught.
    const CliRun wrong = secular_run(spec + "interleaved.cpp");
    ASSERT_EQ(wrong.status, 0) << wrong.err;
    const auto w = nlohmann::json::parse(wrong.out);
    EXPECT_EQ(w.at("agree"), false);
    EXPECT_GT(function(w, "secular_full_rhs").at("max_rel_diff").get<double>(), 0.1);
}

TEST(Handwritten, SyntaxErrorIsExitTwoWithTheCompilersMessage) {
    const CliRun r = secular_run(duffing + "syntax_error.cpp");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "the C++ compiler refused the hand-written file")) << r.err;
    // The compiler's own message, at the file's own path and line (not the cache's copy).
    EXPECT_TRUE(contains(r.err, "tests/specs/handwritten/syntax_error.cpp:4:")) << r.err;
    EXPECT_TRUE(contains(r.err, "error:")) << r.err;
    EXPECT_FALSE(contains(r.err, ".tmp-")) << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
}

TEST(Handwritten, NeitherFunctionIsExitTwo) {
    const CliRun r = secular_run(duffing + "no_function.cpp");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "no_function.cpp: defines neither secular_full_rhs nor secular_slow_rhs")) << r.err;
    const CliRun missing = secular_run(duffing + "no_such_file.cpp");
    EXPECT_EQ(missing.status, 2) << missing.err;
    EXPECT_TRUE(contains(missing.err, "cannot read the hand-written file")) << missing.err;
}

TEST(Handwritten, AnotherSignatureIsACompilerError) {
    const fs::path dir = fs::temp_directory_path() / "secular_test_handwritten_signature";
    fs::create_directories(dir);
    const fs::path file = dir / "signature.cpp";
    std::ofstream(file) << "extern \"C\" void secular_full_rhs(double t, double* y, double* dydt, double* p) { dydt[0] = y[1]; }\n";
    const CliRun r = secular_run("compare tests/specs/textbook/forced_duffing.yaml --handwritten " + quoted(file.string()));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "signature.cpp:1:")) << r.err;
}

TEST(Handwritten, ThePathNeverMeetsAShell) {
    // A name with a space, a quote and a semicolon: passed as one argument, compiled, cached.
    const fs::path dir = fs::temp_directory_path() / "secular test's; handwritten";
    fs::create_directories(dir);
    const fs::path file = dir / "my file; touch pwned.cpp";
    fs::copy_file(fs::path(SECULAR_SOURCE_DIR) / "tests/specs/handwritten/van_der_pol.cpp", file, fs::copy_options::overwrite_existing);
    const std::string args = "compare tests/specs/textbook/van_der_pol.yaml --strict --handwritten " + quoted(file.string());
    const CliRun first = secular_run(args);
    EXPECT_EQ(first.status, 0) << first.err;
    EXPECT_FALSE(fs::exists(fs::path(SECULAR_SOURCE_DIR) / "pwned.cpp"));
    const CliRun second = secular_run(args);
    EXPECT_EQ(second.status, 0) << second.err;
    EXPECT_TRUE(contains(second.err, "the hand-written code of " + file.string() + " from the cache")) << second.err;
}

TEST(Handwritten, TheCacheIsCheckedAsTheGeneratedCodesIs) {
    // A cache of the test's own: a library changed after it was compiled is compiled again,
    // never loaded; a cache folder that others may write is refused (exit 3).
    const fs::path cache = fs::temp_directory_path() / "secular_test_handwritten_cache";
    fs::remove_all(cache);
    fs::create_directories(cache);
    fs::permissions(cache, fs::perms::owner_all);
    const std::string args = "compare tests/specs/textbook/van_der_pol.yaml --strict --handwritten tests/specs/handwritten/van_der_pol.cpp";
    const std::string env = "XDG_CACHE_HOME=" + quoted(cache.string()) + " ";
    const CliRun first = secular_run(args, env);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_TRUE(contains(first.err, "compiled the hand-written code of")) << first.err;
    fs::path library;
    for (const auto& entry : fs::recursive_directory_iterator(cache / "secular"))
        if (entry.path().filename() == "libhandwritten.so") library = entry.path();
    ASSERT_FALSE(library.empty());
    {
        std::fstream f(library, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(100);
        f.put('\x7f');
    }
    const CliRun again = secular_run(args, env);
    EXPECT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(contains(again.err, "is damaged")) << again.err;
    EXPECT_TRUE(contains(again.err, "compiled the hand-written code of")) << again.err;
    fs::permissions(cache / "secular", fs::perms::all);
    const CliRun shared = secular_run(args, env);
    EXPECT_EQ(shared.status, 3) << shared.err;
    EXPECT_TRUE(contains(shared.err, "is not yours alone")) << shared.err;
    fs::remove_all(cache);
}

TEST(Handwritten, SetWithoutHandwrittenIsUsage) {
    const CliRun r = secular_run("compare derivations/parametric_duffing.yaml --set delta1=1");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--handwritten")) << r.err;
}

}  // namespace
