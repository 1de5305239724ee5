// `secular verify [SPEC|DIR ...] [--report F.md] [--json F] [--strict]`: loads each spec's
// claims file (DIR: every *.claims.yaml in it; default derivations/), derives and
// analyses each spec once, and computes a verdict on every claim.
#include "cli/commands.h"

#include "symbolic/analysis.h"
#include "symbolic/claims.h"
#include "symbolic/multiple_scales.h"
#include "symbolic/verify.h"
#include "symbolic/verify_report.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <vector>

namespace secular::cli {

namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The claims files named by the arguments.
std::vector<fs::path> claims_files(const std::vector<std::string>& inputs) {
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
        // A spec: its claims file beside it.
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

void write_file(const fs::path& path, const std::string& content) {
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << content;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

int run_verify(const std::vector<std::string>& inputs_given, const std::string& report, const std::string& json, bool strict,
               std::ostream& out, std::ostream& err) {
    std::string context;
    try {
        const std::vector<std::string> inputs = inputs_given.empty() ? std::vector<std::string>{"derivations"} : inputs_given;
        const std::vector<fs::path> files = claims_files(inputs);
        // Load every claims file first: a bad one stops the run before any work.
        std::vector<ClaimsFile> claims;
        for (const auto& f : files) claims.push_back(load_claims(f));

        struct Prepared {
            Spec spec;
            Derivation derivation;
            Analysis analysis;
            double seconds = 0;
        };
        std::map<std::string, Prepared> prepared;  // by spec path
        std::vector<SystemVerification> systems;
        for (std::size_t i = 0; i < claims.size(); ++i) {
            const ClaimsFile& cf = claims[i];
            const std::string spec_path = cf.spec.lexically_normal().string();
            context = spec_path;
            const auto start = std::chrono::steady_clock::now();
            auto it = prepared.find(spec_path);
            if (it == prepared.end()) {
                if (!fs::exists(cf.spec)) throw InputError({cf.file, 0, 0}, "the spec " + spec_path + " does not exist");
                err << "secular verify: [" << i + 1 << "/" << claims.size() << "] " << spec_path << ": deriving and analysing..." << std::endl;
                Prepared p{load_spec(cf.spec), {}, {}, 0};
                p.derivation = derive(p.spec);
                p.analysis = analyze(p.spec, p.derivation);
                it = prepared.emplace(spec_path, std::move(p)).first;
            }
            err << "secular verify: [" << i + 1 << "/" << claims.size() << "] " << cf.file << ": " << cf.claims.size() << " claims..." << std::endl;
            context = cf.file;
            SystemVerification sv;
            sv.name = it->second.spec.name;
            sv.title = it->second.spec.title;
            sv.spec_file = spec_path;
            sv.claims_file = cf.file;
            sv.verdicts = verify_claims(it->second.spec, it->second.derivation, it->second.analysis, cf);
            sv.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            systems.push_back(std::move(sv));
        }
        context.clear();
        out << verification_text(systems);
        out.flush();
        if (!report.empty()) {
            write_file(report, verification_markdown(systems));
            err << "secular verify: report in " << report << std::endl;
        }
        if (!json.empty()) {
            write_file(json, verification_json(systems).dump(2) + "\n");
            err << "secular verify: JSON in " << json << std::endl;
        }
        const VerdictCounts counts = count_verdicts(systems);
        if (strict && counts.fails > 0) return findings;
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), context, err);
    }
}

}  // namespace secular::cli
