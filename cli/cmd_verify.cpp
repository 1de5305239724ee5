// `secular verify [SPEC|DIR ...] [--report F.md] [--json F] [--strict] [--tex F] [--no-certify]`: a computed verdict on
// every claim (verify/verify.h); the work is verify/verify_session.h's VerifySession, the same as `secular paper`'s.
#include "cli/commands.h"

#include "io/output_file.h"
#include "verify/verify_session.h"

#include <algorithm>
#include <ostream>
#include <vector>

namespace secular::cli {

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
