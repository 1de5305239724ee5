// `secular verify [SPEC|DIR ...] [--report F.md] [--json F] [--format text|json] [--strict] [--tex F] [--no-certify]`: a computed verdict on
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
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.format_help = "What is printed: the verdicts as text, or their JSON (what --json writes)";
    output.json = &c.json;
    output.json_help = "Write the verdicts as JSON to this file, whatever --format";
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
    try {
        const std::vector<std::string> inputs = c.inputs.empty() ? std::vector<std::string>{"derivations"} : c.inputs;
        // One study per spec, derived once with the global options: the claims and the
        // certification take the same derivation.
        VerifySession session({study_options, !c.no_certify, &err});
        VerifyReport verified = session.run(inputs);
        if (!c.tex.empty()) verified.read_source(c.tex, labels_file_for(inputs, c.labels));
        if (c.format == "json") {
            out << verified.json().dump(2) << '\n';
        } else {
            out << verified.text();
        }
        out.flush();
        if (!c.report.empty()) {
            io::write_file(c.report, verified.markdown());
            err << "secular verify: report in " << c.report << std::endl;
        }
        if (!c.json.empty()) {
            write_json_file(c.json, verified.json());
            err << "secular verify: JSON in " << c.json << std::endl;
        }
        // The reports are written first: a file that could not be verified does not hide the
        // others' verdicts; its status (2 input to change, 3 an engine failure) wins over --strict's 1.
        int status = ok;
        for (const auto& e : verification_errors(verified.systems)) status = std::max(status, e.internal ? int(internal_failure) : int(bad_input));
        if (status != ok) return status;
        if (c.strict && count_verdicts(verified.systems).fails > 0) return findings;
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), "", err);
    }
}

}  // namespace secular::cli
