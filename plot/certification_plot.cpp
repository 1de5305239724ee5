// The certification figure of `secular paper` (plot/certification_plot.h, certification_figure):
// the error of the slow amplitude against eps on log-log axes, one series per certified
// system, each with a dashed line of the slope of its expected order through its point at
// the smallest eps, so that a fitted order that misses the expected one shows as a fan.
#include "plot/certification_plot.h"

#include "plot/toolkit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace secular::figures {

namespace {

const char* colour(std::size_t k) {
    static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
    return colours[k % 8];
}

std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace


FigureRecord certification_figure(const std::vector<ErrorSeries>& series, const FiguresOptions& options, const std::string& name) {
    using detail::num;
    const auto start = std::chrono::steady_clock::now();
    if (series.empty()) throw std::invalid_argument("certification_figure: no series");
    detail::Context ctx;
    detail::init_context(ctx, options);

    FigureRecord r;
    r.label = "certify:errors";
    r.panel = "";
    r.name = name;
    r.caption =
        "Error of the slow amplitude against the small parameter, one series per certified system (secular certify): the full equations "
        "integrated numerically against the amplitude equations, on log-log axes. Each dashed line has the slope of the order the "
        "expansion predicts, drawn through the point at the smallest epsilon; a series parallel to its dashed line has the expected order. "
        "Open points on a dotted line: the error with the phase, which must fall at that order too.";
    r.shows = "log-log error of the slow amplitude against eps, per system, with the expected slope dashed";
    for (const auto& s : series) r.system += (r.system.empty() ? "" : ", ") + s.system;

    // One data block per series (gnuplot `index k`): eps, error, reference.
    DataTable table({"eps", "error", "reference_expected_order", "phase_error"});
    nlohmann::json js = nlohmann::json::array();
    std::vector<std::size_t> drawn;  // the series with at least one point on the log axes
    double e_lo = 1e300, e_hi = 0, y_lo = 1e300, y_hi = 0;
    for (std::size_t k = 0; k < series.size(); ++k) {
        const ErrorSeries& s = series[k];
        if (s.eps.size() != s.error.size()) throw std::invalid_argument("certification_figure: " + s.system + ": eps and error differ in length");
        if (!s.phase_error.empty() && s.phase_error.size() != s.eps.size()) {
            throw std::invalid_argument("certification_figure: " + s.system + ": eps and phase_error differ in length");
        }
        std::vector<std::pair<double, double>> pts;
        std::vector<double> phase_of;  // beside pts, sorted with it (NAN: not drawn)
        std::vector<std::size_t> order;
        for (std::size_t i = 0; i < s.eps.size(); ++i) {
            if (s.eps[i] > 0 && s.error[i] > 0 && std::isfinite(s.eps[i]) && std::isfinite(s.error[i])) order.push_back(i);
        }
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.eps[a] < s.eps[b]; });
        for (const std::size_t i : order) {
            pts.push_back({s.eps[i], s.error[i]});
            const double ph = s.phase_error.empty() ? NAN : s.phase_error[i];
            phase_of.push_back(ph > 0 && std::isfinite(ph) ? ph : NAN);
        }
        nlohmann::json reference = nlohmann::json::array();
        if (!pts.empty()) {
            const auto [e0, err0] = pts.front();  // the smallest eps
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const auto [e, err] = pts[i];
                const double ref = err0 * std::pow(e / e0, s.expected_order);
                table.row({e, err, ref, phase_of[i]});
                reference.push_back(ref);
                e_lo = std::min(e_lo, e);
                e_hi = std::max(e_hi, e);
                y_lo = std::min({y_lo, err, ref});
                y_hi = std::max({y_hi, err, ref});
                if (!std::isnan(phase_of[i])) {
                    y_lo = std::min(y_lo, phase_of[i]);
                    y_hi = std::max(y_hi, phase_of[i]);
                }
            }
            drawn.push_back(k);
        } else {
            table.row({NAN, NAN, NAN, NAN});  // keeps the block, so that index k is series k
            r.notes.push_back(s.system + ": no point with eps > 0 and error > 0, not drawn");
        }
        // Two blank lines end a gnuplot data block.
        table.gap();
        table.gap();
        js.push_back({{"system", s.system},
                      {"eps", s.eps},
                      {"error", s.error},
                      {"phase_error", s.phase_error},
                      {"expected_order", s.expected_order},
                      {"lower_bound", s.lower_bound},
                      {"fitted_order", s.fitted_order},
                      {"verdict", numeric::to_string(s.verdict)},
                      {"reference", reference},
                      {"data_index", k}});
    }
    const std::string data_file = r.name + ".dat";
    table.write(ctx.data / data_file);
    r.measured["series"] = js;
    r.notes.push_back("points: the error of each certified eps, joined by a line; dashed: error(eps_min) (eps/eps_min)^p with p the expected order, in the series' colour");
    r.notes.push_back("open points, dotted: the error with the phase (amplitude and phase of the reconstruction), on which the verdict rests as on the modulus error");
    r.notes.push_back("legend: the order fitted by secular certify (least squares of log error on log eps), the expected order ('>=' when only a lower bound is known) and the verdict");

    std::ostringstream g;
    g << "set encoding utf8\n";
    g << "set title 'Certification: error of the slow amplitude against ε'\n";
    g << "set xlabel 'epsilon'\nset ylabel 'error of the slow amplitude (relative)'\n";
    g << "set logscale xy\nset format y '10^{%L}'\nset grid xtics ytics mxtics mytics lc rgb '#dddddd'\n";
    if (!drawn.empty()) {
        g << "set xrange [" << e_lo / 1.4 << ":" << e_hi * 1.4 << "]\n";
        // The data with a margin (log scale); the key below the plot, outside the data.
        const double lo = y_lo / 3, top = y_hi * 3;
        g << "set yrange [" << lo << ":" << top << "]\n";
        // Tics at 1, 2, 5 times the powers of ten in the range (every eps would crowd: 0.1, 0.112).
        g << "set xtics (";
        bool any = false;
        for (int p = -6; p <= 1; ++p) {
            for (double m : {1.0, 2.0, 5.0}) {
                const double t = m * std::pow(10.0, p);
                if (t < e_lo / 1.4 || t > e_hi * 1.4) continue;
                g << (any ? ", " : "") << "'" << num(t, 3) << "' " << t;
                any = true;
            }
        }
        g << ")\n";
    }
    g << "set key outside below center vertical Left reverse noopaque nobox spacing 1.2 samplen 2\n";
    if (drawn.empty()) {
        g << "set xrange [0.01:1]\nset yrange [1e-6:1]\nset label 1 'no error data to draw' at graph 0.5, graph 0.5 center\nplot 1e-300 notitle\n";
    } else {
        g << "plot ";
        bool first = true;
        for (const std::size_t k : drawn) {
            const ErrorSeries& s = series[k];
            const std::string legend = detail::esc(s.system) + ": fitted p = " + fixed(s.fitted_order, 2) + ", expected " + (s.lower_bound ? "≥ " : "") +
                                       num(s.expected_order, 3) + " (" + detail::esc(std::string(numeric::to_string(s.verdict))) + ")";
            g << (first ? "" : ", \\\n     ") << quote("data/" + data_file) << " index " << k << " using 1:2 with linespoints lc rgb '" << colour(k)
              << "' lw 2 pt 7 ps 1.4 title \"" << legend << "\"";
            g << ", \\\n     " << quote("data/" + data_file) << " index " << k << " using 1:3 with lines lc rgb '" << colour(k) << "' lw 1.5 dt 2 notitle";
            if (!s.phase_error.empty()) {
                g << ", \\\n     " << quote("data/" + data_file) << " index " << k << " using 1:4 with linespoints lc rgb '" << colour(k)
                  << "' lw 1 dt 3 pt 6 ps 1.4 notitle";
            }
            first = false;
        }
        g << ", \\\n     keyentry with lines lc 'black' lw 1.5 dt 2 title 'dashed: the expected order through the smallest ε'";
        const bool any_phase = std::any_of(series.begin(), series.end(), [](const ErrorSeries& e) { return !e.phase_error.empty(); });
        if (any_phase) g << ", \\\n     keyentry with linespoints lc 'black' lw 1 dt 3 pt 6 title 'open, dotted: the error with the phase'";
        g << "\n";
    }
    r.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    detail::finish(ctx, r, PlotScript{r.name, 1000, 700, g.str()}, {data_file});
    detail::render_one(ctx, r, options);
    return r;
}

FigureRecord envelope_figure(const std::string& system, const std::vector<EnvelopeSeries>& runs, const FiguresOptions& options) {
    using detail::num;
    const auto start = std::chrono::steady_clock::now();
    if (runs.empty()) throw std::invalid_argument("envelope_figure: no runs");
    detail::Context ctx;
    detail::init_context(ctx, options);

    FigureRecord r;
    r.label = "envelope:" + system;
    r.name = "envelope_" + system;
    r.system = system;
    const std::string k = std::to_string(runs.front().slow_timescale);
    r.caption = "Slow amplitude of " + system + ": measured from the full equations integrated numerically (solid) against the amplitude "
                "equations (dashed), one colour per epsilon, over the slow time eps^" + k + " t (the runs of secular certify).";
    r.shows = "slow amplitude |A| of the full solution (solid) and of the amplitude equations (dashed) against the slow time, per eps";
    DataTable table({"slow_time", "r_full", "r_slow"});
    double t_hi = 0, r_hi = 0;
    nlohmann::json js = nlohmann::json::array();
    for (const auto& run : runs) {
        const std::size_t stride = std::max<std::size_t>(1, run.t.size() / 2000);
        const double scale = std::pow(run.eps, run.slow_timescale);
        for (std::size_t i = 0; i < run.t.size(); i += stride) {
            table.row({run.t[i] * scale, run.r_full[i], run.r_slow[i]});
            t_hi = std::max(t_hi, run.t[i] * scale);
            r_hi = std::max({r_hi, run.r_full[i], run.r_slow[i]});
        }
        table.gap();
        table.gap();
        js.push_back({{"eps", run.eps}, {"points", run.t.size()}});
    }
    const std::string data_file = r.name + ".dat";
    table.write(ctx.data / data_file);
    r.measured["runs"] = js;
    std::ostringstream g;
    g << "set encoding utf8\n";
    g << "set title \"" << detail::esc(system) << ": slow amplitude, full equations (solid) against amplitude equations (dashed)\"\n";
    g << "set xlabel 'slow time ε^" << k << " t'\nset ylabel '|A| (slow amplitude)'\n";
    g << "set grid lc rgb '#dddddd'\nset xrange [0:" << (t_hi > 0 ? t_hi : 1) << "]\nset yrange [0:" << (r_hi > 0 ? 1.25 * r_hi : 1) << "]\n";
    g << "set key outside below center horizontal Left reverse noopaque nobox\nplot ";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        g << (i ? ", \\\n     " : "") << quote("data/" + data_file) << " index " << i << " using 1:2 with lines lc rgb '" << colour(i)
          << "' lw 2 title 'ε = " << num(runs[i].eps, 3) << "', \\\n     " << quote("data/" + data_file) << " index " << i
          << " using 1:3 with lines lc rgb '" << colour(i) << "' lw 1.5 dt 2 notitle";
    }
    g << "\n";
    r.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    detail::finish(ctx, r, PlotScript{r.name, 1000, 700, g.str()}, {data_file});
    detail::render_one(ctx, r, options);
    return r;
}

}  // namespace secular::figures
