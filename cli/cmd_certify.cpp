// `secular certify SPEC`: parses the options, runs study/certification.h, prints.
#include "cli/commands.h"
#include "cli/options.h"
#include "io/output_file.h"

#include "numeric/integrator.h"
#include "study/certification.h"

#include <CLI/CLI.hpp>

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

CLI::App* add_certify_command(CLI::App& app, CertifyCommand& c) {
    CLI::App* sub = app.add_subcommand("certify", "Numerical certification of the amplitude equations");
    sub->add_option("spec", c.spec, "Spec file (YAML) with a `certify` section")->required();
    sub->add_option("--eps", c.eps, "Comma-separated list of epsilon (default: the spec's)");
    OutputOptions output;
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.format_help = "What is printed: a summary (text) or the JSON";
    output.json = &c.json;
    output.json_help = "Write the certification as JSON to this file";
    add_output_options(*sub, output);
    sub->add_option("--tolerance", c.tolerance,
                    "The largest error with the phase (relative to the slow amplitude) a certified run may have (default: the spec's "
                    "certify.tolerance, else 0.1)");
    sub->add_option("--amplitude-equations", c.amplitude_equations,
                    "Certify the amplitude equations stated in this YAML file (amplitude_equations: [\"diff(A,T1) = ...\"]) in place "
                    "of the derived ones");
    sub->add_flag("--strict", c.strict, "Exit 1 when the certification does not hold");
    sub->add_option("--threads", c.threads, "Threads computing the runs, one per eps (per rank under mpirun -n N, which spreads "
                                            "the runs over the ranks); 0: every core. The output is the same whatever the workers")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024));
    sub->add_option("--method", c.method, "Integration method of the full and amplitude equations (auto: dop853; taylor: "
                                          "Taylor's method on recurrences generated from the spec; docs/numerics.md)")
        ->capture_default_str()
        ->check(CLI::IsMember(numeric::method_names()));
    return sub;
}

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
        write_json_file(command.json, o.json);
        if (command.format == "json") {
            out << o.json.dump(2) << '\n';
        } else {
            out << format_certification(o.json.value("name", command.spec), o);
        }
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
