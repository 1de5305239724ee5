// `secular verify [SPEC|DIR ...] [--report F.md] [--json F] [--strict] [--tex F] [--no-certify]`: a computed verdict on
// every claim (symbolic/verify/verify.h); the work is symbolic/verify/report.h's run_verification.
#include "cli/commands.h"
#include "cli/options.h"

#include "io/output_file.h"
#include "study/certification.h"
#include "study/study.h"
#include "symbolic/verify/labels.h"
#include "symbolic/verify/report.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <vector>

namespace secular::cli {

namespace {

// The labels file: the one given, else the one *.labels.yaml in the first folder verified (or
// beside the first file), if there is exactly one.
std::string labels_file(const std::vector<std::string>& inputs, const std::string& given) {
    if (!given.empty()) return given;
    const std::filesystem::path first(inputs.front());
    if (std::filesystem::is_directory(first)) return find_label_notes(first);
    return find_label_notes(first.parent_path().empty() ? std::filesystem::path(".") : first.parent_path());
}

// Certify each verified system; a claim resting on an expansion that does not certify is kept
// apart from holds (apply_certification). A spec without a certify section is left as it is, and
// said so; a certification that cannot run (its code does not compile, the integration fails)
// certifies nothing, so its claims are told that.
void consult_certification(std::vector<SystemVerification>& systems, const std::map<std::string, Study>& studies, std::ostream& err) {
    std::map<std::string, CertificationSummary> by_system;
    for (const auto& s : systems) {
        if (s.error || s.spec_file.empty()) continue;
        const auto found = studies.find(s.spec_file);
        if (found == studies.end()) continue;  // not prepared by run_verification: it failed before
        const Study& study = found->second;
        if (by_system.count(s.name)) continue;  // a second claims file of the same spec
        if (!study.spec().certify) {
            err << "secular verify: " << s.name << " has no certify section: its claims are not told of a certification" << std::endl;
            continue;
        }
        err << "secular verify: certifying " << s.name << std::endl;
        try {
            by_system[s.name] = certification_summary(certify(study), "secular certify " + s.spec_file);
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            by_system[s.name] = {false, std::string("the certification could not run: ") + e.what()};
        }
        err << "secular verify: " << s.name << (by_system[s.name].certified ? " certifies" : " does not certify") << std::endl;
    }
    apply_certification(systems, by_system);
}

}  // namespace

CLI::App* add_verify_command(CLI::App& app, VerifyCommand& c) {
    CLI::App* sub = app.add_subcommand("verify", "A computed verdict on every claim of the paper");
    sub->add_option("specs", c.inputs, "Spec files, claims files or folders (default: derivations/)");
    sub->add_option("--report", c.report, "Write the verdicts as Markdown to this file");
    OutputOptions output;
    output.json = &c.json;
    output.json_help = "Write the verdicts as JSON to this file";
    add_output_options(*sub, output);
    sub->add_flag("--strict", c.strict, "Exit 1 when a claim fails");
    sub->add_flag("--no-certify", c.no_certify,
                  "Do not certify the systems against their full equations first (by default a claim resting on an expansion that "
                  "does not certify is holds_uncertified, not holds: docs/claims.md)");
    sub->add_option("--tex", c.tex, "The paper's LaTeX source: account for every \\label (checked, input, not_checkable)")->check(CLI::ExistingFile);
    sub->add_option("--labels", c.labels, "The reasons for labels no claim checks (default: the *.labels.yaml beside the claims)")
        ->check(CLI::ExistingFile);
    return sub;
}

int run_verify(const VerifyCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    return run_verify(c.inputs, c.report, c.json, c.strict, c.tex, c.labels, !c.no_certify, study_options, out, err);
}

int run_verify(const std::vector<std::string>& given, const std::string& report, const std::string& json, bool strict, const std::string& tex,
               const std::string& labels, bool certify_expansions, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const std::vector<std::string> inputs = given.empty() ? std::vector<std::string>{"derivations"} : given;
        // One study per spec, derived once with the global options: the claims and the
        // certification take the same derivation.
        std::map<std::string, Study> studies;
        const SpecPreparer prepare = [&](const std::string& spec_path) {
            err << "secular verify: " << spec_path << ": deriving and analysing..." << std::endl;
            return studies.try_emplace(spec_path, load_study(spec_path, study_options)).first->second.prepared();
        };
        std::vector<SystemVerification> systems = run_verification(inputs, &err, prepare);
        if (certify_expansions) consult_certification(systems, studies, err);
        std::optional<LabelCoverage> coverage;
        if (!tex.empty()) {
            const TexSource source = read_tex(tex);
            quote_from_source(systems, source);
            const std::string notes_file = labels_file(inputs, labels);
            const auto notes = notes_file.empty() ? std::map<std::string, LabelNote>{} : load_label_notes(notes_file);
            coverage = account_labels(source, systems, notes, notes_file);
        }
        out << verification_text(systems);
        if (coverage) out << labels_text(*coverage);
        out.flush();
        if (!report.empty()) {
            io::write_file(report, verification_markdown(systems) + (coverage ? "\n" + labels_markdown(*coverage) : std::string()));
            err << "secular verify: report in " << report << std::endl;
        }
        if (!json.empty()) {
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
            io::write_file(json, j.dump(2) + "\n");
            err << "secular verify: JSON in " << json << std::endl;
        }
        // The reports are written first: a file that could not be verified does not hide the
        // others' verdicts; its status (2 input to change, 3 an engine failure) wins over --strict's 1.
        int status = ok;
        for (const auto& e : verification_errors(systems)) status = std::max(status, e.internal ? int(internal_failure) : int(bad_input));
        if (status != ok) return status;
        if (strict && count_verdicts(systems).fails > 0) return findings;
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), "", err);
    }
}

}  // namespace secular::cli
