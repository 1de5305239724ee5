// One command style (issue 25): every command spells its output options alike, `--format`
// for what stdout shows, `--json FILE` for the JSON in a file whatever --format, `-o DIR` where
// it writes files (cli/options.h, add_output_options). Each JSON file is what --format json
// prints, and asking for it leaves stdout as it was.
#include "shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using secular::test::CliRun;

// A fresh scratch folder per test, so that tests may run in parallel.
fs::path scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / ("secular_test_command_style_" + std::string(info->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

CliRun secular(const std::string& args, const fs::path& dir) {
    return secular::test::run_cli(SECULAR_EXE, args, SECULAR_SOURCE_DIR, dir / "stderr.txt", 120);
}

// The JSON without what differs between two runs of the same command: times ("seconds",
// "wall_s", "ns_generated", ...).
nlohmann::json without_times(nlohmann::json j) {
    if (j.is_object()) {
        nlohmann::json out = nlohmann::json::object();
        for (auto& [key, value] : j.items()) {
            const bool time = key == "seconds" || (key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0) || key.rfind("ns_", 0) == 0;
            if (!time) out[key] = without_times(value);
        }
        return out;
    }
    if (j.is_array()) {
        for (auto& value : j) value = without_times(value);
    }
    return j;
}

bool has_option(const std::string& help, const std::string& option) {
    return help.find("  " + option + " ") != std::string::npos || help.find("  " + option + ",") != std::string::npos ||
           help.find("," + option + " ") != std::string::npos;
}

TEST(CommandStyle, EveryCommandTakesTheOutputOptionsOfItsResult) {
    const fs::path dir = scratch();
    struct Expected {
        std::string command;
        std::vector<std::string> options;
    };
    const std::vector<Expected> table{
        {"derive", {"--format", "--json"}},
        {"analyze", {"--format", "--json"}},
        {"codegen", {"-o", "--output"}},
        {"compare", {"--format", "--json"}},
        {"certify", {"--format", "--json"}},
        {"verify", {"--format", "--json"}},
        {"simulate", {"--format", "--json"}},
        {"figures", {"--format", "--json", "-o", "--output"}},
        {"floquet", {"--format", "--json", "-o", "--output"}},
        {"response", {"--format", "--json", "-o", "--output"}},
        {"atlas", {"--format", "--json", "-o", "--output"}},
        {"basins", {"--format", "--json", "-o", "--output"}},
        {"paper", {"-o", "--output"}},
    };
    for (const auto& [command, options] : table) {
        const CliRun r = secular(command + " --help", dir);
        ASSERT_EQ(r.status, 0) << command << ": " << r.err;
        for (const auto& option : options) EXPECT_TRUE(has_option(r.out, option)) << command << " has no " << option << ":\n" << r.out;
    }
}

// `CMD ARGS --json F` writes what `CMD ARGS --format json` prints, and prints what `CMD ARGS` prints.
void expect_json_file_is_format_json(const std::string& command, const fs::path& dir) {
    const fs::path file = dir / "out.json";
    const CliRun json = secular(command + " --format json", dir);
    ASSERT_EQ(json.status, 0) << command << ": " << json.err;
    const CliRun text = secular(command, dir);
    ASSERT_EQ(text.status, 0) << command << ": " << text.err;
    const CliRun both = secular(command + " --json " + secular::test::quoted(file.string()), dir);
    ASSERT_EQ(both.status, 0) << command << ": " << both.err;
    ASSERT_TRUE(fs::exists(file)) << command << ": no " << file;
    const std::string written = secular::test::slurp(file);
    EXPECT_EQ(without_times(nlohmann::json::parse(written)), without_times(nlohmann::json::parse(json.out))) << command;
    EXPECT_EQ(written.back(), '\n') << command;
    if (command.rfind("derive", 0) == 0 || command.rfind("analyze", 0) == 0) {
        EXPECT_EQ(both.out, text.out) << command;  // no time in their text
    } else {
        EXPECT_EQ(both.out.empty(), text.out.empty()) << command;
    }
    fs::remove(file);
}

TEST(CommandStyle, TheJsonFileIsWhatFormatJsonPrints) {
    const fs::path dir = scratch();
    const std::string spec = "derivations/parametric_duffing.yaml";
    expect_json_file_is_format_json("derive " + spec, dir);
    expect_json_file_is_format_json("analyze " + spec, dir);
    expect_json_file_is_format_json("compare " + spec, dir);
    expect_json_file_is_format_json("certify " + spec + " --eps 0.08,0.04", dir);
    expect_json_file_is_format_json("floquet " + spec + " --x delta1:-1:1 --y eps:0:0.3 --grid 4 --no-render -o " +
                                        secular::test::quoted((dir / "floquet").string()),
                                    dir);
    expect_json_file_is_format_json("response " + spec + " --parameter delta1 --range -1:1 --points 5", dir);
    expect_json_file_is_format_json("atlas " + spec + " --x delta1:-0.4:0.4:2 --y eps:0.02:0.04:2", dir);
    expect_json_file_is_format_json("basins " + spec + " --set delta1=0.3 --x u:-0.1:0.1:2 --y \"diff(u,t):-0.1:0.1:2\"", dir);
    expect_json_file_is_format_json("verify " + spec + " --no-certify", dir);
    expect_json_file_is_format_json("simulate " + spec + " --t-end 20", dir);
    expect_json_file_is_format_json("figures tests/specs/textbook/forced_duffing.yaml --no-render -o " + secular::test::quoted((dir / "figures").string()),
                                    dir);
}

// figures --format json prints the index the folder gets (figures.json), byte for byte.
TEST(CommandStyle, FiguresPrintsTheIndexOfItsFolder) {
    const fs::path dir = scratch();
    const CliRun r = secular("figures tests/specs/textbook/forced_duffing.yaml --no-render --format json -o " + secular::test::quoted((dir / "f").string()), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, secular::test::slurp(dir / "f" / "figures.json"));
    EXPECT_TRUE(nlohmann::json::parse(r.out).at("complete").get<bool>());
}

// simulate --format csv --json F: the trajectory on stdout as without --json, the JSON in F
// (what --format json prints).
TEST(CommandStyle, SimulateWritesItsJsonBesideTheCsv) {
    const fs::path dir = scratch();
    const std::string run = "simulate derivations/parametric_duffing.yaml --t-end 20 --samples 50";
    const CliRun csv = secular(run + " --format csv", dir);
    ASSERT_EQ(csv.status, 0) << csv.err;
    const CliRun both = secular(run + " --format csv --json " + secular::test::quoted((dir / "s.json").string()), dir);
    ASSERT_EQ(both.status, 0) << both.err;
    EXPECT_EQ(both.out, csv.out);
    const CliRun json = secular(run + " --format json", dir);
    ASSERT_EQ(json.status, 0) << json.err;
    const nlohmann::json written = nlohmann::json::parse(secular::test::slurp(dir / "s.json"));
    EXPECT_EQ(without_times(written), without_times(nlohmann::json::parse(json.out)));
    EXPECT_TRUE(written.contains("final")) << written.dump();
}

// certify's JSON on stdout is the one --json writes (the old spelling, kept).
TEST(CommandStyle, CertifyPrintsItsJsonWithFormatJson) {
    const fs::path dir = scratch();
    const CliRun r = secular("certify derivations/parametric_duffing.yaml --eps 0.08,0.04 --format json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key : {"runs", "expected_order", "fitted_order", "verdict"}) EXPECT_TRUE(j.contains(key)) << key;
    const CliRun bad = secular("certify derivations/parametric_duffing.yaml --format csv", dir);
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("--format"), std::string::npos) << bad.err;
}

}  // namespace
