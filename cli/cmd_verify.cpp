// `secular verify [SPEC|DIR ...] [--report F.md] [--json F] [--strict]`: a computed verdict on
// every claim (symbolic/verify.h); the work is symbolic/verify_report.h's run_verification.
#include "cli/commands.h"

#include "symbolic/verify_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <vector>

namespace secular::cli {

namespace {

void write_file(const std::filesystem::path& path, const std::string& content) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << content;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

int run_verify(const std::vector<std::string>& inputs, const std::string& report, const std::string& json, bool strict,
               std::ostream& out, std::ostream& err) {
    try {
        const std::vector<SystemVerification> systems =
            run_verification(inputs.empty() ? std::vector<std::string>{"derivations"} : inputs, &err);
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
