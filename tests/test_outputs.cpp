// Outputs that cannot lie (issue 13, item 3): atomic output files, write errors reported with
// exit 3, `secular paper`'s completeness marker, its folder lock, and interruptions (SIGINT,
// SIGTERM, SIGKILL) that stop the children and leave neither partial nor temporary files.
//
// The end-to-end tests run the built `secular` (SECULAR_TEST_EXE in the environment runs
// another binary, e.g. an older build, to see which of these it fails).
#include "child_process.h"
#include "shell.h"
#include "io/folder_lock.h"
#include "io/interrupt.h"
#include "io/output_file.h"
#include "io/process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path source_dir = SECULAR_SOURCE_DIR;

std::string executable() {
    const char* other = std::getenv("SECULAR_TEST_EXE");
    return other != nullptr && *other != '\0' ? other : SECULAR_EXE;
}

fs::path scratch(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / ("secular_test_outputs_" + std::string(info->name()) + "_" + purpose);
    std::error_code ignored;
    ::umount2(dir.c_str(), MNT_DETACH);  // a tmpfs left by an earlier, killed run of the test
    fs::remove_all(dir, ignored);
    fs::create_directories(dir);
    return dir;
}

using secular::test::slurp;

// The start of a file, for a failure message (a report is long).
std::string head_of(const fs::path& path) { return slurp(path).substr(0, 800); }

bool contains(const std::string& haystack, const std::string& needle) { return haystack.find(needle) != std::string::npos; }

// Every file under `dir` (relative names), recursively.
std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> out;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) out.push_back(fs::relative(it->path(), dir).string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

// What a run left that a finished run would not: temporaries of io/output_file.h, work
// folders of the compiler, anything at all in the private temporary directory.
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& f : listing(dir)) {
        if (contains(f, ".secular-tmp.") || contains(f, ".tmp-") || contains(f, "secular-rhs")) out.push_back(f);
    }
    return out;
}

// A child `secular ARGS` in its own process group, in `cwd`, with TMPDIR and XDG_CACHE_HOME as
// given, stderr to a file (tests/child_process.h).
struct Child : secular::test::ChildProcess {
    Child(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& tmpdir, const fs::path& cache, const fs::path& err)
        : ChildProcess(executable(), args, cwd, err, {"TMPDIR=" + tmpdir.string(), "XDG_CACHE_HOME=" + cache.string()}) {}
};

using secular::test::exit_code;

// Runs to the end (at most `limit`); the exit code (124 on the time limit, as timeout(1)).
int run_to_end(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& tmpdir, const fs::path& cache, const fs::path& err,
               std::chrono::milliseconds limit = 120s) {
    Child r(args, cwd, tmpdir, cache, err);
    if (!r.started()) return -1;
    const auto raw = r.wait(limit);
    return raw ? exit_code(*raw) : 124;
}

// The claims of report.md and report.json: does either say the run completed successfully?
struct ReportState {
    bool md_exists = false, json_exists = false;
    bool md_claims_success = false;  // "**Run complete**:" (a run with failures says otherwise)
    bool json_complete = false;      // "complete": true
    int json_status = -1;
};
ReportState report_state(const fs::path& dir) {
    ReportState s;
    s.md_exists = fs::exists(dir / "report.md");
    s.json_exists = fs::exists(dir / "report.json");
    const std::string md = slurp(dir / "report.md");
    // An old-style report (no marker at all) that has the body of a finished run claims it too.
    s.md_claims_success = contains(md, "**Run complete**:") || (!contains(md, "**Run ") && contains(md, "## The systems in full"));
    if (s.json_exists) {
        const auto j = nlohmann::json::parse(slurp(dir / "report.json"), nullptr, false);
        if (!j.is_discarded()) {
            s.json_complete = j.value("complete", !j.contains("state") && j.contains("systems"));
            s.json_status = j.value("status", -1);
        }
    }
    return s;
}

// The cheapest `secular paper` that still writes every kind of output: its derivations folder
// holds the paper's parametric_duffing.yaml name over a small textbook spec (van der Pol), so
// that derive, analyze and certify run (the per-system files), compare fails at once (no
// hand-written code for it) and the paper's figure drivers have nothing to draw.
fs::path cheap_derivations(const fs::path& dir) {
    fs::create_directories(dir);
    fs::copy_file(source_dir / "tests/specs/textbook/van_der_pol.yaml", dir / "parametric_duffing.yaml", fs::copy_options::overwrite_existing);
    return dir;
}

// The paper's parametric_duffing alone: its figures (gnuplot) in a few seconds.
fs::path duffing_derivations(const fs::path& dir) {
    fs::create_directories(dir);
    for (const char* f : {"parametric_duffing.yaml", "parametric_duffing.claims.yaml"})
        fs::copy_file(source_dir / "derivations" / f, dir / f, fs::copy_options::overwrite_existing);
    return dir;
}

// The build's test cache (the compiled code of the specs above, shared with the other tests).
fs::path test_cache() {
    const char* c = std::getenv("XDG_CACHE_HOME");
    return c != nullptr && *c != '\0' ? fs::path(c) : fs::temp_directory_path() / "secular_test_outputs_cache";
}

// ---- the library: io/output_file.h, io/process.h, io/folder_lock.h

TEST(OutputFile, CommitReplacesAtOnceAndLeavesNoTemporary) {
    const fs::path dir = scratch("commit");
    secular::io::write_file(dir / "a.txt", "old\n");
    {
        secular::io::OutputFile f(dir / "a.txt");
        f.append("new ");
        EXPECT_EQ(slurp(dir / "a.txt"), "old\n");  // untouched until the commit
        f.append("text\n");
        f.commit();
    }
    EXPECT_EQ(slurp(dir / "a.txt"), "new text\n");
    {
        secular::io::OutputFile f(dir / "a.txt");
        f.append("abandoned");
    }  // not committed: the old file stays, no temporary
    EXPECT_EQ(slurp(dir / "a.txt"), "new text\n");
    EXPECT_EQ(joined(listing(dir)), "a.txt");
    secular::io::write_file(dir / "sub/folder/b.txt", "b");  // missing folders are created
    EXPECT_EQ(slurp(dir / "sub/folder/b.txt"), "b");
}

TEST(OutputFile, WritesThroughASymbolicLinkAndKeepsIt) {
    const fs::path dir = scratch("link");
    secular::io::write_file(dir / "target.txt", "old");
    fs::create_symlink("target.txt", dir / "link.txt");
    secular::io::write_file(dir / "link.txt", "new");
    EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
    EXPECT_EQ(slurp(dir / "target.txt"), "new");
}

TEST(OutputFile, AFullDeviceIsAnErrorNamingTheFile) {
    const fs::path dir = scratch("full");
    fs::create_symlink("/dev/full", dir / "out.json");
    try {
        secular::io::write_file(dir / "out.json", "{}\n");
        FAIL() << "no error writing to /dev/full";
    } catch (const secular::io::WriteError& e) {
        EXPECT_TRUE(contains(e.what(), (dir / "out.json").string())) << e.what();
        EXPECT_TRUE(contains(e.what(), "No space left on device")) << e.what();
    }
    EXPECT_THROW(secular::io::write_file(dir, "x"), secular::io::WriteError);  // a folder
}

TEST(Process, CapturesTheOutputAndTheExitStatus) {
    const auto ok = secular::io::run_process({"sh", "-c", "echo out; echo err >&2; pwd"}, {.directory = "/"});
    EXPECT_TRUE(ok.succeeded()) << ok.describe();
    EXPECT_EQ(ok.output, "out\nerr\n/\n");
    const auto bad = secular::io::run_process({"sh", "-c", "exit 7"});
    EXPECT_EQ(bad.exit_code, 7);
    EXPECT_EQ(bad.describe(), "exit status 7");
    const auto killed = secular::io::run_process({"sh", "-c", "kill -9 $$"});
    EXPECT_EQ(killed.signal, SIGKILL);
    const auto missing = secular::io::run_process({"no-such-program-secular"});
    EXPECT_NE(missing.spawn_error, 0);
    EXPECT_FALSE(missing.succeeded());
}

TEST(Process, AnInterruptStopsTheChildAndItsGroup) {
    secular::io::clear_interrupt();
    const fs::path dir = scratch("group");
    std::thread signaller([] {
        std::this_thread::sleep_for(300ms);
        ::raise(SIGINT);  // the handler below only sets the flag
    });
    secular::io::install_interrupt_handlers();
    const auto start = std::chrono::steady_clock::now();
    // A child and a grandchild: both must be gone after the interruption.
    const std::string script = "sleep 30 & echo $! > " + (dir / "grandchild").string() + "; sleep 30";
    EXPECT_THROW(secular::io::run_process({"sh", "-c", script}), secular::io::Interrupted);
    signaller.join();
    EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
    const pid_t grandchild = std::stoi(slurp(dir / "grandchild"));
    std::this_thread::sleep_for(200ms);
    // Gone, or a zombie waiting for a reaper (in a container, pid 1 may not reap).
    const std::string stat = slurp("/proc/" + std::to_string(grandchild) + "/stat");
    const auto state = stat.find(") ");
    EXPECT_TRUE(stat.empty() || (state != std::string::npos && stat[state + 2] == 'Z')) << "the grandchild still runs: " << stat;
    secular::io::clear_interrupt();
    ::signal(SIGINT, SIG_DFL);
}

TEST(FolderLock, ASecondHolderIsRefusedAndTheLockGoesWithTheFirst) {
    const fs::path dir = scratch("lock");
    {
        const secular::io::FolderLock first(dir);
        // flock locks are per open file: a second open in this process conflicts like another process.
        try {
            const secular::io::FolderLock second(dir);
            FAIL() << "locked twice";
        } catch (const secular::io::FolderBusy& e) {
            EXPECT_TRUE(contains(e.what(), "pid " + std::to_string(::getpid()))) << e.what();
        }
    }
    EXPECT_FALSE(fs::exists(dir / secular::io::FolderLock::file_name));
    const secular::io::FolderLock again(dir);  // free again
}

// ---- the command line

// An output linked to /dev/full (every write fails with ENOSPC): exit 3 naming the file,
// never exit 0 with a file silently lost. (Before: `figures` exited 0; `paper` lost the
// error at close() and marked the stage ok.)
TEST(Outputs, WriteErrorsExit3NamingTheFile) {
    const fs::path dir = scratch("figures");
    fs::create_symlink("/dev/full", dir / "figures.json");
    const fs::path err = scratch("err") / "stderr.txt";
    const int figures = run_to_end({"figures", (source_dir / "tests/specs/textbook/van_der_pol.yaml").string(), "-o", dir.string(), "--no-render"},
                                   source_dir, fs::temp_directory_path(), test_cache(), err);
    EXPECT_EQ(figures, 3) << slurp(err);
    EXPECT_TRUE(contains(slurp(err), "cannot write " + (dir / "figures.json").string() + ": No space left on device")) << slurp(err);

    // secular paper: the per-system derivation linked to /dev/full.
    const fs::path out = scratch("paper");
    fs::create_symlink("/dev/full", out / "parametric_duffing.txt");
    const int paper = run_to_end({"paper", "-o", out.string(), "--derivations", cheap_derivations(scratch("derivations")).string()}, source_dir,
                                 fs::temp_directory_path(), test_cache(), err);
    EXPECT_EQ(paper, 3) << slurp(err);
    EXPECT_TRUE(contains(slurp(err), "cannot write " + (out / "parametric_duffing.txt").string() + ": No space left on device")) << slurp(err);
    const ReportState s = report_state(out);
    EXPECT_FALSE(s.md_claims_success) << head_of(out / "report.md");
    EXPECT_EQ(s.json_status, 3);
    EXPECT_TRUE(contains(slurp(out / "report.md"), "**Run complete with failures**")) << head_of(out / "report.md");
    EXPECT_TRUE(contains(slurp(out / "report.md"), "parametric_duffing derive")) << head_of(out / "report.md");
}

// An output folder that cannot be made (a regular file stands where its parent should be):
// every command that writes a folder says so, exit 3, and calls it no internal error.
TEST(Outputs, AnOutputFolderThatCannotBeMadeIsExit3NotAnInternalError) {
    const fs::path dir = scratch("blocked");
    std::ofstream(dir / "file") << "a file, not a folder\n";
    const std::string blocked = (dir / "file" / "out").string();
    const std::string spec = (source_dir / "derivations/parametric_duffing.yaml").string();
    const fs::path err = scratch("err") / "stderr.txt";
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"codegen", spec, "-o", blocked},
             {"figures", spec, "-o", blocked, "--no-render"},
             {"response", spec, "--parameter", "delta1", "--range", "0:1", "--points", "4", "-o", blocked, "--no-render"},
             {"floquet", spec, "--x", "delta1:0:1", "--y", "eps:0.01:0.1", "--grid", "4", "--steps", "16", "-o", blocked, "--no-render"},
             {"verify", spec, "--no-certify", "--report", blocked + "/claims.md"}}) {
        const int status = run_to_end(args, source_dir, fs::temp_directory_path(), test_cache(), err);
        const std::string message = slurp(err);
        EXPECT_EQ(status, 3) << args.front() << ": " << message;
        EXPECT_TRUE(contains(message, "cannot write")) << args.front() << ": " << message;
        EXPECT_FALSE(contains(message, "internal error")) << args.front() << ": " << message;
    }
}

// A full disk: a 64 KiB tmpfs, mostly filled. Exit 3, the file named, no report that claims
// success, no temporary left. Needs mount(2) (root); skipped otherwise.
TEST(Outputs, AFullDiskExits3AndLeavesNoReportClaimingSuccess) {
    const fs::path dir = scratch("tmpfs");
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    struct Unmount {
        fs::path dir;
        ~Unmount() { ::umount2(dir.c_str(), MNT_DETACH); }
    } unmount{dir};
    const fs::path err = scratch("err") / "stderr.txt";
    const fs::path derivations = cheap_derivations(scratch("derivations"));
    // Room for a few small files and not for the rest: where it runs out varies with the
    // sizes of the outputs, and each size must fail the same honest way.
    for (const std::size_t room : {std::size_t{0}, std::size_t{8} << 10, std::size_t{24} << 10}) {
        for (const auto& f : fs::directory_iterator(dir)) fs::remove_all(f.path());
        {
            std::ofstream filler(dir / "filler", std::ios::binary);
            const std::string block(4096, 'x');
            while (filler.write(block.data(), block.size())) {
            }
        }
        fs::resize_file(dir / "filler", fs::file_size(dir / "filler") > room ? fs::file_size(dir / "filler") - room : 0);
        const fs::path out = dir / "out";
        const int status =
            run_to_end({"paper", "-o", out.string(), "--derivations", derivations.string()}, source_dir, fs::temp_directory_path(), test_cache(), err);
        SCOPED_TRACE("room " + std::to_string(room) + ": " + slurp(err));
        EXPECT_EQ(status, 3);
        EXPECT_TRUE(contains(slurp(err), "cannot write " + out.string() + "/")) << slurp(err);
        EXPECT_TRUE(contains(slurp(err), "No space left on device")) << slurp(err);
        const ReportState s = report_state(out);
        EXPECT_FALSE(s.md_claims_success) << head_of(out / "report.md");
        EXPECT_FALSE(s.json_complete && s.json_status == 0) << head_of(out / "report.json");
        EXPECT_EQ(joined(temporaries(out)), "");
    }
}

// An earlier complete report, then a run that does not finish: the old report must not stand
// beside the new run's files looking complete. (Before: it did.)
TEST(Outputs, AnInterruptedRerunLeavesNoStaleReport) {
    const fs::path out = scratch("out");
    const fs::path tmp = scratch("tmp");
    const fs::path err = scratch("err") / "stderr.txt";
    const fs::path derivations = cheap_derivations(scratch("derivations"));
    const std::vector<std::string> args{"paper", "-o", out.string(), "--derivations", derivations.string()};
    run_to_end(args, source_dir, tmp, test_cache(), err);  // not 0: the paper's other specs are missing, compare has nothing to compare
    ASSERT_TRUE(report_state(out).json_complete) << slurp(err) << head_of(out / "report.json");
    for (const int sig : {SIGINT, SIGKILL}) {
        // The run is short: when it ends before the signal reaches it (a busy machine), again.
        std::optional<int> raw;
        for (int attempt = 0; attempt < 5; ++attempt) {
            ASSERT_TRUE(report_state(out).json_complete) << "the complete report is gone before the test";
            Child r(args, source_dir, tmp, test_cache(), err);
            ASSERT_TRUE(r.wait_for(": certify", 60s)) << r.err();
            r.signal_group(sig);
            raw = r.wait(30s);
            ASSERT_TRUE(raw.has_value()) << "no end after " << strsignal(sig);
            if (exit_code(*raw) == 128 + sig) break;
        }
        EXPECT_EQ(exit_code(*raw), 128 + sig) << slurp(err);
        const ReportState s = report_state(out);
        EXPECT_FALSE(s.md_claims_success) << strsignal(sig) << ":\n" << head_of(out / "report.md");
        EXPECT_FALSE(s.json_complete) << strsignal(sig) << ":\n" << head_of(out / "report.json");
        if (s.md_exists) {
            EXPECT_TRUE(contains(slurp(out / "report.md"), "**Run incomplete**")) << head_of(out / "report.md");
        }
        run_to_end(args, source_dir, tmp, test_cache(), err);  // a complete report again, for the next signal
    }
}

// Two runs into one folder: the second is refused at once with exit 2 and touches nothing.
TEST(Outputs, ASecondRunIntoTheSameFolderIsRefused) {
    const fs::path out = scratch("out");
    const fs::path tmp = scratch("tmp");
    const fs::path derivations = duffing_derivations(scratch("derivations"));
    const std::vector<std::string> args{"paper", "-o", out.string(), "--derivations", derivations.string()};
    Child first(args, source_dir, tmp, test_cache(), scratch("err1") / "stderr.txt");
    ASSERT_TRUE(first.wait_for(": derive", 60s)) << first.err();
    const fs::path err = scratch("err2") / "stderr.txt";
    const auto start = std::chrono::steady_clock::now();
    const int second = run_to_end(args, source_dir, tmp, test_cache(), err, 60s);
    const bool first_still_running = first.running();
    EXPECT_EQ(second, 2) << slurp(err);
    EXPECT_TRUE(contains(slurp(err), "another run is writing into this folder")) << slurp(err);
    EXPECT_LT(std::chrono::steady_clock::now() - start, secular::test::scaled(10s));
    EXPECT_TRUE(first_still_running) << "the first run ended before the second was refused: the test proves nothing";
    first.signal_group(SIGTERM);
    const auto raw = first.wait(30s);
    ASSERT_TRUE(raw.has_value());
    EXPECT_EQ(exit_code(*raw), 143) << first.err();
}

// Ctrl-C while gnuplot draws: the run stops (before: the remaining scripts were drawn and a
// complete-looking report written, exit 3). Then SIGINT, SIGTERM and SIGKILL at random times:
// exit 130 / 143 / killed, never a report that claims a complete run, and after SIGINT and
// SIGTERM no temporary file in the output folder, in TMPDIR or in the working folder.
// scripts/interrupt-check does the same 20 times over the whole paper.
TEST(Outputs, InterruptionsLeaveNoCompleteReportNorTemporaries) {
    const fs::path out = scratch("out");
    const fs::path tmp = scratch("tmp");
    const fs::path cwd = scratch("cwd");
    const fs::path derivations = duffing_derivations(scratch("derivations"));
    const fs::path err = scratch("err") / "stderr.txt";
    const std::vector<std::string> args{"paper", "-o", out.string(), "--derivations", derivations.string()};
    // How a run that is not interrupted ends (not 0: the paper's other specs are missing).
    const int uninterrupted = run_to_end(args, cwd, tmp, test_cache(), err);
    ASSERT_TRUE(report_state(out).json_complete) << slurp(err);
    std::mt19937 random(std::random_device{}());
    struct Try {
        int sig;
        std::string mark;  // signalled when stderr shows it, else after a random delay
    };
    std::vector<Try> tries{{SIGINT, "figures: gnuplot"}, {SIGTERM, "figures: gnuplot"}, {SIGKILL, "figures: gnuplot"}};
    // A SIGKILL of the run's group misses its gnuplot (a process group of its own, so that the
    // run can stop it with its children), which draws on, orphaned, into its temporaries. It was
    // drawing into NAME.png itself: the next try, ended early, saw that image empty while it was
    // drawn (this test failed so under load). This process is made the orphans' parent
    // (subreaper) to wait for them below.
    ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    for (const int sig : {SIGINT, SIGTERM, SIGKILL}) {
        for (int k = 0; k < 2; ++k) tries.push_back({sig, ""});
    }
    for (const auto& t : tries) {
        const std::string report_before = slurp(out / "report.md") + slurp(out / "report.json");
        Child r(args, cwd, tmp, test_cache(), err);
        ASSERT_TRUE(r.started());
        std::string when;
        if (!t.mark.empty()) {
            ASSERT_TRUE(r.wait_for(t.mark, 60s)) << r.err();
            std::this_thread::sleep_for(100ms);
            when = "at '" + t.mark + "'";
        } else {
            const int ms = std::uniform_int_distribution<int>(0, 2500)(random);
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
            when = "after " + std::to_string(ms) + " ms";
        }
        const bool was_running = r.running();
        r.signal_group(t.sig);
        const auto signalled = std::chrono::steady_clock::now();
        const auto raw = r.wait(30s);
        const std::string err_text = r.err();
        SCOPED_TRACE(std::string(strsignal(t.sig)) + " " + when + ":\n..." + err_text.substr(err_text.size() > 1500 ? err_text.size() - 1500 : 0));
        ASSERT_TRUE(raw.has_value()) << "no end within 30 s of the signal";
        if (t.sig != SIGKILL) {
            EXPECT_LT(std::chrono::steady_clock::now() - signalled, secular::test::scaled(10s));
        }
        const int code = exit_code(*raw);
        const ReportState s = report_state(out);
        // Interrupted, or (the signal came as it ended) ended as usual with its full report.
        if (code != uninterrupted || !t.mark.empty() || was_running) {
            EXPECT_TRUE(code == 128 + t.sig || (code == uninterrupted && s.json_complete)) << "exit " << code;
        }
        // Killed in its first milliseconds (before it wrote anything, or even installed its
        // handler): the earlier run's report is left as it was, and nothing beside it is new.
        const bool untouched = WIFSIGNALED(*raw) && slurp(out / "report.md") + slurp(out / "report.json") == report_before;
        if (code == 128 + t.sig && !untouched) {
            EXPECT_FALSE(s.md_claims_success) << head_of(out / "report.md");
            EXPECT_FALSE(s.json_complete) << head_of(out / "report.json");
        }
        if (!t.mark.empty()) {
            EXPECT_EQ(code, 128 + t.sig);
        }
        if (t.sig != SIGKILL) {
            EXPECT_EQ(joined(temporaries(out)), "");
            EXPECT_EQ(joined(listing(tmp)), "");
            EXPECT_EQ(joined(listing(cwd)), "");
        }
        // No image is left empty or cut short, not even by the killed run's orphaned gnuplot
        // (it draws into temporaries, which are renamed only by a run that saw it succeed).
        for (const auto& f : listing(out / "figures")) {
            if ((f.ends_with(".png") || f.ends_with(".svg")) && !contains(f, ".secular-tmp.")) {
                EXPECT_GT(fs::file_size(out / "figures" / f), 0u) << f;
            }
        }
        if (t.sig == SIGKILL) {
            // The orphans' end, and their temporaries swept as the next run does first: the
            // next try's checks are about what that try leaves.
            const auto end = std::chrono::steady_clock::now() + secular::test::scaled(60s);
            while (std::chrono::steady_clock::now() < end && ::waitpid(-1, nullptr, WNOHANG) >= 0) std::this_thread::sleep_for(20ms);
            secular::io::remove_stale_temporaries(out);
        }
    }
    ::prctl(PR_SET_CHILD_SUBREAPER, 0);
}

// SIGTERM while the C++ compiler builds a spec's generated code: the compiler is stopped, its
// work folder in the cache and its files in TMPDIR are removed, exit 143. (Before: the run
// died of the signal itself and left the work folder.)
TEST(Outputs, AnInterruptedCompilationLeavesNothingBehind) {
    const fs::path cache = scratch("cache");  // empty: the spec must be compiled
    const fs::path tmp = scratch("tmp");
    const fs::path cwd = scratch("cwd");
    const fs::path err = scratch("err") / "stderr.txt";
    for (const int sig : {SIGTERM, SIGINT}) {
        Child r({"certify", (source_dir / "tests/specs/textbook/rayleigh.yaml").string()}, cwd, tmp, cache, err);
        // The compiler runs once its work folder exists.
        bool compiling = false;
        for (int i = 0; i < 3000 && !compiling && r.running(); ++i) {
            for (const auto& f : listing(cache)) compiling = compiling || contains(f, ".tmp-");
            std::this_thread::sleep_for(10ms);
        }
        ASSERT_TRUE(compiling) << r.err();
        std::this_thread::sleep_for(300ms);
        r.signal_group(sig);
        const auto raw = r.wait(30s);
        ASSERT_TRUE(raw.has_value());
        EXPECT_EQ(exit_code(*raw), 128 + sig) << r.err();
        EXPECT_EQ(joined(temporaries(cache)), "");
        EXPECT_EQ(joined(listing(tmp)), "");
        EXPECT_EQ(joined(listing(cwd)), "");
    }
}

}  // namespace
