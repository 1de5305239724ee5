// End-to-end tests of the built `secular` executable: exit statuses, messages, JSON.
#include "shell.h"
#include "symbolic/algebra/expression_reader.h"
#include <ginac/ginac.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path source_dir = SECULAR_SOURCE_DIR;

struct Result {
    int status = -1;
    std::string out;
    std::string err;
};

using secular::test::quoted;
using secular::test::slurp;

// A fresh scratch folder per test (and purpose), so that tests may run in parallel.
fs::path scratch(const std::string& purpose = "work") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::temp_directory_path() / ("secular_test_cli_" + std::string(info->name()) + "_" + purpose);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}


// Runs `secular ARGS` in `cwd` (the source tree unless given), stdout and stderr apart; with
// `seconds`, killed after that long (status 124), so that a hang fails the test, not ctest.
Result secular(const std::string& args, const fs::path& cwd = source_dir, int seconds = 0) {
    const fs::path err_file = scratch("run") / "stderr.txt";
    const std::string limit = seconds > 0 ? "timeout -s KILL " + std::to_string(secular::test::scaled_seconds(seconds)) + " " : "";
    const std::string command =
        "cd " + quoted(cwd.string()) + " && " + limit + quoted(SECULAR_EXE) + " " + args + " 2>" + quoted(err_file.string());
    const secular::test::ShellRun shell = secular::test::run_shell(command);
    Result run;
    run.status = shell.status;
    run.out = shell.out;
    run.err = slurp(err_file);
    return run;
}

bool contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

TEST(Cli, HelpListsTheCommands) {
    const Result r = secular("--help");
    EXPECT_EQ(r.status, 0) << r.err;
    for (const char* command :
         {"derive", "analyze", "verify", "codegen", "simulate", "certify", "compare", "figures", "floquet", "response", "paper"}) {
        EXPECT_TRUE(contains(r.out, command)) << command << " missing from\n" << r.out;
    }
}

TEST(Cli, Version) {
    const Result r = secular("--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(contains(r.out, "secular ")) << r.out;
}

TEST(Cli, UsageErrorsExit2) {
    EXPECT_EQ(secular("").status, 2);
    EXPECT_EQ(secular("frobnicate").status, 2);
    EXPECT_EQ(secular("derive").status, 2);
    EXPECT_EQ(secular("derive derivations/parametric_duffing.yaml --format pdf").status, 2);
}

TEST(Cli, MissingFileExits2NamingIt) {
    const Result r = secular("derive no/such/spec_file.yaml");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "spec_file.yaml")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, BadSpecsExit2WithALocatedMessage) {
    std::vector<fs::path> bad;
    const fs::path folder = source_dir / "tests/specs/bad";
    if (fs::is_directory(folder)) {
        for (const auto& entry : fs::directory_iterator(folder)) {
            if (entry.path().extension() == ".yaml") bad.push_back(entry.path());
        }
    }
    if (bad.empty()) GTEST_SKIP() << "no specs in " << folder;
    for (const auto& spec : bad) {
        // Each is refused within seconds (alias bombs, y^(-100) and deep nesting included: issue 13).
        const Result r = secular("derive " + quoted(spec.string()), source_dir, 20);
        EXPECT_EQ(r.status, 2) << spec << ":\n" << r.err;
        EXPECT_TRUE(contains(r.err, spec.filename().string())) << spec << ":\n" << r.err;
        EXPECT_FALSE(contains(r.err, "internal error")) << spec << ":\n" << r.err;
        // ...at a line: "file.yaml:12:" (the loader's errors and the engine's alike).
        const auto at = r.err.find(spec.filename().string() + ":");
        const std::size_t digit = at + spec.filename().string().size() + 1;
        EXPECT_TRUE(at != std::string::npos && digit < r.err.size() && std::isdigit(static_cast<unsigned char>(r.err[digit])) != 0)
            << spec << ": no line in\n" << r.err;
    }
}

TEST(Cli, WhatIsNotARegularFileIsRefusedAtOnce) {
    // /dev/zero was read until memory ran out (issue 13); a named pipe would block in open().
    const fs::path fifo = scratch("fifo") / "spec.yaml";
    ASSERT_EQ(std::system(("mkfifo " + quoted(fifo.string())).c_str()), 0);
    for (const std::string& path : {std::string("/dev/zero"), fifo.string(), scratch("folder").string()}) {
        const Result r = secular("derive " + quoted(path), source_dir, 20);
        EXPECT_EQ(r.status, 2) << path << ":\n" << r.err;
        EXPECT_TRUE(contains(r.err, path)) << r.err;
    }
    const Result claims = secular("verify tests/specs/claims/bad/spec_dev_zero.claims.yaml", source_dir, 20);
    EXPECT_EQ(claims.status, 2) << claims.err;
    EXPECT_TRUE(contains(claims.err, "/dev/zero: is a character device, not a spec file")) << claims.err;
}

TEST(Cli, AnInvalidUtf8TitleIsBadInputForEveryFormat) {
    // nlohmann::json threw on it: "internal error: [json.exception.type_error.316]" (issue 13).
    for (const char* format : {"json", "text"}) {
        const Result r = secular("derive tests/specs/bad/title_invalid_utf8.yaml --format " + std::string(format), source_dir, 20);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_TRUE(contains(r.err, "title_invalid_utf8.yaml:4:")) << r.err;
    }
}

TEST(Cli, ExpansionErrorsNameTheLineOfTheirEquationOrMode) {
    // They named the file only (issue 13's expansion_error_no_line, F_sqrt_of_coordinate...).
    const std::pair<const char*, const char*> cases[] = {
        {"no_timescale_for_secular_terms.yaml:6:", "need the slow time T2 = eps^2*t to absorb them"},
        {"sqrt_of_coordinate.yaml:4:", "non-polynomial function of the leading-order solution"},
        {"rotor_rate_huge.yaml:16:", "harmonics beyond the millionth"},
        {"forcing_tiny_frequency.yaml:12:", "harmonics beyond the millionth"},
        {"negative_power_small.yaml:7:", "negative power of a coordinate that is small"},
    };
    for (const auto& [place, phrase] : cases) {
        const std::string file(place, std::string(place).find(':'));
        const Result r = secular("derive tests/specs/bad/" + file, source_dir, 20);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_TRUE(contains(r.err, place)) << place << " not in\n" << r.err;
        EXPECT_TRUE(contains(r.err, phrase)) << r.err;
    }
}

TEST(Cli, HugeExponentsAreRefusedBeforeCodegenAndSimulate) {
    // eps^(2^64+1) crashed codegen (SIGSEGV in GiNaC's C printer), u^-1e308 simulate (issue 13).
    const Result codegen = secular("codegen tests/specs/bad/exponent_huge.yaml -o " + quoted(scratch("cg").string()), source_dir, 20);
    EXPECT_EQ(codegen.status, 2) << codegen.err;
    EXPECT_TRUE(contains(codegen.err, "exponent_huge.yaml:5:")) << codegen.err;
    const Result simulate = secular("simulate tests/specs/bad/exponent_huge_negative.yaml --eps 0.1 --initial u=0.5 "
                                    "--initial 'diff(u,t)=0' --t-end 1", source_dir, 20);
    EXPECT_EQ(simulate.status, 2) << simulate.err;
    EXPECT_TRUE(contains(simulate.err, "exponent_huge_negative.yaml:5:")) << simulate.err;
}

TEST(Cli, ADerivationPastItsTimeLimitStopsNamingTheOrderAndTheOption) {
    // Issue 13's resources: the free Duffing oscillator to eps^25 ran for minutes with no
    // word, eps^30 did not end. --max-order-seconds (default 60) bounds each order.
    // The limit is well below what the late orders take (0.2 to 0.4 s each on an idle machine),
    // so that the test does not depend on the machine's speed or load.
    // (Scaled with the tests' own limits: under the sanitizers order eps alone takes 0.1 s.)
    const std::string limit = std::to_string(0.1 * secular::test::time_scale());
    const Result r = secular("derive tests/specs/bad/limits/duffing_order25.yaml --max-order-seconds " + limit, source_dir, 60);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "duffing_order25.yaml:9:")) << r.err;
    EXPECT_TRUE(contains(r.err, "the derivation stopped at order eps^")) << r.err;
    EXPECT_TRUE(contains(r.err, "--max-order-seconds")) << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
    // Given before the command as well.
    const Result before = secular("--max-order-seconds " + limit + " derive tests/specs/bad/limits/duffing_order25.yaml", source_dir, 60);
    EXPECT_EQ(before.status, 2) << before.err;
    // Under the default limit it completes (about 3 s), with a progress line once past a second.
    // Not under the sanitizers (SECULAR_TEST_TIME_SCALE > 1): there the 25 orders take more than
    // 20 minutes (eps^18 alone 135 s), and the run proves nothing about memory the limited runs
    // above do not.
    if (secular::test::time_scale() <= 1) {
        const Result whole = secular("derive tests/specs/bad/limits/duffing_order25.yaml", source_dir, 120);
        EXPECT_EQ(whole.status, 0) << whole.err;
        EXPECT_TRUE(contains(whole.err, "s in all")) << whole.err;
    } else {
        std::cout << "[ NOTE ] the whole 25-order derivation is not run at SECULAR_TEST_TIME_SCALE > 1\n";
    }
    for (const char* bad : {"nan", "inf", "-1", "x"}) {
        const Result b = secular("derive derivations/parametric_duffing.yaml --max-order-seconds " + std::string(bad), source_dir, 20);
        EXPECT_EQ(b.status, 2) << bad << ": " << b.err;
        EXPECT_TRUE(contains(b.err, "--max-order-seconds")) << b.err;
    }
}

// The limit travels in the study of every command that derives (it was process-wide state
// that only `derive` was shown to honour): analyze, codegen and verify stop at it too.
TEST(Cli, TheDerivationTimeLimitReachesEveryCommandThatDerives) {
    const fs::path dir = scratch("limit");
    fs::copy_file(source_dir / "tests/specs/bad/limits/duffing_order25.yaml", dir / "duffing_order25.yaml");
    std::ofstream(dir / "duffing_order25.claims.yaml") << "spec: duffing_order25.yaml\nclaims:\n"
                                                          "  - label: test:omega\n    kind: identity\n    statement: \"1 = 1\"\n";
    const std::string spec = quoted((dir / "duffing_order25.yaml").string());
    for (const std::string& command : {"analyze " + spec, "codegen " + spec + " -o " + quoted((dir / "code").string()),
                                       "verify --no-certify " + spec}) {
        // 0.1 s per order stops order two or later, not order one (0.2 s under the sanitizers
        // on a loaded machine): the limit scales with the tests' own.
        const Result r = secular(command + " --max-order-seconds " + std::to_string(0.1 * secular::test::time_scale()), source_dir, 60);
        EXPECT_EQ(r.status, 2) << command << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "the derivation stopped at order eps^")) << command << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "--max-order-seconds")) << command << ": " << r.err;
    }
}

TEST(Cli, ANearResonantForcingIsDerivedWithAWarningNamingTheDivisor) {
    // cos(1000001/1000000*t) on a unit oscillator: the correction is its forcing over
    // 1 - 1.000001^2, 5e5 times larger, and was printed silently (issue 13's resources).
    const Result text = secular("derive tests/specs/warnings/forcing_near_resonance.yaml", source_dir, 20);
    EXPECT_EQ(text.status, 0) << text.err;
    EXPECT_TRUE(contains(text.out, "Warnings:")) << text.out;
    EXPECT_TRUE(contains(text.out, "forcing_near_resonance.yaml:8:")) << text.out;
    EXPECT_TRUE(contains(text.out, "1000001/1000000*I)*T0) is near resonance")) << text.out;
    EXPECT_TRUE(contains(text.out, "-2000001/1000000000000")) << text.out;
    EXPECT_TRUE(contains(text.err, "warning:")) << text.err;
    const Result json = secular("derive tests/specs/warnings/forcing_near_resonance.yaml --format json", source_dir, 20);
    ASSERT_EQ(json.status, 0) << json.err;
    EXPECT_EQ(nlohmann::json::parse(json.out).at("warnings").size(), 1U) << json.out;
    // A system away from resonance has none.
    const Result plain = secular("derive derivations/parametric_duffing.yaml --format json", source_dir, 20);
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_TRUE(nlohmann::json::parse(plain.out).at("warnings").empty()) << plain.out;
}

TEST(CertifyCli, RunsTooLongForMemoryAreRefusedBeforeAnyWorkAtTheEntryToChange) {
    // Issue 13: horizon 1e4 took 915 MB, 1e9 and eps = 1e-9 ended in std::bad_alloc, 1e20 and
    // --eps 1e-300 overflowed the sample count, all "internal error" (exit 3) after compiling.
    const std::pair<const char*, const char*> cases[] = {
        {"horizon_1e4.yaml:24:", "at most 31250 periods"},
        {"horizon_1e9.yaml:23:", "lower the horizon to at most"},
        {"horizon_1e20.yaml:23:", "base periods"},
        {"eps_tiny.yaml:23:", "at eps = 1e-09"},
        {"initial_overflow.yaml:20:", "beyond the range of a double"},
    };
    for (const auto& [place, phrase] : cases) {
        const std::string file(place, std::string(place).find(':'));
        const Result r = secular("certify tests/specs/bad/certify/" + file, source_dir, 20);
        EXPECT_EQ(r.status, 2) << file << ": " << r.err;
        EXPECT_TRUE(contains(r.err, place)) << place << " not in\n" << r.err;
        EXPECT_TRUE(contains(r.err, phrase)) << phrase << " not in\n" << r.err;
        EXPECT_FALSE(contains(r.err, "compiled")) << "refused after compiling: " << r.err;
    }
    // The same limits on the command line's eps, and no value twice (the fit was meaningless).
    const std::pair<const char*, const char*> options[] = {
        {"--eps 1e-300,1e-301", "--eps: certify.horizon 60"},
        {"--eps 0.04,0.04", "--eps: eps 0.04 is given twice"},
        {"--eps 0.04,0.02,0.04", "--eps: eps 0.04 is given twice"},
    };
    for (const auto& [option, phrase] : options) {
        const Result r = secular("certify derivations/parametric_duffing.yaml " + std::string(option), source_dir, 20);
        EXPECT_EQ(r.status, 2) << option << ": " << r.err;
        EXPECT_TRUE(contains(r.err, phrase)) << phrase << " not in\n" << r.err;
    }
}

TEST(CertifyCli, ABlowUpIsANumericalFailureNamingTheRunAndTheTime) {
    // Issue 13's numerics/blowup.yaml: the message came, then SIGSEGV (exit 139): the
    // IntegrationError thrown in the code loaded at run time outlived its library.
    const Result r = secular("certify tests/specs/bad/certify/blowup.yaml", source_dir, 120);
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "blowup.yaml: numerical failure: integration failed (dop853) at t = 0.09")) << r.err;
    EXPECT_TRUE(contains(r.err, "the full equations at eps = 0.04")) << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
}

// Every command of the contract is implemented (`figures` was the last); a missing spec
// for `figures` is bad input, named in the message.
TEST(Cli, FiguresRejectsAMissingSpec) {
    const Result r = secular("figures /nonexistent/spec.yaml -o /tmp/secular_unused");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "/nonexistent/spec.yaml")) << r.err;
}

// The tongues of the three paper systems, from the specs alone (the paper's
// eq:stabAzero, the (A0, 0) state of sec:wellparametric, eq:resparadim).
TEST(Cli, AnalyzeGivesThePaperTongues) {
    struct Case {
        const char* spec;
        const char* parameter;
        const char* about;
        const char* lower;
        const char* upper;
    };
    for (const Case& c : {Case{"derivations/parametric_duffing.yaml", "delta1", "trivial state", "-1/2", "1/2"},
                          Case{"derivations/dimer_well.yaml", "Kt", "B = 0", "0", "1/2*a0^2"},
                          Case{"derivations/dimer_sliding.yaml", "eta", "trivial state", "0", "1"}}) {
        const Result r = secular(std::string("analyze ") + c.spec + " --format json");
        ASSERT_EQ(r.status, 0) << c.spec << ": " << r.err;
        const auto j = nlohmann::json::parse(r.out);
        ASSERT_EQ(j.at("tongues").size(), 1u) << c.spec;
        const auto& t = j.at("tongues").at(0);
        EXPECT_EQ(t.at("parameter"), c.parameter);
        EXPECT_EQ(t.at("about"), c.about);
        EXPECT_EQ(t.at("lower"), c.lower) << c.spec;
        EXPECT_EQ(t.at("upper"), c.upper) << c.spec;
    }
}

TEST(Cli, AnalyzeOfAMissingSpecIsAnInputError) {
    const Result r = secular("analyze derivations/no_such_system.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "no_such_system.yaml")) << r.err;
}

TEST(Cli, DeriveJsonOfTheParametricDuffing) {
    const Result r = secular("derive derivations/parametric_duffing.yaml --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("name"), "parametric_duffing");
    const auto& eqs = j.at("amplitude_equations");
    ASSERT_TRUE(eqs.is_array());
    bool found = false;
    for (const auto& eq : eqs) {
        if (eq.at("amplitude") == "A" && eq.at("timescale") == "T1") {
            found = true;
            const std::string rhs = eq.at("rhs");
            EXPECT_TRUE(contains(rhs, "conjugate(A)")) << rhs;
            EXPECT_TRUE(contains(rhs, "delta1")) << rhs;
        }
    }
    EXPECT_TRUE(found) << eqs.dump(2);
    EXPECT_TRUE(j.at("corrections").contains("u1")) << j.dump(2);
}

TEST(Cli, DeriveTextAndLatex) {
    const Result text = secular("derive derivations/parametric_duffing.yaml");
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_TRUE(contains(text.out, "2*I*dA/dT1 = ")) << text.out;
    const Result tex = secular("derive derivations/parametric_duffing.yaml --format latex");
    ASSERT_EQ(tex.status, 0) << tex.err;
    EXPECT_TRUE(contains(tex.out, "\\frac{\\partial A}{\\partial T_1}")) << tex.out;
    EXPECT_TRUE(contains(tex.out, "\\end{aligned}")) << tex.out;
}

TEST(Cli, PaperWritesEveryStageFigureAndTableIntoTheReport) {
    const fs::path out = scratch() / "paper";
    const fs::path cwd = fs::temp_directory_path();  // outside the source tree: --derivations is needed
    const Result r = secular("paper --derivations " + quoted((source_dir / "derivations").string()) + " -o " +
                              quoted(out.string()),
                          cwd);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "[1/4]")) << "progress on stderr:\n" << r.err;
    for (const char* name : {"parametric_duffing", "dimer_well", "dimer_sliding", "dimer_sliding_phase"}) {
        for (const char* ext : {".txt", ".tex", ".json", ".certify.json"}) {
            EXPECT_TRUE(fs::exists(out / (std::string(name) + ext))) << name << ext;
        }
        EXPECT_TRUE(nlohmann::json::accept(slurp(out / (std::string(name) + ".json")))) << name;
    }
    for (const char* name : {"parametric_duffing", "dimer_well", "dimer_sliding"}) {
        EXPECT_TRUE(fs::exists(out / (std::string(name) + ".compare.json"))) << name;
    }
    const std::string report = slurp(out / "report.md");
    EXPECT_TRUE(contains(report, "2*I*dA/dT1 = ")) << report;
    EXPECT_TRUE(contains(report, "\\frac{\\partial A}{\\partial T_1}")) << report;
    EXPECT_TRUE(contains(report, "Dimer sliding")) << report;

    // Every figure of the paper under its label, each panel an image that exists.
    for (const char* label : {"fig:portraitmathieu", "fig:compaMathieu", "fig:Tonguenonlin", "fig:energtrans", "fig:PortraitPhaseTheo",
                              "fig:PortraitPhaseCalc", "fig:evoltimedata", "fig:DimereSlidingRP", "fig:DimereSliding"}) {
        const std::string heading = std::string("### ") + label + "\n";
        const auto at = report.find(heading);
        ASSERT_NE(at, std::string::npos) << label;
        const auto next = report.find("\n### ", at + heading.size());
        const std::string section = report.substr(at, next == std::string::npos ? std::string::npos : next - at);
        EXPECT_FALSE(contains(section, "**Missing**")) << section;
        std::size_t images = 0;
        for (auto p = section.find("](figures/"); p != std::string::npos; p = section.find("](figures/", p + 1)) {
            const auto end = section.find(')', p);
            const std::string file = section.substr(p + 2, end - p - 2);
            if (file.size() > 4 && file.substr(file.size() - 4) == ".png") {
                ++images;
                EXPECT_TRUE(fs::exists(out / file)) << file;
            }
        }
        EXPECT_GE(images, 1U) << section;
    }
    // The tables: claims with the failures first, certification, comparison.
    const auto claims = report.find("| verdict | label |");
    ASSERT_NE(claims, std::string::npos);
    const auto first_row = report.find("\n| ", report.find("\n|---", claims) + 1);
    EXPECT_EQ(report.substr(first_row, 12), "\n| **fails**") << report.substr(first_row, 80);
    EXPECT_TRUE(contains(report, "| dimer_sliding_phase | 0.2 |")) << report;
    EXPECT_TRUE(contains(report, "| generated function | paper |")) << report;
    EXPECT_TRUE(fs::exists(out / "figures" / "certification_errors.png"));
    EXPECT_TRUE(fs::exists(out / "claims.md"));

    const auto j = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_GT(j.at("verify").at("summary").at("fails").get<int>(), 0);
    EXPECT_GE(j.at("figures").at("figures").size(), 25U);
    EXPECT_EQ(j.at("systems").size(), 4U);
}

TEST(Cli, PaperWithoutDerivationsFolderExits2) {
    const fs::path dir = scratch();
    const Result r = secular("paper -o out", dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "derivations")) << r.err;
}

}  // namespace

namespace {

nlohmann::json certify_json(const std::string& spec, const std::string& extra = "") {
    const fs::path json = scratch("certify") / "certify.json";
    const Result r = secular("certify " + spec + " --json " + quoted(json.string()) + " " + extra);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(slurp(json));
}

// A user's own spec, outside derivations/, certifies without a rebuild: its generated code is
// compiled at run time into a fresh cache, and a second run takes it from there.
struct TextbookCertification {
    const char* spec;
    double expected_order;
};

class CertifyTextbook : public ::testing::TestWithParam<TextbookCertification> {};

TEST_P(CertifyTextbook, CertifiesAtItsPredictedOrderOnCodeCompiledAtRunTimeThenCached) {
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const std::string spec = std::string("tests/specs/textbook/") + GetParam().spec + ".yaml";
    const fs::path json = scratch("certify") / "certify.json";
    const Result first = secular("certify " + spec + " --strict --json " + quoted(json.string()));
    EXPECT_EQ(first.status, 0) << first.out << first.err;
    EXPECT_TRUE(contains(first.err, "compiled the generated code of")) << first.err;
    const auto j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j.at("verdict").get<std::string>(), "certified") << first.out;
    EXPECT_EQ(j.at("expected_order").get<double>(), GetParam().expected_order);
    EXPECT_FALSE(j.at("compiled_code").at("from_cache").get<bool>());
    EXPECT_TRUE(contains(j.at("compiled_code").at("library").get<std::string>(), cache.string()));

    const Result second = secular("certify " + spec + " --strict --json " + quoted(json.string()));
    EXPECT_EQ(second.status, 0) << second.err;
    EXPECT_TRUE(contains(second.err, "from the cache")) << second.err;
    EXPECT_TRUE(nlohmann::json::parse(slurp(json)).at("compiled_code").at("from_cache").get<bool>());
    const auto again = nlohmann::json::parse(slurp(json));
    for (std::size_t i = 0; i < j.at("runs").size(); ++i)
        EXPECT_EQ(again.at("runs").at(i).at("error"), j.at("runs").at(i).at("error")) << "the cached library gives the same numbers";
    unsetenv("XDG_CACHE_HOME");
}

INSTANTIATE_TEST_SUITE_P(Textbook, CertifyTextbook,
                         ::testing::Values(TextbookCertification{"van_der_pol", 1}, TextbookCertification{"damped_linear", 1},
                                           TextbookCertification{"forced_duffing", 1}, TextbookCertification{"pendulum", 2},
                                           TextbookCertification{"mathieu_second_tongue", 2},
                                           // Its first slow scale shifts the frequency at O(eps): measured alike on both sides.
                                           TextbookCertification{"duffing_second_order", 2},
                                           // Order 3 where the order-1 and order-2 flows do not commute.
                                           TextbookCertification{"van_der_pol_third_order", 3},
                                           // Damped, forced, self-excited (docs/analysis.md).
                                           TextbookCertification{"forced_duffing_hysteresis", 1},
                                           TextbookCertification{"van_der_pol_second_order", 2}, TextbookCertification{"rayleigh", 2}),
                         [](const auto& p) { return std::string(p.param.spec); });

// analyze end to end on the textbook systems of docs/analysis.md: the published results in
// its JSON (each against the number or expression Nayfeh & Mook print).
// Two expressions in GiNaC's syntax that are equal: GiNaC orders factors by hashes seeded with
// addresses in the binary, so that the text of a product changes with the build's layout.
::testing::AssertionResult same_expression(const std::string& a, const std::string& b) {
    GiNaC::symtab names;  // shared: the same names are the same symbols
    if ((secular::read_expression_adding(a, names) - secular::read_expression_adding(b, names)).expand().is_zero()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " is not " << b;
}

TEST(AnalyzeCli, DampedForcedAndSelfExcitedSystemsInTheJson) {
    auto analyze = [](const std::string& spec) {
        const Result r = secular("analyze tests/specs/textbook/" + spec + ".yaml --format json");
        EXPECT_EQ(r.status, 0) << spec << ": " << r.err;
        return nlohmann::json::parse(r.out);
    };
    const auto fd = analyze("forced_duffing_hysteresis");
    ASSERT_EQ(fd.at("frequency_response").size(), 1U);
    const auto& response = fd.at("frequency_response")[0];
    EXPECT_EQ(response.at("parameter"), "sigma");
    EXPECT_EQ(response.at("amplitude"), "a");
    EXPECT_TRUE(same_expression(response.at("backbone"), "3/8*alpha*a^2"));
    EXPECT_TRUE(same_expression(response.at("peak").at("amplitude"), "1/2*k*mu^(-1)"));
    ASSERT_EQ(response.at("folds").size(), 2U);
    EXPECT_NEAR(response.at("folds")[0].at("parameter").get<double>(), 0.3641237399, 1e-8);
    EXPECT_NEAR(response.at("folds")[1].at("parameter").get<double>(), 0.8467234792, 1e-8);
    for (const char* spec : {"van_der_pol_second_order", "rayleigh"}) {
        const auto j = analyze(spec);
        ASSERT_EQ(j.at("limit_cycles").size(), 1U) << spec;
        EXPECT_EQ(j.at("limit_cycles")[0].at("amplitude").at("u"), "2") << spec;
        EXPECT_EQ(j.at("limit_cycles")[0].at("stable"), true) << spec;
        EXPECT_TRUE(same_expression(j.at("limit_cycles")[0].at("frequency"), "1-1/16*eps^2")) << spec;
    }
    const auto dm = analyze("damped_mathieu");
    ASSERT_EQ(dm.at("tongues").size(), 1U);
    EXPECT_EQ(dm.at("tongues")[0].at("trace"), "-2*mu");
    EXPECT_TRUE(contains(dm.at("tongues")[0].at("upper").get<std::string>(), "sqrt(")) << dm.at("tongues")[0];
}

TEST(FiguresCli, AUsersSpecGetsItsEnvelopeAndErrorFigures) {
    // A spec beyond the paper, with a `certify` section: the same runs as certify, drawn.
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path out = scratch("figures");
    const Result r = secular("figures tests/specs/textbook/pendulum.yaml -o " + quoted(out.string()));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    for (const char* file : {"envelope_pendulum.png", "envelope_pendulum.svg", "errors_pendulum.png", "errors_pendulum.svg"}) {
        EXPECT_TRUE(fs::exists(out / file)) << file;
        EXPECT_GT(fs::file_size(out / file), 1000U) << file;
    }
    const auto j = nlohmann::json::parse(slurp(out / "figures.json"));
    std::string names;
    for (const auto& f : j.at("figures")) names += f.at("name").get<std::string>() + " ";
    EXPECT_TRUE(contains(names, "envelope_pendulum")) << names;
    EXPECT_TRUE(contains(names, "errors_pendulum")) << names;
    unsetenv("XDG_CACHE_HOME");
}

TEST(FiguresCli, VanDerPolsSlowFlowPortraitShowsTheUnstableOriginAndTheStableCycle) {
    // dA/dT1 = A/2 - |A|^2 A/2: the origin an unstable node, the circle |A| = 1 (amplitude 2)
    // a circle of fixed points, stable: the limit cycle.
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path out = scratch("figures");
    const Result r = secular("figures tests/specs/textbook/van_der_pol.yaml -o " + quoted(out.string()));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_TRUE(fs::exists(out / "slowportrait_van_der_pol.png"));
    const auto j = nlohmann::json::parse(slurp(out / "slowportrait_van_der_pol.json"));
    const auto& fps = j.at("measured").at("fixed_points");
    ASSERT_EQ(fps.size(), 2U) << fps.dump(1);
    int seen = 0;
    for (const auto& f : fps) {
        if (f.at("type") == "unstable node") {
            EXPECT_NEAR(f.at("modulus").get<double>(), 0, 1e-12);
            EXPECT_FALSE(f.at("stable").get<bool>());
            ++seen;
        }
        if (f.at("type") == "circle") {
            EXPECT_NEAR(f.at("modulus").get<double>(), 1, 1e-9);
            EXPECT_TRUE(f.at("stable").get<bool>());
            ++seen;
        }
    }
    EXPECT_EQ(seen, 2) << fps.dump(1);
    // The range holds every fixed point (no clipping).
    EXPECT_GT(j.at("measured").at("range").get<double>(), 1.0);
    unsetenv("XDG_CACHE_HOME");
}

// The damped tongue (analyze: delta1^2 < F^2/4 - 4 mu^2) against the Floquet chart of the full
// equation over (delta1, F): it lifts off the F axis at F = 4 mu, and the chart's unstable cells
// are the tongue's up to a band of O(eps) about its edges.
TEST(FloquetCli, TheDampedMathieuChartIsTheDampedTongue) {
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path out = scratch("floquet");
    const Result r = secular("floquet tests/specs/textbook/damped_mathieu.yaml --x delta1:-1:1 --y F:0:1.2 --set mu=0.1 --eps 0.02 --grid 41 --no-render -o " +
                             quoted(out.string()));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(slurp(out / "floquet_damped_mathieu.json"));
    const auto& x = j.at("x").at("values");
    const auto& y = j.at("y").at("values");
    const auto& exponent = j.at("exponent");
    int agree = 0, disagree_far = 0, unstable = 0;
    for (std::size_t jy = 0; jy < y.size(); ++jy) {
        const double F = y[jy].get<double>();
        const double half = F * F / 4 - 4 * 0.01 > 0 ? std::sqrt(F * F / 4 - 4 * 0.01) : -1;  // the tongue's half-width
        for (std::size_t ix = 0; ix < x.size(); ++ix) {
            const double d = x[ix].get<double>();
            const bool chart = exponent[jy * x.size() + ix].get<double>() > 1e-9;
            const bool tongue = std::abs(d) < half;
            unstable += chart;
            const double margin = half < 0 ? 0.4 - F : std::abs(std::abs(d) - half);  // distance to the edge (or the tip)
            if (chart == tongue) {
                ++agree;
            } else if (margin > 0.05) {
                ++disagree_far;
                ADD_FAILURE() << "delta1 = " << d << ", F = " << F << ": chart " << chart << ", tongue " << tongue;
            }
        }
    }
    EXPECT_EQ(disagree_far, 0);
    EXPECT_GT(unstable, 100);
    EXPECT_GT(agree, static_cast<int>(0.95 * static_cast<double>(x.size() * y.size())));
    unsetenv("XDG_CACHE_HOME");
}

TEST(FloquetCli, ChartsTheParametricTongueWithTheAmplitudeEquationsOverIt) {
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path out = scratch("floquet");
    const Result r = secular("floquet derivations/parametric_duffing.yaml --x delta1:-1.5:1.5 --y eps:0:0.3 --grid 31 -o " + quoted(out.string()));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    for (const char* file : {"floquet_parametric_duffing.png", "floquet_parametric_duffing.svg", "floquet_parametric_duffing.json"}) {
        EXPECT_TRUE(fs::exists(out / file)) << file;
    }
    const auto j = nlohmann::json::parse(slurp(out / "floquet_parametric_duffing.json"));
    ASSERT_EQ(j.at("tongues").size(), 1U);
    EXPECT_EQ(j.at("tongues")[0].at("lower")[0].get<double>(), -0.5);
    // The unstable cells at eps > 0 lie within the amplitude equations' tongue, up to its O(eps) shift.
    const auto& x = j.at("x").at("values");
    const auto& y = j.at("y").at("values");
    const auto& mu = j.at("exponent");
    int inside = 0;
    for (std::size_t jy = 1; jy < y.size(); ++jy) {
        for (std::size_t ix = 0; ix < x.size(); ++ix) {
            const double m = mu[jy * x.size() + ix].get<double>(), d = x[ix].get<double>();
            if (m > 1e-6) {
                EXPECT_LT(std::abs(d), 0.5 + 0.1) << "unstable at delta1 = " << d << ", eps = " << y[jy];
                ++inside;
            }
        }
    }
    EXPECT_GT(inside, 100);
    unsetenv("XDG_CACHE_HOME");
}

TEST(FloquetCli, BadRequestsAreExitTwoWithTheReason) {
    const fs::path out = scratch("floquet");
    const Result unknown = secular("floquet derivations/parametric_duffing.yaml --x delta:-1:1 --y eps:0:0.3 --no-render -o " + quoted(out.string()));
    EXPECT_EQ(unknown.status, 2);
    EXPECT_TRUE(contains(unknown.err, "'delta' is not a parameter")) << unknown.err;
    const fs::path damped = out / "secular_damped.yaml";
    std::ofstream(damped) << "name: damped\nparameters: [mu]\nequations:\n  u: \"-u - eps*mu*diff(u,t) + eps*t*u\"\nexpansion:\n"
                             "  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n  u0: {oscillator: 1, amplitude: A}\n";
    const Result not_periodic = secular("floquet " + quoted(damped.string()) + " --x mu:0:1 --y eps:0:0.2 --no-render -o " + quoted(out.string()));
    EXPECT_EQ(not_periodic.status, 2) << not_periodic.err;
    EXPECT_TRUE(contains(not_periodic.err, "other than periodically")) << not_periodic.err;
}

TEST(CertifyCli, ASpecEditedUnderTheSameNameIsCompiledAgainNotTakenForTheOld) {
    // The reproducer of a wrong verdict: a copy of a spec keeping its name, with its cubic
    // changed. The code integrated must be the copy's own (another library), never the
    // original's.
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path dir = scratch("spec");
    std::string text = slurp(source_dir / "derivations/parametric_duffing.yaml");
    const auto at = text.find("+ u^3");
    ASSERT_NE(at, std::string::npos);
    const fs::path original_json = dir / "original.json", edited_json = dir / "edited.json";
    const Result original = secular("certify derivations/parametric_duffing.yaml --json " + quoted(original_json.string()));
    ASSERT_EQ(original.status, 0) << original.err;
    text.replace(at, 5, "- 100*u^3");
    std::ofstream(dir / "parametric_duffing.yaml") << text;
    const Result edited = secular("certify " + quoted((dir / "parametric_duffing.yaml").string()) + " --json " + quoted(edited_json.string()));
    EXPECT_TRUE(contains(edited.err, "compiled the generated code of parametric_duffing")) << edited.err;
    const auto a = nlohmann::json::parse(slurp(original_json));
    const auto b = nlohmann::json::parse(slurp(edited_json));
    EXPECT_NE(a.at("compiled_code").at("library"), b.at("compiled_code").at("library"));
    EXPECT_NE(a.at("runs").at(0).at("amplitude_max"), b.at("runs").at(0).at("amplitude_max"));
    unsetenv("XDG_CACHE_HOME");
}

TEST(CertifyCli, TheConsistentSlidingDimerCertifiesAtOrderTwo) {
    // The rotor phase as a slow unknown (derivations/dimer_sliding_phase.yaml): the expected
    // order comes from carrying the expansion to T4 in steps of two scales.
    const auto j = certify_json("derivations/dimer_sliding_phase.yaml");
    EXPECT_EQ(j.at("expected_order").get<double>(), 2);
    EXPECT_FALSE(j.at("expected_order_is_lower_bound").get<bool>());
    EXPECT_NEAR(j.at("fitted_order").get<double>(), 2, 0.35);
    EXPECT_EQ(j.at("verdict").get<std::string>(), "certified");
    ASSERT_EQ(j.at("runs").size(), 3U);
    for (std::size_t i = 1; i < j.at("runs").size(); ++i) {
        EXPECT_LT(j["runs"][i]["error"].get<double>(), j["runs"][i - 1]["error"].get<double>());
    }
}

TEST(VerifyCli, AClaimOnAnExpansionThatDoesNotCertifyDoesNotHold) {
    // The same claims on the parametric Duffing spec, then on a copy whose certify section starts
    // the oscillator at an amplitude of order one (0.9 sqrt(eps) where the expansion assumes
    // a small one): the derivation is the same, the certification fails, and the claims that rest
    // on the expansion are holds_uncertified with its numbers; the one about the full equations
    // still holds.
    const fs::path cache = scratch("cache");
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const fs::path dir = scratch("spec");
    const std::string spec = slurp(source_dir / "derivations/parametric_duffing.yaml");
    std::ofstream(dir / "c.claims.yaml") << "spec: parametric_duffing.yaml\nclaims:\n"
        "  - {label: eq:a, kind: amplitude_equation, statement: \"2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A\"}\n"
        "  - {label: eq:b, kind: correction, statement: \"u0 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)\"}\n"
        "  - {label: eq:c, kind: equations_of_motion, statement: \"diff(u,t,2) + (1 + eps*delta1 - eps*cos(2*t))*u - u^3 = 0\"}\n";
    auto verdicts = [&](const std::string& spec_text) {
        std::ofstream(dir / "parametric_duffing.yaml") << spec_text;
        const fs::path json = dir / "claims.json";
        const Result r = secular("verify " + quoted((dir / "c.claims.yaml").string()) + " --json " + quoted(json.string()), source_dir, 300);
        EXPECT_EQ(r.status, 0) << r.err;
        return nlohmann::json::parse(slurp(json));
    };
    const auto good = verdicts(spec);
    for (const auto& c : good.at("claims")) EXPECT_EQ(c.at("verdict"), "holds") << c;
    EXPECT_EQ(good.at("summary").at("uncertified"), 0);
    std::string edited = spec;
    const auto at = edited.find("2*sqrt(eps)*0.00816");
    ASSERT_NE(at, std::string::npos);
    edited.replace(at, 19, "2*sqrt(eps)*0.9");
    const auto bad = verdicts(edited);
    const auto& c = bad.at("claims");
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c[0].at("verdict"), "holds_uncertified");
    EXPECT_EQ(c[1].at("verdict"), "holds_uncertified");
    EXPECT_TRUE(contains(c[0].at("detail").get<std::string>(), "fitted")) << c[0];
    EXPECT_EQ(c[2].at("verdict"), "holds");  // about the full equations
    EXPECT_EQ(bad.at("summary").at("uncertified"), 2);
    EXPECT_EQ(bad.at("summary").at("holds"), 1);
    // --no-certify: the plain verdicts, without integrating anything.
    const Result plain = secular("verify " + quoted((dir / "c.claims.yaml").string()) + " --no-certify", source_dir, 60);
    EXPECT_EQ(plain.status, 0) << plain.err;
    EXPECT_TRUE(contains(plain.out, "3 claims: 3 hold")) << plain.out;
    EXPECT_FALSE(contains(plain.err, "certifying")) << plain.err;
    unsetenv("XDG_CACHE_HOME");
}

TEST(CertifyCli, ThePapersSlidingDimerDoesNotCertifyAndStrictSaysSo) {
    // The paper's expansion fixes the rotor rate (docs/findings.md): the error decreases
    // like eps^0.5, not eps^2. --strict turns that verdict into exit status 1.
    const auto j = certify_json("derivations/dimer_sliding.yaml");
    EXPECT_EQ(j.at("verdict").get<std::string>(), "not certified");
    EXPECT_LT(j.at("fitted_order").get<double>(), 1.0);
    const Result strict = secular("certify derivations/dimer_sliding.yaml --strict");
    EXPECT_EQ(strict.status, 1) << strict.err;
}

}  // namespace

namespace {

TEST(Cli, TheSameSpecPrintsTheSameTextOnEveryRun) {
    // GiNaC orders terms by hashes seeded with addresses; secular prints them in an order of
    // its own (symbolic/algebra/canonical_order.h), so runs agree to the byte.
    const Result first = secular("derive derivations/dimer_sliding.yaml");
    ASSERT_EQ(first.status, 0) << first.err;
    for (int run = 0; run < 3; ++run) {
        const Result again = secular("derive derivations/dimer_sliding.yaml");
        EXPECT_EQ(again.out, first.out) << "run " << run;
    }
}

}  // namespace

namespace {

TEST(Cli, ASlowPhaseRatePrintsAsThetaWithItsScaleInLatex) {
    // The engine gives the rate Theta_T2 its TeX name; the printer writes the rate and its
    // initial value with it.
    const Result r = secular("derive derivations/dimer_sliding_phase.yaml --format latex");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "\\frac{\\partial \\Theta_{T_{2}}}{\\partial T_2}")) << r.out;
    EXPECT_TRUE(contains(r.out, "\\Theta_{T_{2}}(0) &= -1")) << r.out;
    EXPECT_FALSE(contains(r.out, "Theta_T2")) << r.out;
}

}  // namespace
