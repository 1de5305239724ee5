// `secular verify [SPEC|DIR ...] [--report F.md] [--json F] [--strict] [--tex F] [--no-certify]`: a computed verdict on
// every claim (verify/verify.h); the work is verify/verify_session.h's VerifySession, the same as `secular paper`'s.
#include "cli/commands.h"
#include "cli/options.h"

#include "io/output_file.h"
#include "verify/verify_session.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <ostream>
#include <vector>

namespace secular::cli {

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
        VerifySession session({study_options, certify_expansions, &err});
        VerifyReport verified = session.run(inputs);
        if (!tex.empty()) verified.read_source(tex, labels_file_for(inputs, labels));
        out << verified.text();
        out.flush();
        if (!report.empty()) {
            io::write_file(report, verified.markdown());
            err << "secular verify: report in " << report << std::endl;
        }
        if (!json.empty()) {
            io::write_file(json, verified.json().dump(2) + "\n");
            err << "secular verify: JSON in " << json << std::endl;
        }
        // The reports are written first: a file that could not be verified does not hide the
        // others' verdicts; its status (2 input to change, 3 an engine failure) wins over --strict's 1.
        int status = ok;
        for (const auto& e : verification_errors(verified.systems)) status = std::max(status, e.internal ? int(internal_failure) : int(bad_input));
        if (status != ok) return status;
        if (strict && count_verdicts(verified.systems).fails > 0) return findings;
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), "", err);
    }
}

}  // namespace secular::cli
