// Reports of `secular verify`: Markdown for a referee (the paper's form and the derived
// form side by side, failures first, then equivalents, then what holds) and JSON for
// scripts (design.md: `claims`: [{label, kind, verdict, statement, derived, detail}]).
// The run that makes the verdicts is verify/verify_session.h.
#pragma once

#include "study/certification.h"
#include "verify/verify.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace secular {

// Why a claims file got no verdicts: it, or the spec it names, could not be loaded, derived,
// analysed or verified. The other files of the run are verified all the same.
struct VerificationError {
    SourceLocation where;   // the file at fault (the spec or the claims file) and, where known, the line
    std::string message;    // without the place
    bool internal = false;  // an engine failure (exit 3), not input the user must change (exit 2)
    [[nodiscard]] std::string str() const { return where.str() + ": " + message; }
};

// The verdicts on one spec's claims.
struct SystemVerification {
    std::string name;         // the spec's name (the claims file's stem when the spec could not be loaded)
    std::string title;
    std::string spec_file;
    std::string claims_file;
    double seconds = 0;       // derive + analyse + verify
    std::vector<ClaimVerdict> verdicts;
    std::optional<VerificationError> error;  // set: no verdicts, and this says why
};

struct VerdictCounts {
    int holds = 0;
    int equivalent = 0;
    int fails = 0;
    int uncertified = 0;  // holds_uncertified and equivalent_uncertified (apply_certification)
    int errors = 0;  // claims files not verified (SystemVerification::error), not counted in total()
    [[nodiscard]] int total() const { return holds + equivalent + fails + uncertified; }
};
VerdictCounts count_verdicts(const std::vector<SystemVerification>& systems);

// Verdicts that know what certified (docs/claims.md). A claim that holds (or is equivalent) and
// rests on the expansion of a system whose certification does not hold becomes
// `holds_uncertified` (`equivalent_uncertified`), the certification's numbers appended to its
// detail; counted apart from holds everywhere. Kinds about the full equations or plain
// formulas (taylor, potential, full_equations, energy_rate, average) do not rest on it.
// CertificationSummary: study/certification.h, which makes it.
void apply_certification(std::vector<SystemVerification>& systems, const std::map<std::string, CertificationSummary>& by_system);
bool rests_on_expansion(const std::string& kind);

// The files of a run that could not be verified, in order.
std::vector<VerificationError> verification_errors(const std::vector<SystemVerification>& systems);

std::string verification_markdown(const std::vector<SystemVerification>& systems);
nlohmann::json verification_json(const std::vector<SystemVerification>& systems);
// One table row per claim, failures first, then equivalents, then what holds: verdict,
// label, system, kind, the paper's form and the derived (correct) one, and why. For
// `secular paper`'s report; the long form with every detail is verification_markdown.
std::string verification_table_markdown(const std::vector<SystemVerification>& systems);
// One line per claim and the counts, for the terminal.
std::string verification_text(const std::vector<SystemVerification>& systems);

}  // namespace secular
