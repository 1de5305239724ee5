// The referee's account of a paper's labels (`secular verify --tex PAPER.tex`): every \label
// of the source gets a status,
//   checked        at least one claim carries it (its verdicts listed), or a figure check;
//   input          a definition the specs take as given, the reason naming the spec and entry;
//   not_checkable  the reason says why (prose: a section heading, an appendix);
// from the claims and from a labels file beside them (`NAME.labels.yaml`, our own words):
//
//     labels:
//       eq:expansion: {status: input, reason: "my_system.yaml expansion: u = sqrt(eps)*(u0 + eps*u1)"}
//       sec:summary: {status: not_checkable, reason: "a section heading"}
//       fig:response: {status: checked, reason: "figure check of secular figures: ..."}
//
// A label with neither is `not_checkable` and `unaccounted`, counted apart so that a run can
// demand none. What the source gets wrong as a document (a label defined twice, a \ref to
// no label) is listed too.
#pragma once

#include "symbolic/spec/tex_source.h"
#include "verify/verdict_report.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace secular {

enum class LabelStatus { checked, input, not_checkable };
std::string to_string(LabelStatus status);

struct LabelNote {
    LabelStatus status = LabelStatus::not_checkable;
    std::string reason;
    SourceLocation where;  // in the labels file
};
// Throws InputError (file, line) for a malformed labels file.
std::map<std::string, LabelNote> load_label_notes(const std::filesystem::path& file);
// The one *.labels.yaml in a folder (empty if none, or several).
std::string find_label_notes(const std::filesystem::path& dir);

struct LabelClaim {
    std::string claim;    // eq:amplitude#kappa
    Verdict verdict = Verdict::fails;
};

struct LabelAccount {
    std::string label;
    int line = 0;
    TexTarget target = TexTarget::other;
    LabelStatus status = LabelStatus::not_checkable;
    std::vector<LabelClaim> claims;
    std::string reason;
    bool unaccounted = false;  // no claim, no note
};

struct LabelCoverage {
    std::string tex;
    std::string notes_file;  // empty: none
    std::vector<LabelAccount> labels;    // one per distinct label, in the order of the source
    std::vector<std::string> problems;   // of the source, and notes of labels the source does not have
    [[nodiscard]] int count(LabelStatus s) const;
    [[nodiscard]] int unaccounted() const;
};

// `notes` may be empty (no labels file). A claim's label counts for the source's label before
// its '#'.
LabelCoverage account_labels(const TexSource& tex, const std::vector<SystemVerification>& systems,
                             const std::map<std::string, LabelNote>& notes, const std::string& notes_file = "");

// The paper's printed form of each claim that has none of its own (`latex:`), read from the
// source: the display of the claim's label (claims in running text, label#name, get none). The
// project keeps no copy of the paper's text; the reports quote it from --tex at run time.
void quote_from_source(std::vector<SystemVerification>& systems, const TexSource& tex);

nlohmann::json labels_json(const LabelCoverage& coverage);      // `labels`: [{label, status, claims, reason}] and more
std::string labels_markdown(const LabelCoverage& coverage);     // the coverage table, for the reports
std::string labels_text(const LabelCoverage& coverage);         // the counts, for the terminal

}  // namespace secular
