// `secular certify SPEC`: parses the options, runs study/certification.h, prints.
#include "cli/commands.h"
#include "io/output_file.h"

#include "study/certification.h"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace secular::cli {

namespace {

std::vector<double> parse_eps_list(const std::string& text) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        try {
            std::size_t used = 0;
            const double v = std::stod(item, &used);
            if (used != item.size() || !(v > 0 && v < 1)) throw std::invalid_argument(item);
            out.push_back(v);
        } catch (const std::exception&) {
            throw InputError({"--eps", 0, 0}, "not a number in (0, 1): '" + item + "'");
        }
    }
    if (out.size() < 2) throw InputError({"--eps", 0, 0}, "give at least two values of eps, comma-separated");
    return out;
}

}  // namespace

int run_certify(const CertifyCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const std::vector<double> eps = command.eps.empty() ? std::vector<double>{} : parse_eps_list(command.eps);
        const bool tty = isatty(fileno(stderr)) != 0;
        const Study study = load_study(command.spec, study_options);
        CertifyOptions options;
        options.eps = eps;
        if (tty) options.progress = progress_bar(study.name(), err);
        const CertifyOutcome o = certify(study, options);
        if (tty) err << "\n";
        for (const auto& note : study.compiled().notes()) err << "secular certify: " << note << "\n";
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
