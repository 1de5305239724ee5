// `secular simulate SPEC [--eps E] [--set P=V ...] [--initial Q=V ...] [--t-end T] [--rtol R]
//  [--seed-amplitude A [--seed N]] [--atol A] [--method M] [--format json|csv] [--samples N]`: parses, runs study/simulation.h,
// prints the JSON or the CSV.
#include "cli/cmd_simulate.h"

#include "cli/commands.h"
#include "cli/options.h"
#include "numeric/integrator.h"
#include "study/simulation.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <ostream>

namespace secular::cli {

namespace fs = std::filesystem;

CLI::App* add_simulate_command(CLI::App& app, SimulateCommand& c) {
    CLI::App* sub = app.add_subcommand("simulate", "Integrate the full equations");
    sub->add_option("spec", c.spec, "Spec file (YAML)")->required();
    sub->add_option("--eps", c.eps, "The small parameter (default: the first of certify.eps)");
    sub->add_option("--set", c.set, "Parameter value P=V, V a number or an expression in eps (repeatable)");
    sub->add_option("--initial", c.initial, "Initial condition Q=V or \"diff(Q,t)=V\" (repeatable; default certify.initial)");
    sub->add_option("--seed-amplitude", c.seed_amplitude, "Add a seed perturbation of this size (Euclidean norm in the full state) to the initial state");
    sub->add_option("--seed", c.seed, "The seed of the perturbation's random direction (a whole number; default 1): the same seed, the same run");
    sub->add_option("--t-end", c.t_end, "Final time (default: certify.horizon in the slowest time scale)");
    sub->add_option("--rtol", c.rtol, "Relative tolerance")->capture_default_str();
    sub->add_option("--atol", c.atol, "Absolute tolerance")->capture_default_str();
    sub->add_option("--method", c.method, "Integration method (auto: dop853 for small systems; see docs/numerics.md)")
        ->capture_default_str()
        ->check(CLI::IsMember(numeric::method_names()));
    OutputOptions output;
    output.format = &c.format;
    output.formats = {"json", "csv"};
    output.format_help = "Output format: json (final state, counts) or csv (trajectory)";
    output.json = &c.json;
    add_output_options(*sub, output);
    sub->add_option("--samples", c.samples, "Output points (csv) or energy checks (json); default ~20 per fast period")
        ->check(CLI::Range(std::size_t{2}, std::size_t{10'000'000}));
    return sub;
}

int run_simulate(const SimulateCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const Study study = load_study(c.spec, study_options);  // a missing spec, or a folder, is refused there
        SimulationRequest r;
        r.eps = c.eps;
        r.set = c.set;
        r.initial = c.initial;
        if (!c.seed_amplitude.empty()) r.seed_amplitude = finite_number(c.seed_amplitude, "--seed-amplitude");
        if (!c.seed.empty()) r.seed = seed_number(c.seed, "--seed");
        r.t_end = c.t_end;
        r.rtol = c.rtol;
        r.atol = c.atol;
        r.method = c.method;
        r.format = c.format;
        r.samples = c.samples;
        r.message = [&err](const std::string& line) { err << "secular simulate: " << line << std::endl; };
        SimulationResult result;
        try {
            result = simulate(study, r);
        } catch (const numeric::IntegrationError& e) {
            err << "secular simulate: " << c.spec << ": numerical failure: " << e.what() << '\n';
            return internal_failure;
        }
        write_json_file(c.json, result.json);
        if (c.format == "csv") {
            out << result.csv;
            err << "secular simulate: " << result.stats.method << ", " << result.stats.rhs_evals << " rhs evaluations, "
                << result.stats.steps << " steps, " << result.stats.wall_s << " s";
            if (result.energy_drift) err << ", max relative energy drift " << *result.energy_drift;
            err << '\n';
        } else {
            out << result.json.dump(2) << '\n';
        }
        out.flush();
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec, err);
    }
}

}  // namespace secular::cli
