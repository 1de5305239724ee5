#include "study/floquet_chart.h"
#include "study/numbers.h"

#include "symbolic/algebra/frequencies.h"

#include "io/output_file.h"
#include "numeric/floquet_system.h"
#include "numeric/generated_integrate.h"
#include "plot/toolkit.h"
#include "plot/gnuplot.h"
#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <numeric>
#include <sstream>

namespace secular {

namespace {

using GiNaC::ex;

// The frequencies of the explicit time dependence: the coefficients of t in the arguments of
// sin, cos and exp (exp(I w t) and exp(w t) alike: the latter is rejected as not periodic).
struct TimeDependence {
    std::vector<ex> frequencies;  // in eps and the parameters
};

void collect(const ex& e, const GiNaC::realsymbol& t, std::vector<ex>& frequencies, const SourceLocation& where) {
    if (GiNaC::is_a<GiNaC::function>(e) && e.has(t)) {
        const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        if (name != "sin" && name != "cos" && name != "exp")
            throw InputError(where, "floquet: the equations depend on the time through " + name + "(): not periodic");
        const ex arg = e.op(0);
        ex w, phase;
        if (!linear_in(arg, t, w, phase)) throw InputError(where, "floquet: the argument " + to_string(arg) + " is not linear in time");
        if (name == "exp") {
            // exp(I w t + ...): periodic only for an imaginary exponent.
            w = (w / GiNaC::I).expand();
            if (w.has(GiNaC::I)) throw InputError(where, "floquet: exp(" + to_string(arg) + ") is not periodic in time");
        }
        frequencies.push_back(w);
        return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), t, frequencies, where);
}

TimeDependence time_dependence(const Spec& spec) {
    TimeDependence td;
    const GiNaC::realsymbol t = spec.time();
    for (const auto& c : spec.physical_coordinates()) {
        std::vector<ex> found;
        collect(c.rhs, t, found, c.rhs_where);
        // Anything else in t (t*u, t^2) is not periodic.
        ex rest = c.rhs;
        GiNaC::exmap blank;
        for (auto it = c.rhs.preorder_begin(); it != c.rhs.preorder_end(); ++it) {
            if (GiNaC::is_a<GiNaC::function>(*it) && it->has(t)) blank[*it] = 0;
        }
        rest = rest.subs(blank, GiNaC::subs_options::no_pattern);
        if (rest.has(t)) throw InputError(c.rhs_where, "floquet: the equation of " + c.name + " depends on the time other than periodically");
        td.frequencies.insert(td.frequencies.end(), found.begin(), found.end());
    }
    return td;
}

double value_by_name(const ex& e, const std::map<std::string, double>& values, const std::string& what) {
    GiNaC::exmap m;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        const std::string name = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
        const auto v = values.find(name);
        if (v == values.end()) throw InputError({}, "floquet: " + what + " depends on '" + name + "', which has no value");
        m[*it] = v->second;
    }
    const ex r = GiNaC::evalf(e.subs(m, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(r) || !GiNaC::ex_to<GiNaC::numeric>(r).is_real())
        throw InputError({}, "floquet: " + what + " is not a real number: " + to_string(r));
    return GiNaC::ex_to<GiNaC::numeric>(r).to_double();
}

// p/q ~ x with q <= 1000 (continued fractions); false when no such fraction is within 1e-9.
bool rational(double x, long& p, long& q) {
    long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
    double r = x;
    for (int k = 0; k < 40; ++k) {
        const double a = std::floor(r);
        const long ai = static_cast<long>(a);
        const long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
        if (q2 > 1000) break;
        p0 = p1, q0 = q1, p1 = p2, q1 = q2;
        if (std::abs(static_cast<double>(p1) / static_cast<double>(q1) - x) <= 1e-9 * std::max(1.0, std::abs(x))) {
            p = p1;
            q = q1;
            return true;
        }
        if (r - a < 1e-15) break;
        r = 1 / (r - a);
    }
    return false;
}

// 2 pi / gcd of the frequencies (absolute values, zeros dropped); NaN when incommensurate.
double period_of(const std::vector<double>& w, double fallback) {
    std::vector<double> f;
    for (const double x : w) {
        if (std::abs(x) > 1e-14) f.push_back(std::abs(x));
    }
    if (f.empty()) return fallback;
    long lcm = 1;
    for (const double x : f) {
        long p = 0, q = 1;
        if (!rational(x / f.front(), p, q)) return std::numeric_limits<double>::quiet_NaN();
        lcm = std::lcm(lcm, q);
    }
    return 2 * std::numbers::pi * static_cast<double>(lcm) / f.front();
}

std::vector<double> linspace(double lo, double hi, int n) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    return v;
}


// The chart's parameters: the axes' places in the generated code's parameter array (eps first,
// then the spec's), and every other parameter's value (--set, else the certify section at the
// reference eps: the middle of its axis when eps is one).
struct ChartSetup {
    std::vector<std::string> names;
    std::size_t ix = 0, iy = 0;
    std::map<std::string, double> values;
    std::vector<double> parameters;  // in the order of `names`, the axes' entries 0
};

ChartSetup chart_setup(const Study& study, const FloquetRequest& r) {
    const Spec& spec = study.spec();
    ChartSetup c;
    c.names = {spec.small_name};
    c.names.insert(c.names.end(), spec.parameters.begin(), spec.parameters.end());
    auto index_of = [&](const std::string& name, const std::string& option) {
        const auto it = std::find(c.names.begin(), c.names.end(), name);
        if (it == c.names.end()) {
            std::string known;
            for (const auto& n : c.names) known += (known.empty() ? "" : ", ") + n;
            throw InputError({option, 0, 0}, "'" + name + "' is not a parameter of " + spec.file + " (its parameters: " + known + ")");
        }
        return static_cast<std::size_t>(it - c.names.begin());
    };
    c.ix = index_of(r.x.name, "--x");
    c.iy = index_of(r.y.name, "--y");
    if (c.ix == c.iy) throw InputError({"--y", 0, 0}, "the two axes must be different parameters");
    if (!(r.x.hi > r.x.lo) || !(r.y.hi > r.y.lo)) throw InputError({"--x", 0, 0}, "each axis needs LO < HI");
    if (r.grid < 2 || r.grid > 2000) throw InputError({"--grid", 0, 0}, "the grid must have 2 to 2000 cells a side");
    for (const auto& [name, value] : r.set) {
        (void)index_of(name, "--set");
        if (!std::isfinite(value)) throw InputError({"--set", 0, 0}, "the value of " + name + " is not finite");
    }
    const bool eps_axis = c.ix == 0 || c.iy == 0;
    double eps = r.eps;
    if (!eps_axis && std::isnan(eps)) {
        if (const auto it = r.set.find(spec.small_name); it != r.set.end()) eps = it->second;
        else if (spec.certify && !spec.certify->eps.empty()) eps = spec.certify->eps.front();
        else throw InputError({"--eps", 0, 0}, "give eps (--eps, or --set " + spec.small_name + "=V): the spec has no certify section");
    }
    const double eps_reference = eps_axis ? (c.ix == 0 ? 0.5 * (r.x.lo + r.x.hi) : 0.5 * (r.y.lo + r.y.hi)) : eps;
    c.values = {{spec.small_name, eps_reference}};
    const StudyNumbers reference = study.at(eps_reference);
    for (const auto& p : spec.parameters) {
        if (const auto it = r.set.find(p); it != r.set.end()) {
            c.values[p] = it->second;
        } else if (spec.certify && spec.certify->parameters.count(p)) {
            c.values[p] = reference.value(spec.certify->parameters.at(p), "the parameter " + p);
        } else if (p != r.x.name && p != r.y.name) {
            throw InputError({"--set", 0, 0}, "no value for the parameter '" + p + "': give --set " + p + "=V");
        }
    }
    for (const auto& n : c.names) c.parameters.push_back(c.values.count(n) ? c.values.at(n) : 0.0);
    return c;
}

// The full state at t = 0 linearised about: --about over the trivial state.
std::vector<double> about_state(const generated::GeneratedFlow& full, const FloquetRequest& r, const Spec& spec) {
    std::vector<double> about(full.dimension(), 0.0);
    for (const auto& [name, value] : r.about) {
        const auto it = std::find(full.state.begin(), full.state.end(), name);
        if (it == full.state.end()) throw InputError({"--about", 0, 0}, "'" + name + "' is not a coordinate or velocity of " + spec.file);
        about[static_cast<std::size_t>(it - full.state.begin())] = value;
    }
    return about;
}

// The monodromy's integration, resolved (auto) and checked before any cell.
floquet::MonodromyMethod monodromy_of(const generated::GeneratedFlow& full, const FloquetRequest& r, const Spec& spec, std::vector<std::string>& notes) {
    floquet::MonodromyMethod monodromy{.method = r.method, .steps = r.steps > 0 ? r.steps : 256, .tolerance = r.tolerance};
    if (r.method == "auto") {
        monodromy.method = r.steps > 0 || !full.has_variational_taylor() ? "rk4" : "taylor";
        if (r.steps <= 0 && !full.has_variational_taylor())
            notes.push_back("the monodromy by rk4: the variational equations have no Taylor recurrences (" + numeric::variational_taylor_refusal(full) + ")");
    }
    if (const std::string why = numeric::variational_taylor_refusal(full); monodromy.method == "taylor" && !why.empty()) {
        throw InputError({"--method", 0, 0}, "taylor cannot integrate the variational equations of " + spec.name + ": " + why + "; use --method rk4");
    }
    try {
        floquet::check_monodromy(full, monodromy);
    } catch (const std::invalid_argument& e) {
        throw InputError({"--method", 0, 0}, e.what());
    }
    return monodromy;
}

// The lowest leading frequency at these values (0: none is an oscillator's).
double lowest_leading_frequency(const Spec& spec, const std::map<std::string, double>& values) {
    double lowest = 0;
    for (const auto& l : spec.leading) {
        const double w = l.kind == ModeKind::oscillator ? frequency_value(l.frequency, values).value_or(0) : 0;
        if (w > 0) lowest = lowest > 0 ? std::min(lowest, w) : w;
    }
    return lowest;
}

// The period of each cell (row-major, y outer): that of the forcing frequencies there, once
// when they do not move with the axes; NaN where they are incommensurate (the cell is skipped),
// and an error where they are everywhere.
std::vector<double> cell_periods(const Spec& spec, const FloquetRequest& r, const TimeDependence& td, const std::map<std::string, double>& values,
                                 const std::vector<double>& xs, const std::vector<double>& ys, double autonomous_period) {
    std::vector<double> periods(xs.size() * ys.size());
    bool frequencies_vary = false;
    for (const auto& w : td.frequencies) frequencies_vary = frequencies_vary || w.has(spec.symbols.at(r.x.name)) || w.has(spec.symbols.at(r.y.name));
    std::size_t incommensurate = 0;
    for (std::size_t c = 0; c < periods.size(); ++c) {
        if (c > 0 && !frequencies_vary) {
            periods[c] = periods[0];
            continue;
        }
        std::map<std::string, double> v = values;
        v[r.x.name] = xs[c % xs.size()];
        v[r.y.name] = ys[c / xs.size()];
        std::vector<double> w;
        for (const auto& f : td.frequencies) w.push_back(value_by_name(f, v, "the forcing frequency " + to_string(f)));
        periods[c] = period_of(w, autonomous_period);
        if (!std::isfinite(periods[c])) ++incommensurate;
    }
    if (incommensurate == periods.size())
        throw InputError({spec.file, 0, 0}, "floquet: the forcing frequencies are incommensurate: the equations have no period");
    return periods;
}

// A tongue of the amplitude equations about the trivial state, in the chart's axes.
struct Overlay {
    std::string parameter, text;
    bool along_x = true;  // the tongue parameter is the x axis
    int order = 1;        // slow scales of the flow the edges come from
    std::vector<double> other, lower, upper;
};

// The first order's edges of each tongue in one of the axes, then (a spec of several slow
// scales) the reconstituted flow's; none drawn, with a note, when the analysis fails.
std::vector<Overlay> tongue_overlays(const Study& study, const FloquetRequest& r, const std::map<std::string, double>& values,
                                     const std::vector<double>& xs, const std::vector<double>& ys, std::vector<std::string>& notes) {
    std::vector<Overlay> overlays;
    try {
        for (const auto& t : study.analysis().tongues) {
            if (t.about != "trivial state" || (t.parameter != r.x.name && t.parameter != r.y.name)) continue;
            for (int pass = 0; pass < (t.orders > 1 ? 2 : 1); ++pass) {
                const ex& lower = pass == 0 ? t.lower : t.lower_series;
                const ex& upper = pass == 0 ? t.upper : t.upper_series;
                Overlay ov;
                ov.parameter = t.parameter;
                ov.along_x = t.parameter == r.x.name;
                ov.order = pass == 0 ? 1 : t.orders;
                ov.text = "amplitude equations, order " + std::to_string(ov.order) + ": " + to_string(lower) + " < " + t.parameter + " < " + to_string(upper);
                const std::string other = ov.along_x ? r.y.name : r.x.name;
                for (const double v : ov.along_x ? ys : xs) {
                    std::map<std::string, double> at = values;
                    at[other] = v;
                    ov.other.push_back(v);
                    // A damped tongue closes: beyond, its edges are not real (NaN: not drawn).
                    const auto edge = [&](const ex& e, const char* what) {
                        try {
                            return value_by_name(e, at, what);
                        } catch (const InputError&) {
                            return std::numeric_limits<double>::quiet_NaN();
                        }
                    };
                    ov.lower.push_back(edge(lower, "the tongue's lower edge"));
                    ov.upper.push_back(edge(upper, "the tongue's upper edge"));
                }
                overlays.push_back(std::move(ov));
            }
        }
    } catch (const std::exception& e) {
        notes.push_back(std::string("no tongue drawn: ") + e.what());
    }
    return overlays;
}

// The chart's data (the cells, each tongue) under data/, its gnuplot script and images.
void write_chart_figure(const Spec& spec, const FloquetRequest& r, const floquet::SystemChart& ch, const std::vector<Overlay>& overlays,
                        const std::string& about_words, const std::string& stem, FloquetOutcome& out) {
    namespace fs = std::filesystem;
    fs::create_directories(r.output / "data");
    {
        figures::DataTable grid({r.x.name, r.y.name, "exponent", "max_abs_multiplier"});
        for (std::size_t j = 0; j < ch.y.size(); ++j) {
            for (std::size_t i = 0; i < ch.x.size(); ++i) {
                const std::size_t c = j * ch.x.size() + i;
                grid.row({ch.x[i], ch.y[j], std::max(0.0, ch.exponent[c]), ch.max_abs[c]});
            }
            grid.gap();
        }
        grid.write(r.output / "data" / (stem + ".dat"));
        out.files.push_back("data/" + stem + ".dat");
        out.files.push_back("data/" + stem + ".csv");  // DataTable::write puts it beside the .dat
    }
    for (std::size_t k = 0; k < overlays.size(); ++k) {
        figures::DataTable t({"other", "lower", "upper"});
        for (std::size_t i = 0; i < overlays[k].other.size(); ++i) t.row({overlays[k].other[i], overlays[k].lower[i], overlays[k].upper[i]});
        const std::string file = stem + "_tongue" + std::to_string(k) + ".dat";
        t.write(r.output / "data" / file);
        out.files.push_back("data/" + file);
        out.files.push_back("data/" + stem + "_tongue" + std::to_string(k) + ".csv");
    }
    double top = 0;
    for (const double e : ch.exponent) {
        if (std::isfinite(e)) top = std::max(top, e);
    }
    std::ostringstream g;
    g << "set encoding utf8\n";
    g << "set title " << figures::quote("Floquet chart of " + spec.name + " linearised about " + about_words + ": exponent log|λ|/P of the largest multiplier (white: stable)")
      << " font ',11' noenhanced\n";
    g << "set xlabel " << figures::quote(r.x.name) << "\nset ylabel " << figures::quote(r.y.name) << "\n";
    g << "set xrange [" << r.x.lo << ":" << r.x.hi << "]\nset yrange [" << r.y.lo << ":" << r.y.hi << "]\n";
    g << "set palette defined (0 'white', 0.0001 '#fff2e6', 0.3 '#f4a582', 0.7 '#d6604d', 1 '#67001f')\n";
    g << "set cbrange [0:" << (top > 0 ? top : 1.0) << "]\nset cblabel 'Floquet exponent'\n";
    g << "set key below\n";
    g << "plot " << figures::quote("data/" + stem + ".dat") << " using 1:2:3 with image notitle";
    for (std::size_t k = 0; k < overlays.size(); ++k) {
        const std::string file = figures::quote("data/" + stem + "_tongue" + std::to_string(k) + ".dat");
        const char* lu = overlays[k].along_x ? "2:1" : "1:2";
        const char* uu = overlays[k].along_x ? "3:1" : "1:3";
        const char* style = overlays[k].order > 1 ? "lc rgb '#1f5fbf' lw 2 dt 1" : "lc 'black' lw 2 dt 2";
        g << ", \\\n     " << file << " using " << lu << " with lines " << style << " title "
          << figures::quote("tongue of the amplitude equations, order " + std::to_string(overlays[k].order))
          << ", \\\n     " << file << " using " << uu << " with lines " << style << " notitle";
    }
    g << "\n";
    const figures::RenderResult rr = figures::write_figure(r.output, figures::PlotScript{stem, 1000, 700, g.str()}, r.render, out.files);
    out.rendered = rr.ok;
    out.render_message = rr.message;
}

}  // namespace

FloquetOutcome floquet_chart(const Study& study, const FloquetRequest& r) {
    const Spec& spec = study.spec();
    const ChartSetup setup = chart_setup(study, r);
    // The time dependence first: a spec that is not periodic in time is refused before it is
    // derived and compiled.
    const TimeDependence td = time_dependence(spec);
    const auto& compiled = study.compiled_once();
    const auto& full = compiled.system().full();
    std::vector<std::string> notes;
    floquet::SystemChartOptions o;
    o.about = about_state(full, r, spec);
    o.monodromy = monodromy_of(full, r, spec, notes);
    const double lowest = lowest_leading_frequency(spec, setup.values);
    o.x_index = setup.ix;
    o.y_index = setup.iy;
    o.x = linspace(r.x.lo, r.x.hi, r.grid);
    o.y = linspace(r.y.lo, r.y.hi, r.grid);
    o.parameters = setup.parameters;
    o.threads = r.threads;
    o.cluster = study.options().cluster;
    if (r.message) o.progress = parallel::progress_lines(r.message, "the chart", "cells");
    // A hard forcing (Derivation::forced) leaves no trivial state: its forced response is the
    // periodic orbit linearised about, found per cell by shooting from the trivial state.
    const bool forced_orbit = r.about.empty() && !study.derivation().forced.empty();
    o.periodic_orbit = forced_orbit;
    o.periods = cell_periods(spec, r, td, setup.values, o.x, o.y, 2 * std::numbers::pi / (lowest > 0 ? lowest : 1.0));
    if (r.message) r.message("the chart, " + std::to_string(o.x.size()) + " x " + std::to_string(o.y.size()) + " cells");
    const floquet::SystemChart ch = floquet::compute_system_chart(full, o);

    const std::vector<Overlay> overlays = r.about.empty() && !forced_orbit ? tongue_overlays(study, r, setup.values, o.x, o.y, notes) : std::vector<Overlay>{};
    const std::string stem = "floquet_" + spec.name;
    FloquetOutcome out;
    write_chart_figure(spec, r, ch, overlays, forced_orbit ? "the forced response" : r.about.empty() ? "the trivial state" : "the given state", stem, out);

    std::size_t unstable = 0, counted = 0;
    for (std::size_t c = 0; c < ch.exponent.size(); ++c) {
        if (!std::isfinite(ch.exponent[c])) continue;
        ++counted;
        if (ch.max_abs[c] > 1 + 1e-8) ++unstable;
    }
    nlohmann::json j;
    j["spec"] = spec.file;
    j["name"] = spec.name;
    j["x"] = {{"name", r.x.name}, {"lo", r.x.lo}, {"hi", r.x.hi}, {"values", ch.x}};
    j["y"] = {{"name", r.y.name}, {"lo", r.y.lo}, {"hi", r.y.hi}, {"values", ch.y}};
    j["parameters"] = setup.values;
    j["about"] = forced_orbit ? nlohmann::json("forced response (periodic orbit, by shooting)")
                 : r.about.empty() ? nlohmann::json("trivial state") : nlohmann::json(r.about);
    j["period"] = td.frequencies.empty() ? "2 pi / " + figures::detail::num(lowest > 0 ? lowest : 1.0, 4) + " (autonomous: the lowest leading frequency)"
                                         : std::string("2 pi / gcd of the forcing frequencies");
    j["method"] = o.monodromy.method;
    if (o.monodromy.method == "taylor") {
        // Taylor's steps are its own, from the tolerance: the fewest and the most a period took.
        j["tolerance"] = o.monodromy.tolerance;
        j["taylor_steps_per_period"] = {{"min", ch.min_steps}, {"max", ch.max_steps}};
    } else {
        j["steps_per_period"] = o.monodromy.steps;
    }
    j["exponent"] = ch.exponent;  // row-major, y outer
    j["max_abs_multiplier"] = ch.max_abs;
    j["unstable_fraction"] = counted > 0 ? static_cast<double>(unstable) / static_cast<double>(counted) : 0.0;
    j["max_orbit_gap"] = ch.max_orbit_gap;
    if (ch.max_orbit_gap > 1e-8)
        notes.push_back("the state is not periodic with the equations (|y(P) - y(0)| up to " + figures::detail::num(ch.max_orbit_gap, 4) +
                        "): the multipliers are those of the map over one period");
    j["tongues"] = nlohmann::json::array();
    for (const auto& ov : overlays)
        j["tongues"].push_back({{"parameter", ov.parameter}, {"order", ov.order}, {"text", ov.text}, {"other", ov.other}, {"lower", ov.lower}, {"upper", ov.upper}});
    j["notes"] = notes;
    j["files"] = out.files;
    j["wall_s"] = ch.wall_s;
    j["workers"] = {{"kind", ch.workers.kind}, {"count", ch.workers.count}};
    j["compiled_code"] = compiled.library().string();
    io::write_file(r.output / (stem + ".json"), j.dump(2) + "\n");
    out.files.push_back(stem + ".json");
    out.json = std::move(j);
    return out;
}

}  // namespace secular
