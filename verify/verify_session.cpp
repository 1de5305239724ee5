// One verification run (verify/verify_session.h): the claims files of the inputs, the study of
// each spec, the verdicts, the certification consulted, the paper's source read.
#include "verify/verify_session.h"

#include "io/interrupt.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>

namespace secular {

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

}  // namespace

VerifySession::VerifySession(VerifySessionOptions options) : options_(std::move(options)) {}

void VerifySession::add_study(const Study& study) {
    studies_.insert_or_assign(std::filesystem::path(study.file()).lexically_normal().string(), study);
}

void VerifySession::add_certification(const std::string& system, const CertificationSummary& summary) { certifications_[system] = summary; }

const Study& VerifySession::study_for(const ClaimsFile& claims, std::string& at_fault) {
    namespace fs = std::filesystem;
    const std::string spec_path = claims.spec.lexically_normal().string();
    auto it = studies_.find(spec_path);
    if (it == studies_.end()) {
        if (!fs::exists(claims.spec)) throw InputError({claims.file, 0, 0}, "the spec " + spec_path + " does not exist");
        at_fault = spec_path;
        if (options_.progress != nullptr) *options_.progress << "secular verify: " << spec_path << ": deriving and analysing..." << std::endl;
        if (fs::is_directory(spec_path)) throw InputError({spec_path, 0, 0}, "is a directory, expected a spec file");
        it = studies_.emplace(spec_path, Study::load(spec_path, options_.study)).first;
    }
    at_fault = spec_path;
    (void)it->second.analysis();  // and the derivation it stands on: once, here, for every claim
    return it->second;
}

VerifyReport VerifySession::run(const std::vector<std::string>& inputs) {
    const std::vector<std::filesystem::path> paths = claims_files(inputs);
    std::map<std::string, VerificationError> unprepared;  // specs that failed, by path: once per run
    VerifyReport report;
    std::ostream* const progress = options_.progress;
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
                const Study& study = study_for(cf, at_fault);
                at_fault = sv.claims_file;
                sv.name = study.spec().name;
                sv.title = study.spec().title;
                if (progress != nullptr) *progress << "secular verify: " << step << cf.file << ": " << cf.claims.size() << " claims..." << std::endl;
                sv.verdicts = verify_claims(study.spec(), study.derivation(), study.analysis(), cf);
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
        report.systems.push_back(std::move(sv));
    }
    consult_certification(report.systems);
    return report;
}

// Certify each verified system not certified by the caller; a claim resting on an expansion
// that does not certify is kept apart from holds (apply_certification). A spec without a
// certify section is left as it is, and said so; a certification that cannot run (its code
// does not compile, the integration fails) certifies nothing, so its claims are told that.
void VerifySession::consult_certification(std::vector<SystemVerification>& systems) {
    std::map<std::string, CertificationSummary> by_system = certifications_;
    std::ostream* const progress = options_.progress;
    if (options_.certify) {
        for (const auto& s : systems) {
            if (s.error || s.spec_file.empty()) continue;
            const auto found = studies_.find(s.spec_file);
            if (found == studies_.end()) continue;  // never loaded: it failed before
            const Study& study = found->second;
            if (by_system.count(s.name)) continue;  // a second claims file of the same spec, or certified by the caller
            if (!study.spec().certify) {
                if (progress != nullptr) *progress << "secular verify: " << s.name << " has no certify section: its claims are not told of a certification" << std::endl;
                continue;
            }
            if (progress != nullptr) *progress << "secular verify: certifying " << s.name << std::endl;
            try {
                by_system[s.name] = certification_summary(certify(study), "secular certify " + s.spec_file);
            } catch (const InputError&) {
                throw;
            } catch (const std::exception& e) {
                by_system[s.name] = {false, std::string("the certification could not run: ") + e.what()};
            }
            if (progress != nullptr) *progress << "secular verify: " << s.name << (by_system[s.name].certified ? " certifies" : " does not certify") << std::endl;
        }
    }
    apply_certification(systems, by_system);
}

void VerifyReport::read_source(const std::filesystem::path& tex, const std::string& notes_file) {
    const TexSource source = read_tex(tex);
    quote_from_source(systems, source);
    coverage = account_labels(source, systems, notes_file.empty() ? std::map<std::string, LabelNote>{} : load_label_notes(notes_file), notes_file);
}

std::string VerifyReport::text() const { return verification_text(systems) + (coverage ? labels_text(*coverage) : std::string()); }

std::string VerifyReport::markdown() const {
    return verification_markdown(systems) + (coverage ? "\n" + labels_markdown(*coverage) : std::string());
}

nlohmann::json VerifyReport::json() const {
    nlohmann::json j = verification_json(systems);
    if (coverage) {
        j["labels"] = labels_json(*coverage);
        j["tex"] = coverage->tex;
        j["tex_problems"] = coverage->problems;
        j["summary"]["labels"] = {{"total", coverage->labels.size()},
                                  {"checked", coverage->count(LabelStatus::checked)},
                                  {"input", coverage->count(LabelStatus::input)},
                                  {"not_checkable", coverage->count(LabelStatus::not_checkable)},
                                  {"unaccounted", coverage->unaccounted()}};
    }
    return j;
}

std::string labels_file_for(const std::vector<std::string>& inputs, const std::string& given) {
    if (!given.empty()) return given;
    const std::filesystem::path first(inputs.front());
    if (std::filesystem::is_directory(first)) return find_label_notes(first);
    return find_label_notes(first.parent_path().empty() ? std::filesystem::path(".") : first.parent_path());
}

}  // namespace secular
