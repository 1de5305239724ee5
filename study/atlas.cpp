#include "study/atlas.h"
#include "study/numbers.h"

#include "io/output_file.h"
#include "numeric/certify.h"
#include "numeric/generated_integrate.h"
#include "numeric/integrator.h"
#include "plot/contour.h"
#include "plot/toolkit.h"
#include "study/certification.h"
#include "study/map_common.h"
#include "study/simulation.h"
#include "symbolic/print/tex_names.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace secular {

namespace fs = std::filesystem;

std::vector<double> MapAxis::values() const {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1));
    return v;
}

MapAxis parse_map_axis(const std::string& text, const std::string& option) {
    // NAME:LO:HI:N from the right: a name such as diff(u,t) holds no colon, but be plain.
    const auto c3 = text.rfind(':');
    const auto c2 = c3 == std::string::npos || c3 == 0 ? std::string::npos : text.rfind(':', c3 - 1);
    const auto c1 = c2 == std::string::npos || c2 == 0 ? std::string::npos : text.rfind(':', c2 - 1);
    if (c1 == std::string::npos || c1 == 0)
        throw InputError({option, 0, 0}, "expected NAME:LO:HI:N (e.g. sigma:-1:1:20), got '" + text + "'");
    MapAxis a;
    a.option = option;
    a.name = text.substr(0, c1);
    a.name.erase(std::remove(a.name.begin(), a.name.end(), ' '), a.name.end());
    const auto number = [&](const std::string& part, const char* what) {
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(v))
            throw InputError({option, 0, 0}, std::string(what) + " of '" + text + "' is not a finite number: '" + part + "'");
        return v;
    };
    a.lo = number(text.substr(c1 + 1, c2 - c1 - 1), "LO");
    a.hi = number(text.substr(c2 + 1, c3 - c2 - 1), "HI");
    const std::string count = text.substr(c3 + 1);
    if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 6)
        throw InputError({option, 0, 0}, "N of '" + text + "' must be a whole number of values (2 to 999999), got '" + count + "'");
    a.n = std::stoi(count);
    if (a.n < 2) throw InputError({option, 0, 0}, "N of '" + text + "' is " + count + ": an axis needs at least 2 values");
    if (!(a.lo < a.hi)) throw InputError({option, 0, 0}, "LO must be below HI, got '" + text + "'");
    return a;
}

namespace map_detail {

nlohmann::ordered_json workers_json(const parallel::GridRun& run) {
    const parallel::WorkersInfo w = parallel::workers_of(run);
    return {{"kind", w.kind}, {"count", w.count}};
}

std::string label(const Spec& spec, const std::string& name) {
    // diff(u,t) as du/dt: the reader's notation, not the spec's syntax.
    if (name.starts_with("diff(") && name.ends_with(")")) {
        const std::string inside = name.substr(5, name.size() - 6);
        if (const auto comma = inside.find(','); comma != std::string::npos)
            return "d" + label(spec, inside.substr(0, comma)) + "/d" + label(spec, inside.substr(comma + 1));
    }
    return figures::tex_to_enhanced(tex_name(name, spec.tex));
}

std::map<std::string, std::string> set_values(const Spec& spec, const std::vector<std::string>& set, const std::vector<const MapAxis*>& axes) {
    std::map<std::string, std::string> out;
    for (const auto& text : set) {
        auto [name, value] = parameter_assignment(text, spec);
        for (const MapAxis* a : axes)
            if (a->name == name) throw InputError({"--set", 0, 0}, name + " is the axis of " + a->option + ", which gives its values");
        out[name] = value;
    }
    return out;
}

void write_map_figure_and_json(const std::filesystem::path& dir, const std::string& name, int width, int height, const std::string& script,
                               const MapFigure& figure, MapOutcome& out) {
    figures::PlotScript plot{name, width, height, script};
    plot.size = figure.size;
    plot.formats = figure.formats;
    const figures::RenderResult rr = figures::write_figure(dir, plot, figure.render, out.files);
    out.rendered = rr.ok;
    out.render_message = rr.message;
    out.files.push_back(name + ".json");
    out.json["files"] = out.files;
    io::write_file(dir / (name + ".json"), out.json.dump(2) + "\n");
}

parallel::GridRun run_map(std::size_t count, const parallel::PointFunction& point, const parallel::GridOptions& options, const MapAxis& x,
                          const std::vector<double>& xs, const MapAxis& y, const std::vector<double>& ys,
                          const std::function<void(const std::string&)>& message, const std::string& map_name) {
    parallel::GridOptions grid = options;
    if (message && !grid.progress)
        grid.progress = parallel::progress_lines(message, map_name);
    try {
        return parallel::run_grid(count, point, grid);
    } catch (const parallel::PointFailed& e) {
        const std::size_t i = e.index() % xs.size(), j = e.index() / xs.size();
        throw e.at("at " + x.name + " = " + figures::detail::num(xs[i], 8) + ", " + y.name + " = " + figures::detail::num(ys[j], 8));
    }
}

}  // namespace map_detail

namespace {

using map_detail::label;

struct AtlasPoint {
    numeric::CertifyInput input;
    double eps = 0;
    std::vector<double> p, y0, projection;
};

void check_axis(const Spec& spec, const MapAxis& a) {
    const bool parameter = std::find(spec.parameters.begin(), spec.parameters.end(), a.name) != spec.parameters.end();
    if (a.name != spec.small_name && !parameter)
        throw InputError({a.option, 0, 0}, "'" + a.name + "' is neither a parameter of " + spec.name + " (" +
                                               (spec.parameters.empty() ? std::string("none") : map_detail::join(spec.parameters)) + ") nor its small parameter " +
                                               spec.small_name);
    if (a.name == spec.small_name && !(a.lo > 0 && a.hi <= numeric::certify_max_eps)) {
        std::ostringstream os;
        os << spec.small_name << " must lie in (0, " << numeric::certify_max_eps << "], got " << a.lo << ":" << a.hi
           << ": the expansion is asymptotic in a small " << spec.small_name;
        throw InputError({a.option, 0, 0}, os.str());
    }
}

// Where eps is on the atlas: an axis, or the one value of every point.
struct EpsPlace {
    bool x = false, y = false;
    double fixed = 0;
    [[nodiscard]] bool axis() const { return x || y; }
};

EpsPlace eps_place(const Spec& spec, const AtlasRequest& r) {
    EpsPlace e{r.x.name == spec.small_name, r.y.name == spec.small_name, 0};
    if (e.axis() && r.eps) throw InputError({"--eps", 0, 0}, spec.small_name + " is the axis of " + (e.x ? r.x.option : r.y.option) + ", which gives its values");
    if (!e.axis()) e.fixed = r.eps ? *r.eps : spec.certify->eps.empty() ? 0.1 : spec.certify->eps.front();
    return e;
}

// Each point's run, set up here on this thread (GiNaC evaluates the values), as plain numbers
// that the grid's workers integrate; the first point's predicted order and tolerance.
struct AtlasSetup {
    std::vector<AtlasPoint> points;
    PredictedOrder predicted;
    double tolerance = 0;
};

AtlasSetup atlas_setup(const Study& study, const AtlasRequest& r, const EpsPlace& at, const std::map<std::string, std::string>& set,
                       const std::vector<double>& xs, const std::vector<double>& ys) {
    AtlasSetup out;
    out.points.reserve(xs.size() * ys.size());
    for (std::size_t j = 0; j < ys.size(); ++j) {
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const double eps = at.x ? xs[i] : at.y ? ys[j] : at.fixed;
            CertifyOptions o;
            o.eps = {eps};
            o.single_eps = true;
            o.eps_where = {at.x ? "--x" : at.y ? "--y" : "--eps", 0, 0};
            o.tolerance = r.tolerance;
            for (const auto& [name, value] : set) o.parameters[name] = study.at(eps).option_value(value, "--set " + name);
            if (!at.x) o.parameters[r.x.name] = xs[i];
            if (!at.y) o.parameters[r.y.name] = ys[j];
            o.initial = r.initial;
            o.method = r.method;
            CertifySetup s = certify_setup(study, o);
            if (out.points.empty()) {
                out.predicted = s.predicted;
                out.tolerance = s.input.max_error;
                if (r.message) {
                    for (const auto& note : s.code_notes) r.message(note);
                }
            }
            out.points.push_back({std::move(s.input), eps, std::move(s.parameters.front()), std::move(s.initial.front()), std::move(s.projection.front())});
        }
    }
    return out;
}

// The order along eps, as certify fits it (least squares of log error on log eps), for each
// value of the other axis.
std::vector<double> orders_along_eps(const EpsPlace& at, const std::vector<std::vector<double>>& error, const std::vector<double>& xs,
                                     const std::vector<double>& ys) {
    std::vector<double> order;
    const std::size_t lines = at.y ? xs.size() : ys.size();
    for (std::size_t l = 0; l < lines; ++l) {
        std::vector<double> e, pe;
        for (std::size_t k = 0; k < (at.y ? ys.size() : xs.size()); ++k) {
            const std::size_t i = at.y ? l : k, j = at.y ? k : l;
            e.push_back(at.y ? ys[j] : xs[i]);
            pe.push_back(std::max(error[j][i], 1e-300));
        }
        order.push_back(numeric::fit_power(e, pe));
    }
    return order;
}

// The atlas's data (the cells, the edge) and its figure: the log10 error as an image, the
// edge of validity over it.
void write_atlas_figure(const Spec& spec, const AtlasRequest& r, const std::vector<double>& xs, const std::vector<double>& ys,
                        const std::vector<std::vector<double>>& error, const std::vector<std::vector<double>>& modulus, const figures::Grid& grid,
                        const std::vector<figures::Polyline>& edge, double tolerance, bool all_within, MapOutcome& out) {
    const std::size_t nx = xs.size(), ny = ys.size();
    const double level = std::log10(tolerance);
    const fs::path& dir = r.figure.output;
    fs::create_directories(dir / "data");
    figures::DataTable cells({r.x.name, r.y.name, "log10_error"});
    figures::DataTable csv({r.x.name, r.y.name, "error", "modulus_error"});
    for (std::size_t jj = 0; jj < ny; ++jj) {
        for (std::size_t i = 0; i < nx; ++i) {
            cells.row({xs[i], ys[jj], grid.at(static_cast<int>(i), static_cast<int>(jj))});
            csv.row({xs[i], ys[jj], error[jj][i], modulus[jj][i]});
        }
        cells.gap();
    }
    cells.write(dir / "data" / "atlas_grid.dat");
    csv.write_csv(dir / "atlas.csv");
    figures::DataTable edges({r.x.name, r.y.name});
    for (const auto& line : edge) {
        for (const auto& p : line.points) edges.row({p.x, p.y});
        edges.gap();
    }
    edges.write(dir / "data" / "atlas_edge.dat");
    out.files = {"atlas.csv", "data/atlas_grid.dat", "data/atlas_grid.csv", "data/atlas_edge.dat", "data/atlas_edge.csv"};

    std::ostringstream g;
    const std::string tol = figures::detail::num(tolerance, 3);
    g << "set encoding utf8\n";
    if (r.figure.size == figures::FigureSize::screen)
        g << "set title " << figures::quote("Validity of the asymptotics of " + spec.name + ": largest relative error over the horizon") << " noenhanced\n";
    g << "set xlabel " << figures::quote(label(spec, r.x.name)) << "\nset ylabel " << figures::quote(label(spec, r.y.name)) << "\n";
    // Each cell centred on its point, the image's edges half a cell beyond the extreme points.
    const double hx = 0.5 * (xs.back() - xs.front()) / static_cast<double>(nx - 1), hy = 0.5 * (ys.back() - ys.front()) / static_cast<double>(ny - 1);
    g << "set xrange [" << xs.front() - hx << ":" << xs.back() + hx << "]\nset yrange [" << ys.front() - hy << ":" << ys.back() + hy << "]\n";
    double lo = INFINITY, hi = -INFINITY;
    for (const double v : grid.v) {
        if (v < 299) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    if (!(lo < hi)) {
        lo = level - 1;
        hi = level + 1;
    }
    g << "set cbrange [" << std::floor(lo * 4) / 4 << ":" << std::ceil(hi * 4) / 4 << "]\n";
    g << "set cblabel " << figures::quote("log_{10} relative error") << "\n";
    // Dark where the asymptotics hold, light where they fail: readable in grey too.
    g << "set palette defined (0 '#0d0887', 0.25 '#6a00a8', 0.5 '#b12a90', 0.75 '#e16462', 1 '#fca636')\n";
    // The key in a margin of its own below the x label (gnuplot's `below` ran into it).
    // At a journal's column width the text is larger against the figure: wider margins
    // (at 8.6 cm the key hid the x label and the colour bar's label was cut off).
    const bool journal = r.figure.size != figures::FigureSize::screen;
    g << "set bmargin at screen " << (journal ? 0.25 : 0.17) << "\nset rmargin at screen " << (journal ? 0.74 : 0.84)
      << "\nset key at screen 0.5, screen " << (journal ? 0.05 : 0.035) << " center center horizontal noopaque nobox\n";
    g << "set tics out\n";
    g << "plot " << figures::quote("data/atlas_grid.dat") << " using 1:2:3 with image notitle";
    if (edge.empty()) {
        // No level curve to draw (gnuplot refuses an empty file): the key says why.
        g << ", \\\n     NaN with lines lc rgb 'black' lw 2 title "
          << figures::quote(std::string("the error stays ") + (all_within ? "below" : "above") + " the tolerance " + tol + " everywhere");
    } else {
        // White under black: the edge reads on the dark and the light colours alike.
        g << ", \\\n     " << figures::quote("data/atlas_edge.dat") << " using 1:2 with lines lc rgb 'white' lw 4 notitle, \\\n     "
          << figures::quote("data/atlas_edge.dat") << " using 1:2 with lines lc rgb 'black' lw 2 title "
          << figures::quote("error = tolerance " + tol + " (edge of validity)");
    }
    g << "\n";
    map_detail::write_map_figure_and_json(dir, "atlas", 1000, 700, g.str(), r.figure, out);
}

}  // namespace

MapOutcome atlas(const Study& study, const AtlasRequest& r) {
    const Spec& spec = study.spec();
    // The method by name first: an unknown one is the request's error, not a grid point's.
    numeric::check_method(r.method);
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: the atlas integrates over its horizon from its initial state");
    check_axis(spec, r.x);
    check_axis(spec, r.y);
    if (r.x.name == r.y.name) throw InputError({"--y", 0, 0}, "'" + r.y.name + "' is the axis of --x too: give two different axes");
    const std::map<std::string, std::string> set = map_detail::set_values(spec, r.set, {&r.x, &r.y});
    const EpsPlace at = eps_place(spec, r);
    const std::vector<double> xs = r.x.values(), ys = r.y.values();
    const std::size_t nx = xs.size(), ny = ys.size();
    const AtlasSetup setup = atlas_setup(study, r, at, set, xs, ys);
    const double tolerance = setup.tolerance;
    if (r.message) r.message("the atlas, " + std::to_string(nx) + " x " + std::to_string(ny) + " points");
    const parallel::GridRun run = map_detail::run_map(
        setup.points.size(),
        [&points = setup.points](std::size_t k) {
            const AtlasPoint& pt = points[k];
            const numeric::CertifyRun c = numeric::certify_run(pt.input, pt.eps, pt.p, pt.y0, pt.projection);
            return parallel::PointResult{c.phase_error, c.error};
        },
        r.grid, r.x, xs, r.y, ys, r.message, "the atlas");

    // Everything below from run.results alone: one place writes every output.
    std::vector<std::vector<double>> error(ny, std::vector<double>(nx)), modulus(ny, std::vector<double>(nx));
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            error[j][i] = run.results[j * nx + i].at(0);
            modulus[j][i] = run.results[j * nx + i].at(1);
        }
    }
    // The edge of validity: the level curve error = tolerance of log10(error), on the grid.
    figures::Grid grid{xs.front(), xs.back(), ys.front(), ys.back(), static_cast<int>(nx), static_cast<int>(ny), {}};
    std::size_t within = 0, counted = 0;
    double largest = 0, smallest = INFINITY;
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            const double e = error[j][i];
            // Not a number: no valid asymptotics there, drawn as beyond any tolerance.
            grid.v.push_back(std::isfinite(e) ? std::log10(std::max(e, 1e-300)) : 300.0);
            if (!std::isfinite(e)) continue;
            ++counted;
            within += e <= tolerance;
            largest = std::max(largest, e);
            smallest = std::min(smallest, e);
        }
    }
    const std::vector<figures::Polyline> edge = figures::contour(grid, std::log10(tolerance));

    MapOutcome out;
    auto& j = out.json;
    j["spec"] = spec.file;
    j["name"] = spec.name;
    j["x"] = {{"name", r.x.name}, {"values", xs}};
    j["y"] = {{"name", r.y.name}, {"values", ys}};
    j["error"] = error;
    j["modulus_error"] = modulus;
    j["tolerance"] = tolerance;
    j["within_tolerance"] = counted > 0 ? static_cast<double>(within) / static_cast<double>(counted) : 0.0;
    if (at.axis()) {
        j["order"] = orders_along_eps(at, error, xs, ys);
        j["modulus_order"] = orders_along_eps(at, modulus, xs, ys);
        j["order_along"] = at.y ? "y" : "x";
    } else {
        j["eps"] = at.fixed;
    }
    j["expected_order"] = GiNaC::ex_to<GiNaC::numeric>(setup.predicted.order).to_double();
    j["expected_order_is_lower_bound"] = setup.predicted.lower_bound;
    j["horizon"] = spec.certify->horizon;
    j["slow_timescale"] = "T" + std::to_string(setup.predicted.flow_timescale);
    j["set"] = set;
    j["initial"] = r.initial;
    nlohmann::ordered_json lines = nlohmann::ordered_json::array();
    for (const auto& line : edge) {
        nlohmann::ordered_json pts = nlohmann::ordered_json::array();
        for (const auto& p : line.points) pts.push_back({p.x, p.y});
        lines.push_back(pts);
    }
    j["edge"] = lines;
    j["method"] = r.method;
    j["workers"] = map_detail::workers_json(run);
    j["summary"] = {{"largest_error", counted > 0 ? largest : NAN}, {"smallest_error", counted > 0 ? smallest : NAN}, {"points", nx * ny}};
    if (!r.figure.output.empty()) write_atlas_figure(spec, r, xs, ys, error, modulus, grid, edge, tolerance, within == counted, out);
    return out;
}

}  // namespace secular
