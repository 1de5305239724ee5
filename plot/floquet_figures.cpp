// Beyond the paper: Floquet stability charts of the full equations linearised about the
// paper's basic states (numeric/floquet.h), with the amplitude equations' tongue overlaid,
// and the gap between the asymptotic and the exact tongue edges as eps grows.
#include "plot/floquet_figures.h"

#include "plot/toolkit.h"

#include "numeric/certify.h"
#include "numeric/floquet.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace secular::figures::detail {

std::vector<FigureRecord> floquet_figures(Context& ctx, const FloquetPlot& plot) {
    const auto start = std::chrono::steady_clock::now();
    floquet::Family family = plot.family;
    family.asymptotic_lower = plot.tongue_lower;
    family.asymptotic_upper = plot.tongue_upper;
    floquet::ChartOptions o;
    o.p_min = plot.p_min;
    o.p_max = plot.p_max;
    o.eps_min = plot.eps_min;
    o.eps_max = plot.eps_max;
    o.n_p = plot.grid;
    o.n_eps = plot.grid;
    o.threads = 1;  // the figure tasks already run in parallel
    const floquet::Chart ch = floquet::compute_chart(family, o);
    const double k = plot.time_power;

    const std::string name = plot.name;
    const std::string gap_name = plot.name + "_gap";
    DataTable grid({family.parameter, "eps", "growth_rate_slow_time"});
    for (std::size_t j = 0; j < ch.eps.size(); ++j) {
        for (std::size_t i = 0; i < ch.p.size(); ++i) {
            const double mu = ch.exponent[j * ch.p.size() + i];
            const double e = ch.eps[j];
            grid.row({ch.p[i], e, (e > 0 && std::isfinite(mu)) ? mu / std::pow(e, k) : 0.0});
        }
        grid.gap();
    }
    DataTable edges({"eps", "asymptotic_lower", "asymptotic_upper", "exact_lower", "exact_upper", "extra"});
    DataTable gaps({"eps", "gap_lower", "gap_upper", "reference_lower", "reference_upper"});
    std::vector<double> ge, gl, gu;
    for (std::size_t j = 0; j < ch.eps.size(); ++j) {
        const double e = ch.eps[j];
        const double extra = plot.extra_line ? plot.extra_line(e) : NAN;
        edges.row({e, ch.asymptotic_lower[j], ch.asymptotic_upper[j], ch.lower_edge[j], ch.upper_edge[j],
                   (std::isfinite(extra) && extra >= plot.p_min && extra <= plot.p_max) ? extra : NAN});
        const double a = ch.lower_edge[j] - ch.asymptotic_lower[j], b = ch.upper_edge[j] - ch.asymptotic_upper[j];
        gaps.row({e, a, b, plot.reference_lower ? plot.reference_lower(e) : NAN, plot.reference_upper ? plot.reference_upper(e) : NAN});
        if (e > 0 && e <= 0.3 * plot.eps_max && std::isfinite(a) && std::isfinite(b) && a != 0 && b != 0) {
            ge.push_back(e);
            gl.push_back(std::abs(a));
            gu.push_back(std::abs(b));
        }
    }
    const std::vector<std::string> files{name + "_grid.dat", name + "_edges.dat", gap_name + ".dat"};
    grid.write(ctx.data / files[0]);
    edges.write(ctx.data / files[1]);
    gaps.write(ctx.data / files[2]);

    // Small-eps check: the asymptotic tongue predicts the unstable cells away from its edges.
    long predicted = 0, agree = 0;
    for (std::size_t j = 0; j < ch.eps.size(); ++j) {
        const double e = ch.eps[j];
        if (e < 0.02 * plot.eps_max || e > 0.25 * plot.eps_max) continue;  // below: growth under the trace's resolution
        const double lo = ch.asymptotic_lower[j], hi = ch.asymptotic_upper[j], w = hi - lo;
        for (std::size_t i = 0; i < ch.p.size(); ++i) {
            const double p = ch.p[i];
            const bool inside = p > lo + 0.2 * w && p < hi - 0.2 * w;
            const bool outside = p < lo - 0.2 * w - 0.1 * std::abs(w) || p > hi + 0.2 * w + 0.1 * std::abs(w);
            if (!inside && !outside) continue;
            if (outside && std::abs(p - 0.5 * (lo + hi)) > 0.5 * (plot.p_max - plot.p_min) * 0.9) continue;
            ++predicted;
            agree += ch.unstable(i, j) == inside;
        }
    }
    // The growth rate at the centre, at the smallest eps > 0, in the slow time.
    double growth = NAN, growth_eps = NAN;
    for (std::size_t j = 1; j < ch.eps.size() && std::isnan(growth); ++j) {
        if (ch.eps[j] < 0.02 * plot.eps_max) continue;
        const floquet::Column col = family.column(ch.eps[j], o.steps);
        const double tr = floquet::monodromy(col, plot.centre).trace();
        growth = std::log(floquet::max_multiplier(tr)) / col.period / std::pow(ch.eps[j], k);
        growth_eps = ch.eps[j];
    }
    nlohmann::json at = nlohmann::json::array();
    for (double target : {0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0}) {
        if (target > plot.eps_max) continue;
        std::size_t best = 0;
        for (std::size_t j = 0; j < ch.eps.size(); ++j) {
            if (std::abs(ch.eps[j] - target) < std::abs(ch.eps[best] - target)) best = j;
        }
        const floquet::Column col = family.column(ch.eps[best], o.steps);
        at.push_back({{"eps", ch.eps[best]},
                      {"trace_at_asymptotic_lower", floquet::monodromy(col, ch.asymptotic_lower[best]).trace()},
                      {"trace_at_asymptotic_upper", floquet::monodromy(col, ch.asymptotic_upper[best]).trace()},
                      {"exact_lower", ch.lower_edge[best]},
                      {"exact_upper", ch.upper_edge[best]},
                      {"asymptotic_lower", ch.asymptotic_lower[best]},
                      {"asymptotic_upper", ch.asymptotic_upper[best]},
                      {"gap_lower", ch.lower_edge[best] - ch.asymptotic_lower[best]},
                      {"gap_upper", ch.upper_edge[best] - ch.asymptotic_upper[best]}});
    }
    const double fit_l = gl.size() >= 3 ? numeric::fit_power(ge, gl) : NAN;
    const double fit_u = gu.size() >= 3 ? numeric::fit_power(ge, gu) : NAN;
    const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    nlohmann::json measured = {{"family", family.name},
                               {"equation", family.equation},
                               {"grid", {ch.p.size(), ch.eps.size()}},
                               {"steps_per_period", o.steps},
                               {"chart_wall_s", ch.wall_s},
                               {"chart_threads", ch.threads},
                               {"monodromies", ch.monodromies},
                               {"asymptotic_tongue", plot.tongue_text},
                               {"small_eps_cells_checked", predicted},
                               {"small_eps_cells_agreeing", agree},
                               {"growth_rate_at_centre", {{"eps", growth_eps}, {"measured_mu_over_eps^k", growth}, {"amplitude_equation", plot.growth_centre}}},
                               {"edges", at},
                               {"gap_power_fit_small_eps", {{"lower", fit_l}, {"upper", fit_u}}}};
    FigureRecord chart;
    chart.label = "floquet:" + family.name;
    chart.panel = "chart";
    chart.name = name;
    chart.system = plot.system;
    chart.caption = "Beyond the paper. Floquet stability chart of " + family.equation + " (the full equation linearised about the paper's basic state): growth rate of the largest multiplier, mu/eps^" + num(k, 1) + " (the slow time of the amplitude equation), on a " + std::to_string(plot.grid) + " x " + std::to_string(plot.grid) + " grid; white is stable. Dashed black: the tongue of the amplitude equation (" + plot.tongue_text + "); blue: the exact edges of the first tongue (bisection on |tr M| = 2).";
    chart.shows = "stability chart with the asymptotic and the exact tongue";
    chart.measured = measured;
    chart.notes.push_back("monodromy over one period by RK4 with " + std::to_string(o.steps) + " steps; multipliers from tr M (det M = 1)");
    chart.compute_s = compute_s;
    if (predicted && agree != predicted) {
        chart.differences.push_back("at small eps " + std::to_string(predicted - agree) + " of " + std::to_string(predicted) + " cells away from the edges disagree with the asymptotic tongue");
    }
    FigureRecord gap = chart;
    gap.panel = "gap";
    gap.name = gap_name;
    gap.caption = "Beyond the paper. The gap between the exact first-tongue edges of " + family.equation + " and the amplitude equation's tongue (" + plot.tongue_text + "), as eps grows" + (plot.reference_text.empty() ? std::string(".") : ("; dotted: " + plot.reference_text + "."));
    gap.shows = "exact minus asymptotic tongue edges against eps";

    std::ostringstream gp;
    gp << "set encoding utf8\nset title " << quote("Floquet chart: " + (plot.display.empty() ? family.equation : plot.display)) << " font ',12'\n";
    gp << "set xlabel " << quote(plot.parameter_label) << "\nset ylabel " << quote(plot.eps_label) << "\n";
    gp << "set xrange [" << plot.p_min << ":" << plot.p_max << "]\nset yrange [" << plot.eps_min << ":" << plot.eps_max << "]\n";
    gp << "set palette defined (0 'white', 0.0001 '#fff2e6', 0.3 '#f4a582', 0.7 '#d6604d', 1 '#67001f')\n";
    // The colour scale of the tongue's growth rates (cells beyond saturate).
    double inside_max = 0;
    for (std::size_t j = 0; j < ch.eps.size(); ++j) {
        for (std::size_t i = 0; i < ch.p.size(); ++i) {
            const double e = ch.eps[j], mu = ch.exponent[j * ch.p.size() + i];
            if (e > 0 && std::isfinite(mu) && ch.p[i] > ch.asymptotic_lower[j] && ch.p[i] < ch.asymptotic_upper[j]) inside_max = std::max(inside_max, mu / std::pow(e, k));
        }
    }
    gp << "set cbrange [0:" << (inside_max > 0 ? 1.1 * inside_max : 1.0) << "]\nset cblabel 'growth rate μ/ε" << (k == 2 ? "^2 (in T_2)" : " (in T_1)") << "'\n";
    gp << "set key outside below center horizontal Left reverse noopaque nobox\n";
    gp << "plot " << quote("data/" + files[0]) << " using 1:2:3 with image notitle, \\\n"
       << "     " << quote("data/" + files[1]) << " using 2:1 with lines lc 'black' lw 2 dt 2 title 'amplitude equation tongue', \\\n"
       << "     " << quote("data/" + files[1]) << " using 3:1 with lines lc 'black' lw 2 dt 2 notitle, \\\n"
       << "     " << quote("data/" + files[1]) << " using 4:1 with lines lc 'blue' lw 1.5 title 'exact edges (|tr M| = 2)', \\\n"
       << "     " << quote("data/" + files[1]) << " using 5:1 with lines lc 'blue' lw 1.5 notitle";
    if (plot.extra_line) gp << ", \\\n     " << quote("data/" + files[1]) << " using 6:1 with lines lc 'black' lw 1.5 dt 4 title " << quote(plot.extra_text);
    gp << "\n";
    finish(ctx, chart, PlotScript{name, 1000, 700, gp.str()}, {files[0], files[1]});

    std::ostringstream gg;
    gg << "set encoding utf8\nset title 'Exact minus asymptotic tongue edges'\n";
    gg << "set xlabel " << quote(plot.eps_label) << "\nset ylabel " << quote("gap in " + plot.parameter_label) << "\n";
    gg << "set xrange [" << plot.eps_min << ":" << plot.eps_max << "]\nset key outside below center vertical\nset grid\n";
    // The largest gap where the tongue's growth is resolved (eps >= 0.1 eps_max: below, the
    // edges' error is the trace's integration error over d|tr|/dp, which vanishes with eps).
    double max_gap = 0;
    for (std::size_t j = 0; j < ch.eps.size(); ++j) {
        if (ch.eps[j] < 0.1 * plot.eps_max) continue;
        for (double g : {ch.lower_edge[j] - ch.asymptotic_lower[j], ch.upper_edge[j] - ch.asymptotic_upper[j]}) {
            if (std::isfinite(g)) max_gap = std::max(max_gap, std::abs(g));
        }
    }
    if (max_gap < 1e-7) {
        gg << "set label 1 \"max |gap| for ε ≥ " << num(0.1 * plot.eps_max, 2) << ": " << num(max_gap, 2) << ": the edges are exact, up to the integration's error\" at graph 0.02, graph 0.06 left front\n";
        gg << "set yrange [-1e-5:1e-5]\n";
    } else {
        gg << "set label 1 \"fitted power at small ε: lower " << num(fit_l, 3) << ", upper " << num(fit_u, 3) << "\" at graph 0.02, graph 0.06 left front\n";
    }
    gg << "plot " << quote("data/" + files[2]) << " using 1:2 with lines lc 'blue' lw 2 title 'lower edge', \\\n"
       << "     " << quote("data/" + files[2]) << " using 1:3 with lines lc 'red' lw 2 title 'upper edge'";
    if (plot.reference_lower) gg << ", \\\n     " << quote("data/" + files[2]) << " using 1:4 with lines lc 'black' lw 1.5 dt 3 title " << quote(plot.reference_text);
    gg << "\n";
    gap.measured["gap_power_fit_small_eps"] = {{"lower", fit_l}, {"upper", fit_u}};
    gap.measured["max_abs_gap_eps_above_0.1_eps_max"] = max_gap;
    chart.measured["max_abs_gap_eps_above_0.1_eps_max"] = max_gap;
    write_sidecar(ctx, chart);
    finish(ctx, gap, PlotScript{gap_name, 1000, 700, gg.str()}, {files[2]});
    ctx.progress("figures: " + name + " done (" + std::to_string(plot.grid) + "x" + std::to_string(plot.grid) + " chart in " + num(ch.wall_s, 3) + " s)");
    return {chart, gap};
}

}  // namespace secular::figures::detail
