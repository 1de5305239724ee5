#include "io/output_file.h"
#include "io/text.h"
#include "plot/toolkit.h"
#include "numeric/generated_integrate.h"
#include "study/atlas.h"
#include "study/numbers.h"
#include "study/map_common.h"
#include "study/response.h"
#include "study/simulation.h"
#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

namespace secular {

namespace fs = std::filesystem;

namespace {

using map_detail::label;
using std::numbers::pi;


double wrap(double phase) {
    const double w = std::remainder(phase, 2 * pi);
    return w;
}

double real_value(const GiNaC::ex& e, const GiNaC::exmap& numbers, const std::string& what) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(numbers, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        throw InputError({}, "basins: " + what + " = " + to_string(e) + " is not a real number at these parameters");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// An attractor of the slow flow, as the full equations should show it.
struct Attractor {
    std::string kind;        // fixed_point | limit_cycle
    double amplitude = 0;    // physical, of the first coordinate (response's measure)
    std::optional<double> phase;  // of the first amplitude in the rotating frame (fixed points)
    std::vector<double> state;    // x_1, y_1, ... of the slow flow in its rotating frame (fixed points)
    std::string text;
    std::string key;  // the figure's shorter words (the key must fit a journal's column)
};

// The fixed points of the slow flow at `values`, by `response`'s continuation over a narrow
// range of one parameter around its value, each branch's state interpolated at that value.
// Stable ones become attractors; the others are listed (a saddle bounds the basins).
void fixed_points(const Study& study, const std::map<std::string, double>& values, double eps, std::vector<Attractor>& stable,
                  std::vector<Attractor>& unstable, std::vector<std::string>& notes) {
    const Spec& spec = study.spec();
    if (spec.parameters.empty()) {
        notes.push_back("no parameter to continue the slow flow's fixed points in: none traced");
        return;
    }
    // The detuning of the frequency response when there is one, else the first parameter.
    std::string parameter = spec.parameters.front();
    for (const auto& fr : study.analysis().frequency_response) {
        parameter = fr.parameter;
        break;
    }
    const double v = values.at(parameter);
    const double h = 1e-4 * std::max(1.0, std::abs(v));
    ResponseRequest r;
    r.parameter = parameter;
    r.lo = v - h;
    r.hi = v + h;
    r.eps = eps;
    for (const auto& [name, value] : values)
        if (name != parameter) r.set[name] = value;
    ResponseOutcome o;
    try {
        o = frequency_response(study, r);
    } catch (const InputError& e) {
        notes.push_back(std::string("no fixed points of the slow flow traced: ") + e.message());
        return;
    }
    for (const auto& b : o.branches) {
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const auto& a = b.points[i];
            const auto& c = b.points[i + 1];
            if (v < std::min(a.parameter, c.parameter) || v > std::max(a.parameter, c.parameter) || a.parameter == c.parameter) continue;
            const double w = (v - a.parameter) / (c.parameter - a.parameter);
            Attractor at;
            at.kind = "fixed_point";
            at.amplitude = (1 - w) * a.amplitude + w * c.amplitude;
            for (std::size_t k = 0; k < a.state.size(); ++k) at.state.push_back((1 - w) * a.state[k] + w * c.state[k]);
            if (at.state.size() >= 2) at.phase = std::atan2(at.state[1], at.state[0]);
            // The same point on two branches (a fold split them): once.
            auto& list = b.stable && *b.stable ? stable : unstable;
            const bool seen = std::any_of(list.begin(), list.end(), [&at](const Attractor& x) {
                return std::abs(x.amplitude - at.amplitude) <= 1e-6 * (1 + at.amplitude) && (!x.phase || std::abs(wrap(*x.phase - *at.phase)) < 1e-6);
            });
            if (!seen) list.push_back(at);
            break;
        }
    }
    for (auto* list : {&stable, &unstable})
        std::sort(list->begin(), list->end(), [](const Attractor& x, const Attractor& y) { return x.amplitude < y.amplitude; });
    notes.push_back("fixed points of the slow flow by continuation in " + parameter + " over [" + text::finite_number(r.lo, 8) + ", " + text::finite_number(r.hi, 8) + "] (secular response)");
}

// The full equations from one initial state to a settled state: whole periods of the rotating
// frame's frequency, chunk by chunk, until the amplitude and the phase over the last ten periods
// stop changing. The amplitude is `response`'s (half the peak-to-peak of the coordinate), the
// phase that of (q - i q'/W) e^{-i W t} averaged over the window: for q = a cos(W t + phi) it is phi.
struct Settled {
    double amplitude = 0, phase = 0, time = 0;
    bool settled = false;
    double drift = 0;  // of the phase over the last chunk: a limit cycle's frequency differs from the frame's
};

struct Integration {
    const generated::GeneratedFlow* full = nullptr;
    std::vector<double> parameters;
    std::size_t position = 0, velocity = 1;  // of the first coordinate in the full state
    double omega = 1;                        // the frame's frequency of the first amplitude, in 1/t
    double max_time = 0;
    std::string method = "dop853";  // of the full equations (auto: dop853, as it always was here)
};

Settled settle(const Integration& in, std::vector<double> y) {
    const double period = 2 * pi / in.omega;
    constexpr int window = 10, per_period = 64, chunk_periods = 20;
    numeric::IntegratorOptions options;
    options.method = in.method;
    options.rtol = 1e-10;
    options.atol = 1e-12;
    Settled out;
    double t = 0, previous_amplitude = -1, previous_phase = 0, previous_drift = INFINITY;
    std::vector<double> q, v, times;
    while (t < in.max_time) {
        const double t1 = t + chunk_periods * period;
        times = numeric::uniform_times(t1 - window * period, t1, window * per_period + 1);
        q.clear();
        v.clear();
        numeric::integrate_flow(*in.full, in.parameters, t, t1, y, options, times, [&](double, const double* s) {
            q.push_back(s[in.position]);
            v.push_back(s[in.velocity]);
        });
        t = t1;
        std::complex<double> z = 0;
        for (std::size_t i = 0; i + 1 < times.size(); ++i)  // whole periods: the last sample is the first's next period
            z += std::complex<double>(q[i], -v[i] / in.omega) * std::exp(std::complex<double>(0, -in.omega * times[i]));
        z /= static_cast<double>(times.size() - 1);
        const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
        out.amplitude = 0.5 * (*hi - *lo);
        out.phase = std::arg(z);
        // Settled: the amplitude stopped changing, and the phase too, or it turns at a steady rate
        // (a limit cycle, whose frequency is not the frame's, or has corrections the frame lacks).
        out.drift = wrap(out.phase - previous_phase);
        if (previous_amplitude >= 0 && std::abs(out.amplitude - previous_amplitude) <= 1e-5 * out.amplitude + 1e-9 &&
            (std::abs(out.drift) <= 1e-4 || std::abs(out.drift - previous_drift) <= 1e-4)) {
            out.settled = true;
            break;
        }
        previous_amplitude = out.amplitude;
        previous_phase = out.phase;
        previous_drift = previous_amplitude >= 0 && t > chunk_periods * period ? out.drift : INFINITY;
    }
    out.time = t;
    return out;
}

// The attractor a settled state has reached: the nearest in amplitude (relative to the largest
// attractor's) and phase, within the request's match (10 % and 0.3 rad by default); -1 (other)
// when none is that near.
int identify(const Settled& s, const std::vector<Attractor>& attractors, double match_amplitude, double match_phase) {
    if (!s.settled) return -1;
    double scale = 0;
    for (const auto& a : attractors) scale = std::max(scale, a.amplitude);
    if (!(scale > 0)) scale = 1;
    int best = -1;
    double best_d = INFINITY;
    for (std::size_t k = 0; k < attractors.size(); ++k) {
        const auto& a = attractors[k];
        const double da = std::abs(s.amplitude - a.amplitude) / (match_amplitude * scale);
        // A fixed point is a state locked to the forcing: its phase stands still.
        if (a.phase && std::abs(s.drift) > 1e-3) continue;
        const double dp = a.phase ? std::abs(wrap(s.phase - *a.phase)) / match_phase : 0.0;
        const double d = std::max(da, dp);
        if (d <= 1 && d < best_d) {
            best_d = d;
            best = static_cast<int>(k);
        }
    }
    return best;
}

const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
constexpr const char* other_colour = "#c8c8c8";

// The axes: two different state components of the spec (q or diff(q,t)).
void check_basin_axes(const Spec& spec, const BasinsRequest& r) {
    std::vector<std::string> components;
    for (const auto& c : spec.physical_coordinates()) {
        components.push_back(c.name);
        components.push_back(c.derivative_name);
    }
    for (const MapAxis* a : {&r.x, &r.y}) {
        if (std::find(components.begin(), components.end(), a->name) == components.end())
            throw InputError({a->option, 0, 0}, "'" + a->name + "' is not a state component of " + spec.name + " (" + map_detail::join(components) + ")");
    }
    if (r.x.name == r.y.name) throw InputError({"--y", 0, 0}, "'" + r.y.name + "' is the axis of --x too: give two different components");
}

// The parameters: certify's, --set over them; every one must have a value.
std::map<std::string, double> basin_values(const Spec& spec, const BasinsRequest& r, const StudyNumbers& numbers_at) {
    std::map<std::string, double> values;
    if (spec.certify)
        for (const auto& [name, value] : spec.certify->parameters) values[name] = numbers_at.value(value, "the parameter " + name);
    for (const auto& [name, value] : map_detail::set_values(spec, r.set, {})) values[name] = numbers_at.option_value(value, "--set " + name);
    for (const auto& name : spec.parameters)
        if (values.count(name) == 0) throw InputError({"--set", 0, 0}, "no value for the parameter '" + name + "': give --set " + name + "=V");
    return values;
}

// The slow flow's attractors at these values: its stable fixed points (and the unstable ones,
// drawn apart) and its stable limit cycles that exist there, each with its text and key.
void find_attractors(const Study& study, const std::map<std::string, double>& values, double eps, const GiNaC::exmap& numbers,
                     std::vector<Attractor>& attractors, std::vector<Attractor>& saddles, std::vector<std::string>& notes) {
    const auto& coords = study.spec().physical_coordinates();
    fixed_points(study, values, eps, attractors, saddles, notes);
    for (const auto& cycle : study.analysis().limit_cycles) {
        if (!cycle.stable || !*cycle.stable) continue;
        const auto it = cycle.amplitude.find(coords.front().name);
        if (it == cycle.amplitude.end()) continue;
        try {
            Attractor a;
            a.kind = "limit_cycle";
            a.amplitude = real_value(it->second, numbers, "the limit cycle's amplitude");
            bool exists = a.amplitude > 0;
            for (const auto& c : cycle.conditions) exists = exists && real_value(c, numbers, "a condition of the limit cycle") >= 0;
            if (exists) attractors.push_back(a);
        } catch (const InputError&) {
            // not real at these values: no cycle here
        }
    }
    for (auto& a : attractors) {
        a.text = std::string(a.kind == "fixed_point" ? "fixed point" : "limit cycle") + ", amplitude " + text::finite_number(a.amplitude, 3) +
                 (a.phase ? ", phase " + text::finite_number(*a.phase, 3) + " rad" : std::string());
        a.key = (a.kind == "fixed_point" ? "" : "limit cycle, ") + std::string("amplitude ") + text::finite_number(a.amplitude, 3) +
                (a.phase ? ", phase " + text::finite_number(*a.phase, 3) + " rad" : std::string());
    }
    if (attractors.empty()) notes.push_back("the slow flow has no stable fixed point or limit cycle at these parameters: every point is other");
}

// The index of a named component in the generated full state.
std::size_t state_index(const generated::GeneratedFlow& full, const std::string& name) {
    const auto it = std::find(full.state.begin(), full.state.end(), name);
    if (it == full.state.end()) throw EngineError("basins: the generated full state has no " + name);
    return static_cast<std::size_t>(it - full.state.begin());
}

// The full equations' integration: the method (taylor refused here, before any point, where the
// flow has no recurrences), the parameter array, the rotating frame's frequency, the horizon.
Integration basin_integration(const Study& study, const numeric::CompiledSystem& compiled, const BasinsRequest& r, double eps,
                              const std::map<std::string, double>& values, const GiNaC::exmap& numbers) {
    const Spec& spec = study.spec();
    const Analysis& analysis = study.analysis();
    Integration in;
    in.full = &compiled.system().full();
    in.method = r.method == "auto" ? "dop853" : r.method;
    if (in.method == "taylor") numeric::check_taylor(*in.full, spec.name);
    for (const auto& name : compiled.system().parameters) {
        const std::string n(name);
        in.parameters.push_back(n == spec.small_name ? eps : values.at(n));
    }
    const auto& coords = spec.physical_coordinates();
    in.position = state_index(*in.full, coords.front().name);
    in.velocity = state_index(*in.full, coords.front().derivative_name);
    double w = 1;
    for (const auto& m : spec.leading)
        if (m.kind == ModeKind::oscillator) {
            w = real_value(m.frequency, numbers, "the leading frequency");
            break;
        }
    const int k = analysis.autonomous.timescale;
    const double frame = analysis.frame.omega.empty() ? 0.0 : real_value(analysis.frame.omega.front(), numbers, "the rotating frame's frequency");
    in.omega = w + std::pow(eps, k) * frame;
    if (!(in.omega > 0)) throw InputError({spec.file, 0, 0}, "basins: the frequency of the rotating frame is not positive at these parameters");
    in.max_time = 400 / std::pow(eps, k);
    return in;
}

// The map's cells from the grid's results: each one's attractor (-1 other), amplitude and phase.
struct BasinCells {
    std::vector<std::vector<int>> basin;
    std::vector<std::vector<double>> amplitude, phase;
    std::vector<int> counts;  // per attractor
    int others = 0, unsettled = 0;
};

BasinCells basin_cells(const parallel::GridRun& run, std::size_t nx, std::size_t ny, const std::vector<Attractor>& attractors, const BasinsRequest& r) {
    BasinCells c;
    c.basin.assign(ny, std::vector<int>(nx));
    c.amplitude.assign(ny, std::vector<double>(nx));
    c.phase.assign(ny, std::vector<double>(nx));
    c.counts.assign(attractors.size(), 0);
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            const auto& res = run.results[j * nx + i];
            Settled s{res.at(0), res.at(1), res.at(3), res.at(2) > 0, res.at(4)};
            c.amplitude[j][i] = s.amplitude;
            c.phase[j][i] = s.phase;
            c.basin[j][i] = identify(s, attractors, r.match_amplitude, r.match_phase);
            c.unsettled += !s.settled;
            if (c.basin[j][i] < 0) ++c.others;
            else ++c.counts[static_cast<std::size_t>(c.basin[j][i])];
        }
    }
    return c;
}

// The map's data and figure: each cell in its attractor's colour, each fixed point's orbit at
// leading order over its basin where the axes are the first coordinate and its rate, the key.
void write_basins_figure(const Spec& spec, const BasinsRequest& r, double eps, const std::map<std::string, double>& values, double omega,
                         const std::vector<double>& xs, const std::vector<double>& ys, const BasinCells& cells_of, const std::vector<Attractor>& attractors,
                         MapOutcome& out) {
    const std::size_t nx = xs.size(), ny = ys.size();
    const auto& coords = spec.physical_coordinates();
    const fs::path& dir = r.figure.output;
    fs::create_directories(dir / "data");
    figures::DataTable cells({r.x.name, r.y.name, "red", "green", "blue", "attractor"});
    // simulate's column names: du_dt for diff(u,t), which every CSV reader takes as it is.
    figures::DataTable csv({csv_name(r.x.name), csv_name(r.y.name), "attractor", "amplitude", "phase"});
    for (std::size_t jj = 0; jj < ny; ++jj) {
        for (std::size_t i = 0; i < nx; ++i) {
            const int b = cells_of.basin[jj][i];
            const std::string c = b < 0 ? other_colour : colours[static_cast<std::size_t>(b) % std::size(colours)];
            const auto hex = [&c](int at) { return static_cast<double>(std::stoi(c.substr(static_cast<std::size_t>(at), 2), nullptr, 16)); };
            cells.row({xs[i], ys[jj], hex(1), hex(3), hex(5), static_cast<double>(b)});
            csv.row({xs[i], ys[jj], static_cast<double>(b), cells_of.amplitude[jj][i], cells_of.phase[jj][i]});
        }
        cells.gap();
    }
    cells.write(dir / "data" / "basins_grid.dat");
    csv.write_csv(dir / "basins.csv");
    out.files = {"basins.csv", "data/basins_grid.dat", "data/basins_grid.csv"};
    std::ostringstream g;
    g << "set encoding utf8\n";
    if (r.figure.size == figures::FigureSize::screen) {
        std::string v;
        for (const auto& [name, value] : values) v += (v.empty() ? "" : ", ") + name + " = " + text::finite_number(value, 4);
        g << "set title " << figures::quote("Basins of attraction of " + spec.name + " (" + spec.small_name + " = " + text::finite_number(eps, 4) + ", " + v + ")") << " noenhanced\n";
    }
    g << "set xlabel " << figures::quote(label(spec, r.x.name)) << "\nset ylabel " << figures::quote(label(spec, r.y.name)) << "\n";
    const double hx = 0.5 * (xs.back() - xs.front()) / static_cast<double>(nx - 1), hy = 0.5 * (ys.back() - ys.front()) / static_cast<double>(ny - 1);
    g << "set xrange [" << xs.front() - hx << ":" << xs.back() + hx << "]\nset yrange [" << ys.front() - hy << ":" << ys.back() + hy << "]\n";
    // The key below the map in a margin of its own, one attractor a line, its amplitude (of the
    // first coordinate) and phase (against the forcing, in the rotating frame) from the slow
    // flow. (To the right it squeezed the map to a third of the width.)
    // At a journal's column width the text is larger against the figure: a line of the key
    // takes more of its height (at 8.6 cm the key ran into the x label).
    const bool journal = r.figure.size != figures::FigureSize::screen;
    const double key_height = (journal ? 0.062 : 0.045) * static_cast<double>(attractors.size() + 3);
    g << "set tics out\nset bmargin at screen " << 0.1 + key_height << "\nset key at screen 0.5, screen 0.015 center bottom vertical Left reverse noopaque nobox title "
      << figures::quote("attractors of the slow flow, amplitude of " + label(spec, coords.front().name)) << "\n";
    // Each fixed point's orbit, q = a cos(W t + phase), over its basin, and its state at t = 0,
    // where the axes are the first coordinate and its rate.
    const std::string q = coords.front().name, dq = coords.front().derivative_name;
    const bool phase_plane = (r.x.name == q && r.y.name == dq) || (r.x.name == dq && r.y.name == q);
    std::vector<figures::DataTable> orbits;
    if (phase_plane) {
        for (std::size_t a = 0; a < attractors.size(); ++a) {
            figures::DataTable t({r.x.name, r.y.name});
            const auto& at = attractors[a];
            if (at.phase) {
                for (int s = 0; s <= 200; ++s) {
                    const double th = *at.phase + 2 * pi * s / 200;
                    const double u = at.amplitude * std::cos(th), v = -at.amplitude * omega * std::sin(th);
                    t.row(r.x.name == q ? std::vector<double>{u, v} : std::vector<double>{v, u});
                }
            }
            const std::string file = "data/basins_orbit" + std::to_string(a + 1) + ".dat";
            t.write(dir / file);
            out.files.push_back(file);
            out.files.push_back("data/basins_orbit" + std::to_string(a + 1) + ".csv");
            orbits.push_back(std::move(t));
        }
    }
    g << "plot " << figures::quote("data/basins_grid.dat") << " using 1:2:3:4:5 with rgbimage notitle";
    for (std::size_t a = 0; a < orbits.size(); ++a) {
        if (orbits[a].rows() == 0) continue;
        const std::string file = figures::quote("data/basins_orbit" + std::to_string(a + 1) + ".dat");
        g << ", \\\n     " << file << " using 1:2 with lines lc rgb 'white' lw 5 notitle, \\\n     " << file << " using 1:2 with lines lc rgb 'black' lw 1.5 dt 1 notitle"
          << ", \\\n     " << file << " every ::0::0 using 1:2 with points pt 7 ps 1.6 lc rgb 'black' notitle";
    }
    // The key: one entry per attractor, its amplitude and phase from the slow flow.
    for (std::size_t a = 0; a < attractors.size(); ++a)
        g << ", \\\n     NaN with boxes fs solid lc rgb '" << colours[a % std::size(colours)] << "' title " << figures::quote(std::to_string(a + 1) + ": " + attractors[a].key);
    g << ", \\\n     NaN with boxes fs solid lc rgb '" << other_colour << "' title 'other'";
    if (phase_plane && !orbits.empty()) g << ", \\\n     NaN with linespoints lc rgb 'black' lw 1.5 pt 7 title 'orbit at leading order (dot: t = 0)'";
    g << "\n";
    map_detail::write_map_figure_and_json(dir, "basins", 1000, 750, g.str(), r.figure, out);
}

nlohmann::ordered_json attractor_json(const Attractor& a, int index, int points) {
    nlohmann::ordered_json o{{"index", index}, {"kind", a.kind}, {"amplitude", a.amplitude}};
    o["phase"] = a.phase ? nlohmann::ordered_json(*a.phase) : nlohmann::ordered_json(nullptr);
    o["state"] = a.state;
    if (points >= 0) o["points"] = points;
    o["text"] = a.text;
    return o;
}

}  // namespace

MapOutcome basins(const Study& study, const BasinsRequest& r) {
    const Spec& spec = study.spec();
    // The method by name first: an unknown one is the request's error, not a grid point's.
    numeric::check_method(r.method);
    check_basin_axes(spec, r);
    if (!std::isfinite(r.match_amplitude) || !(r.match_amplitude > 0) || !std::isfinite(r.match_phase) || !(r.match_phase > 0))
        throw InputError({"--match", 0, 0}, "the match of an attractor must be two positive numbers, amplitude (a fraction) and phase (radians)");
    const auto& coords = spec.physical_coordinates();
    double eps = r.eps.value_or(spec.certify && !spec.certify->eps.empty() ? spec.certify->eps.front() : 0.1);
    if (!std::isfinite(eps) || !(eps > 0)) throw InputError({"--eps", 0, 0}, spec.small_name + " must be a finite positive number");
    const StudyNumbers numbers_at = study.at(eps);
    const std::map<std::string, double> values = basin_values(spec, r, numbers_at);
    GiNaC::exmap numbers{{spec.small(), eps}};
    for (const auto& [name, value] : values) numbers[spec.symbols.at(name)] = value;

    std::vector<Attractor> attractors, saddles;
    std::vector<std::string> notes;
    find_attractors(study, values, eps, numbers, attractors, saddles, notes);

    // The full equations: the parameter array, the frame's frequency, the base state.
    const auto& compiled = study.compiled_once();  // under MPI: rank 0 compiles, the others load
    for (const auto& note : compiled.notes())
        if (r.message) r.message(note);
    const Integration in = basin_integration(study, compiled, r, eps, values, numbers);
    const std::vector<double> base = numbers_at.initial_state(r.initial, 0.0);
    std::vector<double> start(in.full->dimension(), 0.0);
    for (std::size_t i = 0; i < coords.size(); ++i) {
        start[state_index(*in.full, coords[i].name)] = base[2 * i];
        start[state_index(*in.full, coords[i].derivative_name)] = base[2 * i + 1];
    }
    const std::size_t ix = state_index(*in.full, r.x.name), iy = state_index(*in.full, r.y.name);
    const std::vector<double> xs = r.x.values(), ys = r.y.values();
    const std::size_t nx = xs.size(), ny = ys.size();
    if (r.message) r.message("the basins, " + std::to_string(nx) + " x " + std::to_string(ny) + " initial states");
    const parallel::GridRun run = map_detail::run_map(
        nx * ny,
        [&](std::size_t p) {
            std::vector<double> y = start;
            y[ix] = xs[p % nx];
            y[iy] = ys[p / nx];
            const Settled s = settle(in, y);
            return parallel::PointResult{s.amplitude, s.phase, s.settled ? 1.0 : 0.0, s.time, s.drift};
        },
        r.grid, r.x, xs, r.y, ys, r.message, "the basins");

    // Every output from run.results, in one place.
    const BasinCells cells = basin_cells(run, nx, ny, attractors, r);
    if (cells.unsettled > 0)
        notes.push_back(std::to_string(cells.unsettled) + " initial state(s) not settled within " + text::finite_number(in.max_time, 4) + " (400 slow times): counted as other");

    MapOutcome out;
    auto& j = out.json;
    j["spec"] = spec.file;
    j["name"] = spec.name;
    j["eps"] = eps;
    j["parameters"] = values;
    j["coordinate"] = coords.front().name;
    j["frame_frequency"] = in.omega;
    j["x"] = {{"name", r.x.name}, {"values", xs}};
    j["y"] = {{"name", r.y.name}, {"values", ys}};
    j["attractors"] = nlohmann::ordered_json::array();
    for (std::size_t a = 0; a < attractors.size(); ++a) j["attractors"].push_back(attractor_json(attractors[a], static_cast<int>(a), cells.counts[a]));
    j["unstable_fixed_points"] = nlohmann::ordered_json::array();
    for (const auto& s : saddles) j["unstable_fixed_points"].push_back(attractor_json(s, -1, -1));
    j["basin"] = cells.basin;  // one row per y value; the attractor's index, -1 other
    j["other_points"] = cells.others;
    j["amplitude"] = cells.amplitude;
    j["phase"] = cells.phase;
    j["tolerances"] = {{"amplitude", r.match_amplitude}, {"phase", r.match_phase}};
    j["method"] = r.method;
    j["workers"] = map_detail::workers_json(run);
    j["notes"] = notes;
    if (!r.figure.output.empty()) write_basins_figure(spec, r, eps, values, in.omega, xs, ys, cells, attractors, out);
    return out;
}

}  // namespace secular
