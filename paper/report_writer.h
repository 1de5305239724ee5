// What a run of `secular paper` is made of (paper/report.cpp runs it) and the writers of its
// report.md and report.json from it (paper/report_writer.cpp): apart, so that running the stages
// and printing what they found are read one at a time. Internal to paper/.
#pragma once

#include "paper/paper.h"
#include "plot/figures.h"
#include "study/certification.h"
#include "study/failure.h"
#include "verify/verify_session.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace secular::paper {

// One stage: its Markdown section, its JSON, its status and time.
struct Stage {
    std::string name;
    Failure failure{ok, ""};
    double seconds = 0;
    std::string markdown;
    nlohmann::json json;
};

// One system of the report: its stages, what they found, and its study.
struct SystemReport {
    std::string name;
    bool paper = true;
    std::string title;
    std::string source;
    std::string spec;
    std::vector<Stage> stages;
    std::optional<CertifyOutcome> certification;
    std::optional<CompareOutcome> comparison;
    std::optional<Study> study;  // loaded once; handed to verification and figures too
    [[nodiscard]] const Stage* stage(const std::string& n) const {
        for (const auto& st : stages) {
            if (st.name == n) return &st;
        }
        return nullptr;
    }
};

// What a run is made of, stage by stage: the matter of report.md and report.json.
struct PaperRun {
    std::filesystem::path derivations;
    std::filesystem::path output;
    std::map<std::string, std::string> captions;  // the figures', from the paper's source (empty: none)
    std::vector<SystemReport> systems;
    VerifyReport verified;  // the claims' verdicts, the figure rows that disagree among them, the labels
    Stage verify;
    Stage figures_stage;
    figures::FiguresResult drawn;
    std::optional<figures::FigureRecord> certification_plot;
    double seconds = 0;
    int status = ok;                  // the exit status
    std::vector<std::string> failed;  // "system stage" or "stage", for each stage that failed
};

// A fenced block of Markdown.
std::string code_block(const std::string& lang, const std::string& body);
// A failed stage's section: its exit status and message.
std::string failed_markdown(const Stage& st);

// report.md: the summary tables first, then the figures, then each system in full.
std::string report_markdown(const PaperRun& run);
// report.json: everything, by stage.
nlohmann::json report_json(const PaperRun& run);

}  // namespace secular::paper
