#include "numeric/energy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace secular::numeric {

namespace {

using GiNaC::ex;

constexpr int gauss_points = 10;

// Nodes and weights of Gauss-Legendre on [0, 1], by Newton's iteration on P_n.
struct GaussLegendre {
    std::array<double, gauss_points> x{}, w{};
    GaussLegendre() {
        const int n = gauss_points;
        for (int i = 0; i < n; ++i) {
            double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
            double dp = 1;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1, p1 = z;
                for (int k = 2; k <= n; ++k) {
                    const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (z * p1 - p0) / (z * z - 1);
                const double dz = p1 / dp;
                z -= dz;
                if (std::abs(dz) < 1e-16) break;
            }
            x[static_cast<std::size_t>(i)] = 0.5 * (1 - z);
            w[static_cast<std::size_t>(i)] = 1.0 / ((1 - z * z) * dp * dp);  // 2/((1-z^2)P'^2), halved
        }
    }
};

const GaussLegendre& gauss() {
    static const GaussLegendre g;
    return g;
}

}  // namespace

ConservativeCheck check_conservative(const RuntimeRhs& rhs) {
    ConservativeCheck out;
    if (!rhs.autonomous()) {
        out.reason = "the equations depend on time explicitly";
        return out;
    }
    const auto& f = rhs.expressions();
    const auto& vars = rhs.variables();
    const std::size_t n = rhs.coordinate_names().size();
    // As expressions: copying them into GiNaC::symbol would slice the realsymbols (has() and
    // subs() would then not find them).
    std::vector<ex> positions, velocities;
    for (std::size_t i = 0; i < n; ++i) {
        positions.push_back(vars.op(1 + 2 * i));
        velocities.push_back(vars.op(2 + 2 * i));
    }
    auto position = [&](std::size_t i) -> const ex& { return positions[i]; };
    auto velocity = [&](std::size_t i) -> const ex& { return velocities[i]; };
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (f[2 * i + 1].has(velocity(j))) {
                out.reason = "the force on '" + rhs.coordinate_names()[i] + "' depends on a velocity";
                return out;
            }
    bool numeric_only = false;
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const ex d = (f[2 * i + 1].diff(GiNaC::ex_to<GiNaC::symbol>(position(j))) -
                          f[2 * j + 1].diff(GiNaC::ex_to<GiNaC::symbol>(position(i))))
                             .expand();
            if (d.is_zero() || d.normal().is_zero()) continue;
            // GiNaC may not see a trigonometric identity: try random points.
            for (int trial = 0; trial < 8; ++trial) {
                GiNaC::exmap at;
                for (std::size_t k = 0; k < n; ++k) at[position(k)] = GiNaC::numeric(uniform(random));
                const ex v = d.subs(at, GiNaC::subs_options::no_pattern).evalf();
                const double value = GiNaC::is_a<GiNaC::numeric>(v) ? std::abs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) : 1.0;
                if (!(value < 1e-12)) {
                    out.reason = "the force field is not a gradient: d F_" + rhs.coordinate_names()[i] + "/d " +
                                 rhs.coordinate_names()[j] + " != d F_" + rhs.coordinate_names()[j] + "/d " +
                                 rhs.coordinate_names()[i];
                    return out;
                }
            }
            numeric_only = true;
        }
    }
    out.conservative = true;
    out.reason = numeric_only ? "symmetric Jacobian of the force (checked numerically at random points)"
                              : "symmetric Jacobian of the force (checked symbolically)";
    return out;
}

EnergyFunction::EnergyFunction(const RuntimeRhs& rhs) : EnergyFunction(rhs, rhs.system()) {}

EnergyFunction::EnergyFunction(const RuntimeRhs& rhs, OdeSystem same_system) : system_(std::move(same_system)) {
    const ConservativeCheck c = check_conservative(rhs);
    if (!c.conservative) throw std::invalid_argument("not a conservative system: " + c.reason);
    if (system_.dim != rhs.dim()) throw std::invalid_argument("EnergyFunction: the two systems differ in dimension");
}

double EnergyFunction::kinetic(const double* y) const {
    double k = 0;
    const int n = system_.dim / 2;
    for (int i = 0; i < n; ++i) k += 0.5 * y[2 * i + 1] * y[2 * i + 1];
    return k;
}

double EnergyFunction::potential(const double* y) const {
    const int dim = system_.dim;
    const int n = dim / 2;
    double qmax = 0;
    for (int i = 0; i < n; ++i) qmax = std::max(qmax, std::abs(y[2 * i]));
    // One 10-node panel per 4 units of max |q_i| (about 0.64 of a period of sin(q) each:
    // quadrature error ~1e-13), so that a sliding coordinate stays accurate.
    const int panels = std::clamp(static_cast<int>(std::ceil(qmax / 4)), 1, 4096);
    std::vector<double> state(static_cast<std::size_t>(dim), 0.0), force(static_cast<std::size_t>(dim));
    const GaussLegendre& g = gauss();
    double integral = 0;
    for (int p = 0; p < panels; ++p) {
        for (int k = 0; k < gauss_points; ++k) {
            const double s = (p + g.x[static_cast<std::size_t>(k)]) / panels;
            for (int i = 0; i < n; ++i) state[static_cast<std::size_t>(2 * i)] = s * y[2 * i];
            system_.rhs(0.0, state.data(), force.data());
            double dot = 0;
            for (int i = 0; i < n; ++i) dot += force[static_cast<std::size_t>(2 * i + 1)] * y[2 * i];
            integral += g.w[static_cast<std::size_t>(k)] / panels * dot;
        }
    }
    return -integral;
}

double EnergyFunction::operator()(const double* y) const { return kinetic(y) + potential(y); }

EnergyMonitor::EnergyMonitor(EnergyFunction energy, const double* y0) : energy_(std::move(energy)) {
    const double k = energy_.kinetic(y0), v = energy_.potential(y0);
    e0_ = last_ = k + v;
    scale_ = std::max(std::abs(e0_), k + std::abs(v));
    if (!(scale_ > 0)) scale_ = 1;
}

void EnergyMonitor::observe(const double* y) {
    last_ = energy_(y);
    max_drift_ = std::max(max_drift_, std::abs(last_ - e0_) / scale_);
    ++count_;
}

}  // namespace secular::numeric
