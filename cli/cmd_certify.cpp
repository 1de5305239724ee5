// `secular certify SPEC`: parses the options, runs study/certification.h, prints.
#include "cli/commands.h"
#include "io/output_file.h"

#include "study/certification.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace secular::cli {

namespace {

// The numbers of --eps; their rules are the library's (check_certify_eps), as for the spec's
// list and the Python module's.
std::vector<double> parse_eps_list(const std::string& text) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        try {
            std::size_t used = 0;
            const double v = std::stod(item, &used);
            if (used != item.size()) throw std::invalid_argument(item);
            out.push_back(v);
        } catch (const std::exception&) {
            throw InputError({"--eps", 0, 0}, "not a number: '" + item + "' (a comma-separated list of eps)");
        }
    }
    check_certify_eps(out, {"--eps", 0, 0});
    return out;
}

// --tolerance, a number; its rule is the library's (check_certify_tolerance).
std::optional<double> parse_tolerance(const std::string& text) {
    if (text.empty()) return std::nullopt;
    double v = 0;
    try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
        throw InputError({"--tolerance", 0, 0}, "not a number: '" + text + "'");
    }
    check_certify_tolerance(v, {"--tolerance", 0, 0});
    return v;
}

}  // namespace

int run_certify(const CertifyCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const std::vector<double> eps = command.eps.empty() ? std::vector<double>{} : parse_eps_list(command.eps);
        const std::optional<double> tolerance = parse_tolerance(command.tolerance);
        const bool tty = isatty(fileno(stderr)) != 0;
        const Study study = load_study(command.spec, study_options);
        CertifyOptions options;
        options.eps = eps;
        options.tolerance = tolerance;
        options.amplitude_equations = command.amplitude_equations;
        options.method = command.method;
        options.threads = command.threads;
        if (tty) options.progress = progress_bar(study.name(), err);
        const CertifyOutcome o = certify(study, options);
        if (tty) err << "\n";
        for (const auto& note : o.code_notes) err << "secular certify: " << note << "\n";
        for (const auto& w : o.warnings) err << "secular certify: warning: " << w << "\n";
        if (!command.json.empty()) io::write_file(command.json, o.json.dump(2) + "\n");
        out << format_certification(o.json.value("name", command.spec), o);
        if (command.strict && o.result.verdict != numeric::Certification::certified) return findings;
        return ok;
    } catch (const numeric::IntegrationError& e) {
        // A numerical failure, not a bug: where (the run and the equations, in the reason) and when.
        err << command.spec << ": numerical failure: integration failed (" << e.method() << ") at t = " << e.t() << ": " << e.reason() << "\n";
        return internal_failure;
    } catch (...) {
        return report_failure(std::current_exception(), command.spec, err);
    }
}

}  // namespace secular::cli
