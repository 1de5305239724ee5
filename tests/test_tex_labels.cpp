// The paper's labels accounted for (`secular verify --tex`): the LaTeX reader (labels, what
// they label, references, what the source gets wrong), the accounting against claims and the
// labels file, and the run on the paper itself when its source is at hand.
#include "symbolic/print/markdown.h"
#include "symbolic/spec/tex_source.h"
#include "verify/labels.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace secular;

const char* const paper_like = R"(\documentclass{article}
\newcommand{\beq}{\begin{equation}}
\newcommand{\eeq}{\end{equation}}
\def\refpar[#1]{(\ref{#1})}
\begin{document}
\section{Intro}
\label{sec:intro}
The equation \eqref{eq:one} and \ref{eq:missing}.
\beq
x = 1
\label{eq:one}
\eeq
% \label{eq:commented}
\begin{align}
y &= 2 \nonumber \\ z &= 3 \label{eq:two}
\end{align}
\begin{figure}
\caption{\label{fig:a} A figure.}
\end{figure}
\begin{table}
\caption{A table.\label{tab:b}}
\end{table}
Text \label{eq:one} again.
\end{document}
)";

TEST(TexSource, LabelsTheirTargetsAndTheSourcesMistakes) {
    const TexSource t = parse_tex(paper_like, "p.tex");
    const auto labels = t.distinct_labels();
    ASSERT_EQ(labels.size(), 5u);  // the commented one is not a label
    EXPECT_EQ(labels[0].label, "sec:intro");
    EXPECT_EQ(labels[0].target, TexTarget::section);
    EXPECT_EQ(labels[0].line, 7);
    EXPECT_EQ(labels[1].label, "eq:one");
    EXPECT_EQ(labels[1].target, TexTarget::equation);  // through the \beq macro
    EXPECT_EQ(labels[2].target, TexTarget::equation);  // align
    EXPECT_EQ(labels[3].target, TexTarget::figure);
    EXPECT_EQ(labels[4].target, TexTarget::table);
    // What each labels, as printed (whitespace folded, the \label removed).
    EXPECT_EQ(labels[0].body, "Intro");
    EXPECT_EQ(labels[1].body, "x = 1");
    EXPECT_EQ(labels[2].body, "y &= 2 \\\\ z &= 3");  // \nonumber is numbering, not mathematics
    // Shown in a table cell, aligned rows stay aligned.
    EXPECT_EQ(markdown::math_cell(labels[2].body), "$\\begin{aligned}y &= 2 \\\\ z &= 3\\end{aligned}$");
    EXPECT_EQ(markdown::math_cell("a \\\\ b"), "$\\begin{gathered}a \\\\ b\\end{gathered}$");
    EXPECT_EQ(labels[3].body, "A figure.");
    EXPECT_EQ(labels[4].body, "A table.");
    ASSERT_EQ(t.labels.size(), 6u);  // eq:one twice
    // A label defined twice, and a \ref to no label; the \ref{#1} of a macro is neither.
    ASSERT_EQ(t.problems.size(), 2u);
    EXPECT_NE(t.problems[0].find("p.tex:23: \\label{eq:one} defined again (first at line 11)"), std::string::npos) << t.problems[0];
    EXPECT_NE(t.problems[1].find("p.tex:8: \\ref{eq:missing} to no label"), std::string::npos) << t.problems[1];
}

SystemVerification verdicts(std::initializer_list<std::pair<const char*, secular::Verdict>> claims) {
    SystemVerification s;
    s.name = "sys";
    for (const auto& [label, verdict] : claims) {
        ClaimVerdict v;
        v.label = label;
        v.verdict = verdict;
        s.verdicts.push_back(v);
    }
    return s;
}

TEST(LabelCoverage, ClaimsNotesAndTheUnaccounted) {
    const TexSource t = parse_tex(paper_like, "p.tex");
    std::map<std::string, LabelNote> notes;
    notes["sec:intro"] = {LabelStatus::not_checkable, "a heading", {"n.yaml", 3, 3}};
    notes["eq:two"] = {LabelStatus::input, "spec.yaml equations.y", {"n.yaml", 4, 3}};
    notes["eq:gone"] = {LabelStatus::input, "no such label", {"n.yaml", 5, 3}};
    const LabelCoverage c = account_labels(t, {verdicts({{"eq:one", secular::Verdict::holds}, {"eq:one#detail", secular::Verdict::fails}, {"fig:nowhere", secular::Verdict::holds}})}, notes, "n.yaml");
    ASSERT_EQ(c.labels.size(), 5u);
    EXPECT_EQ(c.labels[1].status, LabelStatus::checked);
    EXPECT_EQ(c.labels[1].claims.size(), 2u);  // eq:one and eq:one#detail
    EXPECT_EQ(c.labels[0].status, LabelStatus::not_checkable);
    EXPECT_EQ(c.labels[0].reason, "a heading");
    EXPECT_EQ(c.labels[2].status, LabelStatus::input);
    EXPECT_TRUE(c.labels[3].unaccounted);  // fig:a: no claim, no note
    EXPECT_EQ(c.unaccounted(), 2);         // fig:a, tab:b
    // The note and the claim whose labels the source does not have are reported.
    std::string problems;
    for (const auto& p : c.problems) problems += p + "\n";
    EXPECT_NE(problems.find("n.yaml:5:3: eq:gone is not a label of p.tex"), std::string::npos) << problems;
    EXPECT_NE(problems.find("claim fig:nowhere: fig:nowhere is not a label of p.tex"), std::string::npos) << problems;
    // The JSON and the table say the same: one row per label.
    EXPECT_EQ(labels_json(c).size(), 5u);
    const std::string md = labels_markdown(c);
    std::size_t rows = 0;
    for (std::size_t at = md.find("\n| `"); at != std::string::npos; at = md.find("\n| `", at + 1)) ++rows;
    EXPECT_EQ(rows, 5u) << md;
}

TEST(LabelCoverage, AClaimChecksTheLabelsItUses) {
    // eq:two is the `where` of a claim on eq:one: the claim's verdict accounts for it, and only
    // through that claim (take the `uses` away and eq:two is unaccounted again).
    const TexSource t = parse_tex(paper_like, "p.tex");
    SystemVerification s = verdicts({{"eq:one", secular::Verdict::fails}});
    s.verdicts[0].uses = {"eq:two", "eq:absent"};
    const LabelCoverage c = account_labels(t, {s}, {}, "n.yaml");
    ASSERT_EQ(c.labels.size(), 5u);
    EXPECT_EQ(c.labels[2].label, "eq:two");
    EXPECT_EQ(c.labels[2].status, LabelStatus::checked);
    ASSERT_EQ(c.labels[2].claims.size(), 1u);
    EXPECT_EQ(c.labels[2].claims[0].claim, "eq:one");
    EXPECT_EQ(secular::to_string(c.labels[2].claims[0].verdict), "fails");
    std::string problems;
    for (const auto& p : c.problems) problems += p + "\n";
    EXPECT_NE(problems.find("claim eq:one: eq:absent is not a label of p.tex"), std::string::npos) << problems;
    s.verdicts[0].uses.clear();
    EXPECT_TRUE(account_labels(t, {s}, {}, "n.yaml").labels[2].unaccounted);
}

TEST(LabelCoverage, ALabelsFileWithABadStatusNamesItsLine) {
    const fs::path file = fs::temp_directory_path() / "secular_test_bad.labels.yaml";
    std::ofstream(file) << "labels:\n  eq:one: {status: checked, reason: ok}\n  eq:two: {status: maybe, reason: x}\n";
    try {
        (void)load_label_notes(file);
        ADD_FAILURE() << "a bad status was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("maybe"), std::string::npos) << e.what();
    }
    std::ofstream(file) << "labels:\n  eq:one: {status: input}\n";
    EXPECT_THROW((void)load_label_notes(file), InputError);  // no reason
    fs::remove(file);
}

// The paper itself (its source is an input, not part of the project): every one of its labels
// accounted for, none without a reason, the report's table and the JSON in agreement.
TEST(LabelCoverage, EveryLabelOfThePaperIsAccountedFor) {
    const fs::path paper = fs::path(SECULAR_SOURCE_DIR) / ".." / "shared" / "paper" / "000_eda5bf1ee8af256e.txt";
    if (!fs::exists(paper)) GTEST_SKIP() << "the paper's source is not at " << paper;
    const fs::path json = fs::temp_directory_path() / "secular_test_labels.json";
    const fs::path report = fs::temp_directory_path() / "secular_test_labels.md";
    const std::string command = std::string(SECULAR_EXE) + " verify derivations --tex '" + paper.string() + "' --json '" + json.string() +
                                "' --report '" + report.string() + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(in);
    const auto& labels = j.at("labels");
    EXPECT_EQ(labels.size(), 104u);
    int unaccounted = 0;
    for (const auto& l : labels) {
        const std::string status = l.at("status");
        EXPECT_TRUE(status == "checked" || status == "input" || status == "not_checkable") << l;
        // Every status but a claim's checked carries its reason.
        const bool needs_reason = status != "checked" || l.at("claims").empty();
        EXPECT_TRUE(!needs_reason || !l.at("reason").get<std::string>().empty()) << l;
        unaccounted += l.at("unaccounted").get<bool>();
    }
    EXPECT_EQ(unaccounted, 0);
    EXPECT_EQ(j.at("summary").at("labels").at("total"), 104);
    // Every equation is checked but the one assumption, eq:inegdim.
    std::set<std::string> unchecked_equations;
    for (const auto& l : labels) {
        const std::string label = l.at("label");
        if (label.rfind("eq:", 0) == 0 && l.at("status") != "checked") unchecked_equations.insert(label);
    }
    EXPECT_EQ(unchecked_equations, (std::set<std::string>{"eq:inegdim"}));
    // Three labels are defined twice in the source.
    EXPECT_EQ(j.at("tex_problems").size(), 3u) << j.at("tex_problems");
    std::stringstream md;
    md << std::ifstream(report).rdbuf();
    std::size_t rows = 0;
    const std::string text = md.str();
    const auto table = text.find("## Coverage of the paper's labels");
    ASSERT_NE(table, std::string::npos);
    for (std::size_t at = text.find("\n| `", table); at != std::string::npos; at = text.find("\n| `", at + 1)) ++rows;
    EXPECT_EQ(rows, labels.size());
    // The paper's printed forms come from the source at run time: an equation's claim shows it.
    EXPECT_NE(text.find("\\frac{\\partial D}{\\partial T_2}"), std::string::npos);
    fs::remove(json);
    fs::remove(report);
}

// The accounting catches what is left out: a label added to the source, and a claim taken out
// of a claims file, are each reported as unaccounted.
TEST(LabelCoverage, ALabelAddedToTheSourceOrAClaimRemovedIsUnaccounted) {
    const fs::path paper = fs::path(SECULAR_SOURCE_DIR) / ".." / "shared" / "paper" / "000_eda5bf1ee8af256e.txt";
    if (!fs::exists(paper)) GTEST_SKIP() << "the paper's source is not at " << paper;
    const fs::path dir = fs::temp_directory_path() / "secular_test_labels_mutated";
    fs::remove_all(dir);
    fs::create_directories(dir / "derivations");
    for (const auto& e : fs::directory_iterator(fs::path(SECULAR_SOURCE_DIR) / "derivations")) fs::copy(e.path(), dir / "derivations" / e.path().filename());
    auto read = [](const fs::path& f) {
        std::stringstream ss;
        ss << std::ifstream(f).rdbuf();
        return ss.str();
    };
    auto unaccounted = [&](const fs::path& tex) {
        const fs::path json = dir / "labels.json";
        const std::string command = "cd '" + dir.string() + "' && " + std::string(SECULAR_EXE) + " verify derivations --no-certify --tex '" + tex.string() +
                                    "' --json '" + json.string() + "' > /dev/null 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
        std::set<std::string> out;
        const auto j = nlohmann::json::parse(read(json));  // kept: a range-for over a temporary's member would dangle
        for (const auto& l : j.at("labels")) {
            if (l.at("unaccounted").get<bool>()) out.insert(l.at("label").get<std::string>());
        }
        return out;
    };
    EXPECT_TRUE(unaccounted(paper).empty());
    // The source gains an equation no claim and no reason mentions.
    std::string text = read(paper);
    const auto end = text.rfind("\\end{document}");
    ASSERT_NE(end, std::string::npos);
    text.insert(end, "\\begin{equation}\nx = y\n\\label{eq:added}\n\\end{equation}\n");
    std::ofstream(dir / "mutated.tex") << text;
    EXPECT_EQ(unaccounted(dir / "mutated.tex"), (std::set<std::string>{"eq:added"}));
    // The claims file loses the claim of eq:pendulum (and nothing else carries it).
    const fs::path claims = dir / "derivations" / "parametric_duffing.claims.yaml";
    std::string yaml = read(claims);
    const auto from = yaml.find("  - label: eq:pendulum\n");
    ASSERT_NE(from, std::string::npos);
    const auto to = yaml.find("  - label:", from + 10);
    yaml.erase(from, to == std::string::npos ? std::string::npos : to - from);
    std::ofstream(claims) << yaml;
    EXPECT_EQ(unaccounted(paper), (std::set<std::string>{"eq:pendulum"}));
    fs::remove_all(dir);
}

// The project holds no copy of the paper's sentences: no 100 characters of its source (spaces
// folded) appear in the repository's claims, specs or code.
TEST(LabelCoverage, TheRepositoryHoldsNoCopyOfThePapersText) {
    const fs::path root(SECULAR_SOURCE_DIR);
    const fs::path paper = root / ".." / "shared" / "paper" / "000_eda5bf1ee8af256e.txt";
    if (!fs::exists(paper)) GTEST_SKIP() << "the paper's source is not at " << paper;
    auto folded = [](const fs::path& p) {
        std::stringstream in;
        in << std::ifstream(p).rdbuf();
        std::string out;
        bool space = false;
        for (const char ch : in.str()) {
            const bool s = ch == ' ' || ch == '\n' || ch == '\t' || ch == '\r';
            if (s && space) continue;
            out += s ? ' ' : ch;
            space = s;
        }
        return out;
    };
    const std::string text = folded(paper);
    std::vector<std::string> windows;
    for (std::size_t i = 0; i + 100 < text.size(); i += 20) windows.push_back(text.substr(i, 100));
    for (const char* dir : {"derivations", "symbolic", "numeric", "study", "verify", "paper", "cli", "docs"}) {
        for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
            if (!e.is_regular_file()) continue;
            const std::string body = folded(e.path());
            for (const auto& w : windows) EXPECT_EQ(body.find(w), std::string::npos) << e.path() << " holds the paper's \"" << w << "\"";
        }
    }
}

}  // namespace
