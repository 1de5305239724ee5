// Issue 21, part 3: no text of a spec reaches generated code unescaped, and no name or number
// that the generated code cannot hold gets past the spec's line. The reproducers N1 (a title
// that ran C++ at dlopen), N2 (gnuplot ran a title's backquotes), N3/N3b (a title's second
// line was Python / Maple code, `*)` closed the Mathematica comment), N7 (keywords and macros
// as names), N8 (numbers beyond a double) and N9 (a 250-character name).
#include "shell.h"

#include "plot/gnuplot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using secular::test::quoted;
using secular::test::slurp;

const fs::path source_dir = SECULAR_SOURCE_DIR;
const fs::path specs = source_dir / "tests" / "specs" / "trust";

fs::path scratch(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::temp_directory_path() / ("secular_trust_inject_" + std::string(info->name()) + "_" + purpose);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Result {
    int status = -1;
    std::string out;
    std::string err;
};

// `secular ARGS` in `cwd`, with a cache of its own (the generated code compiled afresh).
Result secular(const std::string& args, const fs::path& cwd, int seconds = 120) {
    const fs::path err = cwd / "stderr.txt";
    const std::string command = "cd " + quoted(cwd.string()) + " && XDG_CACHE_HOME=" + quoted((cwd / "cache").string()) +
                                " timeout -s KILL " + std::to_string(secular::test::scaled_seconds(seconds)) + " " +
                                quoted(SECULAR_EXE) + " " + args + " 2>" + quoted(err.string());
    const auto run = secular::test::run_shell(command);
    return {run.status, run.out, slurp(err)};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool have(const std::string& program) { return secular::test::run_shell("command -v " + program + " >/dev/null 2>&1").status == 0; }

// N1: the title's C++ (std::system at static initialisation) must not run when the library of
// the generated code is loaded, and the library must compile.
TEST(TrustInject, TitleDoesNotReachTheGeneratedCpp) {
    const fs::path dir = scratch("n1");
    const Result r = secular("simulate " + quoted((specs / "title_cxx_injection.yaml").string()) + " --t-end 1 --format json", dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir / "PWNED_title")) << "the title's C++ ran inside secular";
    // The generated text: the title only in a one-line comment and an escaped literal.
    const fs::path out = dir / "gen";
    const Result c = secular("codegen " + quoted((specs / "title_cxx_injection.yaml").string()) + " -o " + quoted(out.string()), dir);
    ASSERT_EQ(c.status, 0) << c.err;
    const std::string header = slurp(out / "generated_van_der_pol_t.h");
    EXPECT_FALSE(contains(header, "\n#include <cstdlib>")) << "a line of the title became a line of the header";
    EXPECT_FALSE(contains(header, "oscillator\\\n")) << "a backslash-newline of the title in the header";
    EXPECT_TRUE(contains(header, ".title = \"Van der Pol oscillator\\\\\\012\\\", //\\012#ifndef")) << header.substr(0, 600);
}

// N2: gnuplot substitutes `cmd` in double-quoted strings; the quoted title must hold the
// backquotes as text (and a newline must not end the command).
TEST(TrustInject, GnuplotTitleBackquotesAreText) {
    const fs::path dir = scratch("n2");
    const std::string title = "Duffing `echo injected > PWNED_gnuplot` $(echo injected > PWNED_gnuplot)\nprint system(\"echo injected > PWNED_gnuplot\")\\";
    secular::figures::PlotScript script;
    script.name = "title";
    script.body = "set title " + secular::figures::quote(title) + "\nset print " + secular::figures::quote("printed.txt") +
                  "\nprint " + secular::figures::quote(title) + "\nplot x notitle";
    const fs::path gp = secular::figures::write_script(dir, script);
    const std::string text = slurp(gp);
    EXPECT_FALSE(contains(text, " `echo")) << "an unescaped backquote in " << text;
    EXPECT_FALSE(contains(text, "\nprint system(")) << "the title's second line is a command of its own";
    if (!have("gnuplot")) GTEST_SKIP() << "no gnuplot to run the script";
    const auto run = secular::test::run_shell("cd " + quoted(dir.string()) + " && gnuplot title.gp 2>&1");
    EXPECT_EQ(run.status, 0) << run.out;
    EXPECT_FALSE(fs::exists(dir / "PWNED_gnuplot")) << "gnuplot ran the title's command";
    // What gnuplot printed is the title, its newline a blank.
    std::string expected = title;
    expected[expected.find('\n')] = ' ';
    EXPECT_EQ(slurp(dir / "printed.txt"), expected + "\n");
}

// N3: the SymPy file runs without running the title; the Maple file has every title line in a
// comment; the Mathematica file's comments close where the writer closes them.
TEST(TrustInject, ExportTitlesStayComments) {
    const fs::path dir = scratch("n3");
    const std::string spec = quoted((specs / "title_sympy_injection.yaml").string());
    const Result py = secular("derive " + spec + " --format sympy", dir);
    ASSERT_EQ(py.status, 0) << py.err;
    for (const std::string& line : {std::string("import os"), std::string("system(")}) {
        std::size_t at = 0;
        while ((at = py.out.find(line, at)) != std::string::npos) {
            const std::size_t start = py.out.rfind('\n', at);
            EXPECT_EQ(py.out[start == std::string::npos ? 0 : start + 1], '#') << "outside a comment: " << py.out.substr(start + 1, 80);
            ++at;
        }
    }
    if (have("python3") && secular::test::run_shell("python3 -c 'import sympy' 2>/dev/null").status == 0) {
        {
            std::ofstream(dir / "out.py") << py.out;
        }
        const auto run = secular::test::run_shell("cd " + quoted(dir.string()) + " && python3 out.py 2>&1");
        EXPECT_EQ(run.status, 0) << run.out;
        EXPECT_FALSE(fs::exists(dir / "PWNED_export")) << "the SymPy export ran the title";
    }
    const Result maple = secular("derive " + spec + " --format maple", dir);
    ASSERT_EQ(maple.status, 0) << maple.err;
    std::size_t at = 0;
    while ((at = maple.out.find("system(", at)) != std::string::npos) {
        const std::size_t start = maple.out.rfind('\n', at);
        EXPECT_EQ(maple.out[start == std::string::npos ? 0 : start + 1], '#');
        ++at;
    }
    // Mathematica: (* *) nest; outside every comment no Run[ and no import.
    const Result m = secular("derive " + spec + " --format mathematica", dir);
    ASSERT_EQ(m.status, 0) << m.err;
    std::string code;
    int depth = 0;
    for (std::size_t i = 0; i < m.out.size(); ++i) {
        if (m.out.compare(i, 2, "(*") == 0) {
            ++depth, ++i;
        } else if (depth > 0 && m.out.compare(i, 2, "*)") == 0) {
            --depth, ++i;
        } else if (depth == 0) {
            code += m.out[i];
        }
    }
    EXPECT_EQ(depth, 0) << m.out.substr(0, 300);
    EXPECT_FALSE(contains(code, "Run[")) << code.substr(0, 300);
    EXPECT_FALSE(contains(code, "import")) << code.substr(0, 300);
}

// Met while writing fuzz/fuzz_inject (which catches it on the old code): a title that declares
// the Python file's encoding (PEP 263) as UTF-7 turns "+AAo-" into a line end, and the rest of
// the title into code.
TEST(TrustInject, SympyTitleCannotDeclareTheEncoding) {
    if (!have("python3")) GTEST_SKIP() << "no python3";
    const fs::path dir = scratch("coding");
    const Result py = secular("derive " + quoted((specs / "title_coding_injection.yaml").string()) + " --format sympy", dir);
    ASSERT_EQ(py.status, 0) << py.err;
    {
        std::ofstream(dir / "out.py") << py.out;
    }
    // Compiled, not run: the check needs no SymPy.
    const auto run = secular::test::run_shell("cd " + quoted(dir.string()) +
                                              " && python3 -c 'import ast, sys; ast.parse(open(\"out.py\", \"rb\").read()); "
                                              "exec(compile(open(\"out.py\", \"rb\").read().split(b\"from sympy\")[0], \"out.py\", \"exec\"))' 2>&1");
    EXPECT_EQ(run.status, 0) << run.out;
    EXPECT_FALSE(fs::exists(dir / "PWNED_coding")) << "the title's Python ran";
}

// N7: names that are C++ keywords, alternative tokens, macros or the tool's own namespace are
// renamed in the generated code, which compiles; messages keep the spec's names.
TEST(TrustInject, KeywordAndMacroNamesCompile) {
    if (!have("c++")) GTEST_SKIP() << "no C++ compiler";
    for (const std::string name : {"keyword_names", "spec_named_secular"}) {
        const fs::path dir = scratch("n7_" + name);
        const Result c = secular("codegen " + quoted((specs / (name + ".yaml")).string()) + " -o gen", dir);
        ASSERT_EQ(c.status, 0) << c.err;
        for (const auto& entry : fs::directory_iterator(dir / "gen")) {
            // fuzz_inject found EOF_ renamed EOF__, a reserved identifier (no compiler says so).
            if (entry.path().extension() == ".h" && name == "keyword_names") {
                const std::string header = slurp(entry.path());
                EXPECT_TRUE(contains(header, "    double EOF_r = 0;\n")) << header.substr(0, 3000);
                EXPECT_TRUE(contains(header, "    double decltype_2 = 0;\n")) << header.substr(0, 3000);
                EXPECT_FALSE(contains(header, "__ = 0;")) << header.substr(0, 3000);
            }
            if (entry.path().extension() != ".cpp") continue;
            const auto run = secular::test::run_shell("c++ -std=c++20 -fsyntax-only -I" + quoted(source_dir.string()) + " -I" +
                                                      quoted((dir / "gen").string()) + " " + quoted(entry.path().string()) + " 2>&1");
            EXPECT_EQ(run.status, 0) << name << ": " << run.out.substr(0, 2000);
        }
    }
    // The parameters keep their names where the user reads them.
    const fs::path dir = scratch("n7_json");
    const Result d = secular("derive " + quoted((specs / "keyword_names.yaml").string()) + " --format json", dir);
    ASSERT_EQ(d.status, 0) << d.err;
    EXPECT_TRUE(contains(d.out, "decltype")) << d.out.substr(0, 400);
}

// N8: numbers beyond a double are refused at their place in the spec; a coefficient the engine
// computes beyond a double is an error of codegen, never a source with inf.
TEST(TrustInject, NumbersBeyondADoubleAreRefused) {
    const fs::path dir = scratch("n8");
    for (const std::string name : {"coefficient_subnormal", "coefficient_huge"}) {
        const Result r = secular("derive " + quoted((specs / (name + ".yaml")).string()), dir);
        EXPECT_EQ(r.status, 2) << name << ": " << r.err;
        EXPECT_TRUE(contains(r.err, name + ".yaml:7:")) << r.err;
        EXPECT_TRUE(contains(r.err, "double")) << r.err;
    }
    const Result c = secular("codegen " + quoted((specs / "coefficient_computed.yaml").string()) + " -o gen", dir);
    EXPECT_EQ(c.status, 3) << c.err;
    EXPECT_TRUE(contains(c.err, "beyond the range of a double")) << c.err;
}

// N9: a name longer than 64 characters is refused at its line, before any path is built of it.
TEST(TrustInject, LongNamesAreRefusedAtTheirLine) {
    const fs::path dir = scratch("n9");
    const Result spec = secular("certify " + quoted((specs / "long_name.yaml").string()), dir);
    EXPECT_EQ(spec.status, 2) << spec.err;
    EXPECT_TRUE(contains(spec.err, "long_name.yaml:3:")) << spec.err;
    EXPECT_TRUE(contains(spec.err, "at most 64")) << spec.err;
    EXPECT_FALSE(contains(spec.err, "File name too long")) << spec.err;
    const Result parameter = secular("derive " + quoted((specs / "long_parameter.yaml").string()), dir);
    EXPECT_EQ(parameter.status, 2) << parameter.err;
    EXPECT_TRUE(contains(parameter.err, "long_parameter.yaml:5:")) << parameter.err;
}

}  // namespace
