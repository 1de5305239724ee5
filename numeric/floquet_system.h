// Floquet multipliers of any spec's full equations, linearised about a state, from its
// generated code (numeric/generated_registry.h: the full flow's rhs and Jacobian, which take
// the parameters as an array), and charts of them over two parameters.
//
// For a state y(t) of y' = f(t, y; p) with f periodic of period P in t, the fundamental
// matrix Phi of the variational equation Phi' = J(t, y(t); p) Phi, Phi(0) = I, is integrated
// together with y, by the classical Runge-Kutta method of order 4 on a fixed grid of `steps`
// steps per period (method rk4), or by Taylor's method on the recurrences of the variational
// equations generated from the spec (method taylor, GeneratedFlow::integrate_variational_taylor,
// at rtol = atol = `tolerance`, ending exactly at P); the multipliers are the eigenvalues of
// Phi(P) (Eigen). The state is
// unstable when the largest |multiplier| exceeds 1 (the Floquet exponent log|lambda|/P > 0).
// When y(0) is not on a solution of period P (y(P) != y(0)), orbit_gap says by how much: the
// multipliers are then those of the map over one period, not of a periodic orbit.
#pragma once

#include "numeric/generated_registry.h"
#include "parallel/grid.h"

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace secular::floquet {

struct Multipliers {
    std::vector<std::complex<double>> values;  // eigenvalues of Phi(P)
    double max_abs = 0;                        // the largest |lambda|
    double exponent = 0;                       // log(max_abs) / P
    double orbit_gap = 0;                      // max_i |y_i(P) - y_i(0)|
    double determinant = 0;                    // det Phi(P) (Liouville: exp of the integral of tr J)
    std::vector<double> end;                   // y(P)
    std::vector<double> monodromy;             // Phi(P), row-major
    long steps = 0;                            // of the integration over the period
};

// How Phi(P) is integrated.
struct MonodromyMethod {
    std::string method = "rk4";  // rk4 | taylor
    int steps = 256;             // rk4: steps per period
    double tolerance = 1e-12;    // taylor: rtol = atol
};

// "rk4" or "taylor"; throws std::invalid_argument naming the method otherwise, and for taylor
// on a flow without the generated variational entry (its variational_refusal).
void check_monodromy(const generated::GeneratedFlow& flow, const MonodromyMethod& how);

// `p`: the flow's parameter array; y0: the state at t = 0 (full state, flow.dimension()).
// Multipliers::steps is the number of steps taken (rk4: `steps`).
Multipliers multipliers(const generated::GeneratedFlow& flow, const std::vector<double>& p, const std::vector<double>& y0,
                        double period, const MonodromyMethod& how);
Multipliers multipliers(const generated::GeneratedFlow& flow, const std::vector<double>& p, const std::vector<double>& y0,
                        double period, int steps);

// The multipliers of the periodic orbit of period P found from y0 by shooting (Newton on
// y(P) = y(0), at most 30 steps; where it stalls, again after following the flow for 60
// periods); orbit_gap says how far it got.
Multipliers periodic_multipliers(const generated::GeneratedFlow& flow, const std::vector<double>& p, std::vector<double> y0, double period,
                                 const MonodromyMethod& how);

struct SystemChartOptions {
    std::size_t x_index = 0, y_index = 1;  // which entries of the parameter array vary
    std::vector<double> x, y;              // the grid values
    std::vector<double> parameters;        // the others (and p[0] = eps unless it varies)
    std::vector<double> about;             // the state at t = 0
    // The period of each cell (row-major, y outer): computed by the caller, which may need
    // GiNaC (not thread-safe) to find it; NaN: the cell is skipped.
    std::vector<double> periods;
    MonodromyMethod monodromy;  // rk4 with its steps, or taylor with its tolerance
    int threads = 0;  // 0: hardware concurrency
    const parallel::Cluster* cluster = nullptr;  // under mpirun: the cells spread over the ranks (parallel/grid.h)
    // A long chart's progress (parallel::GridOptions::progress); empty: silent.
    std::function<void(std::size_t done, std::size_t count, double elapsed_s)> progress{};
    // Linearise about the periodic orbit found from `about` by Newton's method on y(P) = y(0)
    // (shooting, per cell), not about `about` itself: a hard forcing's response (no trivial state).
    bool periodic_orbit = false;
};

struct SystemChart {
    std::vector<double> x, y;
    std::vector<double> max_abs, exponent;  // row-major, y outer
    double max_orbit_gap = 0;
    long min_steps = 0, max_steps = 0;  // per period over the cells integrated (taylor's vary)
    double wall_s = 0;
    parallel::WorkersInfo workers;  // who computed the cells
};

SystemChart compute_system_chart(const generated::GeneratedFlow& flow, const SystemChartOptions& options);

}  // namespace secular::floquet
