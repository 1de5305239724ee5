// `secular response SPEC --parameter NAME --range LO:HI [--set P=V ...] [--eps E] [--full]
//  [--over Q:LO:HI:N] [--points N] [--initial Q=V ...] [--seed-amplitude A] [--seed N] [-o DIR] [--format text|json]`:
//  parses, runs study/response.h, prints.
#include "cli/commands.h"
#include "cli/options.h"
#include "numeric/integrator.h"

#include "parallel/cluster.h"
#include "study/atlas.h"
#include "study/response.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace secular::cli {

namespace {

// LO:HI (a leading minus sign is part of the number: -1:3).
std::pair<double, double> range(const std::string& text) {
    const auto colon = text.find(':', 1);
    if (colon == std::string::npos) throw InputError({"--range", 0, 0}, "expected LO:HI, e.g. -1:3, got '" + text + "'");
    const double lo = finite_number(text.substr(0, colon), "--range"), hi = finite_number(text.substr(colon + 1), "--range");
    if (!(lo < hi)) throw InputError({"--range", 0, 0}, "expected LO < HI, got '" + text + "'");
    return {lo, hi};
}

std::string g(double v) {
    std::ostringstream os;
    os << std::setprecision(5) << v;
    return os.str();
}

// The hysteresis map (--over): per value of Q, where the sweeps differ, against the slow flow's folds there.
void print_map_text(const ResponseOutcome& o, const ResponseRequest& r, const std::string& name, std::ostream& out) {
    const auto& w = o.json.at("workers");
    out << name << ": hysteresis of the full equations in (" << o.parameter << ", " << r.over << "), " << o.parameter << " over [" << g(r.lo) << ", " << g(r.hi)
        << "] (" << r.points << " values, up and down), " << r.over << " over [" << g(r.over_lo) << ", " << g(r.over_hi) << "] (" << r.over_n
        << " values), amplitude of " << o.coordinate << ", eps = " << g(o.eps);
    for (const auto& [p, v] : o.values) out << ", " << p << " = " << g(v);
    out << "\n  " << o.json.at("hysteresis_cells").get<std::size_t>() << " of " << r.points * r.over_n << " cells with hysteresis (the sweeps' amplitudes differ by more than "
        << g(o.hysteresis_tolerance) << " of the larger); " << g(o.grid.wall_s) << " s on " << w.at("count").get<int>() << " "
        << (w.at("kind") == "mpi" ? "ranks" : "threads") << "\n";
    const double step = (r.hi - r.lo) / (r.points - 1);
    for (const auto& row : o.rows) {
        out << "    " << r.over << " = " << g(row.value) << ": ";
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t i = 0; i < row.hysteresis.size(); ++i) {
            if (!row.hysteresis[i]) continue;
            lo = std::min(lo, r.lo + step * static_cast<double>(i));
            hi = std::max(hi, r.lo + step * static_cast<double>(i));
        }
        if (lo <= hi) {
            out << "hysteresis at " << o.parameter << " in [" << g(lo) << ", " << g(hi) << "]";
        } else {
            out << "no hysteresis";
        }
        out << "; slow flow's folds: ";
        if (row.folds.empty()) out << "none";
        for (std::size_t k = 0; k < row.folds.size(); ++k) out << (k ? ", " : "") << g(row.folds[k]);
        out << '\n';
    }
    out << "  fold curves of the slow flow in (" << o.parameter << ", " << r.over << ") (" << o.fold_curves.size() << ")";
    for (const auto& c : o.fold_curves)
        if (c.cusp) out << "; cusp at " << o.parameter << " = " << std::setprecision(10) << c.cusp->p << ", " << r.over << " = " << c.cusp->q;
    out << '\n';
    for (const auto& w2 : o.warnings) out << "  warning: " << w2 << '\n';
    for (const auto& n : o.notes) out << "  note: " << n << '\n';
    if (!o.files.empty()) {
        out << "  files in " << r.output.string() << ":";
        for (const auto& f : o.files) out << ' ' << f;
        out << '\n';
    }
}

void print_text(const ResponseOutcome& o, const ResponseRequest& r, const std::string& name, std::ostream& out) {
    out << name << ": response in " << o.parameter << " over [" << g(r.lo) << ", " << g(r.hi) << "], amplitude of " << o.coordinate << ", "
        << "eps = " << g(o.eps);
    for (const auto& [p, v] : o.values) out << ", " << p << " = " << g(v);
    out << "\n  the slow flow through order " << o.order << (o.order > 1 ? " (the reconstituted flow; --order 1: the first order)" : "");
    out << "\n  branches (" << o.branches.size() << "):\n";
    for (const auto& b : o.branches) {
        const auto& f = b.points.front();
        const auto& l = b.points.back();
        const auto [lo, hi] = std::minmax_element(b.points.begin(), b.points.end(), [](const auto& x, const auto& y) { return x.parameter < y.parameter; });
        const auto [alo, ahi] = std::minmax_element(b.points.begin(), b.points.end(), [](const auto& x, const auto& y) { return x.amplitude < y.amplitude; });
        out << "    " << (b.stable ? (*b.stable ? "stable  " : "unstable") : "neutral ") << "  " << o.parameter << " " << g(f.parameter) << " -> "
            << g(l.parameter) << ", amplitude " << g(f.amplitude) << " -> " << g(l.amplitude) << "  (" << b.points.size() << " points; "
            << o.parameter << " in [" << g(lo->parameter) << ", " << g(hi->parameter) << "], amplitude in [" << g(alo->amplitude) << ", "
            << g(ahi->amplitude) << "])\n";
    }
    out << "  folds (" << o.folds.size() << "):";
    if (o.folds.empty()) out << " none";
    out << '\n';
    for (const auto& f : o.folds) out << "    " << o.parameter << " = " << std::setprecision(10) << f.parameter << ", amplitude " << f.amplitude << '\n';
    if (!o.bifurcations.empty()) out << "  stability changes that are not folds (" << o.bifurcations.size() << "):\n";
    for (const auto& b : o.bifurcations)
        out << "    " << o.parameter << " = " << std::setprecision(10) << b.parameter << ", amplitude " << b.amplitude << ": " << b.kind << '\n';
    if (r.full) {
        const auto jump = [&](const char* what, const std::optional<Jump>& j) {
            if (!j) {
                out << "  sweep " << what << ": no jump\n";
                return;
            }
            out << "  sweep " << what << ": largest jump between " << o.parameter << " = " << g(j->from) << " and " << g(j->to) << " (amplitude " << g(j->before)
                << " -> " << g(j->after) << ")";
            if (j->fold) out << ", " << g(j->grid_steps) << " grid steps from the fold at " << g(*j->fold);
            out << '\n';
        };
        jump("up", o.up_jump);
        jump("down", o.down_jump);
        if (o.compared_to_stable) {
            out << "  steady amplitudes of the sweeps: at most " << g(o.max_distance_to_stable) << " from a stable branch\n";
        } else {
            out << "  steady amplitudes of the sweeps: no stable branch to compare them with\n";
        }
        for (const auto& w : o.warnings) out << "  warning: " << w << '\n';
    }
    if (!r.curve.empty()) {
        out << "  fold curves in (" << o.parameter << ", " << r.curve << ") over " << r.curve << " in [" << g(r.curve_lo) << ", " << g(r.curve_hi) << "] ("
            << o.fold_curves.size() << "):\n";
        for (const auto& c : o.fold_curves) {
            const auto [plo, phi] = std::minmax_element(c.points.begin(), c.points.end(), [](const auto& x, const auto& y) { return x.p < y.p; });
            const auto [qlo, qhi] = std::minmax_element(c.points.begin(), c.points.end(), [](const auto& x, const auto& y) { return x.q < y.q; });
            const auto branch = std::count_if(c.points.begin(), c.points.end(), [](const auto& x) { return x.kind == "branch point"; });
            out << "    " << c.points.size() << " points, " << o.parameter << " in [" << g(plo->p) << ", " << g(phi->p) << "], " << r.curve << " in ["
                << g(qlo->q) << ", " << g(qhi->q) << "]" << (branch > 0 ? ", " + std::to_string(branch) + " branch points" : std::string()) << "\n";
            if (c.cusp)
                out << "      cusp at " << o.parameter << " = " << std::setprecision(10) << c.cusp->p << ", " << r.curve << " = " << c.cusp->q << ", amplitude "
                    << c.cusp->amplitude << "\n";
            if (c.inside)
                out << "      between its folds (" << o.parameter << " = " << g(c.inside->p) << ", " << r.curve << " = " << g(c.inside->q) << "): " << c.inside->fixed_points
                    << " fixed points, " << c.inside->stable << " stable" << (c.inside->stable >= 2 ? " (hysteresis)" : "") << "\n";
        }
    }
    for (const auto& n : o.notes) out << "  note: " << n << '\n';
    if (!o.files.empty()) {
        out << "  files in " << r.output.string() << ":";
        for (const auto& f : o.files) out << ' ' << f;
        out << '\n';
    }
}

}  // namespace

CLI::App* add_response_command(CLI::App& app, ResponseCommand& c) {
    CLI::App* sub = app.add_subcommand("response", "Frequency response by continuation of the slow flow's fixed points; --full: sweeps of the full equations");
    sub->add_option("spec", c.spec, "Spec file (YAML)")->required();
    sub->add_option("--parameter", c.parameter, "The parameter continued (e.g. sigma)")->required();
    sub->add_option("--range", c.range, "LO:HI")->required()->allow_extra_args(false);
    sub->add_option("--set", c.set, "Parameter value P=V (default: the spec's certify section)");
    sub->add_option("--eps", c.eps, "eps (default: the first of certify.eps, else 0.1)");
    sub->add_option("--coordinate", c.coordinate, "The coordinate whose amplitude is given (default: the first)");
    sub->add_flag("--full", c.full, "Also sweep the full equations up and down the range");
    sub->add_option("--initial", c.initial, "With --full: the first state, Q=V or \"diff(Q,t)=V\" (repeatable; default certify.initial, else rest)");
    sub->add_option("--seed-amplitude", c.seed_amplitude,
                    "With --full: the size of the seed perturbation that leaves a state the slow flow calls unstable (default 1e-4 of a unit slow "
                    "amplitude's; 0: never seed, only flag)");
    sub->add_option("--seed", c.seed, "With --full: the seed of the perturbations' random directions (a whole number; default 1)");
    sub->add_option("--method", c.method, "With --full: integration method of the sweeps, as certify's (auto: dop853; taylor: Taylor's method on "
                                          "recurrences generated from the spec; docs/numerics.md)")
        ->capture_default_str()
        ->check(CLI::IsMember(numeric::method_names()));
    sub->add_option("--curve", c.curve,
                    "Q:LO:HI: the fold curves in the plane of the parameter and Q (the two-parameter fold condition continued in Q, to the cusps)");
    sub->add_option("--over", c.over,
                    "Q:LO:HI:N, with --full: the sweeps at N values of Q, the map of the hysteresis in the plane of the parameter and Q against the slow "
                    "flow's fold curves (one grid point a value of Q: all the cores, and the ranks under mpirun)");
    sub->add_option("--threads", c.threads, "With --over: workers on this machine (0: every core); the output is the same for any number")
        ->capture_default_str()
        ->check(CLI::Range(0, 4096));
    sub->add_option("--order", c.order, "Slow scales of the flow continued: 1 (the first order), or all the spec carries (the default)")
        ->check(CLI::Range(1, 1000));
    sub->add_option("--points", c.points, "Grid of the sweeps")->capture_default_str()->check(CLI::Range(2, 100000));
    OutputOptions output;
    output.folder = &c.output;
    output.folder_help = "Output folder: JSON, data, gnuplot script, PNG and SVG";
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.json = &c.json;
    add_output_options(*sub, output);
    sub->add_flag("--no-render", c.no_render, "With -o: write the data, script and JSON only");
    sub->add_option("--size", c.size, "Figure size: screen, single (8.6 cm, one journal column) or double (17.8 cm)")->capture_default_str();
    sub->add_option("--images", c.images, "Image formats, of png,svg,pdf")->capture_default_str();
    sub->add_flag("--physical-axis", c.physical_axis, "A second x axis in the physical forcing frequency");
    return sub;
}

FigureLook figure_look(const std::string& size, const std::string& images) {
    FigureLook look;
    const auto s = figures::parse_figure_size(size);
    if (!s) throw InputError({"--size", 0, 0}, "expected screen, single or double, got '" + size + "'");
    look.size = *s;
    const auto f = figures::parse_image_formats(images);
    if (!f) throw InputError({"--images", 0, 0}, "expected a comma-separated list of png, svg and pdf, each once, got '" + images + "'");
    look.formats = *f;
    return look;
}

int run_response(const ResponseCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    // Under mpirun the other ranks take part in --over's grid only; the rest is rank 0's.
    if (c.over.empty() && study_options.cluster != nullptr && !study_options.cluster->root()) return ok;
    try {
        ResponseRequest r;
        r.parameter = c.parameter;
        std::tie(r.lo, r.hi) = range(c.range);
        r.set = assignments(c.set, "--set");
        if (!c.eps.empty()) r.eps = finite_number(c.eps, "--eps");
        r.coordinate = c.coordinate;
        r.full = c.full;
        r.order = c.order;
        r.points = c.points;
        r.initial = c.initial;
        if (!c.seed_amplitude.empty()) r.seed_amplitude = finite_number(c.seed_amplitude, "--seed-amplitude");
        if (!c.seed.empty()) r.seed = seed_number(c.seed, "--seed");
        r.method = c.method;
        if (!c.full && (!c.initial.empty() || !c.seed_amplitude.empty() || !c.seed.empty() || c.method != "auto"))
            throw InputError({"--full", 0, 0}, "--initial, --seed-amplitude, --seed and --method set up the sweeps of the full equations: give --full");
        if (!c.curve.empty()) {
            const auto colon = c.curve.find(':');
            if (colon == std::string::npos || colon == 0)
                throw InputError({"--curve", 0, 0}, "expected Q:LO:HI (a parameter and its range, e.g. k:0:1), got '" + c.curve + "'");
            r.curve = c.curve.substr(0, colon);
            try {
                std::tie(r.curve_lo, r.curve_hi) = range(c.curve.substr(colon + 1));
            } catch (const InputError& e) {
                throw InputError({"--curve", 0, 0}, "expected Q:LO:HI (a parameter and its range, e.g. k:0:1), got '" + c.curve + "'");
            }
        }
        if (!c.over.empty()) {
            if (!c.full) throw InputError({"--over", 0, 0}, "--over maps the sweeps of the full equations: give --full");
            const MapAxis axis = parse_map_axis(c.over, "--over");
            r.over = axis.name;
            r.over_lo = axis.lo;
            r.over_hi = axis.hi;
            r.over_n = axis.n;
            r.grid.threads = c.threads;
            r.grid.cluster = study_options.cluster;  // under mpirun: the ranks
        } else if (c.threads != 0) {
            throw InputError({"--threads", 0, 0}, "--threads sets the workers of --over's map: give --over (a sweep alone is serial: each value starts from the last)");
        }
        r.output = c.output;
        r.render = !c.no_render;
        const FigureLook look = figure_look(c.size, c.images);
        r.size = look.size;
        r.formats = look.formats;
        r.physical_axis = c.physical_axis;
        r.message = [&err](const std::string& m) { err << "secular response: " << m << '\n'; };
        const Study study = load_study(c.spec, study_options);
        const ResponseOutcome o = frequency_response(study, r);
        write_json_file(c.json, o.json);
        if (c.format == "json") {
            out << o.json.dump(2) << '\n';
        } else if (!r.over.empty()) {
            print_map_text(o, r, study.name(), out);
        } else {
            print_text(o, r, study.name(), out);
        }
        if (!r.output.empty() && r.render && !o.rendered) {
            err << "secular response: gnuplot did not render: " << o.render_message << '\n';
            return internal_failure;
        }
        return ok;
    } catch (const NumericalFailure& e) {
        err << "secular response: numerical failure: " << c.spec << ": " << e.what() << '\n';
        return internal_failure;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec, err);
    }
}

}  // namespace secular::cli
