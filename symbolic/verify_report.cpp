#include "symbolic/verify_report.h"

#include <iomanip>
#include <sstream>

namespace secular {

namespace {

std::string fixed(double v, int digits) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits) << v;
    return os.str();
}

// Inline math for a Markdown table cell.
std::string math_cell(const std::string& latex) {
    if (latex.empty()) return "";
    std::string s;
    for (char c : latex) {
        if (c == '|') {
            s += "\\vert ";
        } else if (c == '\n') {
            s += ' ';
        } else {
            s += c;
        }
    }
    if (s.find("\\\\") != std::string::npos) s = "\\begin{gathered}" + s + "\\end{gathered}";
    return "$" + s + "$";
}

std::string text_cell(const std::string& text) {
    std::string s;
    for (char c : text) {
        if (c == '|') {
            s += "\\|";
        } else if (c == '\n') {
            s += ' ';
        } else {
            s += c;
        }
    }
    return s;
}

void claim_section(std::ostringstream& md, const ClaimVerdict& v) {
    md << "#### `" << v.label << "` (" << v.kind << ", " << v.system << "): **" << v.verdict << "**\n\n";
    md << "| | paper | derived |\n|---|---|---|\n";
    md << "| LaTeX | " << math_cell(v.statement_latex) << " | " << math_cell(v.derived_latex) << " |\n";
    md << "| text | `" << text_cell(v.statement) << "` | " << (v.derived.empty() ? "" : "`" + text_cell(v.derived) + "`") << " |\n";
    if (!v.definitions.empty()) md << "| under | `" << text_cell(v.definitions) << "` | |\n";
    md << "\n" << v.detail << "\n";
    if (!v.note.empty()) md << "\n*Note:* " << v.note << "\n";
    md << "\n*Claim at* `" << v.location.str() << "`.\n\n";
}

}  // namespace

VerdictCounts count_verdicts(const std::vector<SystemVerification>& systems) {
    VerdictCounts c;
    for (const auto& s : systems) {
        for (const auto& v : s.verdicts) {
            if (v.verdict == "holds") ++c.holds;
            else if (v.verdict == "equivalent") ++c.equivalent;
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
       << "## Summary\n\n| system | claims | holds | equivalent | fails | time (s) |\n|---|---|---|---|---|---|\n";
    for (const auto& s : systems) {
        const VerdictCounts c = count_verdicts({s});
        md << "| " << s.name << " (`" << s.claims_file << "`) | " << c.total() << " | " << c.holds << " | " << c.equivalent << " | " << c.fails
           << " | " << fixed(s.seconds, 2) << " |\n";
    }
    md << "| **all** | " << total.total() << " | " << total.holds << " | " << total.equivalent << " | " << total.fails << " | |\n\n";
    const std::pair<const char*, const char*> groups[] = {
        {"fails", "Claims that fail"}, {"equivalent", "Claims that hold up to a transformation"}, {"holds", "Claims that hold"}};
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

nlohmann::json verification_json(const std::vector<SystemVerification>& systems) {
    nlohmann::json j;
    j["claims"] = nlohmann::json::array();
    j["systems"] = nlohmann::json::array();
    for (const auto& s : systems) {
        const VerdictCounts c = count_verdicts({s});
        j["systems"].push_back({{"name", s.name},
                                {"title", s.title},
                                {"spec", s.spec_file},
                                {"claims_file", s.claims_file},
                                {"seconds", s.seconds},
                                {"holds", c.holds},
                                {"equivalent", c.equivalent},
                                {"fails", c.fails}});
        for (const auto& v : s.verdicts) {
            j["claims"].push_back({{"label", v.label},
                                   {"kind", v.kind},
                                   {"verdict", v.verdict},
                                   {"statement", v.statement},
                                   {"derived", v.derived},
                                   {"detail", v.detail},
                                   {"system", v.system},
                                   {"latex", v.statement_latex},
                                   {"derived_latex", v.derived_latex},
                                   {"definitions", v.definitions},
                                   {"note", v.note},
                                   {"file", v.location.file},
                                   {"line", v.location.line}});
        }
    }
    const VerdictCounts t = count_verdicts(systems);
    j["summary"] = {{"claims", t.total()}, {"holds", t.holds}, {"equivalent", t.equivalent}, {"fails", t.fails}};
    return j;
}

std::string verification_text(const std::vector<SystemVerification>& systems) {
    std::ostringstream out;
    for (const auto& s : systems) {
        out << s.name << " (" << s.claims_file << "):\n";
        for (const auto& v : s.verdicts) {
            out << "  " << std::left << std::setw(11) << v.verdict << std::setw(44) << v.label << " " << v.kind << "\n";
            if (v.verdict != "holds") {
                if (!v.derived.empty()) out << "      derived: " << v.derived << "\n";
                out << "      " << v.detail << "\n";
            }
        }
    }
    const VerdictCounts t = count_verdicts(systems);
    out << t.total() << " claims: " << t.holds << " hold, " << t.equivalent << " equivalent, " << t.fails << " fail\n";
    return out.str();
}

}  // namespace secular
