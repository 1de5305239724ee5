#include "numeric/floquet.h"

#include "io/interrupt.h"
#include "parallel/grid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace secular::floquet {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Column unfilled_column(double eps, int steps, double slope) {
    Column c;
    c.eps = eps;
    c.steps = steps;
    c.slope = slope;
    c.q0.assign(static_cast<std::size_t>(2 * steps + 1), nan);
    return c;
}

Monodromy monodromy(const Column& c, double p) {
    // Two solutions at once: (y, v) from (1, 0) and from (0, 1); y' = v, v' = -q y.
    double y1 = 1, v1 = 0, y2 = 0, v2 = 1;
    const double h = c.period / c.steps;
    const double s = c.slope * p;
    const double* q = c.q0.data();
    for (int k = 0; k < c.steps; ++k) {
        const double qa = q[2 * k] + s, qm = q[2 * k + 1] + s, qb = q[2 * k + 2] + s;
        // RK4 for the linear system, applied to both solutions.
        auto step = [&](double& y, double& v) {
            const double k1y = v, k1v = -qa * y;
            const double y2m = y + 0.5 * h * k1y, v2m = v + 0.5 * h * k1v;
            const double k2y = v2m, k2v = -qm * y2m;
            const double y3m = y + 0.5 * h * k2y, v3m = v + 0.5 * h * k2v;
            const double k3y = v3m, k3v = -qm * y3m;
            const double y4 = y + h * k3y, v4 = v + h * k3v;
            const double k4y = v4, k4v = -qb * y4;
            y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
            v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        };
        step(y1, v1);
        step(y2, v2);
    }
    Monodromy m;
    m.m[0] = y1;
    m.m[1] = y2;
    m.m[2] = v1;
    m.m[3] = v2;
    return m;
}

double max_multiplier(double trace) {
    const double a = std::abs(trace) / 2;
    if (!unstable_trace(trace)) return 1;
    return a + std::sqrt(a * a - 1);
}

namespace {

// The edge |tr M| = 2 between a parameter `inside` the tongue and one `outside`, by
// `bisections` bisections on the plain sign of |tr M| - 2 (no margin: a margin would bias
// the edge by margin / (d|tr|/dp), large where the tongue's growth is slow).
double bisect_edge(const Column& column, double inside, double outside, int bisections) {
    for (int k = 0; k < bisections; ++k) {
        const double mid = 0.5 * (inside + outside);
        if (std::abs(monodromy(column, mid).trace()) > 2) inside = mid;
        else outside = mid;
    }
    return 0.5 * (inside + outside);
}

}  // namespace

std::pair<double, double> tongue_edges(const Column& column, double centre, double step, double reach, int bisections) {
    if (!std::isfinite(column.period)) return {nan, nan};
    auto unstable = [&](double p) { return unstable_trace(monodromy(column, p).trace()); };
    if (!unstable(centre)) return {nan, nan};
    auto edge = [&](double dir) {
        double inside = centre;
        double outside = nan;
        for (double d = step; d <= reach + 1e-12; d += step) {
            const double p = centre + dir * d;
            if (!unstable(p)) {
                outside = p;
                break;
            }
            inside = p;
        }
        if (std::isnan(outside)) return nan;
        return bisect_edge(column, inside, outside, bisections);
    };
    return {edge(-1), edge(+1)};
}

Chart compute_chart(const Family& family, const ChartOptions& o) {
    if (o.n_p < 2 || o.n_eps < 2 || o.steps < 8) throw std::invalid_argument("floquet: the chart needs at least 2 x 2 points and 8 steps");
    const auto start = std::chrono::steady_clock::now();
    Chart ch;
    ch.family = family.name;
    ch.parameter = family.parameter;
    ch.options = o;
    for (int i = 0; i < o.n_p; ++i) ch.p.push_back(o.p_min + (o.p_max - o.p_min) * i / (o.n_p - 1));
    for (int j = 0; j < o.n_eps; ++j) ch.eps.push_back(o.eps_min + (o.eps_max - o.eps_min) * j / (o.n_eps - 1));
    const std::size_t cells = static_cast<std::size_t>(o.n_p) * static_cast<std::size_t>(o.n_eps);
    ch.trace.assign(cells, nan);
    ch.multiplier.assign(cells, nan);
    ch.exponent.assign(cells, nan);
    ch.period.assign(static_cast<std::size_t>(o.n_eps), nan);
    ch.lower_edge.assign(static_cast<std::size_t>(o.n_eps), nan);
    ch.upper_edge.assign(static_cast<std::size_t>(o.n_eps), nan);
    ch.asymptotic_lower.resize(static_cast<std::size_t>(o.n_eps));
    ch.asymptotic_upper.resize(static_cast<std::size_t>(o.n_eps));
    const double dp = (o.p_max - o.p_min) / (o.n_p - 1);
    // One column (one eps) a grid point (parallel/grid.h): the column's period, asymptotic
    // tongue, edges and integrations, then its n_p traces.
    enum : std::size_t { period_at, lower_at, upper_at, lower_edge_at, upper_edge_at, count_at, traces_at };
    const auto column = [&](std::size_t uj) -> parallel::PointResult {
        const double eps = ch.eps[uj];
        const std::size_t n_p = static_cast<std::size_t>(o.n_p);
        parallel::PointResult out(traces_at + n_p, nan);
        const Column col = family.column(eps, o.steps);
        out[period_at] = col.period;
        out[lower_at] = family.asymptotic_lower(eps);
        out[upper_at] = family.asymptotic_upper(eps);
        long local = 0;
        if (std::isfinite(col.period)) {
            for (std::size_t i = 0; i < n_p; ++i) {
                // After a Ctrl-C nothing more is computed (run_grid throws once the workers stop).
                io::check_interrupted();
                out[traces_at + i] = monodromy(col, ch.p[i]).trace();
                ++local;
            }
        }
        const auto trace_at = [&](int i) { return out[traces_at + static_cast<std::size_t>(i)]; };
        if (std::isfinite(col.period) && o.edges) {
            const double centre = 0.5 * (out[lower_at] + out[upper_at]);
            auto unstable_at = [&](int i) { return unstable_trace(trace_at(i)); };
            auto bisect = [&](double inside, double outside) {
                local += std::max(o.bisections, 0);
                return bisect_edge(col, inside, outside, o.bisections);
            };
            const int i0 = static_cast<int>(std::lround((centre - o.p_min) / dp));
            // Where the centre's |tr| - 2 is under 1e-8 the growth is below what the
            // integration resolves: the edges are left NaN.
            const double tr_centre = monodromy(col, centre).trace();
            if (std::abs(tr_centre) - 2 > 1e-8) {
                if (i0 >= 0 && i0 < o.n_p && unstable_at(i0)) {
                    // Bracket on the grid, then bisect.
                    int r = i0;
                    while (r + 1 < o.n_p && unstable_at(r + 1)) ++r;
                    int l = i0;
                    while (l - 1 >= 0 && unstable_at(l - 1)) --l;
                    if (r + 1 < o.n_p) out[upper_edge_at] = bisect(ch.p[static_cast<std::size_t>(r)], ch.p[static_cast<std::size_t>(r + 1)]);
                    if (l - 1 >= 0) out[lower_edge_at] = bisect(ch.p[static_cast<std::size_t>(l)], ch.p[static_cast<std::size_t>(l - 1)]);
                } else {
                    // A tongue narrower than the grid: walk from its centre in fine steps.
                    const double width = std::abs(out[upper_at] - out[lower_at]);
                    const double step = std::max(width / 16, 1e-12);
                    const auto [lo, hi] = tongue_edges(col, centre, step, 4 * width + 2 * dp, o.bisections);
                    out[lower_edge_at] = lo;
                    out[upper_edge_at] = hi;
                    local += 2L * o.bisections + 64;
                }
            }
        }
        out[count_at] = static_cast<double>(local);
        return out;
    };
    const parallel::GridRun run = parallel::run_grid(static_cast<std::size_t>(o.n_eps), column, parallel::GridOptions{.threads = o.threads, .cluster = o.cluster});
    ch.threads = run.workers;
    long count = 0;
    for (std::size_t uj = 0; uj < run.results.size(); ++uj) {
        const auto& r = run.results[uj];
        ch.period[uj] = r.at(period_at);
        ch.asymptotic_lower[uj] = r.at(lower_at);
        ch.asymptotic_upper[uj] = r.at(upper_at);
        ch.lower_edge[uj] = r.at(lower_edge_at);
        ch.upper_edge[uj] = r.at(upper_edge_at);
        count += static_cast<long>(r.at(count_at));
        if (!std::isfinite(ch.period[uj])) continue;
        for (std::size_t i = 0; i < static_cast<std::size_t>(o.n_p); ++i) {
            const std::size_t k = uj * static_cast<std::size_t>(o.n_p) + i;
            const double tr = r.at(traces_at + i);
            ch.trace[k] = tr;
            ch.multiplier[k] = max_multiplier(tr);
            ch.exponent[k] = std::log(ch.multiplier[k]) / ch.period[uj];
        }
    }
    ch.monodromies = count;
    ch.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ch;
}

}  // namespace secular::floquet
