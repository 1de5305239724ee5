// `secular floquet SPEC --x NAME:LO:HI --y NAME:LO:HI [--about Q=V ...] [--set P=V ...]
//  [--eps E] [--grid N] [--method rk4|taylor] [--steps N] [--tolerance T] -o DIR [--format text|json] [--json F]`: parses, runs
//  study/floquet_chart.h, prints a summary or the JSON.
#include "cli/commands.h"
#include "cli/options.h"

#include "study/floquet_chart.h"

#include <CLI/CLI.hpp>

#include <ostream>
#include <sstream>

namespace secular::cli {

namespace {

FloquetAxis axis(const std::string& text, const std::string& option) {
    // NAME:LO:HI
    const auto a = text.find(':');
    const auto b = a == std::string::npos ? a : text.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos || a == 0)
        throw InputError({option, 0, 0}, "expected NAME:LO:HI, e.g. delta1:-1:1, got '" + text + "'");
    return {text.substr(0, a), finite_number(text.substr(a + 1, b - a - 1), option), finite_number(text.substr(b + 1), option)};
}

// The text of `secular floquet`: the chart's ranges, its unstable share, the tongues drawn and the files.
void print_summary(const std::string& name, const FloquetRequest& r, const std::string& output, const FloquetOutcome& o, std::ostream& out) {
    const auto& j = o.json;
    out << name << ": Floquet chart over " << r.x.name << " in [" << r.x.lo << ", " << r.x.hi << "] and " << r.y.name << " in ["
        << r.y.lo << ", " << r.y.hi << "], " << r.grid << " x " << r.grid << " cells, " << j.at("wall_s").get<double>() << " s on "
        << j.at("workers").at("count").get<int>() << " " << (j.at("workers").at("kind") == "mpi" ? "ranks" : "threads") << "\n";
    if (j.at("method") == "taylor") {
        const auto& steps = j.at("taylor_steps_per_period");
        out << "  monodromy: taylor at tolerance " << j.at("tolerance").get<double>() << ", " << steps.at("min").get<long>() << " to "
            << steps.at("max").get<long>() << " steps a period\n";
    } else {
        out << "  monodromy: rk4, " << j.at("steps_per_period").get<int>() << " steps a period\n";
    }
    out << "  unstable: " << 100 * j.at("unstable_fraction").get<double>() << "% of the cells\n";
    for (const auto& t : j.at("tongues")) out << "  drawn over it: " << t.at("text").get<std::string>() << '\n';
    for (const auto& n : j.at("notes")) out << "  note: " << n.get<std::string>() << '\n';
    out << "  files in " << output << ": ";
    for (const auto& f : o.files) out << f << ' ';
    out << '\n';
}

}  // namespace

CLI::App* add_floquet_command(CLI::App& app, FloquetCommand& c) {
    CLI::App* sub = app.add_subcommand("floquet", "Floquet chart of the linearised full equations over two parameters (PNG, SVG, JSON)");
    sub->add_option("spec", c.spec, "Spec file (YAML)")->required();
    sub->add_option("--x", c.x, "The horizontal axis NAME:LO:HI (a parameter, or eps)")->required();
    sub->add_option("--y", c.y, "The vertical axis NAME:LO:HI")->required();
    sub->add_option("--about", c.about, "The state linearised about, Q=V or \"diff(Q,t)=V\" at t = 0 (default: the trivial state)");
    sub->add_option("--set", c.set, "Parameter value P=V (default: the spec's certify section)");
    sub->add_option("--eps", c.eps, "eps when it is not an axis (default: the first of certify.eps)");
    sub->add_option("--grid", c.grid, "Cells a side")->capture_default_str()->check(CLI::Range(2, 2000));
    sub->add_option("--method", c.method, "Integration of the variational equations over one period: rk4 (fixed steps, --steps), "
                                          "taylor (Taylor's method on recurrences generated from the spec, --tolerance; docs/taylor.md) or "
                                          "auto (rk4 when --steps is given, else taylor where the spec has the recurrences, else rk4)")
        ->capture_default_str();
    sub->add_option("--steps", c.steps, "rk4: Runge-Kutta steps per period")
        ->capture_default_str()
        ->check(CLI::Range(8, 100000))
        ->each([&c](const std::string&) { c.steps_given = true; });
    sub->add_option("--tolerance", c.tolerance, "taylor: its relative and absolute tolerance (default 1e-12)");
    OutputOptions output;
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.format_help = "What is printed: a summary (text) or the JSON";
    output.json = &c.json;
    output.folder = &c.output;
    output.folder_required = true;
    add_output_options(*sub, output);
    sub->add_option("--threads", c.threads, "Threads computing the cells (per rank under mpirun -n N, which spreads the cells over the ranks); "
                                            "0: every core. The output is the same whatever the workers")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024));
    sub->add_flag("--no-render", c.no_render, "Write the data, gnuplot script and JSON only");
    return sub;
}

int run_floquet(const FloquetCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        // The monodromy integrates the variational equations Phi' = J(t, y(t)) Phi beside the
        // state: by rk4 on fixed steps, or by Taylor's method on the recurrences the code
        // generator emits for them (numeric/floquet_system.h). Each takes its own option.
        if (c.method != "auto" && c.method != "rk4" && c.method != "taylor")
            throw InputError({"--method", 0, 0}, "floquet integrates with rk4 (fixed steps, --steps), taylor (--tolerance) or auto, got '" + c.method + "'");
        if (c.method == "auto" && c.steps_given && !c.tolerance.empty())
            throw InputError({"--tolerance", 0, 0}, "--steps asks for rk4, --tolerance for taylor: give one, or --method");
        if (c.method == "taylor" && c.steps_given)
            throw InputError({"--steps", 0, 0}, "the Runge-Kutta steps of --method rk4; taylor chooses its steps from --tolerance");
        if (c.method == "rk4" && !c.tolerance.empty())
            throw InputError({"--tolerance", 0, 0}, "the tolerance of --method taylor; rk4 takes fixed steps (--steps)");
        FloquetRequest r;
        r.method = c.method == "auto" && !c.tolerance.empty() ? "taylor" : c.method;
        if (!c.tolerance.empty()) {
            r.tolerance = finite_number(c.tolerance, "--tolerance");
            if (!(r.tolerance >= 1e-16 && r.tolerance <= 1e-3))
                throw InputError({"--tolerance", 0, 0}, "must lie in [1e-16, 1e-3], got " + c.tolerance);
        }
        r.x = axis(c.x, "--x");
        r.y = axis(c.y, "--y");
        r.about = assignments(c.about, "--about");
        r.set = assignments(c.set, "--set");
        if (!c.eps.empty()) r.eps = finite_number(c.eps, "--eps");
        r.grid = c.grid;
        r.steps = c.steps_given ? c.steps : 0;
        r.threads = c.threads;
        r.output = c.output;
        r.render = !c.no_render;
        r.message = [&err](const std::string& m) { err << "secular floquet: " << m << std::endl; };
        const Study study = load_study(c.spec, study_options);
        const FloquetOutcome o = floquet_chart(study, r);
        for (const auto& note : study.compiled().notes()) err << "secular floquet: " << note << '\n';
        const auto& j = o.json;
        write_json_file(c.json, j);
        if (c.format == "json") {
            out << j.dump(2) << '\n';
        } else {
            print_summary(study.name(), r, c.output, o, out);
        }
        if (r.render && !o.rendered) {
            err << "secular floquet: gnuplot did not render: " << o.render_message << '\n';
            return internal_failure;
        }
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec, err);
    }
}

}  // namespace secular::cli
