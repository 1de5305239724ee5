// Reports of `secular verify`: Markdown for a referee (the paper's form and the derived
// form side by side, failures first, then equivalents, then what holds) and JSON for
// scripts (design.md: `claims`: [{label, kind, verdict, statement, derived, detail}]).
#pragma once

#include "symbolic/prepared.h"
#include "symbolic/verify.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace secular {

// The verdicts on one spec's claims.
struct SystemVerification {
    std::string name;         // the spec's name
    std::string title;
    std::string spec_file;
    std::string claims_file;
    double seconds = 0;       // derive + analyse + verify
    std::vector<ClaimVerdict> verdicts;
};

struct VerdictCounts {
    int holds = 0;
    int equivalent = 0;
    int fails = 0;
    [[nodiscard]] int total() const { return holds + equivalent + fails; }
};
VerdictCounts count_verdicts(const std::vector<SystemVerification>& systems);

// Everything `secular verify` does before printing: each input is a claims file, a spec
// (its claims file beside it) or a folder (every *.claims.yaml in it); every claims file is
// loaded first (a bad one throws InputError before any work), each spec is derived and
// analysed once, every claim gets its verdict. Progress lines go to `progress` if given.
// Specs in `prepared` (by path) are used as they are instead of being loaded and derived again.
std::vector<SystemVerification> run_verification(const std::vector<std::string>& inputs, std::ostream* progress = nullptr,
                                                 const PreparedSpecs& prepared = {});

std::string verification_markdown(const std::vector<SystemVerification>& systems);
nlohmann::json verification_json(const std::vector<SystemVerification>& systems);
// One table row per claim, failures first, then equivalents, then what holds: verdict,
// label, system, kind, the paper's form and the derived (correct) one, and why. For
// `secular paper`'s report; the long form with every detail is verification_markdown.
std::string verification_table_markdown(const std::vector<SystemVerification>& systems);
// One line per claim and the counts, for the terminal.
std::string verification_text(const std::vector<SystemVerification>& systems);

}  // namespace secular
