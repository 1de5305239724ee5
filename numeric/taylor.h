// A Taylor-series integrator (the approach of Jorba & Zou's taylor and of heyoka) for the
// flows the code generator emits: symbolic/codegen/codegen.cpp writes, beside each flow's right-hand
// side, the recurrences of its Taylor coefficients over the expression's DAG (sums, Cauchy
// products, powers, sin/cos, sinh/cosh, exp and log as coupled recurrences), a function
// jet(t, y, order, w) that fills row i of w (stride taylor_detail::coefficients) with the
// coefficients y_i^[0..order] of the solution through y at t. This header drives it:
//
// - order p = ceil(-ln(tol)/2 + 1), tol = min(rtol, atol), held for the whole run (Jorba & Zou,
//   "A software package for the numerical integration of ODEs by means of high-order Taylor
//   methods", Exp. Math. 14 (2005), sec. 3.2);
// - step h = min over k in {p-1, p} of (tol_k / ||y^[k]||)^(1/k) times exp(-0.7/(p-1)) (the
//   safety factor heyoka uses), tol_k = max(atol, rtol ||y||), max norms over the components;
// - dense output from the series itself: an output time inside a step is the polynomial
//   evaluated there (steps are never shortened to land on output times);
// - a non-finite coefficient (a singularity within reach) or a step below the time's
//   resolution is an IntegrationError, as for the other methods.
//
// stats.rhs_evals counts jets (one per step, each of order p; its cost is that of about p^2/2
// right-hand sides for products, p for the rest), stats.steps the steps. Header-only, like
// numeric/dop853.h, so that generated code compiled at run time needs nothing of the tool's.
#pragma once

#include "numeric/dop853.h"
#include "numeric/integrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace secular::numeric {

namespace taylor_detail {

// Room for the coefficients 0..max_order of every node of a jet.
inline constexpr int max_order = 40;
inline constexpr int coefficients = max_order + 1;

// The order for a tolerance: Jorba & Zou's p = -ln(tol)/2 + 1, at least 4.
inline int order_for(double tol) {
    const double p = std::ceil(-0.5 * std::log(tol) + 1);
    if (!(p >= 4)) return 4;
    return p > max_order ? max_order : static_cast<int>(p);
}

// sum_k c[k] dt^k, k = 0..order.
inline double horner(const double* c, int order, double dt) {
    double v = c[order];
    for (int k = order - 1; k >= 0; --k) v = v * dt + c[k];
    return v;
}

// horner for every component at once (row i of w, stride coefficients): the Dim chains of
// multiply-adds interleaved instead of one after the other, the same arithmetic per component.
template <int Dim>
inline void horner_all(const double* w, int order, double dt, double* out) {
    for (int i = 0; i < Dim; ++i) out[i] = w[i * coefficients + order];
    for (int k = order - 1; k >= 0; --k) {
        for (int i = 0; i < Dim; ++i) out[i] = out[i] * dt + w[i * coefficients + k];
    }
}

}  // namespace taylor_detail

// Taylor's method on a generated jet (see above); the same arguments, checks and failures as
// integrate() (options.method is ignored; `sample(t, y)` is called at each of `times`).
// `work` is the jet's workspace (its nodes times taylor_detail::coefficients doubles).
template <int Dim, class Jet, class Sample>
IntegrationStats integrate_taylor_fixed(Jet&& jet, double t0, double t_end, std::vector<double>& y,
                                        const IntegratorOptions& options, const std::vector<double>& times,
                                        Sample&& sample, double* work) {
    using taylor_detail::coefficients;
    dop853_detail::check_arguments(Dim, t0, t_end, y, options, times);
    IntegrationStats stats;
    stats.method = "taylor";
    stats.t_reached = t0;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    const int p = taylor_detail::order_for(std::min(options.rtol, options.atol));
    const double safety = std::exp(-0.7 / (p - 1));
    double out[static_cast<std::size_t>(Dim > 0 ? Dim : 1)];
    double t = t0, carry = 0;  // compensated sum of the steps: 1e7 steps keep t to an ulp or so
    std::size_t next = 0;
    for (;;) {
        jet(t, y.data(), p, work);
        ++stats.rhs_evals;
        double ny = 0, n1 = 0, n2 = 0;
        for (int i = 0; i < Dim; ++i) {
            const double* c = work + i * coefficients;
            ny = std::max(ny, std::abs(c[0]));
            n1 = std::max(n1, std::abs(c[p - 1]));
            n2 = std::max(n2, std::abs(c[p]));
        }
        if (!std::isfinite(n1) || !std::isfinite(n2)) {
            throw IntegrationError("taylor", t, "the Taylor coefficients are not finite (a singularity within reach of t)");
        }
        const double tol = std::max(options.atol, options.rtol * ny);
        double h = std::numeric_limits<double>::infinity();
        if (n1 > 0) h = std::pow(tol / n1, 1.0 / (p - 1));
        if (n2 > 0) h = std::min(h, std::pow(tol / n2, 1.0 / p));
        h *= safety;
        if (options.max_step > 0) h = std::min(h, options.max_step);
        const bool last = !(t + h < t_end);
        if (last) h = t_end - t;
        if (!(h > 0) || (!last && t + h == t)) {
            throw IntegrationError("taylor", t, "step size too small (h = " + std::to_string(h) + ")");
        }
        // The output times within this step, from the series.
        while (next < times.size() && (last || times[next] - t <= h)) {
            const double dt = std::min(times[next] - t, h);
            taylor_detail::horner_all<Dim>(work, p, dt, out);
            sample(times[next], out);
            ++next;
        }
        bool finite = true;
        taylor_detail::horner_all<Dim>(work, p, h, out);
        for (int i = 0; i < Dim; ++i) {
            y[static_cast<std::size_t>(i)] = out[i];
            finite = finite && std::isfinite(out[i]);
        }
        ++stats.steps;
        if (last) {
            t = t_end;
        } else {
            const double step = h - carry;
            const double sum = t + step;
            carry = (sum - t) - step;
            t = sum;
        }
        stats.t_reached = t;
        if (!finite) throw IntegrationError("taylor", t, "the state is not finite");
        if (last) break;
        if (stats.steps >= options.max_steps) {
            throw IntegrationError("taylor", t, "too many steps (" + std::to_string(options.max_steps) + ")");
        }
    }
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.cpu_s = process_cpu_seconds() - cpu_start;
    return stats;
}

}  // namespace secular::numeric
