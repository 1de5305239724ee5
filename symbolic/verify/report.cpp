#include "symbolic/verify/report.h"

#include "io/interrupt.h"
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

namespace {

// An exception of one file's verification as an error entry. `file` is the file being worked
// on when it was thrown; an InputError names its own place, a tongue its spec entry.
VerificationError to_error(const std::exception_ptr& thrown, const std::string& file) {
    VerificationError e;
    e.where.file = file;
    try {
        std::rethrow_exception(thrown);
    } catch (const InputError& x) {
        e.where = x.where();
        if (e.where.file.empty()) e.where.file = file;
        e.message = x.message();
    } catch (const TongueError& x) {
        if (!x.where().file.empty()) e.where = x.where();
        e.message = std::string("cannot analyse: ") + x.what();
    } catch (const ExpansionError& x) {
        if (!x.where().file.empty()) e.where = x.where();
        e.message = std::string("cannot expand: ") + x.what();
    } catch (const std::exception& x) {
        e.message = std::string("internal error: ") + x.what();
        e.internal = true;
    } catch (...) {
        e.message = "internal error: unknown exception";
        e.internal = true;
    }
    return e;
}

// x for x.claims.yaml: the name of a system whose spec could not be loaded.
std::string claims_stem(const std::filesystem::path& claims) {
    const std::string name = claims.filename().string();
    const std::string suffix = ".claims.yaml";
    return ends_with(name, suffix) ? name.substr(0, name.size() - suffix.size()) : name;
}

struct Prepared {
    Spec spec;
    Derivation derivation;
    Analysis analysis;
};

// The spec of a claims file, derived and analysed once per run (by path); `spec_file` names
// the file at fault while it is loaded and worked on.
const Prepared& prepare(const ClaimsFile& cf, const SpecPreparer& given, std::map<std::string, Prepared>& prepared,
                        std::string& spec_file, std::ostream* progress, const std::string& step) {
    namespace fs = std::filesystem;
    const std::string spec_path = cf.spec.lexically_normal().string();
    if (auto it = prepared.find(spec_path); it != prepared.end()) return it->second;
    if (!fs::exists(cf.spec)) throw InputError({cf.file, 0, 0}, "the spec " + spec_path + " does not exist");
    spec_file = spec_path;
    if (given) {
        if (const PreparedSpec g = given(spec_path); g.spec != nullptr) {
            return prepared.emplace(spec_path, Prepared{*g.spec, *g.derivation, *g.analysis}).first->second;
        }
    }
    if (progress != nullptr) *progress << "secular verify: " << step << spec_path << ": deriving and analysing..." << std::endl;
    Prepared p{load_spec(cf.spec), {}, {}};
    p.derivation = derive(p.spec);
    p.analysis = analyze(p.spec, p.derivation);
    return prepared.emplace(spec_path, std::move(p)).first->second;
}

}  // namespace

std::vector<SystemVerification> run_verification(const std::vector<std::string>& inputs, std::ostream* progress,
                                                 const SpecPreparer& given) {
    const std::vector<std::filesystem::path> paths = claims_files(inputs);
    std::map<std::string, Prepared> prepared;              // by spec path
    std::map<std::string, VerificationError> unprepared;  // specs that failed, by path: once per run
    std::vector<SystemVerification> systems;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string step = "[" + std::to_string(i + 1) + "/" + std::to_string(paths.size()) + "] ";
        const auto start = std::chrono::steady_clock::now();
        SystemVerification sv;
        sv.claims_file = paths[i].string();
        sv.name = claims_stem(paths[i]);
        std::string at_fault = sv.claims_file;  // the file being worked on, for an error
        std::string spec_path;
        try {
            io::check_interrupted();  // between claims files: a Ctrl-C stops the run here
            const ClaimsFile cf = load_claims(paths[i]);
            spec_path = cf.spec.lexically_normal().string();
            sv.spec_file = spec_path;
            if (auto u = unprepared.find(spec_path); u != unprepared.end()) {
                sv.error = u->second;  // its spec failed for an earlier claims file
            } else {
                const Prepared& p = prepare(cf, given, prepared, at_fault, progress, step);
                at_fault = sv.claims_file;
                sv.name = p.spec.name;
                sv.title = p.spec.title;
                if (progress != nullptr) *progress << "secular verify: " << step << cf.file << ": " << cf.claims.size() << " claims..." << std::endl;
                sv.verdicts = verify_claims(p.spec, p.derivation, p.analysis, cf);
            }
        } catch (...) {
            io::rethrow_if_interrupted();
            sv.error = to_error(std::current_exception(), at_fault);
            // Every claims file of a spec that cannot be prepared gets the same error, without a second try.
            if (!spec_path.empty() && at_fault == spec_path) unprepared.emplace(spec_path, *sv.error);
        }
        if (sv.error) {
            sv.verdicts.clear();
            if (progress != nullptr) *progress << "secular verify: " << step << sv.error->str() << " (" << sv.claims_file << " not verified)" << std::endl;
        }
        sv.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        systems.push_back(std::move(sv));
    }
    return systems;
}

std::vector<VerificationError> verification_errors(const std::vector<SystemVerification>& systems) {
    std::vector<VerificationError> out;
    for (const auto& s : systems) {
        if (s.error) out.push_back(*s.error);
    }
    return out;
}

}  // namespace secular
