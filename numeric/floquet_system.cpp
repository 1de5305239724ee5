#include "numeric/floquet_system.h"

#include "numeric/generated_integrate.h"
#include "numeric/integrator.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace secular::floquet {

namespace {

// z' = F(t, z) for z = (y, Phi row-major): y' = f(t, y), Phi' = J(t, y) Phi.
struct Augmented {
    const generated::GeneratedFlow& flow;
    const double* p;
    std::size_t n;
    mutable std::vector<double> jac;

    void operator()(double t, const double* z, double* dz) const {
        flow.rhs(t, z, dz, p);
        flow.jacobian(t, z, jac.data(), p);
        const double* phi = z + n;
        double* dphi = dz + n;
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < n; ++j) {
                double s = 0;
                for (std::size_t k = 0; k < n; ++k) s += jac[i * n + k] * phi[k * n + j];
                dphi[i * n + j] = s;
            }
        }
    }
};

// z = (y, Phi) at t = P by the classical Runge-Kutta method, `steps` fixed steps.
void rk4(const generated::GeneratedFlow& flow, const std::vector<double>& p, std::vector<double>& z, double period, int steps) {
    const std::size_t n = flow.dimension(), m = z.size();
    std::vector<double> k1(m), k2(m), k3(m), k4(m), tmp(m);
    const Augmented f{flow, p.data(), n, std::vector<double>(n * n)};
    const double h = period / steps;
    for (int s = 0; s < steps; ++s) {
        const double t = s * h;
        f(t, z.data(), k1.data());
        for (std::size_t i = 0; i < m; ++i) tmp[i] = z[i] + 0.5 * h * k1[i];
        f(t + 0.5 * h, tmp.data(), k2.data());
        for (std::size_t i = 0; i < m; ++i) tmp[i] = z[i] + 0.5 * h * k2[i];
        f(t + 0.5 * h, tmp.data(), k3.data());
        for (std::size_t i = 0; i < m; ++i) tmp[i] = z[i] + h * k3[i];
        f(t + h, tmp.data(), k4.data());
        for (std::size_t i = 0; i < m; ++i) z[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
}

// z = (y, Phi) at t = P by the generated Taylor integrator of the variational equations. A
// failure (coefficients or state no longer finite: the state runs off within the period, as
// in a trial step of the shooting) leaves z not finite, as rk4's overflow does: the cell is
// then unstable (|lambda| infinite) or its orbit not found, never a number made up.
long taylor(const generated::GeneratedFlow& flow, const std::vector<double>& p, std::vector<double>& z, double period, double tolerance) {
    numeric::IntegratorOptions o;
    o.method = "taylor";
    o.rtol = tolerance;
    o.atol = tolerance;
    try {
        return static_cast<long>(flow.integrate_variational_taylor(p.data(), 0.0, period, z, o, {}, {}).steps);
    } catch (const numeric::IntegrationError& e) {
        // Copied out of the library's object (generated_integrate.cpp's from_compiled says why)
        // before it is judged: "not finite" is an overflow, anything else a failure to report.
        const std::string reason = e.reason();
        if (reason.find("not finite") == std::string::npos) throw numeric::IntegrationError(e.method(), e.t(), reason);
        std::fill(z.begin(), z.end(), std::numeric_limits<double>::infinity());
        return 0;
    }
}

}  // namespace

void check_monodromy(const generated::GeneratedFlow& flow, const MonodromyMethod& how) {
    if (how.method == "rk4") {
        if (how.steps < 1) throw std::invalid_argument("floquet: at least one step per period");
        return;
    }
    if (how.method != "taylor") throw std::invalid_argument("floquet: the monodromy is integrated by rk4 or taylor, not '" + how.method + "'");
    if (!(how.tolerance > 0) || !(how.tolerance < 1)) throw std::invalid_argument("floquet: the Taylor tolerance must lie in (0, 1)");
    if (const std::string why = numeric::variational_taylor_refusal(flow); !why.empty()) {
        throw std::invalid_argument("taylor cannot integrate the variational equations of the " + std::string(flow.name) + " flow: " + why);
    }
}

Multipliers multipliers(const generated::GeneratedFlow& flow, const std::vector<double>& p, const std::vector<double>& y0,
                        double period, int steps) {
    return multipliers(flow, p, y0, period, MonodromyMethod{.method = "rk4", .steps = steps});
}

Multipliers multipliers(const generated::GeneratedFlow& flow, const std::vector<double>& p, const std::vector<double>& y0,
                        double period, const MonodromyMethod& how) {
    const std::size_t n = flow.dimension();
    if (flow.rhs == nullptr || flow.jacobian == nullptr) throw std::invalid_argument("floquet: the flow has no rhs or Jacobian");
    if (y0.size() != n) throw std::invalid_argument("floquet: the state has the wrong size");
    if (!(period > 0) || !std::isfinite(period)) throw std::invalid_argument("floquet: the period must be positive and finite");
    check_monodromy(flow, how);
    const std::size_t m = n + n * n;
    std::vector<double> z(m, 0.0);
    std::copy(y0.begin(), y0.end(), z.begin());
    for (std::size_t i = 0; i < n; ++i) z[n + i * n + i] = 1;
    long steps = how.steps;
    if (how.method == "taylor") {
        steps = taylor(flow, p, z, period, how.tolerance);
    } else {
        rk4(flow, p, z, period, how.steps);
    }
    Eigen::MatrixXd phi(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) phi(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = z[n + i * n + j];
    Multipliers out;
    const Eigen::EigenSolver<Eigen::MatrixXd> es(phi, false);
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
        const std::complex<double> l = es.eigenvalues()[i];
        out.values.push_back(l);
        out.max_abs = std::max(out.max_abs, std::abs(l));
    }
    out.exponent = std::log(out.max_abs) / period;
    out.determinant = phi.determinant();
    for (std::size_t i = 0; i < n; ++i) out.orbit_gap = std::max(out.orbit_gap, std::abs(z[i] - y0[i]));
    out.end.assign(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(n));
    out.monodromy.assign(z.begin() + static_cast<std::ptrdiff_t>(n), z.end());
    out.steps = steps;
    if (!std::isfinite(out.max_abs)) out.exponent = std::numeric_limits<double>::infinity();
    return out;
}

namespace {

// Newton on y(P) - y(0) = 0 from y0: (Phi - I) dy = y(0) - y(P), a step halved until the gap
// falls (a step that never does ends the search).
Multipliers shoot(const generated::GeneratedFlow& flow, const std::vector<double>& p, std::vector<double> y0, double period, const MonodromyMethod& how) {
    const auto n = static_cast<Eigen::Index>(flow.dimension());
    Multipliers m = multipliers(flow, p, y0, period, how);
    for (int iter = 0; iter < 30 && m.orbit_gap > 1e-11 && std::isfinite(m.orbit_gap); ++iter) {
        Eigen::MatrixXd a(n, n);
        Eigen::VectorXd r(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            for (Eigen::Index j = 0; j < n; ++j) a(i, j) = m.monodromy[static_cast<std::size_t>(i * n + j)] - (i == j ? 1.0 : 0.0);
            r(i) = y0[static_cast<std::size_t>(i)] - m.end[static_cast<std::size_t>(i)];
        }
        const Eigen::VectorXd dy = a.colPivHouseholderQr().solve(r);
        bool better = false;
        for (double scale = 1; scale > 1e-3 && !better; scale /= 2) {
            std::vector<double> y = y0;
            for (Eigen::Index i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] += scale * dy(i);
            Multipliers next = multipliers(flow, p, y, period, how);
            if (next.orbit_gap < m.orbit_gap) {
                better = true;
                y0 = std::move(y);
                m = std::move(next);
            }
        }
        if (!better) break;
    }
    return m;
}

}  // namespace

Multipliers periodic_multipliers(const generated::GeneratedFlow& flow, const std::vector<double>& p, std::vector<double> y0, double period,
                                 const MonodromyMethod& how) {
    // From y0, one Newton step solves the linear forced response, the weak nonlinearity takes a
    // few more. Near a resonance Phi - I is nearly singular and the search may stall far from
    // an orbit: then the flow itself is followed for 60 periods (a damped system nears its
    // attracting orbit) and the search starts again from there.
    Multipliers m = shoot(flow, p, y0, period, how);
    if (m.orbit_gap <= 1e-9 || !std::isfinite(m.orbit_gap)) return m;
    std::vector<double> y = std::move(y0);
    for (int k = 0; k < 60; ++k) {
        const Multipliers once = multipliers(flow, p, y, period, how);
        if (!std::isfinite(once.orbit_gap)) return m;
        y = once.end;
    }
    Multipliers again = shoot(flow, p, y, period, how);
    return again.orbit_gap < m.orbit_gap ? again : m;
}

SystemChart compute_system_chart(const generated::GeneratedFlow& flow, const SystemChartOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t nx = o.x.size(), ny = o.y.size(), cells = nx * ny;
    if (o.periods.size() != cells) throw std::invalid_argument("floquet: one period per cell");
    if (o.x_index >= o.parameters.size() || o.y_index >= o.parameters.size() || o.x_index == o.y_index)
        throw std::invalid_argument("floquet: the two chart parameters must be distinct entries of the parameter array");
    check_monodromy(flow, o.monodromy);  // before any cell
    SystemChart ch;
    ch.x = o.x;
    ch.y = o.y;
    ch.max_abs.assign(cells, std::numeric_limits<double>::quiet_NaN());
    ch.exponent.assign(cells, std::numeric_limits<double>::quiet_NaN());
    // One cell a grid point (parallel/grid.h): its largest |multiplier|, exponent and orbit gap.
    const auto cell = [&](std::size_t c) -> parallel::PointResult {
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        if (!std::isfinite(o.periods[c])) return {nan, nan, 0.0, 0.0};
        std::vector<double> p = o.parameters;
        p[o.x_index] = o.x[c % nx];
        p[o.y_index] = o.y[c / nx];
        const Multipliers m = o.periodic_orbit ? periodic_multipliers(flow, p, o.about, o.periods[c], o.monodromy)
                                               : multipliers(flow, p, o.about, o.periods[c], o.monodromy);
        return {m.max_abs, m.exponent, m.orbit_gap, static_cast<double>(m.steps)};
    };
    const parallel::GridRun run = parallel::run_grid(cells, cell, parallel::GridOptions{.threads = o.threads, .cluster = o.cluster, .progress = o.progress});
    std::vector<double> gaps(cells, 0.0);
    bool first = true;
    for (std::size_t c = 0; c < cells; ++c) {
        const auto& r = run.results[c];
        ch.max_abs[c] = r.at(0);
        ch.exponent[c] = r.at(1);
        gaps[c] = r.at(2);
        if (!std::isfinite(o.periods[c])) continue;
        const auto steps = static_cast<long>(r.at(3));
        ch.min_steps = first ? steps : std::min(ch.min_steps, steps);
        ch.max_steps = first ? steps : std::max(ch.max_steps, steps);
        first = false;
    }
    ch.workers = parallel::workers_of(run);
    for (const double g : gaps) ch.max_orbit_gap = std::max(ch.max_orbit_gap, g);
    ch.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ch;
}

}  // namespace secular::floquet
