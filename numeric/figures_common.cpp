// The shared pieces of the figures (numeric/figures_internal.h) and make_figures().
#include "numeric/figures_internal.h"

#include "io/interrupt.h"
#include "io/output_file.h"

#include "symbolic/multiple_scales.h"
#include "symbolic/slow_flow.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace secular::figures {

namespace detail {

void init_context(Context& ctx, const FiguresOptions& options) {
    ctx.out = options.output;
    ctx.data = options.output / "data";
    ctx.progress_sink = options.progress;
    ctx.captions = &options.captions;
    ctx.size = options.size;
    ctx.formats = options.formats;
    std::filesystem::create_directories(ctx.data);
}

void Context::progress(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex);
    if (progress_sink) progress_sink(line);
}

SystemModel load_model(const fs::path& file, const PreparedSpec* prepared) {
    SystemModel m;
    m.file = file;
    if (prepared != nullptr && prepared->spec != nullptr) {
        m.spec = *prepared->spec;
        m.derivation = *prepared->derivation;
        m.analysis = *prepared->analysis;
    } else {
        m.spec = load_spec(file);
        m.derivation = derive(m.spec);
        m.analysis = analyze(m.spec, m.derivation);
    }
    std::vector<GiNaC::ex> state, rhs, params;
    for (const auto& c : m.spec.physical_coordinates()) {  // the physical equations also with normal modes
        const GiNaC::ex q = m.spec.symbols.at(c.name);
        const GiNaC::ex v = m.spec.symbols.at(c.derivative_name);
        state.push_back(q);
        state.push_back(v);
        rhs.push_back(v);
        rhs.push_back(c.rhs);
        m.state_names.push_back(c.name);
        m.state_names.push_back("diff(" + c.name + "," + m.spec.time_name + ")");
    }
    params.push_back(m.spec.small());
    m.parameter_names.push_back(m.spec.small_name);
    for (const auto& p : m.spec.parameters) {
        params.push_back(m.spec.symbols.at(p));
        m.parameter_names.push_back(p);
    }
    m.full = CompiledSystem(rhs, state, params, m.spec.time());
    return m;
}

std::vector<double> full_parameters(const SystemModel& m, double eps, const std::map<std::string, double>& values) {
    std::vector<double> p{eps};
    for (const auto& name : m.spec.parameters) {
        const auto it = values.find(name);
        if (it == values.end()) throw std::runtime_error("figures: no value for the parameter " + name + " of " + m.spec.name);
        p.push_back(it->second);
    }
    return p;
}

const Invariant& invariant(const Analysis& a, const std::string& name) {
    for (const auto& inv : a.invariants) {
        if (inv.name == name) return inv;
    }
    throw std::runtime_error("figures: analyze found no invariant " + name);
}

std::string classify_numeric(double trace, double det) {
    const double scale = std::max({std::abs(trace) * std::abs(trace), std::abs(det), 1e-300});
    if (std::abs(det) <= 1e-12 * std::max(scale, 1.0)) return "degenerate";
    if (det < 0) return "saddle";
    const double disc = trace * trace - 4 * det;
    if (std::abs(trace) <= 1e-12 * std::sqrt(std::abs(det))) return "centre";
    const std::string kind = trace < 0 ? "stable " : "unstable ";
    return kind + (disc < 0 ? "focus" : "node");
}

namespace {

// A number from an expression that should be numeric at the point; NaN when not real.
double real_value(const GiNaC::ex& e, const GiNaC::exmap& at) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(at, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::numeric_limits<double>::quiet_NaN();
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(v);
    const double re = GiNaC::real(n).to_double();
    const double im = GiNaC::imag(n).to_double();
    if (std::abs(im) > 1e-12 * std::max(1.0, std::abs(re))) return std::numeric_limits<double>::quiet_NaN();
    return re;
}

}  // namespace

std::vector<FixedPointValue> evaluate_fixed_points(const std::vector<FixedPoint>& points, const GiNaC::exmap& at) {
    std::vector<FixedPointValue> out;
    for (const auto& fp : points) {
        FixedPointValue v;
        v.symbolic = fp.classification;
        for (const auto& [name, value] : fp.values) {
            v.values[name] = real_value(value, at);
            v.exists = v.exists && std::isfinite(v.values[name]);
        }
        for (const auto& c : fp.conditions) {
            const double x = real_value(c, at);
            v.exists = v.exists && std::isfinite(x) && x >= 0;
        }
        v.trace = real_value(fp.trace, at);
        v.det = real_value(fp.determinant, at);
        v.kind = (std::isfinite(v.trace) && std::isfinite(v.det)) ? classify_numeric(v.trace, v.det) : "undetermined";
        out.push_back(std::move(v));
    }
    return out;
}

GiNaC::ex polar_real(const SlowFlow& flow, const GiNaC::ex& e, const GiNaC::ex& R, const GiNaC::ex& phi) {
    if (flow.amps.size() != 1) throw std::runtime_error("figures: a polar invariant needs a single amplitude");
    const auto& a = flow.amps.front();
    const GiNaC::exmap polar{{a.a, R * GiNaC::exp(GiNaC::I * phi)}, {a.ab, R * GiNaC::exp(-GiNaC::I * phi)}};
    const GiNaC::ex z = exponentials_to_trig(e.subs(polar, GiNaC::subs_options::no_pattern));
    const GiNaC::ex im = z.imag_part().expand();
    if (!im.is_zero()) {
        std::ostringstream os;
        os << "figures: the polar form of an invariant is not real (imaginary part " << im << ")";
        throw std::runtime_error(os.str());
    }
    return z.real_part().expand();
}

std::string ex_text(const GiNaC::ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
}

double ex_double(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

PolarRates polar_rates(const Analysis& a, const GiNaC::ex& R, const GiNaC::ex& phi) {
    PolarRates r;
    for (const auto& eq : a.polar.equations) {
        if (eq.symbol.is_equal(R)) r.dR = eq.rhs;
        if (eq.symbol.is_equal(phi)) r.dphi = eq.rhs;
    }
    return r;
}

TongueBounds tongue_bounds(const Tongue& t, const std::string& parameter) {
    TongueBounds b;
    b.lower = ex_double(t.lower);
    b.upper = ex_double(t.upper);
    b.text = ex_text(t.lower) + " < " + parameter + " < " + ex_text(t.upper);
    return b;
}

double tongue_growth_at_centre(const Tongue& t, const GiNaC::ex& parameter) {
    const GiNaC::ex det = t.determinant.subs(parameter == (t.lower + t.upper) / 2);
    return std::sqrt(-ex_double(det));
}

numeric::OdeSystem ode_of(const CompiledSystem& s, std::vector<double> p, const std::string& name) {
    numeric::OdeSystem o;
    o.dim = s.dim();
    o.name = name;
    o.rhs = [s, p = std::move(p)](double t, const double* y, double* dy) { s(t, y, dy, p); };
    return o;
}

numeric::Trajectory integrate_uniform(const CompiledSystem& s, const std::vector<double>& p, const std::vector<double>& y0,
                                      double t_end, std::size_t n, double rtol, double atol, const std::string& name) {
    numeric::IntegratorOptions opt;
    opt.method = "rkf78";
    opt.rtol = rtol;
    opt.atol = atol;
    return numeric::integrate_trajectory(ode_of(s, p, name), 0, y0, numeric::uniform_times(0, t_end, n), opt);
}

Demodulated demodulate(const numeric::Trajectory& tr, int coordinate, double w, double scale, std::size_t per_period) {
    Demodulated d;
    const std::size_t n = tr.t.size();
    if (n <= per_period) return d;
    std::vector<cplx> z(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double q = tr.at(i, 2 * coordinate);
        const double v = tr.at(i, 2 * coordinate + 1);
        z[i] = cplx(q, -v / w) * std::exp(cplx(0, -w * tr.t[i])) / scale;
    }
    const std::size_t h = per_period / 2;
    // Running trapezoid sums over the window [i - h, i + h].
    cplx s = 0;
    for (std::size_t k = 0; k <= 2 * h && k < n; ++k) s += z[k];
    for (std::size_t i = h; i + h < n; ++i) {
        if (i > h) s += z[i + h] - z[i - h - 1];
        const cplx trap = s - 0.5 * (z[i - h] + z[i + h]);
        d.t.push_back(tr.t[i]);
        d.z.push_back(trap / static_cast<double>(2 * h));
    }
    return d;
}

double interpolate_uniform(const std::vector<double>& v, double fraction) {
    const double pos = fraction * (static_cast<double>(v.size()) - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(pos), v.size() - 2);
    const double f = pos - static_cast<double>(i);
    return v[i] * (1 - f) + v[i + 1] * f;
}

std::vector<double> maxima_times(const std::vector<double>& t, const std::vector<double>& v, double min_separation) {
    std::vector<double> out;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        if (v[i] > v[i - 1] && v[i] >= v[i + 1]) {
            const double a = v[i - 1], b = v[i], c = v[i + 1];
            const double den = a - 2 * b + c;
            const double off = den != 0 ? 0.5 * (a - c) / den : 0;
            const double ti = t[i] + off * (t[i + 1] - t[i - 1]) / 2;
            if (!out.empty() && ti - out.back() < min_separation) {
                continue;
            }
            out.push_back(ti);
        }
    }
    return out;
}

double mean_spacing(const std::vector<double>& times) {
    if (times.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

namespace {

// f(r) = level between a and b (fa = f(a) - level, of the other sign than at b): `iterations`
// bisections at mid(a, b), then mid of the last bracket.
double bisect_level(const std::function<double(double)>& f, double level, double a, double b, double fa, int iterations,
                    double (*mid)(double, double)) {
    for (int it = 0; it < iterations; ++it) {
        const double m = mid(a, b);
        const double fm = f(m) - level;
        if ((fm <= 0) == (fa <= 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return mid(a, b);
}

double arithmetic_mid(double a, double b) { return 0.5 * (a + b); }
double geometric_mid(double a, double b) { return std::sqrt(a * b); }

}  // namespace

double upper_root(const std::function<double(double)>& f, double level, double r_max, int scan) {
    double hi = r_max;
    double fhi = f(hi) - level;
    for (int k = scan - 1; k >= 1; --k) {
        const double lo = r_max * k / scan;
        const double flo = f(lo) - level;
        if ((flo <= 0) != (fhi <= 0)) return bisect_level(f, level, lo, hi, flo, 80, arithmetic_mid);
        hi = lo;
        fhi = flo;
    }
    // Below the first scan point: bisect on (0, r_max/scan] if there is a sign change.
    const double lo = r_max * 1e-9;
    const double flo = f(lo) - level;
    if ((flo <= 0) != (fhi <= 0)) return bisect_level(f, level, lo, hi, flo, 100, geometric_mid);
    return std::numeric_limits<double>::quiet_NaN();
}

void add_arrow(DataTable& table, Point q, const std::function<std::pair<double, double>(double, double)>& flow, double sx, double sy,
              double aspect, double length) {
    auto [dx, dy] = flow(q.x, q.y);
    // Screen units: x over the width, y over the height (times the aspect).
    const double ux = dx / sx, uy = dy / sy * aspect;
    const double norm = std::hypot(ux, uy);
    if (!(norm > 0) || !std::isfinite(norm)) return;
    const double ax = ux / norm * length * sx, ay = uy / norm * length * sy / aspect;
    table.row({q.x - ax / 2, q.y - ay / 2, ax, ay});
}

void add_arrows(DataTable& table, const Polyline& line, const std::vector<double>& fractions,
                const std::function<std::pair<double, double>(double, double)>& flow, double sx, double sy, double aspect,
                double length) {
    const auto& p = line.points;
    if (p.size() < 3) return;
    std::vector<double> s(p.size(), 0);
    for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + std::hypot((p[i].x - p[i - 1].x) / sx, (p[i].y - p[i - 1].y) / sy * aspect);
    for (double f : fractions) {
        const double target = f * s.back();
        const std::size_t i = static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), target) - s.begin());
        add_arrow(table, p[std::min(i, p.size() - 1)], flow, sx, sy, aspect, length);
    }
}

void add_arrows_at_x(DataTable& table, const Polyline& line, const std::vector<double>& xs,
                     const std::function<std::pair<double, double>(double, double)>& flow, double sx, double sy, double aspect,
                     double length) {
    if (line.points.size() < 3) return;
    for (double x : xs) {
        std::size_t best = 0;
        for (std::size_t i = 0; i < line.points.size(); ++i) {
            if (std::abs(line.points[i].x - x) < std::abs(line.points[best].x - x)) best = i;
        }
        if (std::abs(line.points[best].x - x) > 0.02 * sx) continue;
        add_arrow(table, line.points[best], flow, sx, sy, aspect, length);
    }
}

void add_minmax_bins(DataTable& table, const std::vector<double>& t, const std::vector<double>& v, int bins) {
    if (t.empty()) return;
    const double t0 = t.front(), t1 = t.back();
    const double w = (t1 - t0) / bins;
    std::size_t i = 0;
    for (int b = 0; b < bins; ++b) {
        const double end = t0 + w * (b + 1);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        while (i < t.size() && (t[i] <= end || b == bins - 1)) {
            lo = std::min(lo, v[i]);
            hi = std::max(hi, v[i]);
            ++i;
        }
        if (lo > hi) continue;
        const double tc = t0 + w * (b + 0.5);
        if (b % 2 == 0) {
            table.row({tc, lo});
            table.row({tc, hi});
        } else {
            table.row({tc, hi});
            table.row({tc, lo});
        }
    }
}

std::string pi_tics(const char* axis) {
    return std::string("set ") + axis + "tics ('-π' -pi, '-π/2' -pi/2, '0' 0, 'π/2' pi/2, 'π' pi)\n";
}

std::string num(double v, int digits) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

std::string esc(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '^' || c == '_' || c == '@' || c == '&' || c == '{' || c == '}') out += "\\\\";
        out += c;
    }
    return out;
}

std::string quoted_panel_data(const std::string& name, const std::string& suffix) { return quote("data/" + name + "_" + suffix + ".dat"); }

std::string arrows_plot(const std::string& quoted_file, const std::string& colour) {
    return quoted_file + " using 1:2:3:4 with vectors head filled size screen 0.012,25 lw 1.2 lc '" + colour + "' notitle";
}

std::string ringed_points_plot(const std::string& quoted_file, const std::string& ring_size, const std::string& dot_size,
                               const std::string& colour, const std::string& quoted_title) {
    return quoted_file + " using 1:2 with points pt 7 ps " + ring_size + " lc 'black' notitle, " + quoted_file + " using 1:2 with points pt 7 ps " +
           dot_size + " lc '" + colour + "' title " + quoted_title;
}

void write_plot_command(std::ostream& gp, const std::vector<std::string>& plots) {
    gp << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) gp << (i ? ", \\\n     " : "") << plots[i];
    gp << "\n";
}

void write_phase_plane_axes(std::ostream& gp, double y0, double y1) {
    gp << "set xlabel 'phase φ (rad)'\nset ylabel 'amplitude R (dimensionless)'\n";
    gp << "set xrange [-pi:pi]\nset yrange [" << y0 << ":" << y1 << "]\n" << pi_tics();
}

std::pair<double, double> level_range(const std::vector<LevelCurve>& curves) {
    double lo = 1e300, hi = -1e300;
    for (const auto& c : curves) {
        lo = std::min(lo, c.level);
        hi = std::max(hi, c.level);
    }
    return {lo, hi};
}

nlohmann::json level_range_json(const std::vector<LevelCurve>& curves) {
    const auto [lo, hi] = level_range(curves);
    return curves.empty() ? nlohmann::json(nullptr) : nlohmann::json::array({lo, hi});
}

std::string level_curves_text(const std::vector<LevelCurve>& curves, const std::string& kind, const std::string& invariant) {
    if (curves.empty()) return "no " + kind + " curve";
    const auto [lo, hi] = level_range(curves);
    return std::to_string(curves.size()) + " " + kind + " curves, " + invariant + " in [" + num(lo, 4) + ", " + num(hi, 4) + "]";
}

void add_distinct_level(std::vector<double>& levels, double level) {
    bool dup = false;
    for (double s : levels) dup = dup || std::abs(s - level) < 1e-12;
    if (!dup) levels.push_back(level);
}

void add_portrait_curve_plots(std::vector<std::string>& plots, const std::string& name, const PortraitCurves& curves,
                              const std::string& separatrix_style) {
    auto d = [&](const std::string& suffix) { return quoted_panel_data(name, suffix); };
    if (!curves.open.empty()) {
        plots.push_back(d("open") + " using 1:2 with lines lc 'black' lw 1.2 title 'open'");
        plots.push_back(arrows_plot(d("arrows_open"), "black"));
    }
    if (!curves.closed.empty()) {
        plots.push_back(d("closed") + " using 1:2 with lines lc 'blue' lw 1.2 title 'closed'");
        plots.push_back(arrows_plot(d("arrows_closed"), "blue"));
    }
    if (!curves.separatrix.empty()) {
        plots.push_back(d("sep") + " using 1:2 with lines lc 'red' " + separatrix_style);
        plots.push_back(arrows_plot(d("arrows_sep"), "red"));
    }
}

FigureRecord paper_record(const Context& ctx, const std::string& system, const std::string& label, const std::string& panel,
                          const std::string& name) {
    FigureRecord r;
    r.label = label;
    r.panel = panel;
    r.name = name;
    r.system = system;
    if (ctx.captions != nullptr) {
        if (const auto it = ctx.captions->find(label); it != ctx.captions->end()) r.caption = it->second;
    }
    return r;
}

void compare(FigureRecord& record, const std::string& quantity, const std::string& paper, const std::string& measured, bool agrees) {
    record.against_paper.push_back({quantity, paper, measured, agrees});
}

bool agrees_to_printed(double measured, const std::string& paper) {
    if (!std::isfinite(measured)) return false;
    std::string mantissa = paper;
    int exponent = 0;
    const std::size_t e = paper.find_first_of("eE");
    try {
        if (e != std::string::npos) {
            mantissa = paper.substr(0, e);
            exponent = std::stoi(paper.substr(e + 1));
        }
        std::size_t used = 0;
        const double value = std::stod(paper, &used);
        if (used != paper.size()) return false;
        // The unit of the last printed digit.
        double unit = 1;
        const std::size_t dot = mantissa.find('.');
        if (dot != std::string::npos) {
            unit = std::pow(10.0, -static_cast<double>(mantissa.size() - dot - 1));
        } else {
            std::size_t zeros = 0;
            for (std::size_t i = mantissa.size(); i > 0 && mantissa[i - 1] == '0' && i > 1; --i) ++zeros;
            unit = std::pow(10.0, static_cast<double>(zeros));
        }
        unit *= std::pow(10.0, exponent);
        return std::abs(measured - value) <= 0.5 * unit * (1 + 1e-9);
    } catch (const std::exception&) {
        return false;
    }
}

bool within(double a, double b, double rel) { return std::isfinite(a) && std::isfinite(b) && b != 0 && std::abs(a / b - 1) <= rel; }

nlohmann::json to_json(const PaperComparison& c) {
    return {{"quantity", c.quantity}, {"paper", c.paper}, {"measured", c.measured}, {"agrees", c.agrees}};
}

nlohmann::json to_json(const FigureRecord& r) {
    nlohmann::json j;
    j["label"] = r.label;
    j["panel"] = r.panel;
    j["name"] = r.name;
    j["system"] = r.system;
    j["caption"] = r.caption;
    j["shows"] = r.shows;
    j["files"] = r.files;
    j["measured"] = r.measured;
    j["differences"] = r.differences;
    j["notes"] = r.notes;
    j["against_paper"] = nlohmann::json::array();
    for (const auto& c : r.against_paper) j["against_paper"].push_back(to_json(c));
    j["compute_s"] = r.compute_s;
    return j;
}

void finish(Context& ctx, FigureRecord& r, const PlotScript& script, const std::vector<std::string>& data_files) {
    PlotScript sized = script;
    sized.size = ctx.size;
    sized.formats = ctx.formats;
    write_script(ctx.out, sized);
    r.files.clear();
    for (const auto& f : sized.formats) r.files.push_back(r.name + "." + f);
    r.files.push_back(r.name + ".json");
    r.files.push_back(r.name + ".gp");
    for (const auto& d : data_files) {
        r.files.push_back("data/" + d);
        // DataTable::write puts the CSV beside each .dat.
        if (fs::path(d).extension() == ".dat") r.files.push_back("data/" + fs::path(d).replace_extension(".csv").string());
    }
    write_sidecar(ctx, r);
}

void write_sidecar(Context& ctx, const FigureRecord& r) {
    io::write_file(ctx.out / (r.name + ".json"), to_json(r).dump(2) + "\n");
}

void render_one(Context& ctx, FigureRecord& r, const FiguresOptions& options) {
    if (!options.render) return;
    const RenderResult rr = render(ctx.out, {r.name}, 1, options.gnuplot);
    r.measured["rendered"] = rr.ok;
    if (!rr.ok) {
        r.measured["render_message"] = rr.message;
        r.notes.push_back("gnuplot did not render: " + rr.message);
    }
    write_sidecar(ctx, r);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void finish_panel(Context& ctx, FigureRecord& r, const PlotScript& script, const std::vector<std::string>& data_files,
                  std::chrono::steady_clock::time_point start) {
    r.compute_s = seconds_since(start);
    finish(ctx, r, script, data_files);
    ctx.progress("figures: " + r.name + " done");
}

}  // namespace detail

nlohmann::json FiguresResult::to_json() const {
    nlohmann::json j;
    j["complete"] = true;
    j["state"] = "complete";
    j["systems"] = systems;
    j["skipped"] = skipped;
    j["rendered"] = rendered;
    j["render_message"] = render_message;
    j["missing"] = missing;
    j["timing"] = {{"symbolic_s", symbolic_s}, {"compute_s", compute_s}, {"render_s", render_s}, {"wall_s", wall_s}, {"threads", threads}};
    j["figures"] = nlohmann::json::array();
    for (const auto& f : figures) j["figures"].push_back(detail::to_json(f));
    return j;
}

const FigureRecord* FiguresResult::find(const std::string& name) const {
    for (const auto& f : figures) {
        if (f.name == name) return &f;
    }
    return nullptr;
}

void write_incomplete_index(const std::filesystem::path& dir, const std::string& state, const std::string& reason) {
    const nlohmann::json j{{"complete", false}, {"state", state}, {"reason", reason}};
    io::write_file(dir / "figures.json", j.dump(2) + "\n");
}

void mark_index_incomplete(const std::filesystem::path& dir) noexcept {
    try {
        try {
            throw;
        } catch (const io::Interrupted& e) {
            write_incomplete_index(dir, "interrupted", e.what());
        } catch (const std::exception& e) {
            write_incomplete_index(dir, "failed", e.what());
        } catch (...) {
            write_incomplete_index(dir, "failed", "unknown exception");
        }
    } catch (...) {
        // figures.json itself cannot be written (a full disk): the error in flight says why the run ended
    }
}

void write_figures_index(const std::filesystem::path& dir, const FiguresResult& result) {
    io::write_file(dir / "figures.json", result.to_json().dump(2) + "\n");
}

std::vector<std::filesystem::path> spec_files(const std::filesystem::path& p) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return {p};
    if (!fs::is_directory(p, ec)) throw InputError({p.string(), 0, 0}, "no such spec file or folder");
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(p)) {
        const std::string n = e.path().filename().string();
        if (!e.is_regular_file()) continue;
        if (e.path().extension() != ".yaml" && e.path().extension() != ".yml") continue;
        if (n.find(".claims.") != std::string::npos || n.find(".labels.") != std::string::npos) continue;  // not specs
        out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    if (out.empty()) throw InputError({p.string(), 0, 0}, "the folder holds no spec (*.yaml)");
    return out;
}

namespace {

// make_figures() but for figures.json.
FiguresResult draw_figures(const std::vector<std::filesystem::path>& specs, const FiguresOptions& options) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    FiguresResult result;
    detail::Context ctx;
    detail::init_context(ctx, options);

    // Symbolic stage, in this thread (GiNaC is not thread-safe).
    std::vector<detail::Task> tasks;
    for (const auto& file : specs) {
        io::check_interrupted();
        const auto given = options.prepared.find(file.lexically_normal().string());
        ctx.progress("figures: " + file.string() + (given == options.prepared.end() ? ": derive, analyze" : ": as derived and analysed already"));
        detail::SystemModel m = detail::load_model(file, given == options.prepared.end() ? nullptr : &given->second);
        const std::string& name = m.spec.name;
        bool driven = false;
        for (const auto& driver : options.drivers) {
            if (driver(m, tasks, options)) {
                driven = true;
                break;
            }
        }
        if (!driven) {
            std::string why;
            if (!detail::generic_tasks(m, tasks, why)) {
                result.skipped.push_back(file.string() + ": " + why);
                continue;
            }
        }
        result.systems.push_back(name);
    }
    if (!options.only.empty()) {
        // Keep the tasks that produce a wanted panel: a stem starting with an `only` entry.
        std::vector<detail::Task> kept;
        for (auto& t : tasks) {
            bool want = false;
            for (const auto& stem : t.produces) {
                for (const auto& w : options.only) want = want || stem.rfind(w, 0) == 0;
            }
            if (want) kept.push_back(std::move(t));
        }
        for (const auto& w : options.only) {
            bool any = false;
            for (const auto& t : kept) {
                for (const auto& stem : t.produces) any = any || stem.rfind(w, 0) == 0;
            }
            if (!any) result.skipped.push_back("--only " + w + ": no panel of these specs has a name starting with it");
        }
        tasks = std::move(kept);
    }
    const auto t1 = clock::now();
    result.symbolic_s = std::chrono::duration<double>(t1 - t0).count();

    // Numeric stage: the tasks in parallel.
    int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::max<int>(1, static_cast<int>(tasks.size())));
    result.threads = threads;
    std::vector<std::vector<FigureRecord>> produced(tasks.size());
    std::vector<std::exception_ptr> errors(tasks.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < tasks.size(); i = next++) {
            try {
                io::check_interrupted();  // the remaining tasks are not started
                produced[i] = tasks[i].run(ctx);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const auto& e : errors) {
        if (e) std::rethrow_exception(e);
    }
    for (auto& p : produced) {
        for (auto& r : p) result.figures.push_back(std::move(r));
    }
    const auto t2 = clock::now();
    result.compute_s = std::chrono::duration<double>(t2 - t1).count();

    if (options.render) {
        ctx.progress("figures: gnuplot, " + std::to_string(result.figures.size()) + " figures");
        std::vector<std::string> names;
        for (const auto& f : result.figures) names.push_back(f.name);
        const RenderResult r = render(ctx.out, names, threads, options.gnuplot);
        result.rendered = r.ok;
        result.render_message = r.message;
        result.missing = r.missing;
    }
    const auto t3 = clock::now();
    result.render_s = std::chrono::duration<double>(t3 - t2).count();
    result.wall_s = std::chrono::duration<double>(t3 - t0).count();
    return result;
}

}  // namespace

FiguresResult make_figures(const std::vector<std::filesystem::path>& specs, const FiguresOptions& options) {
    // First: an earlier run's index no longer describes the folder.
    write_incomplete_index(options.output, "running", "a figures run is under way, or was killed");
    try {
        FiguresResult result = draw_figures(specs, options);
        if (options.final_index) write_figures_index(options.output, result);
        return result;
    } catch (...) {
        mark_index_incomplete(options.output);
        throw;
    }
}

}  // namespace secular::figures
