// Reports of `secular verify`: Markdown for a referee (the paper's form and the derived
// form side by side, failures first, then equivalents, then what holds) and JSON for
// scripts (design.md: `claims`: [{label, kind, verdict, statement, derived, detail}]).
#pragma once

#include "symbolic/verify.h"

#include <nlohmann/json.hpp>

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

std::string verification_markdown(const std::vector<SystemVerification>& systems);
nlohmann::json verification_json(const std::vector<SystemVerification>& systems);
// One line per claim and the counts, for the terminal.
std::string verification_text(const std::vector<SystemVerification>& systems);

}  // namespace secular
