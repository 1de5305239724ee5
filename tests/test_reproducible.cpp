// The printed output is the same on every run and every build (symbolic/algebra/canonical_order.h):
// - every derivation of derivations/ and tests/specs/{textbook,engine}/, as text, LaTeX and
//   JSON, equals its golden file in tests/golden/derive/ byte for byte;
// - runs with address randomisation on print the same bytes;
// - `secular_layout_probe`, the same program with code and data linked in ahead of it (every
//   address moved), prints what `secular` prints, in every format, with randomisation off so
//   that only the layout differs.
// SECULAR_UPDATE_GOLDEN=1 writes the golden files anew instead of comparing (then review the
// diff: tests/golden/derive/README.md).
#include "child_process.h"
#include "shell.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using secular::test::Randomisation;

namespace fs = std::filesystem;

const fs::path source_dir = SECULAR_SOURCE_DIR;

using Output = secular::test::ShellRun;

// `exe args` from the source tree, stdout only (stderr has timings).
Output run(const std::string& exe, const std::string& args) {
    const std::string command = "cd '" + source_dir.string() + "' && '" + exe + "' " + args + " 2>/dev/null";
    return secular::test::run_shell(command);
}

struct Spec {
    std::string group;  // derivations, textbook, engine
    fs::path path;      // relative to the source tree
};

std::vector<Spec> specs() {
    std::vector<Spec> out;
    const std::vector<std::pair<std::string, fs::path>> folders = {
        {"derivations", "derivations"}, {"textbook", "tests/specs/textbook"}, {"engine", "tests/specs/engine"}};
    for (const auto& [group, folder] : folders) {
        std::vector<fs::path> found;
        for (const auto& entry : fs::directory_iterator(source_dir / folder)) {
            const std::string name = entry.path().filename().string();
            if (entry.path().extension() != ".yaml" || name.ends_with(".claims.yaml") || name.ends_with(".labels.yaml")) {
                continue;
            }
            found.push_back(folder / name);
        }
        std::sort(found.begin(), found.end());
        for (auto& p : found) out.push_back({group, std::move(p)});
    }
    return out;
}

// The JSON without its timings ("seconds" of each order), which differ on every run.
std::string without_timings(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    if (j.contains("orders")) {
        for (auto& order : j["orders"]) order.erase("seconds");
    }
    return j.dump(2) + "\n";
}

struct Format {
    const char* option;     // after `derive SPEC`
    const char* extension;  // of the golden file
    bool json;
};
constexpr std::array<Format, 3> golden_formats{{{"", "txt", false}, {"--format latex", "tex", false}, {"--format json", "json", true}}};

using secular::test::slurp;

TEST(Reproducible, EveryDerivationPrintsItsGoldenFile) {
    const bool update = std::getenv("SECULAR_UPDATE_GOLDEN") != nullptr;
    const Randomisation on(true);
    for (const auto& spec : specs()) {
        for (const auto& format : golden_formats) {
            const Output r = run(SECULAR_EXE, "derive " + spec.path.string() + " " + format.option);
            ASSERT_EQ(r.status, 0) << spec.path << " " << format.option;
            const std::string got = format.json ? without_timings(r.out) : r.out;
            const fs::path golden = source_dir / "tests/golden/derive" / spec.group /
                                    (spec.path.stem().string() + "." + format.extension);
            if (update) {
                fs::create_directories(golden.parent_path());
                std::ofstream(golden, std::ios::binary) << got;
                continue;
            }
            ASSERT_TRUE(fs::exists(golden)) << golden << " missing: SECULAR_UPDATE_GOLDEN=1 writes it";
            EXPECT_EQ(got, slurp(golden)) << spec.path << " " << format.option << " differs from " << golden;
        }
    }
}

TEST(Reproducible, RunsWithAddressRandomisationPrintTheSameBytes) {
    const Randomisation on(true);
    for (const char* args : {"derive derivations/dimer_sliding.yaml", "derive derivations/dimer_well.yaml --format latex",
                             "analyze derivations/parametric_duffing.yaml", "analyze tests/specs/textbook/forced_duffing.yaml",
                             "derive derivations/dimer_sliding_phase.yaml --format mathematica"}) {
        const Output first = run(SECULAR_EXE, args);
        ASSERT_EQ(first.status, 0) << args;
        for (int again = 0; again < 4; ++again) EXPECT_EQ(run(SECULAR_EXE, args).out, first.out) << args << ", run " << again;
    }
}

// One test per spec, so that ctest runs them in parallel.
class AnotherLayout : public ::testing::TestWithParam<Spec> {};

TEST_P(AnotherLayout, PrintsTheSameBytes) {
    const Spec& spec = GetParam();
    const Randomisation off(false);  // the same addresses on every run: only the layout differs
    const std::vector<std::string> formats = {"",  "--format latex", "--format json", "--format sympy", "--format mathematica",
                                              "--format maple"};
    for (const std::string& command : {std::string("derive"), std::string("analyze")}) {
        for (const auto& format : formats) {
            if (command == "analyze" && format == "--format json") continue;  // timings; the text is enough
            const std::string args = command + " " + spec.path.string() + " " + format;
            const Output a = run(SECULAR_EXE, args);
            const Output b = run(SECULAR_PROBE_EXE, args);
            EXPECT_EQ(a.status, b.status) << args;
            const bool json = format == "--format json" && a.status == 0;
            EXPECT_EQ(json ? without_timings(b.out) : b.out, json ? without_timings(a.out) : a.out) << args;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Specs, AnotherLayout, ::testing::ValuesIn(specs()), [](const ::testing::TestParamInfo<Spec>& param) {
    std::string name = param.param.group + "_" + param.param.path.stem().string();
    for (char& c : name) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
    }
    return name;
});

std::vector<fs::path> claims_files() {
    std::vector<fs::path> out;
    for (const fs::path folder : {"derivations", "tests/specs/claims"}) {
        for (const auto& entry : fs::directory_iterator(source_dir / folder)) {
            if (entry.path().filename().string().ends_with(".claims.yaml")) out.push_back(folder / entry.path().filename());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

class AnotherLayoutVerifies : public ::testing::TestWithParam<fs::path> {};

TEST_P(AnotherLayoutVerifies, TheSameReport) {
    // The verdicts' details print expressions and sample points (a map keyed by symbols).
    const Randomisation off(false);
    const std::string args = "verify " + GetParam().string();
    const Output a = run(SECULAR_EXE, args);
    const Output b = run(SECULAR_PROBE_EXE, args);
    EXPECT_EQ(a.status, b.status) << args;
    EXPECT_EQ(b.out, a.out) << args;
}

INSTANTIATE_TEST_SUITE_P(Claims, AnotherLayoutVerifies, ::testing::ValuesIn(claims_files()),
                         [](const ::testing::TestParamInfo<fs::path>& param) {
                             std::string name = param.param.parent_path().filename().string() + "_" + param.param.stem().stem().string();
                             for (char& c : name) {
                                 if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
                             }
                             return name;
                         });

TEST(Reproducible, AnotherLayoutGeneratesTheSameCode) {
    // The generated C++ is compiled and cached by its text: the same text on every build.
    const Randomisation off(false);
    for (const char* spec : {"derivations/dimer_sliding.yaml", "derivations/dimer_well.yaml", "derivations/dimer_sliding_phase.yaml",
                             "tests/specs/textbook/forced_duffing.yaml"}) {
        // Per process: other checkouts may run this suite at the same time.
        const fs::path base = fs::temp_directory_path() / ("secular_test_reproducible_codegen_" + std::to_string(getpid()));
        fs::remove_all(base);
        const std::string name = fs::path(spec).stem().string();
        ASSERT_EQ(run(SECULAR_EXE, "codegen " + std::string(spec) + " -o '" + (base / "a").string() + "'").status, 0) << spec;
        ASSERT_EQ(run(SECULAR_PROBE_EXE, "codegen " + std::string(spec) + " -o '" + (base / "b").string() + "'").status, 0) << spec;
        for (const char* extension : {".h", ".cpp"}) {
            const std::string file = "generated_" + name + extension;
            EXPECT_EQ(slurp(base / "b" / file), slurp(base / "a" / file)) << file;
        }
        fs::remove_all(base);
    }
}

}  // namespace
