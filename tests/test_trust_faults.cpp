// Faults of the environment (issue 21, part 6; /work/shared/reliability/trust N15, N16, N17):
// a full disk under stdout, Ctrl-C in the long loops, the index of an interrupted figures run,
// and images that an interrupted or killed gnuplot leaves behind.
//
// The tests run the built `secular` (SECULAR_TEST_EXE and SECULAR_TEST_PROBE_EXE in the
// environment run other binaries, e.g. an older build and its layout probe, to see which of
// these it fails).
#include "child_process.h"
#include "shell.h"
#include "plot/gnuplot.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

using secular::test::Randomisation;

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using secular::test::quoted;
using secular::test::slurp;

const fs::path source_dir = SECULAR_SOURCE_DIR;

std::string executable() {
    const char* other = std::getenv("SECULAR_TEST_EXE");
    return other != nullptr && *other != '\0' ? other : SECULAR_EXE;
}

// Its layout probe (cli/CMakeLists.txt), or SECULAR_TEST_PROBE_EXE's.
std::string probe() {
    const char* other = std::getenv("SECULAR_TEST_PROBE_EXE");
    return other != nullptr && *other != '\0' ? other : SECULAR_PROBE_EXE;
}

fs::path scratch(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / ("secular_test_trust_faults_" + std::string(info->name()) + "_" + purpose);
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    fs::create_directories(dir);
    return dir;
}

bool contains(const std::string& haystack, const std::string& needle) { return haystack.find(needle) != std::string::npos; }

// `secular ARGS` in its own process group, from the source tree, stderr to a file, with `env`
// in the environment (tests/child_process.h).
struct Child : secular::test::ChildProcess {
    Child(const std::vector<std::string>& args, const fs::path& err, const std::vector<std::string>& env = {})
        : ChildProcess(executable(), args, source_dir, err, env) {}
};

// ---- N15: stdout on a full disk

// Every command that prints its result on stdout, with stdout on /dev/full (every write
// fails with ENOSPC): exit 3 and a message naming stdout. Before: exit 0, the output lost.
TEST(TrustFaults, StdoutOnAFullDiskIsExit3NamingStdout) {
    const fs::path err = scratch("err") / "stderr.txt";
    const std::vector<std::string> commands{
        "derive tests/specs/textbook/van_der_pol.yaml",
        "derive tests/specs/textbook/van_der_pol.yaml --format json",
        "analyze tests/specs/textbook/van_der_pol.yaml",
        "verify derivations/parametric_duffing.claims.yaml --no-certify",
        "certify tests/specs/textbook/van_der_pol.yaml",
        "response tests/specs/textbook/forced_duffing.yaml --parameter sigma --range -2:3 --format json",
        "simulate tests/specs/textbook/van_der_pol.yaml --format csv --samples 20000",
        "simulate tests/specs/textbook/van_der_pol.yaml",
    };
    for (const auto& c : commands) {
        SCOPED_TRACE(c);
        const auto r = secular::test::run_shell("cd " + quoted(source_dir.string()) + " && " + quoted(executable()) + " " + c + " > /dev/full 2> " +
                                                quoted(err.string()));
        EXPECT_EQ(r.status, 3) << slurp(err);
        EXPECT_TRUE(contains(slurp(err), "cannot write to stdout: No space left on device")) << slurp(err);
    }
    // The check itself costs nothing where stdout can be written: the same output as before.
    const auto ok = secular::test::run_shell("cd " + quoted(source_dir.string()) + " && " + quoted(executable()) +
                                             " derive tests/specs/textbook/van_der_pol.yaml --format json 2>/dev/null");
    EXPECT_EQ(ok.status, 0);
    EXPECT_TRUE(nlohmann::json::accept(ok.out)) << ok.out.substr(0, 200);
}

// A closed stdout (`>&-`) is one too: "Bad file descriptor", exit 3.
TEST(TrustFaults, AClosedStdoutIsAFailureToo) {
    const fs::path err = scratch("err") / "stderr.txt";
    const auto printed = secular::test::run_shell("cd " + quoted(source_dir.string()) + " && " + quoted(executable()) +
                                                  " derive tests/specs/textbook/van_der_pol.yaml >&- 2> " + quoted(err.string()));
    EXPECT_EQ(printed.status, 3) << slurp(err);
    EXPECT_TRUE(contains(slurp(err), "cannot write to stdout")) << slurp(err);
}

// ---- N16: Ctrl-C in the long loops

// SIGINT (SIGTERM) 1 s into the sweeps of `response --full` over 20000 points (about 20 s to
// the end on two cores): exit 130 (143) within about a second. Before: only once both sweeps
// had ended.
TEST(TrustFaults, ASignalStopsTheResponseSweepsWithinASecond) {
    const fs::path out = scratch("out");
    const fs::path err = scratch("err") / "stderr.txt";
    for (const int sig : {SIGINT, SIGTERM}) {
        SCOPED_TRACE(strsignal(sig));
        Child c({"response", "tests/specs/textbook/forced_duffing.yaml", "--parameter", "sigma", "--range", "-2:3", "--full", "--points", "20000", "-o",
                 out.string(), "--no-render"},
                err);
        ASSERT_TRUE(c.started());
        ASSERT_TRUE(c.wait_for("sweep up", 60s)) << c.err();
        std::this_thread::sleep_for(1s);
        ASSERT_TRUE(c.running()) << c.err();
        c.signal_group(sig);
        const auto signalled = std::chrono::steady_clock::now();
        const auto code = c.wait_code(60s);
        const auto took = std::chrono::steady_clock::now() - signalled;
        ASSERT_TRUE(code.has_value());
        EXPECT_EQ(*code, 128 + sig) << c.err();
        EXPECT_LT(took, secular::test::scaled(2500ms)) << std::chrono::duration<double>(took).count() << " s";
    }
}

// The same for a Floquet chart of 1000 x 1000 cells (about 20 s on two cores).
TEST(TrustFaults, ASignalStopsAFloquetChartWithinASecond) {
    const fs::path out = scratch("out");
    const fs::path err = scratch("err") / "stderr.txt";
    Child c({"floquet", "tests/specs/textbook/damped_mathieu.yaml", "--x", "delta1:-1:1", "--y", "F:0:1.2", "--set", "mu=0.1", "--eps", "0.02", "--grid",
             "1000", "--no-render", "-o", out.string()},
            err);
    ASSERT_TRUE(c.started());
    // Into the grid (an older build does not say so: 10 s, past its setup).
    (void)c.wait_for("cells", 10s);
    std::this_thread::sleep_for(1s);
    ASSERT_TRUE(c.running()) << c.err();
    c.signal_group(SIGINT);
    const auto signalled = std::chrono::steady_clock::now();
    const auto code = c.wait_code(60s);
    const auto took = std::chrono::steady_clock::now() - signalled;
    ASSERT_TRUE(code.has_value());
    EXPECT_EQ(*code, 130) << c.err();
    EXPECT_LT(took, secular::test::scaled(2500ms)) << std::chrono::duration<double>(took).count() << " s";
}

// ---- N17: the index of an interrupted figures run

// Ctrl-C while the certification code of a spec compiles (after its generic panels are
// drawn): figures.json says the run is not complete. Before: {"rendered": true, "missing": [],
// one panel}, as a complete run that has one figure reads.
TEST(TrustFaults, AnInterruptedFiguresRunLeavesNoIndexThatReadsComplete) {
    const fs::path dir = scratch("run");
    const fs::path err = scratch("err") / "stderr.txt";
    // A title of its own: its code is not in any cache, so the compiler runs.
    std::string spec = slurp(source_dir / "tests/specs/textbook/duffing_second_order.yaml");
    const auto title = spec.find("\ntitle:");
    ASSERT_NE(title, std::string::npos);
    spec.replace(title + 1, spec.find('\n', title + 1) - title - 1,
                 "title: interrupted figures " + std::to_string(::getpid()) + " " +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::ofstream(dir / "s.yaml") << spec;
    Child c({"figures", (dir / "s.yaml").string(), "-o", (dir / "figs").string()}, err, {"XDG_CACHE_HOME=" + (dir / "cache").string()});
    ASSERT_TRUE(c.started());
    ASSERT_TRUE(c.wait_for("certification runs", 120s)) << c.err();
    std::this_thread::sleep_for(300ms);
    c.signal_group(SIGINT);
    const auto code = c.wait_code(60s);
    ASSERT_TRUE(code.has_value());
    EXPECT_EQ(*code, 130) << c.err();
    ASSERT_TRUE(fs::exists(dir / "figs" / "figures.json"));
    const auto j = nlohmann::json::parse(slurp(dir / "figs" / "figures.json"));
    EXPECT_EQ(j.value("complete", true), false) << j.dump(2);
    EXPECT_EQ(j.value("state", ""), "interrupted") << j.dump(2);
    EXPECT_FALSE(j.contains("figures")) << j.dump(2);
}

// A run that goes through says so.
TEST(TrustFaults, ACompleteFiguresRunSaysComplete) {
    const fs::path dir = scratch("run");
    const fs::path err = scratch("err") / "stderr.txt";
    Child c({"figures", "tests/specs/textbook/duffing_fifth_order.yaml", "-o", dir.string(), "--no-render"}, err);
    ASSERT_TRUE(c.started());
    const auto code = c.wait_code(120s);
    ASSERT_TRUE(code.has_value());
    ASSERT_EQ(*code, 0) << c.err();
    const auto j = nlohmann::json::parse(slurp(dir / "figures.json"));
    EXPECT_EQ(j.value("complete", false), true) << j.dump(2);
    EXPECT_EQ(j.value("state", ""), "complete");
    EXPECT_FALSE(j.at("figures").empty());
}

// ---- images: through temporaries, whatever stops gnuplot

// A gnuplot that opens its outputs at once and draws into them 3 s later (as the real one does
// with pngcairo: the file exists, empty, while it draws). The run is killed (SIGKILL, the whole
// group) while it draws: the orphaned gnuplot draws on. Before, it drew into NAME.png itself,
// which stayed empty (or cut short, had it been killed) for any reader, e.g. the next run's
// check: the cause of Outputs.InterruptionsLeaveNoCompleteReportNorTemporaries failing under
// load. Now it draws into temporaries, which no one renames: no image is half there.
TEST(TrustFaults, AKilledRunsOrphanedGnuplotLeavesNoHalfDrawnImage) {
    const fs::path dir = scratch("run");
    const fs::path bin = scratch("bin");
    const fs::path err = scratch("err") / "stderr.txt";
    std::ofstream(bin / "gnuplot") << "#!/bin/sh\n"
                                      "[ \"$1\" = --version ] && { echo 'gnuplot 5.4 (a test double)'; exit 0; }\n"
                                      "outputs=$(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p' \"$1\")\n"
                                      "for f in $outputs; do : > \"$f\"; done\n"
                                      "sleep 3\n"
                                      "for f in $outputs; do echo drawn > \"$f\"; done\n";
    fs::permissions(bin / "gnuplot", fs::perms::owner_all);
    // The orphaned gnuplot becomes this process's child, so that the test can wait for it.
    ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    const char* path = std::getenv("PATH");
    Child c({"figures", "tests/specs/textbook/duffing_fifth_order.yaml", "-o", dir.string()}, err,
            {"PATH=" + bin.string() + ":" + (path != nullptr ? path : "/usr/bin:/bin")});
    ASSERT_TRUE(c.started());
    ASSERT_TRUE(c.wait_for("figures: gnuplot", 120s)) << c.err();
    std::this_thread::sleep_for(500ms);
    c.signal_group(SIGKILL);
    (void)c.wait_code(10s);
    std::vector<std::string> half;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if ((name.ends_with(".png") || name.ends_with(".svg")) && name[0] != '.') half.push_back(name + " (" + std::to_string(fs::file_size(e.path())) + " bytes)");
    }
    EXPECT_TRUE(half.empty()) << "an image at its final name while gnuplot draws it: " << half.front();
    // The orphan's end.
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < end && ::waitpid(-1, nullptr, WNOHANG) >= 0) std::this_thread::sleep_for(50ms);
    ::prctl(PR_SET_CHILD_SUBREAPER, 0);
}

// The renaming itself, with a gnuplot double that draws what the script says into the files
// it names and then succeeds or fails: on success the images are at their names and the
// script beside them still names them; on failure there is no image; never a temporary.
TEST(TrustFaults, ImagesAreRenamedIntoPlaceOnlyWhenGnuplotSucceeds) {
    const fs::path dir = scratch("figs");
    const fs::path bin = scratch("bin");
    for (const int status : {0, 1}) {
        SCOPED_TRACE("gnuplot exit " + std::to_string(status));
        const fs::path fake = bin / ("gnuplot" + std::to_string(status));
        std::ofstream(fake) << "#!/bin/sh\n"
                               "[ \"$1\" = --version ] && exit 0\n"
                               "for f in $(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p' \"$1\"); do echo drawn > \"$f\"; done\n"
                               "exit "
                            << status << "\n";
        fs::permissions(fake, fs::perms::owner_all);
        secular::figures::write_script(dir, {"panel", 400, 300, "plot x"});
        const std::string script = slurp(dir / "panel.gp");
        const auto r = secular::figures::render(dir, {"panel"}, 1, fake.string());
        EXPECT_EQ(r.ok, status == 0) << r.message;
        for (const char* ext : {".png", ".svg"}) {
            if (status == 0) {
                EXPECT_EQ(slurp(dir / ("panel" + std::string(ext))), "drawn\n");
            } else {
                EXPECT_FALSE(fs::exists(dir / ("panel" + std::string(ext))));
            }
        }
        EXPECT_EQ(slurp(dir / "panel.gp"), script);
        for (const auto& e : fs::directory_iterator(dir)) EXPECT_FALSE(contains(e.path().filename().string(), ".secular-tmp.")) << e.path();
    }
}

// ---- N26: the numbers of a figure and of a response, the same on every run

// `exe args` from the source tree: its stdout (exit status checked).
std::string printed(const std::string& exe, const std::string& args) {
    const auto r = secular::test::run_shell("cd " + quoted(source_dir.string()) + " && " + quoted(exe) + " " + args + " 2>/dev/null");
    EXPECT_EQ(r.status, 0) << exe << " " << args;
    return r.out;
}

// The data files of a figures run into `dir` (name and bytes; the sidecars have timings).
std::string figure_data(const std::string& exe, const std::string& args, const fs::path& dir) {
    fs::remove_all(dir);
    (void)printed(exe, args + " -o " + quoted(dir.string()));
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir / "data")) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::string all;
    for (const auto& f : files) all += "== " + f.filename().string() + "\n" + slurp(f);
    return all;
}

// GiNaC orders the terms of a sum by hashes seeded with addresses; the compiled expressions of
// the figures and of the continuation (numeric/lambdify.h, then two evaluators) summed them
// in that order, so the rounding followed the layout of the binary: the dimer's phase portrait
// (integrations of its full equations, 1 s) and the JSON of a frequency response (17 digits,
// 0.3 s) differed between `secular` and its layout probe (every address moved, randomisation
// off), and between runs with randomisation. They are summed in canonical order now.
TEST(TrustFaults, AnotherLayoutComputesTheSameNumbers) {
    const fs::path dir = scratch("figs");
    const std::string response = "response tests/specs/textbook/forced_duffing.yaml --parameter sigma --range -2:3 --format json";
    const std::string figure = "figures derivations/dimer_well.yaml --no-render --only PortraitPhaseCalc_top";
    {
        const Randomisation off(false);
        EXPECT_EQ(printed(executable(), response), printed(probe(), response));
        const std::string data = figure_data(executable(), figure, dir / "a");
        EXPECT_FALSE(data.empty());
        EXPECT_TRUE(data == figure_data(probe(), figure, dir / "b")) << "the figure's data differ";
    }
    const Randomisation on(true);
    const std::string first = printed(executable(), response);
    for (int run = 0; run < 3; ++run) EXPECT_EQ(printed(executable(), response), first) << "run " << run;
}

}  // namespace
