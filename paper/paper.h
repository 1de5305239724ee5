// The paper, a case study standing on the library: `secular paper` (its report), the comparison
// of the generated code with its printed equations, its figures (paper/figures/) and hand-written
// functions (paper/handwritten/). Nothing of the library (symbolic/, numeric/, study/) names it.
#pragma once

#include "numeric/compare.h"
#include "study/study.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iosfwd>
#include <string>

namespace secular::paper {

// The generated code of the study's system against the paper's hand-written functions.
// Throws InputError when the paper types none for the system.
struct CompareOutcome {
    numeric::Comparison comparison;
    nlohmann::json json;
};
CompareOutcome compare_with_paper(const Study& study);

struct PaperOptions {
    std::filesystem::path output = "out/paper";
    std::filesystem::path derivations = "derivations";  // relative to the current directory
    std::filesystem::path tex;  // the paper's LaTeX source: its figure captions (empty: none quoted)
    StudyOptions study;         // of every system's study (its derivation limits)
};

// `secular paper`: derive, analyze, certify and compare the paper's systems (and the
// consistent sliding dimer), verify the claims, draw the figures; report.md/report.json and
// every stage's files in the output folder, progress on `err`. Returns the exit status.
int run_paper(const PaperOptions& options, std::ostream& err);

}  // namespace secular::paper
