// Reports of `secular verify`: Markdown for a referee (the paper's form and the derived
// form side by side, failures first, then equivalents, then what holds) and JSON for
// scripts (design.md: `claims`: [{label, kind, verdict, statement, derived, detail}]).
#pragma once

#include "symbolic/prepared.h"
#include "symbolic/verify/verify.h"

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

// Everything `secular verify` does before printing: each input is a claims file, a spec
// (its claims file beside it) or a folder (every *.claims.yaml in it); each spec is derived
// and analysed once, every claim gets its verdict. An input that does not exist, or a folder
// without claims files, throws InputError before any work; a claims file or spec that cannot
// be loaded, derived, analysed or verified gets its SystemVerification::error and the run goes
// on. Progress lines (and each error, with its file and line) go to `progress` if given.
// Each spec comes from `prepare` when given (the caller's studies, derived with its options),
// else it is loaded, derived with the default DeriveOptions and analysed here.
std::vector<SystemVerification> run_verification(const std::vector<std::string>& inputs, std::ostream* progress = nullptr,
                                                 const SpecPreparer& prepare = {});

// Verdicts that know what certified (docs/claims.md). A claim that holds (or is equivalent) and
// rests on the expansion of a system whose certification does not hold becomes
// `holds_uncertified` (`equivalent_uncertified`), the certification's numbers appended to its
// detail; counted apart from holds everywhere. Kinds about the full equations or plain
// formulas (taylor, potential, full_equations, energy_rate, average) do not rest on it.
struct CertificationSummary {
    bool certified = false;
    std::string detail;  // the numbers: expected and fitted order, the eps, the errors
};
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
