// `secular atlas SPEC --x P:LO:HI:N --y Q:LO:HI:N [--set P=V ...] [--initial Q=V ...]
//  [--tolerance T] [--eps E] [--method M] [-o DIR] [--format text|json]` and `secular basins SPEC
//  --set P=V ... --x COORD:LO:HI:N --y COORD:LO:HI:N [--method M] [-o DIR]`: parse, run
//  study/atlas.h, print a summary.
#include "cli/cmd_maps.h"

#include "cli/commands.h"
#include "cli/options.h"
#include "numeric/integrator.h"
#include "study/atlas.h"

#include <CLI/CLI.hpp>

#include <ostream>

namespace secular::cli {

namespace {

void add_common(CLI::App* sub, MapCommand& c) {
    sub->add_option("spec", c.spec, "Spec file (YAML)")->required();
    sub->add_option("--set", c.set, "Parameter value P=V, V a number or an expression in eps (repeatable; default: the spec's certify section)");
    OutputOptions output;
    output.folder = &c.output;
    output.folder_help = "Output folder (the image as PNG, SVG and PDF, the JSON, the CSV)";
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.format_help = "What is printed: a summary (text) or the JSON";
    output.json = &c.json;
    add_output_options(*sub, output);
    sub->add_option("--size", c.size, "Figure size: screen, single (8.6 cm, one journal column) or double (17.8 cm)")->capture_default_str();
    sub->add_option("--images", c.images, "Image formats, of png,svg,pdf")->capture_default_str();
    sub->add_option("--threads", c.threads, "Workers on this machine (0: every core); the output is the same for any number")
        ->capture_default_str()
        ->check(CLI::Range(0, 4096));
    sub->add_flag("--no-render", c.no_render, "Write the data, gnuplot script, JSON and CSV only");
}

// --method, certify's values and meaning; `what`: the equations it integrates.
void add_method(CLI::App* sub, MapCommand& c, const std::string& what) {
    sub->add_option("--method", c.method, "Integration method of " + what + ", as certify's (auto: dop853; taylor: "
                                          "Taylor's method on recurrences generated from the spec; docs/numerics.md)")
        ->capture_default_str()
        ->check(CLI::IsMember(numeric::method_names()));
}

MapFigure figure_of(const MapCommand& c) {
    MapFigure f;
    f.output = c.output;
    f.render = !c.no_render;
    const FigureLook look = figure_look(c.size, c.images);
    f.size = look.size;
    f.formats = look.formats;
    return f;
}

void print_files(const MapCommand& c, const MapOutcome& o, std::ostream& out) {
    if (c.output.empty()) return;
    out << "  files in " << c.output << ": ";
    for (const auto& f : o.files) out << f << ' ';
    out << '\n';
}

}  // namespace

CLI::App* add_atlas_command(CLI::App& app, MapCommand& c) {
    CLI::App* sub = app.add_subcommand("atlas", "Validity map: the error of the asymptotics against the full equations over two of the parameters and eps");
    sub->add_option("--x", c.x, "The horizontal axis P:LO:HI:N (a parameter, or eps), N values")->required();
    sub->add_option("--y", c.y, "The vertical axis Q:LO:HI:N")->required();
    sub->add_option("--initial", c.initial, "Initial condition Q=V or \"diff(Q,t)=V\" (repeatable; default certify.initial)");
    sub->add_option("--tolerance", c.tolerance, "The error drawn as the edge of validity (default: certify.tolerance, else 0.1)");
    sub->add_option("--eps", c.eps, "eps when it is not an axis (default: the first of certify.eps)");
    add_method(sub, c, "the full and the amplitude equations");
    add_common(sub, c);
    return sub;
}

CLI::App* add_basins_command(CLI::App& app, MapCommand& c) {
    CLI::App* sub = app.add_subcommand("basins", "Which attractor each initial state of the full equations reaches");
    sub->add_option("--x", c.x, "The horizontal axis COORD:LO:HI:N (a coordinate, or \"diff(q,t)\")")->required();
    sub->add_option("--y", c.y, "The vertical axis COORD:LO:HI:N")->required();
    sub->add_option("--initial", c.initial, "The other state components Q=V (default certify.initial, else 0)");
    sub->add_option("--eps", c.eps, "The small parameter (default: the first of certify.eps)");
    sub->add_option("--match", c.match,
                    "A:PHASE, how near a settled state must be to an attractor to reach it: in amplitude a fraction of the largest "
                    "attractor's, in phase radians (default 0.1:0.3)");
    add_method(sub, c, "the full equations");
    add_common(sub, c);
    return sub;
}

int run_atlas(const MapCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        AtlasRequest r;
        r.x = parse_map_axis(c.x, "--x");
        r.y = parse_map_axis(c.y, "--y");
        r.set = c.set;
        r.initial = c.initial;
        r.method = c.method;
        if (!c.tolerance.empty()) r.tolerance = finite_number(c.tolerance, "--tolerance");
        if (!c.eps.empty()) r.eps = finite_number(c.eps, "--eps");
        r.figure = figure_of(c);
        r.grid.threads = c.threads;
        r.grid.cluster = study_options.cluster;  // under mpirun: the ranks
        r.message = [&err](const std::string& m) { err << "secular atlas: " << m << std::endl; };
        const Study study = load_study(c.spec, study_options);
        const MapOutcome o = atlas(study, r);
        const auto& j = o.json;
        write_json_file(c.json, j);
        if (c.format == "json") {
            out << j.dump(2) << '\n';
        } else {
            const auto& s = j.at("summary");
            out << study.name() << ": atlas over " << r.x.name << " in [" << r.x.lo << ", " << r.x.hi << "] (" << r.x.n << ") and " << r.y.name << " in ["
                << r.y.lo << ", " << r.y.hi << "] (" << r.y.n << "), " << j.at("workers").at("count").get<int>() << " worker(s)\n";
            out << "  largest relative error " << s.at("largest_error").get<double>() << ", smallest " << s.at("smallest_error").get<double>() << "; tolerance "
                << j.at("tolerance").get<double>() << ": " << 100 * j.at("within_tolerance").get<double>() << "% of the points within\n";
            if (j.contains("order")) {
                out << "  fitted order along " << study.spec().small_name << " (expected " << (j.at("expected_order_is_lower_bound").get<bool>() ? ">= " : "")
                    << j.at("expected_order").get<double>() << "):";
                for (const auto& v : j.at("order")) out << ' ' << v.get<double>();
                out << '\n';
            }
            out << "  edge of validity: " << j.at("edge").size() << " curve(s)\n";
            print_files(c, o, out);
        }
        if (!c.output.empty() && r.figure.render && !o.rendered) {
            err << "secular atlas: gnuplot did not render: " << o.render_message << '\n';
            return internal_failure;
        }
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec, err);
    }
}

int run_basins(const MapCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        BasinsRequest r;
        r.x = parse_map_axis(c.x, "--x");
        r.y = parse_map_axis(c.y, "--y");
        r.set = c.set;
        r.initial = c.initial;
        r.method = c.method;
        if (!c.eps.empty()) r.eps = finite_number(c.eps, "--eps");
        if (!c.match.empty()) {
            const auto colon = c.match.find(':');
            if (colon == std::string::npos) throw InputError({"--match", 0, 0}, "expected A:PHASE, e.g. 0.05:0.2, got '" + c.match + "'");
            r.match_amplitude = finite_number(c.match.substr(0, colon), "--match");
            r.match_phase = finite_number(c.match.substr(colon + 1), "--match");
        }
        r.figure = figure_of(c);
        r.grid.threads = c.threads;
        r.grid.cluster = study_options.cluster;  // under mpirun: the ranks
        r.message = [&err](const std::string& m) { err << "secular basins: " << m << std::endl; };
        const Study study = load_study(c.spec, study_options);
        const MapOutcome o = basins(study, r);
        const auto& j = o.json;
        write_json_file(c.json, j);
        if (c.format == "json") {
            out << j.dump(2) << '\n';
        } else {
            out << study.name() << ": basins over " << r.x.name << " in [" << r.x.lo << ", " << r.x.hi << "] (" << r.x.n << ") and " << r.y.name << " in ["
                << r.y.lo << ", " << r.y.hi << "] (" << r.y.n << "), " << j.at("workers").at("count").get<int>() << " worker(s)\n";
            for (const auto& a : j.at("attractors")) {
                out << "  attractor " << a.at("index").get<int>() + 1 << ": " << a.at("text").get<std::string>() << ", " << a.at("points").get<int>() << " point(s)\n";
            }
            out << "  other: " << j.at("other_points").get<int>() << " point(s)\n";
            print_files(c, o, out);
        }
        if (!c.output.empty() && r.figure.render && !o.rendered) {
            err << "secular basins: gnuplot did not render: " << o.render_message << '\n';
            return internal_failure;
        }
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec, err);
    }
}

}  // namespace secular::cli
