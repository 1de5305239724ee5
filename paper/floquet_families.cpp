// The paper's two Floquet families (paper/floquet_families.h).
#include "paper/floquet_families.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace secular::paper {

using floquet::Column;
using floquet::Family;
using floquet::unfilled_column;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The sliding solution of x'' = -eps^2 sin x, x(0) = 0, x'(0) = 1 (energy 1/2): the period
// of x mod 2 pi by the trapezoid rule on the periodic integrand (exponentially accurate).
double sliding_period(double eps) {
    const int n = 512;
    double s = 0;
    for (int k = 0; k < n; ++k) {
        const double x = 2 * std::numbers::pi * k / n;
        s += 1 / std::sqrt(1 - 2 * eps * eps * (1 - std::cos(x)));
    }
    return s * 2 * std::numbers::pi / n;
}

}  // namespace

Family mathieu_family() {
    Family f;
    f.name = "mathieu";
    f.parameter = "delta";
    f.equation = "u'' + (1 + delta - eps cos 2t) u = 0";
    f.column = [](double eps, int steps) {
        Column c = unfilled_column(eps, steps, 1);
        c.period = std::numbers::pi;
        const double h = c.period / steps;
        for (int k = 0; k <= 2 * steps; ++k) c.q0[static_cast<std::size_t>(k)] = 1 - eps * std::cos(2 * (0.5 * h * k));
        return c;
    };
    f.asymptotic_lower = [](double eps) { return -eps / 2; };
    f.asymptotic_upper = [](double eps) { return eps / 2; };
    f.time_scale_power = 1;
    return f;
}

Family sliding_dimer_family() {
    Family f;
    f.name = "sliding_dimer";
    f.parameter = "eta";
    f.equation = "y'' + (1/4 - eta eps^2 + eps^2 cos x(tau)) y = 0,  x'' = -eps^2 sin x, x(0) = 0, x'(0) = 1";
    f.column = [](double eps, int steps) {
        Column c = unfilled_column(eps, steps, -eps * eps);
        if (!(2 * eps * eps * 2 < 1)) {  // the dimer does not slide over the top (x = pi)
            c.period = nan;
            return c;
        }
        c.period = sliding_period(eps);
        // x at the half-step nodes, RK4 with 4 substeps per half step.
        const int sub = 4;
        const double dt = c.period / steps / 2 / sub;
        const double e2 = eps * eps;
        double x = 0, v = 1;
        c.q0[0] = 0.25 + e2 * std::cos(x);
        for (int k = 1; k <= 2 * steps; ++k) {
            for (int r = 0; r < sub; ++r) {
                const double k1x = v, k1v = -e2 * std::sin(x);
                const double k2x = v + 0.5 * dt * k1v, k2v = -e2 * std::sin(x + 0.5 * dt * k1x);
                const double k3x = v + 0.5 * dt * k2v, k3v = -e2 * std::sin(x + 0.5 * dt * k2x);
                const double k4x = v + dt * k3v, k4v = -e2 * std::sin(x + dt * k3x);
                x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
                v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            }
            c.q0[static_cast<std::size_t>(k)] = 0.25 + e2 * std::cos(x);
        }
        return c;
    };
    f.asymptotic_lower = [](double) { return 0.0; };
    f.asymptotic_upper = [](double) { return 1.0; };
    f.time_scale_power = 2;
    return f;
}

}  // namespace secular::paper
