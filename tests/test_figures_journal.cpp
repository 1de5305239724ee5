// Figures for a journal (issue 23, part 4): the response figure of the forced Duffing
// oscillator with hysteresis (Nayfeh & Mook 1979, sec. 4.1.4) draws its backbone
// sigma = 3/8 alpha a^2 up to the peak a = k/(2 mu), its folds and the jumps of the sweeps, a
// key that lists exactly the curves drawn, TeX labels from the spec's `tex:`, ranges that
// hold every point with a margin, an optional axis in the forcing frequency 1 + eps*sigma;
// each requested image exists; every data table is also a CSV that a CSV reader takes. The
// slow portrait of van der Pol follows its start over the whole certify horizon. A hostile
// `tex:` name cannot run a gnuplot command.
#include "plot/gnuplot.h"
#include "shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using secular::test::quoted;
using secular::test::run_cli;
using secular::test::run_shell;
using secular::test::slurp;

const fs::path source = SECULAR_SOURCE_DIR;
const std::string hysteresis = (source / "tests/specs/textbook/forced_duffing_hysteresis.yaml").string();
constexpr double mu = 0.1, k = 0.3, alpha = 1, eps = 0.05, lo = -0.5, hi = 1.5;

// One folder per process: CTest runs each test of a suite as a process of its own, two at a
// time, and a suite's shared run (SetUpTestSuite) is made again in each.
fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("secular_test_figures_journal_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

bool have(const std::string& program) { return run_shell("command -v " + program + " >/dev/null 2>&1").status == 0; }

// RFC 4180 records (quoted fields with doubled quotes; CRLF or LF line ends).
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted_field = false, in_quotes = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_quotes) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                in_quotes = false;
            } else {
                field += c;
            }
        } else if (c == '"' && field.empty() && !quoted_field) {
            in_quotes = quoted_field = true;
        } else if (c == ',') {
            row.push_back(field);
            field.clear();
            quoted_field = false;
        } else if (c == '\r') {
        } else if (c == '\n') {
            row.push_back(field);
            rows.push_back(row);
            row.clear();
            field.clear();
            quoted_field = false;
        } else {
            field += c;
        }
    }
    if (!field.empty() || !row.empty()) {
        row.push_back(field);
        rows.push_back(row);
    }
    return rows;
}

bool is_number(const std::string& s) {
    if (s == "NaN" || s == "Inf" || s == "-Inf") return true;
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
}

// The first plot command of a script (the PNG's; each format repeats it): its entries, each
// the data file and the key's title ("" for notitle).
struct PlotEntry {
    std::string file, title;
};
std::vector<PlotEntry> plot_entries(const std::string& script) {
    // One entry a line: "plot A, \" then "     B, \" ... up to a line without the backslash.
    std::vector<PlotEntry> out;
    std::istringstream in(script.substr(script.find("\nplot ") + 1));
    for (std::string line; std::getline(in, line);) {
        const std::size_t open = line.find('"');
        const std::size_t close = line.find('"', open + 1);
        PlotEntry e{line.substr(open + 1, close - open - 1), ""};
        if (const std::size_t t = line.find("title \""); t != std::string::npos) {
            std::size_t q = t + 7;
            while (q < line.size() && (line[q] != '"' || line[q - 1] == '\\')) ++q;
            e.title = line.substr(t + 7, q - t - 7);
        } else if (const std::size_t t1 = line.find("title '"); t1 != std::string::npos) {
            e.title = line.substr(t1 + 7, line.find('\'', t1 + 7) - t1 - 7);
        }
        out.push_back(e);
        if (line.empty() || line.back() != '\\') break;
    }
    return out;
}

// Rows of numbers in a .dat file (not comments, not blank).
std::size_t data_rows(const fs::path& file) {
    std::istringstream in(slurp(file));
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line[0] != '#') ++n;
    }
    return n;
}

// Two numbers of "set NAME [a:b]".
std::pair<double, double> range_of(const std::string& script, const std::string& name) {
    const std::string key = "set " + name + " [";
    const std::size_t at = script.find(key);
    if (at == std::string::npos) return {NAN, NAN};
    const std::size_t colon = script.find(':', at + key.size());
    const std::size_t close = script.find(']', colon);
    char* end = nullptr;
    const std::string a = script.substr(at + key.size(), colon - at - key.size()), b = script.substr(colon + 1, close - colon - 1);
    const double x = std::strtod(a.c_str(), &end);
    if (end != a.c_str() + a.size()) return {NAN, NAN};
    const double y = std::strtod(b.c_str(), &end);
    if (end != b.c_str() + b.size()) return {x, NAN};
    return {x, y};
}

// One run of `secular response --full` with every option of a journal's figure, shared.
class JournalResponse : public ::testing::Test {
protected:
    static fs::path dir;
    static int status;
    static std::string stem;
    static void SetUpTestSuite() {
        dir = fresh_dir("response");
        // The spec with a TeX name for the detuning.
        std::string spec = slurp(hysteresis);
        spec += "tex: {sigma: '\\widetilde{\\sigma}_1'}\n";
        std::ofstream(dir / "duffing.yaml") << spec;
        const auto r = run_cli(SECULAR_EXE,
                               "response duffing.yaml --parameter sigma --range -0.5:1.5 --eps 0.05 --full --physical-axis --size single "
                               "--images png,svg,pdf -o out --format json",
                               dir, dir / "err.txt", 300);
        status = r.status;
        stem = "response_forced_duffing_hysteresis";
    }
    static std::string script() { return slurp(dir / "out" / (stem + ".gp")); }
    static nlohmann::json json() { return nlohmann::json::parse(slurp(dir / "out" / (stem + ".json"))); }
};
fs::path JournalResponse::dir;
int JournalResponse::status = -1;
std::string JournalResponse::stem;

TEST_F(JournalResponse, EveryRequestedImageExistsAndIsNotEmpty) {
    ASSERT_EQ(status, 0) << slurp(dir / "err.txt");
    for (const char* ext : {".png", ".svg", ".pdf"}) {
        const fs::path f = dir / "out" / (stem + ext);
        ASSERT_TRUE(fs::exists(f)) << f;
        EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
    EXPECT_EQ(slurp(dir / "out" / (stem + ".pdf")).rfind("%PDF", 0), 0u);
    // The single column: 8.6 cm at 300 dpi, and the PDF at 8.6 cm.
    EXPECT_NE(script().find("size 1016,"), std::string::npos);
    EXPECT_NE(script().find("size 8.6cm,"), std::string::npos);
    const nlohmann::json j = json();
    const auto& files = j["files"];
    for (const char* ext : {".png", ".svg", ".pdf", ".csv"}) EXPECT_NE(std::find(files.begin(), files.end(), stem + ext), files.end()) << ext;
}

TEST_F(JournalResponse, KeyListsExactlyTheCurvesDrawn) {
    ASSERT_EQ(status, 0) << slurp(dir / "err.txt");
    std::set<std::string> titles;
    for (const auto& e : plot_entries(script())) {
        const std::size_t rows = data_rows(dir / "out" / e.file);
        EXPECT_GT(rows, 0u) << e.file << " is plotted with no data";
        if (!e.title.empty()) {
            EXPECT_TRUE(titles.insert(e.title).second) << "twice in the key: " << e.title;
        }
    }
    // Hysteresis: both stabilities, the backbone, two folds, both sweeps and both jumps; no
    // neutral branch, so no key for one.
    const std::set<std::string> expected{"stable (slow flow)",       "unstable (slow flow)",       "backbone",       "fold",
                                         "full equations, sweep up", "full equations, sweep down", "jump, sweep up", "jump, sweep down"};
    EXPECT_EQ(titles, expected);
    EXPECT_EQ(data_rows(dir / "out/data" / (stem + "_neutral.dat")), 0u);
    // The key outside the data.
    EXPECT_NE(script().find("set key outside below"), std::string::npos);
    EXPECT_EQ(script().find("opaque box"), std::string::npos);
}

TEST_F(JournalResponse, BackboneFoldsAndJumpsAreDrawnWhereTheTheorySaysTheyAre) {
    ASSERT_EQ(status, 0) << slurp(dir / "err.txt");
    // Backbone sigma = 3/8 alpha a^2, up to the peak a = k / (2 mu) = 1.5.
    const auto bb = parse_csv(slurp(dir / "out/data" / (stem + "_backbone.csv")));
    ASSERT_GT(bb.size(), 10u);
    double top = 0;
    for (std::size_t i = 1; i < bb.size(); ++i) {
        const double s = std::stod(bb[i][0]), a = std::stod(bb[i][1]);
        EXPECT_NEAR(s, 3 * alpha * a * a / 8, 1e-9) << "row " << i;
        top = std::max(top, a);
    }
    EXPECT_NEAR(top, k / (2 * mu), 1e-6);
    // The sweep up falls off the upper branch (a jump down), the sweep down jumps up.
    const auto up = parse_csv(slurp(dir / "out/data" / (stem + "_jump_up.csv")));
    const auto down = parse_csv(slurp(dir / "out/data" / (stem + "_jump_down.csv")));
    ASSERT_EQ(up.size(), 2u);
    ASSERT_EQ(down.size(), 2u);
    EXPECT_EQ(up[0], (std::vector<std::string>{"sigma", "amplitude", "d_sigma", "d_amplitude"}));
    EXPECT_LT(std::stod(up[1][3]), -1.0);
    EXPECT_GT(std::stod(down[1][3]), 0.4);
    // Each near its fold (0.8467 and 0.3641).
    EXPECT_NEAR(std::stod(up[1][0]), 0.8467, 0.15);
    EXPECT_NEAR(std::stod(down[1][0]), 0.3641, 0.1);
}

TEST_F(JournalResponse, RangesHoldThePeakAndTheEndsWithAMargin) {
    ASSERT_EQ(status, 0) << slurp(dir / "err.txt");
    double top = 0;
    const nlohmann::json j = json();
    for (const auto& b : j["branches"]) {
        for (const auto& p : b["points"]) top = std::max(top, p["amplitude"].get<double>());
    }
    EXPECT_NEAR(top, k / (2 * mu), 0.01);
    const auto [y0, y1] = range_of(script(), "yrange");
    EXPECT_EQ(y0, 0);
    EXPECT_GT(y1, 1.05 * top) << "the peak touches the frame";
    const auto [x0, x1] = range_of(script(), "xrange");
    EXPECT_LT(x0, lo);
    EXPECT_GT(x1, hi);
    // The physical axis: the forcing frequency 1 + eps sigma over the same range.
    const auto [w0, w1] = range_of(script(), "x2range");
    EXPECT_NEAR(w0, 1 + eps * x0, 1e-9);
    EXPECT_NEAR(w1, 1 + eps * x1, 1e-9);
}

TEST_F(JournalResponse, AxisLabelsComeFromTheSpecsTexNames) {
    ASSERT_EQ(status, 0) << slurp(dir / "err.txt");
    // \widetilde{\sigma}_1: sigma, a combining tilde, subscript 1, as enhanced text.
    EXPECT_NE(script().find("set xlabel \"\u03c3\u0303_{1}\"\n"), std::string::npos) << script().substr(0, 1500);
    EXPECT_NE(script().find("forcing frequency 1 + 0.05\u03c3\u0303_{1}"), std::string::npos);
    EXPECT_EQ(script().find("set xlabel \"sigma\""), std::string::npos);
}

TEST_F(JournalResponse, EveryCsvParsesWithItsHeader) {
    ASSERT_EQ(status, 0) << slurp(dir / "err.txt");
    const auto all = parse_csv(slurp(dir / "out" / (stem + ".csv")));
    ASSERT_GT(all.size(), 10u);
    EXPECT_EQ(all[0], (std::vector<std::string>{"sigma", "amplitude", "stable", "branch"}));
    std::set<std::string> stabilities;
    int csvs = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir / "out")) {
        if (entry.path().extension() != ".csv") continue;
        ++csvs;
        const auto rows = parse_csv(slurp(entry.path()));
        ASSERT_FALSE(rows.empty()) << entry.path();
        std::set<std::string> names;
        for (const auto& name : rows[0]) {
            EXPECT_FALSE(name.empty()) << entry.path();
            EXPECT_FALSE(is_number(name)) << entry.path() << ": a header of numbers";
            EXPECT_TRUE(names.insert(name).second) << entry.path() << ": column " << name << " twice";
        }
        for (std::size_t i = 1; i < rows.size(); ++i) {
            ASSERT_EQ(rows[i].size(), rows[0].size()) << entry.path() << " row " << i;
            for (const auto& f : rows[i]) EXPECT_TRUE(is_number(f)) << entry.path() << " row " << i << ": " << f;
        }
        // Every .csv has its .dat, with the same rows of data.
        if (entry.path().parent_path().filename() == "data") {
            fs::path dat = entry.path();
            dat.replace_extension(".dat");
            EXPECT_EQ(data_rows(dat), rows.size() - 1) << dat;
        }
    }
    EXPECT_GE(csvs, 10);
    for (std::size_t i = 1; i < all.size(); ++i) stabilities.insert(all[i][2]);
    EXPECT_EQ(stabilities, (std::set<std::string>{"0", "1"}));
    // And Python's csv module reads each with its header (DictReader: one name per column).
    if (!have("python3")) GTEST_SKIP() << "no python3";
    const std::string py =
        "import csv,glob,math,sys\n"
        "n=0\n"
        "for f in glob.glob(sys.argv[1]+'/**/*.csv',recursive=True):\n"
        "  with open(f,newline='') as h:\n"
        "    r=csv.DictReader(h)\n"
        "    for row in r:\n"
        "      assert None not in row and None not in row.values(), f\n"
        "      [float(v) for v in row.values()]\n"
        "    n+=1\n"
        "print(n)\n";
    std::ofstream(dir / "check.py") << py;
    const auto run = run_shell("python3 " + quoted((dir / "check.py").string()) + " " + quoted((dir / "out").string()) + " 2>&1");
    EXPECT_EQ(run.status, 0) << run.out;
    EXPECT_EQ(std::stoi(run.out), csvs);
}

TEST(JournalFigures, CsvQuotesNamesWithCommas) {
    EXPECT_EQ(secular::figures::csv_field("diff(u,t)"), "\"diff(u,t)\"");
    EXPECT_EQ(secular::figures::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(secular::figures::csv_field("sigma"), "sigma");
    const fs::path d = fresh_dir("csv");
    secular::figures::DataTable t({"t", "diff(u,t)"});
    t.row({0, 1});
    t.gap();
    t.row({1, NAN});
    t.row({NAN, NAN});  // a break of gnuplot's, not data
    t.row({2, 3});
    t.write(d / "x.dat");
    const auto rows = parse_csv(slurp(d / "x.csv"));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "diff(u,t)", "segment"}));
    EXPECT_EQ(rows[1], (std::vector<std::string>{"0", "1", "0"}));
    EXPECT_EQ(rows[2], (std::vector<std::string>{"1", "NaN", "1"}));
    EXPECT_EQ(rows[3], (std::vector<std::string>{"2", "3", "2"}));
}

TEST(JournalFigures, TexToEnhancedText) {
    using secular::figures::tex_to_enhanced;
    EXPECT_EQ(tex_to_enhanced("\\sigma"), "\u03c3");
    EXPECT_EQ(tex_to_enhanced("\\delta_1"), "\u03b4_{1}");
    EXPECT_EQ(tex_to_enhanced("\\widetilde{K}"), "K\u0303");
    EXPECT_EQ(tex_to_enhanced("\\omega^{2}_{n}"), "\u03c9^{2}_{n}");
    EXPECT_EQ(tex_to_enhanced("\\mathrm{amp}"), "amp");
    EXPECT_EQ(tex_to_enhanced("a@b&c~d"), "a\\@b\\&c\\~d");
    EXPECT_EQ(tex_to_enhanced("\\foo"), "foo");
    EXPECT_EQ(tex_to_enhanced("x}"), "x");
    // A hostile nesting: no deep recursion, the rest as text.
    const std::string deep = tex_to_enhanced(std::string(100000, '^') + "x" + std::string(100000, '{'));
    EXPECT_GT(deep.size(), 100000u);
}

TEST(JournalFigures, BadSizeOrImagesExitTwo) {
    const fs::path d = fresh_dir("bad");
    const auto size = run_cli(SECULAR_EXE, "response " + quoted(hysteresis) + " --parameter sigma --range 0:1 --size triple -o out", d, d / "err.txt", 60);
    EXPECT_EQ(size.status, 2);
    EXPECT_NE(size.err.find("--size"), std::string::npos) << size.err;
    const auto images = run_cli(SECULAR_EXE, "response " + quoted(hysteresis) + " --parameter sigma --range 0:1 --images png,gif -o out", d, d / "err.txt", 60);
    EXPECT_EQ(images.status, 2);
    EXPECT_NE(images.err.find("--images"), std::string::npos) << images.err;
    // The forcing frequency 1 + eps sigma does not move with mu: no physical axis for mu.
    const auto axis = run_cli(SECULAR_EXE, "response " + quoted(hysteresis) + " --parameter mu --range 0.05:0.2 --physical-axis -o out", d, d / "err.txt", 60);
    EXPECT_EQ(axis.status, 2);
    EXPECT_NE(axis.err.find("moves with mu"), std::string::npos) << axis.err;
    const auto figures = run_cli(SECULAR_EXE, "figures " + quoted(hysteresis) + " --size huge -o out", d, d / "err.txt", 60);
    EXPECT_EQ(figures.status, 2);
}

// A hostile `tex:` name: gnuplot's backquotes, a string that ends the label and a second
// command, a line end. The label is text: nothing runs, the script has no command of its own
// made of it, and gnuplot draws the figure.
TEST(JournalFigures, HostileTexNameRunsNoGnuplotCommand) {
    const fs::path d = fresh_dir("hostile");
    std::string spec = slurp(hysteresis);
    spec += "tex:\n  sigma: \"`touch PWNED_tex` \\\"; system(\\\"touch PWNED_tex\\\"); print \\\"\\n!touch PWNED_tex\\n\\\\\"\n";
    std::ofstream(d / "hostile.yaml") << spec;
    const auto r = run_cli(SECULAR_EXE, "response hostile.yaml --parameter sigma --range 0:1 --physical-axis -o out", d, d / "err.txt", 120);
    const bool rendered = have("gnuplot");
    EXPECT_EQ(r.status, rendered ? 0 : 3) << r.err;
    EXPECT_FALSE(fs::exists(d / "PWNED_tex"));
    EXPECT_FALSE(fs::exists(d / "out" / "PWNED_tex"));
    const std::string script = slurp(d / "out" / "response_forced_duffing_hysteresis.gp");
    ASSERT_FALSE(script.empty());
    // (`_t` is TeX's subscript: PWNED_{t}ex.)
    EXPECT_NE(script.find("set xlabel \"\\`touch PWNED_{t}ex\\` \\\"; system("), std::string::npos) << script.substr(0, 1500);
    EXPECT_EQ(script.find("\nsystem("), std::string::npos);
    EXPECT_EQ(script.find("\n!touch"), std::string::npos);
    if (!rendered) return;
    // Redrawn by hand from its folder, as docs/figures.md says: still nothing runs.
    const auto again = run_shell("cd " + quoted((d / "out").string()) + " && gnuplot response_forced_duffing_hysteresis.gp 2>&1");
    EXPECT_EQ(again.status, 0) << again.out;
    EXPECT_FALSE(fs::exists(d / "out" / "PWNED_tex"));
}

// van der Pol: from |A| = 0.2 the slow flow dA/dT1 = A/2 (1 - |A|^2) nears the circle |A| = 1
// over the certify horizon (6 in T1: |A| = 0.96 there), where the old figure stopped near 0.7.
TEST(JournalFigures, SlowPortraitFollowsTheStartOverTheWholeHorizon) {
    const fs::path d = fresh_dir("vdp");
    const auto r = run_cli(SECULAR_EXE, "figures " + quoted((source / "tests/specs/textbook/van_der_pol.yaml").string()) + " -o out --no-render", d,
                           d / "err.txt", 300);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = parse_csv(slurp(d / "out/data/slowportrait_van_der_pol_start.csv"));
    ASSERT_GT(rows.size(), 2u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y"}));
    const double x = std::stod(rows.back()[0]), y = std::stod(rows.back()[1]);
    // |A|^2 = 1 / (1 + (1/0.04 - 1) e^{-6}) at T1 = 6.
    const double expected = 1 / std::sqrt(1 + (1 / 0.04 - 1) * std::exp(-6.0));
    EXPECT_NEAR(std::hypot(x, y), expected, 1e-3);
    // The key: no kind of fixed point that is not drawn (van der Pol has an unstable node and a circle).
    const std::string script = slurp(d / "out/slowportrait_van_der_pol.gp");
    EXPECT_EQ(script.find("centre or degenerate"), std::string::npos);
    EXPECT_EQ(script.find("'stable fixed point'"), std::string::npos);
    EXPECT_NE(script.find("'unstable fixed point'"), std::string::npos);
    EXPECT_NE(script.find("circle of fixed points"), std::string::npos);
}

// The parametric Duffing oscillator's start runs along the separatrix loop to |Im A| = 0.707,
// beyond the range of its fixed points (|A| = 0.5 times 1.4): the range holds the whole
// trajectory, where the old figure cut the loop at 0.7.
TEST(JournalFigures, SlowPortraitRangeHoldsTheWholeStartTrajectory) {
    const fs::path d = fresh_dir("parametric");
    const auto r = run_cli(SECULAR_EXE, "figures " + quoted((source / "derivations/parametric_duffing.yaml").string()) +
                                            " -o out --only slowportrait --no-render", d, d / "err.txt", 300);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(d / "out/slowportrait_parametric_duffing.json"));
    const double range = j["measured"]["range"].get<double>();
    const auto rows = parse_csv(slurp(d / "out/data/slowportrait_parametric_duffing_start.csv"));
    ASSERT_GT(rows.size(), 100u);
    double reach = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) reach = std::max({reach, std::abs(std::stod(rows[i][0])), std::abs(std::stod(rows[i][1]))});
    EXPECT_GT(reach, 0.7);
    EXPECT_GT(range, 1.05 * reach);
}

}  // namespace
