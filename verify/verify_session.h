// One verification run, the same for `secular verify` and for the claims of `secular paper`:
// every claims file of the inputs judged against the study of its spec (study/study.h), the
// caller's when it has one (loaded and derived once, shared with its other stages), else
// loaded here with the run's options; then each claim told of its system's certification
// (docs/claims.md); then, given the paper's source, each claim quoted from it and every label
// of it accounted for (verify/labels.h).
//
//     VerifySession session({study_options, /*certify=*/true, &std::cerr});
//     session.add_study(study);                 // optional: not loaded again
//     VerifyReport report = session.run({"derivations"});
//     report.read_source("paper.tex", labels_file_for({"derivations"}, ""));
//     std::cout << report.text();
#pragma once

#include "study/certification.h"
#include "study/study.h"
#include "verify/labels.h"
#include "verify/verdict_report.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace secular {

// The verdicts of a run and, once the paper's source is read, its labels.
struct VerifyReport {
    std::vector<SystemVerification> systems;
    std::optional<LabelCoverage> coverage;  // set by read_source

    // Each claim without a printed form of its own quoted from the paper's source, and every
    // label of the source accounted for, with the reasons of the labels file `notes_file`
    // (empty: none). Throws InputError for a source or labels file that cannot be read.
    void read_source(const std::filesystem::path& tex, const std::string& notes_file);

    [[nodiscard]] std::string text() const;      // one line per claim and the counts, then the labels' counts
    [[nodiscard]] std::string markdown() const;  // the long report, then the labels' table
    // The verdicts (verification_json) and, with the source read, the labels, the source's
    // problems and their counts in `summary`.
    [[nodiscard]] nlohmann::json json() const;
};

struct VerifySessionOptions {
    StudyOptions study;  // of every study loaded here (a spec the caller gave no study for)
    // Certify each verified system whose certification the caller did not give
    // (add_certification) and whose spec has a certify section (`secular verify`; not with
    // --no-certify, nor in `secular paper`, which certifies in a stage of its own).
    bool certify = false;
    std::ostream* progress = nullptr;  // progress lines, and each error with its file and line
};

class VerifySession {
public:
    explicit VerifySession(VerifySessionOptions options);

    // A study the caller loaded (a copy shares its state): its spec, by its file, is judged on
    // it and not loaded or derived again.
    void add_study(const Study& study);
    // A certification the caller ran, told to the claims of `system` (the spec's name).
    void add_certification(const std::string& system, const CertificationSummary& summary);

    // Each input is a claims file, a spec (its claims file beside it) or a folder (every
    // *.claims.yaml in it); each spec is derived and analysed once, every claim gets its
    // verdict, then certification is consulted. An input that does not exist, or a folder
    // without claims files, throws InputError before any work; a claims file or spec that
    // cannot be loaded, derived, analysed or verified gets its SystemVerification::error and
    // the run goes on. A certification that cannot run certifies nothing (its claims are told
    // so), but an InputError of it (a bad certify section) is thrown.
    [[nodiscard]] VerifyReport run(const std::vector<std::string>& inputs);

private:
    // The study of a claims file's spec, derived and analysed (throws what they throw);
    // `at_fault` names the spec while it is loaded and worked on.
    const Study& study_for(const ClaimsFile& claims, std::string& at_fault);
    void consult_certification(std::vector<SystemVerification>& systems);

    VerifySessionOptions options_;
    std::map<std::string, Study> studies_;                        // by spec path, lexically normal
    std::map<std::string, CertificationSummary> certifications_;  // by system name
};

// The labels file of a run: `given`, else the one *.labels.yaml in the first folder verified
// (or beside the first file), if there is exactly one; empty: none.
std::string labels_file_for(const std::vector<std::string>& inputs, const std::string& given);

}  // namespace secular
