// The verdicts of a run as the reports print them (verify/verdict_report.h).
#include "verify/verdict_report.h"

#include "symbolic/print/markdown.h"
#include "symbolic/engine/multiple_scales.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace secular {

namespace {

using markdown::fixed;
using markdown::math_cell;
using markdown::text_cell;

void claim_section(std::ostringstream& md, const ClaimVerdict& v) {
    md << "#### `" << v.label << "` (" << v.kind << ", " << v.system << "): **" << to_string(v.verdict) << "**\n\n";
    md << "| | paper | derived |\n|---|---|---|\n";
    md << "| LaTeX | " << math_cell(v.statement_latex) << " | " << math_cell(v.derived_latex) << " |\n";
    md << "| text | `" << text_cell(v.statement) << "` | " << (v.derived.empty() ? "" : "`" + text_cell(v.derived) + "`") << " |\n";
    if (!v.definitions.empty()) md << "| under | `" << text_cell(v.definitions) << "` | |\n";
    md << "\n" << v.detail << "\n";
    if (!v.note.empty()) md << "\n*Note:* " << v.note << "\n";
    if (!v.uses.empty()) {
        md << "\n*Also checks:*";
        for (const auto& u : v.uses) md << " `" << u << "`";
        md << "\n";
    }
    md << "\n*Claim at* `" << v.location.str() << "`.\n\n";
}

}  // namespace

bool rests_on_expansion(const std::string& kind) {
    static const std::set<std::string> independent{"taylor", "potential", "full_equations", "equations_of_motion", "energy_rate", "average"};
    return independent.count(kind) == 0;
}

void apply_certification(std::vector<SystemVerification>& systems, const std::map<std::string, CertificationSummary>& by_system) {
    for (auto& s : systems) {
        const auto c = by_system.find(s.name);
        if (c == by_system.end() || c->second.certified) continue;
        for (auto& v : s.verdicts) {
            if ((v.verdict != Verdict::holds && v.verdict != Verdict::equivalent) || !rests_on_expansion(v.kind)) continue;
            v.verdict = v.verdict == Verdict::holds ? Verdict::holds_uncertified : Verdict::equivalent_uncertified;
            v.detail += std::string(v.detail.empty() ? "" : " ") + "It rests on the expansion of " + s.name +
                        ", which does not certify against the full equations: " + c->second.detail;
        }
    }
}

VerdictCounts count_verdicts(const std::vector<SystemVerification>& systems) {
    VerdictCounts c;
    for (const auto& s : systems) {
        if (s.error) ++c.errors;
        for (const auto& v : s.verdicts) {
            if (v.verdict == Verdict::holds) ++c.holds;
            else if (v.verdict == Verdict::equivalent) ++c.equivalent;
            else if (v.verdict == Verdict::holds_uncertified || v.verdict == Verdict::equivalent_uncertified) ++c.uncertified;
            else ++c.fails;
        }
    }
    return c;
}

std::string verification_markdown(const std::vector<SystemVerification>& systems) {
    std::ostringstream md;
    const VerdictCounts total = count_verdicts(systems);
    md << "# Verification of the paper's claims\n\n"
       << "Each claim is encoded literally as printed (typos included) in the claims files; its verdict is computed "
          "on this run from the engine's derivation and analysis: `holds`, `equivalent` (with the transformation that "
          "maps one to the other) or `fails` (with what the engine derives instead).\n\n"
       << "A claim that holds on an expansion which does not certify against the full equations is `holds_uncertified` "
          "(`equivalent_uncertified`), counted apart (docs/claims.md).\n\n"
       << "## Summary\n\n| system | claims | holds | equivalent | fails | uncertified | time (s) |\n|---|---|---|---|---|---|---|\n";
    for (const auto& s : systems) {
        const VerdictCounts c = count_verdicts({s});
        md << "| " << s.name << " (`" << s.claims_file << "`) | ";
        if (s.error) {
            md << "**not verified** (below) | | | | | ";
        } else {
            md << c.total() << " | " << c.holds << " | " << c.equivalent << " | " << c.fails << " | " << c.uncertified << " | ";
        }
        md << fixed(s.seconds, 2) << " |\n";
    }
    md << "| **all** | " << total.total() << " | " << total.holds << " | " << total.equivalent << " | " << total.fails << " | " << total.uncertified
       << " | |\n\n";
    if (total.errors > 0) {
        md << "## Files that could not be verified\n\nTheir claims have no verdict; the other files were verified.\n\n";
        for (const auto& s : systems) {
            if (s.error) md << "- `" << text_cell(s.error->where.str()) << "`: " << text_cell(s.error->message) << " (claims `" << s.claims_file << "`)\n";
        }
        md << "\n";
    }
    const std::pair<Verdict, const char*> groups[] = {
        {Verdict::fails, "Claims that fail"},
        {Verdict::holds_uncertified, "Claims that hold on an expansion that does not certify"},
        {Verdict::equivalent_uncertified, "Claims equivalent on an expansion that does not certify"},
        {Verdict::equivalent, "Claims that hold up to a transformation"},
        {Verdict::holds, "Claims that hold"}};
    for (const auto& [verdict, title] : groups) {
        md << "## " << title << "\n\n";
        int n = 0;
        for (const auto& s : systems) {
            for (const auto& v : s.verdicts) {
                if (v.verdict != verdict) continue;
                claim_section(md, v);
                ++n;
            }
        }
        if (n == 0) md << "None.\n\n";
    }
    return md.str();
}

std::string verification_table_markdown(const std::vector<SystemVerification>& systems) {
    std::ostringstream md;
    md << "| verdict | label | system | kind | the paper | derived (the correct form where it fails) | why |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const Verdict verdict : {Verdict::fails, Verdict::holds_uncertified, Verdict::equivalent_uncertified, Verdict::equivalent, Verdict::holds}) {
        for (const auto& s : systems) {
            for (const auto& v : s.verdicts) {
                if (v.verdict != verdict) continue;
                const std::string paper = v.statement_latex.empty() ? "`" + text_cell(v.statement) + "`" : math_cell(v.statement_latex);
                std::string derived;
                if (!v.derived_latex.empty()) {
                    derived = math_cell(v.derived_latex);
                } else if (!v.derived.empty()) {
                    derived = "`" + text_cell(v.derived) + "`";
                }
                md << "| " << (v.verdict == Verdict::fails ? std::string("**fails**") : std::string(to_string(v.verdict))) << " | `" << v.label << "` | " << v.system << " | " << v.kind
                   << " | " << paper << " | " << derived << " | " << text_cell(v.verdict == Verdict::holds ? "" : v.detail) << " |\n";
            }
        }
    }
    return md.str();
}

nlohmann::json verification_json(const std::vector<SystemVerification>& systems) {
    nlohmann::json j;
    j["claims"] = nlohmann::json::array();
    j["systems"] = nlohmann::json::array();
    j["errors"] = nlohmann::json::array();
    for (const auto& s : systems) {
        const VerdictCounts c = count_verdicts({s});
        j["systems"].push_back({{"name", s.name},
                                {"title", s.title},
                                {"spec", s.spec_file},
                                {"claims_file", s.claims_file},
                                {"seconds", s.seconds},
                                {"holds", c.holds},
                                {"equivalent", c.equivalent},
                                {"fails", c.fails},
                                {"uncertified", c.uncertified},
                                {"error", s.error ? nlohmann::json(s.error->str()) : nlohmann::json(nullptr)}});
        if (s.error) {
            j["errors"].push_back({{"file", s.error->where.file},
                                   {"line", s.error->where.line},
                                   {"message", s.error->message},
                                   {"internal", s.error->internal},
                                   {"system", s.name},
                                   {"claims_file", s.claims_file}});
        }
        for (const auto& v : s.verdicts) {
            j["claims"].push_back({{"label", v.label},
                                   {"kind", v.kind},
                                   {"verdict", to_string(v.verdict)},
                                   {"statement", v.statement},
                                   {"derived", v.derived},
                                   {"detail", v.detail},
                                   {"system", v.system},
                                   {"latex", v.statement_latex},
                                   {"derived_latex", v.derived_latex},
                                   {"definitions", v.definitions},
                                   {"note", v.note},
                                   {"uses", v.uses},
                                   {"file", v.location.file},
                                   {"line", v.location.line}});
        }
    }
    const VerdictCounts t = count_verdicts(systems);
    j["summary"] = {{"claims", t.total()}, {"holds", t.holds},   {"equivalent", t.equivalent}, {"fails", t.fails},
                    {"uncertified", t.uncertified}, {"errors", t.errors}};
    return j;
}

std::string verification_text(const std::vector<SystemVerification>& systems) {
    std::ostringstream out;
    for (const auto& s : systems) {
        out << s.name << " (" << s.claims_file << "):\n";
        if (s.error) out << "  " << std::left << std::setw(11) << "error" << s.error->str() << "\n";
        for (const auto& v : s.verdicts) {
            const std::string_view verdict = to_string(v.verdict);
            out << "  " << std::left << std::setw(11) << verdict << (verdict.size() >= 11 ? " " : "") << std::setw(44) << v.label << " "
                << v.kind << "\n";
            if (v.verdict != Verdict::holds) {
                if (!v.derived.empty()) out << "      derived: " << v.derived << "\n";
                out << "      " << v.detail << "\n";
            }
        }
    }
    const VerdictCounts t = count_verdicts(systems);
    out << t.total() << " claims: " << t.holds << " hold, " << t.equivalent << " equivalent, " << t.fails << " fail";
    if (t.uncertified > 0) out << ", " << t.uncertified << " hold on an expansion that does not certify";
    if (t.errors > 0) out << "; " << t.errors << " claims file" << (t.errors == 1 ? "" : "s") << " not verified (error above)";
    out << "\n";
    return out.str();
}


std::vector<VerificationError> verification_errors(const std::vector<SystemVerification>& systems) {
    std::vector<VerificationError> out;
    for (const auto& s : systems) {
        if (s.error) out.push_back(*s.error);
    }
    return out;
}

}  // namespace secular
