#include "symbolic/verify_report.h"

#include "symbolic/markdown.h"
#include "symbolic/multiple_scales.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

namespace secular {

namespace {

using markdown::fixed;
using markdown::math_cell;
using markdown::text_cell;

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

std::string verification_table_markdown(const std::vector<SystemVerification>& systems) {
    std::ostringstream md;
    md << "| verdict | label | system | kind | the paper | derived (the correct form where it fails) | why |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const char* verdict : {"fails", "equivalent", "holds"}) {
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
                md << "| " << (v.verdict == "fails" ? "**fails**" : v.verdict) << " | `" << v.label << "` | " << v.system << " | " << v.kind
                   << " | " << paper << " | " << derived << " | " << text_cell(v.verdict == "holds" ? "" : v.detail) << " |\n";
            }
        }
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


namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::filesystem::path> claims_files(const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::vector<fs::path> out;
    for (const auto& input : inputs) {
        const fs::path p = input;
        if (!fs::exists(p)) throw InputError({input, 0, 0}, "no such file or directory");
        if (fs::is_directory(p)) {
            std::vector<fs::path> found;
            for (const auto& entry : fs::directory_iterator(p)) {
                if (entry.is_regular_file() && ends_with(entry.path().filename().string(), ".claims.yaml")) found.push_back(entry.path());
            }
            std::sort(found.begin(), found.end());
            if (found.empty()) throw InputError({input, 0, 0}, "no *.claims.yaml in this directory");
            out.insert(out.end(), found.begin(), found.end());
            continue;
        }
        const std::string name = p.filename().string();
        if (ends_with(name, ".claims.yaml")) {
            out.push_back(p);
            continue;
        }
        std::string stem = name;
        for (const std::string ext : {".yaml", ".yml"}) {
            if (ends_with(stem, ext)) stem = stem.substr(0, stem.size() - ext.size());
        }
        const fs::path claims = p.parent_path() / (stem + ".claims.yaml");
        if (!fs::exists(claims)) throw InputError({input, 0, 0}, "no claims file beside this spec (expected " + claims.string() + ")");
        out.push_back(claims);
    }
    return out;
}

}  // namespace

std::vector<SystemVerification> run_verification(const std::vector<std::string>& inputs, std::ostream* progress,
                                                 const PreparedSpecs& given) {
    namespace fs = std::filesystem;
    std::vector<ClaimsFile> files;
    for (const auto& f : claims_files(inputs)) files.push_back(load_claims(f));
    struct Prepared {
        Spec spec;
        Derivation derivation;
        Analysis analysis;
    };
    std::map<std::string, Prepared> prepared;  // by spec path
    std::vector<SystemVerification> systems;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const ClaimsFile& cf = files[i];
        const std::string spec_path = cf.spec.lexically_normal().string();
        const std::string step = "[" + std::to_string(i + 1) + "/" + std::to_string(files.size()) + "] ";
        const auto start = std::chrono::steady_clock::now();
        auto it = prepared.find(spec_path);
        if (const auto g = given.find(spec_path); it == prepared.end() && g != given.end() && g->second.spec != nullptr) {
            it = prepared.emplace(spec_path, Prepared{*g->second.spec, *g->second.derivation, *g->second.analysis}).first;
        }
        if (it == prepared.end()) {
            if (!fs::exists(cf.spec)) throw InputError({cf.file, 0, 0}, "the spec " + spec_path + " does not exist");
            if (progress != nullptr) *progress << "secular verify: " << step << spec_path << ": deriving and analysing..." << std::endl;
            Prepared p{load_spec(cf.spec), {}, {}};
            // The spec's own failures name it: a folder of specs says which one could not be expanded.
            try {
                p.derivation = derive(p.spec);
                p.analysis = analyze(p.spec, p.derivation);
            } catch (const ExpansionError& e) {
                throw ExpansionError(spec_path + ": " + e.what());
            } catch (const EngineError& e) {
                throw EngineError(spec_path + ": " + e.what());
            }
            it = prepared.emplace(spec_path, std::move(p)).first;
        }
        if (progress != nullptr) *progress << "secular verify: " << step << cf.file << ": " << cf.claims.size() << " claims..." << std::endl;
        SystemVerification sv;
        sv.name = it->second.spec.name;
        sv.title = it->second.spec.title;
        sv.spec_file = spec_path;
        sv.claims_file = cf.file;
        sv.verdicts = verify_claims(it->second.spec, it->second.derivation, it->second.analysis, cf);
        sv.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        systems.push_back(std::move(sv));
    }
    return systems;
}

}  // namespace secular
