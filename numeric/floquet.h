// Floquet stability charts of Hill equations  y'' + q(t) y = 0,  q periodic of period P.
//
// The monodromy matrix M (the fundamental matrix after one period, from the identity) is
// computed with the classical Runge-Kutta method of order 4 on a fixed grid of `steps`
// steps per period; det M = 1 (Liouville), so the multipliers are
//   lambda = tr/2 +- sqrt(tr^2/4 - 1),
// and the solution y = 0 is unstable exactly where |tr M| > 2 (the Floquet exponent
// mu = log(max |lambda|) / P is then positive).
//
// A chart is a family q(t) = q0(t; eps) + slope(eps) * p over a grid of (p, eps): for each
// eps (a column) the period and q0 at the Runge-Kutta nodes are tabulated once, and every
// p of the column reuses them. Columns are the points of a grid (parallel/grid.h). The edges of the first
// instability tongue (the unstable interval in p that contains the asymptotic tongue's
// centre) are located in each column by bisection on |tr M| - 2.
//
// The families themselves are the caller's (the paper's two are in paper/floquet_families.h).
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace secular::parallel {
class Cluster;
}

namespace secular::floquet {

// q0 at the Runge-Kutta nodes of one period: q0[2k] at t_k = k h, q0[2k+1] at t_k + h/2,
// k = 0..steps (h = period / steps), so 2*steps + 1 values.
struct Column {
    double eps = 0;
    double period = 0;
    int steps = 0;
    std::vector<double> q0;
    double slope = 1;  // dq/dp
};

struct Family {
    std::string name;       // for files and captions
    std::string parameter;  // the row parameter p
    std::string equation;   // one line, for captions
    // The column at eps with `steps` Runge-Kutta steps per period.
    std::function<Column(double eps, int steps)> column;
    // The asymptotic tongue (from the amplitude equations) at eps: lower(eps) < p < upper(eps).
    std::function<double(double eps)> asymptotic_lower;
    std::function<double(double eps)> asymptotic_upper;
    double time_scale_power = 1;  // mu / eps^k is the growth rate in the slow time T_k
};

// A column's header: eps, steps and slope, its coefficient at the 2 steps + 1 half-step nodes
// NaN until the family fills them in.
Column unfilled_column(double eps, int steps, double slope);

// The monodromy of y'' + (q0 + slope * p) y = 0 over the column's period (row-major 2x2).
struct Monodromy {
    double m[4] = {1, 0, 0, 1};
    [[nodiscard]] double trace() const { return m[0] + m[3]; }
    [[nodiscard]] double determinant() const { return m[0] * m[3] - m[1] * m[2]; }
};
Monodromy monodromy(const Column& column, double p);

// |tr M| > 2, with a margin of 1e-10 for the rounding of the integration (at eps = 0 the
// trace is exactly -2 on the tongue's tip).
inline bool unstable_trace(double trace) { return std::abs(trace) > 2 + 2e-10; }

// The largest modulus of the multipliers of a monodromy with det 1 (|tr| <= 2: 1).
double max_multiplier(double trace);

struct ChartOptions {
    double p_min = -1, p_max = 1;
    double eps_min = 0, eps_max = 1;
    int n_p = 200;
    int n_eps = 200;
    int steps = 512;     // Runge-Kutta steps per period
    int threads = 0;     // 0: std::thread::hardware_concurrency()
    const parallel::Cluster* cluster = nullptr;  // under mpirun: the columns spread over the ranks (parallel/grid.h)
    bool edges = true;   // locate the first tongue's edges in each column
    int bisections = 40;
};

struct Chart {
    std::string family;
    std::string parameter;
    ChartOptions options;
    std::vector<double> p;      // n_p values
    std::vector<double> eps;    // n_eps values
    // Row-major by eps: index j * n_p + i for (p[i], eps[j]).
    std::vector<double> trace;
    std::vector<double> multiplier;  // max |lambda|
    std::vector<double> exponent;    // mu = log(max |lambda|) / period
    std::vector<double> period;      // per column
    // The first tongue's edges per column (NaN where not found, e.g. eps = 0).
    std::vector<double> lower_edge;
    std::vector<double> upper_edge;
    std::vector<double> asymptotic_lower;
    std::vector<double> asymptotic_upper;
    double wall_s = 0;
    int threads = 1;
    long monodromies = 0;  // integrations done (grid and bisections)
    [[nodiscard]] bool unstable(std::size_t i, std::size_t j) const { return unstable_trace(trace[j * p.size() + i]); }
};

Chart compute_chart(const Family& family, const ChartOptions& options);

// The edges of the unstable interval of `column` that contains p_centre (found by walking
// out from p_centre in steps of `step` up to `reach`, then bisecting on the plain sign of
// |tr M| - 2); NaN, NaN when p_centre is stable.
std::pair<double, double> tongue_edges(const Column& column, double p_centre, double step, double reach, int bisections);

}  // namespace secular::floquet
