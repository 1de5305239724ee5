// The energy of a conservative system q'' = F(q) (numeric/runtime_rhs.h), monitored along an
// integration as a check of its accuracy.
//
// Conservative means: no explicit time, no velocities in F, and a symmetric Jacobian
// dF_i/dq_j = dF_j/dq_i (checked symbolically with GiNaC; when GiNaC cannot decide that a
// difference vanishes, numerically at random points). Then F = -grad V with
//   V(q) = -int_0^1 F(s q) . q ds      (V(0) = 0),
// computed by composite Gauss-Legendre quadrature (10 nodes per panel, one panel per 4 units
// of max |q_i|, so that large excursions such as a sliding coordinate stay accurate), and
//   E = sum_i q_i'^2 / 2 + V(q).
#pragma once

#include "numeric/ode_system.h"
#include "numeric/runtime_rhs.h"

#include <string>

namespace secular::numeric {

struct ConservativeCheck {
    bool conservative = false;
    std::string reason;  // why not (or, when conservative, how the symmetry was established)
};

ConservativeCheck check_conservative(const RuntimeRhs& rhs);

class EnergyFunction {
public:
    // Throws std::invalid_argument when the system is not conservative.
    explicit EnergyFunction(const RuntimeRhs& rhs);
    // The force evaluated by `same_system` (e.g. the spec's generated code, compiled), the
    // conservative check made on `rhs`: both must be the same equations.
    EnergyFunction(const RuntimeRhs& rhs, OdeSystem same_system);
    // The state y = (q1, q1', q2, q2', ...).
    [[nodiscard]] double operator()(const double* y) const;
    [[nodiscard]] double kinetic(const double* y) const;
    [[nodiscard]] double potential(const double* y) const;  // uses only the positions of y

private:
    OdeSystem system_;
};

// max |E(t) - E(0)| / scale over the observed states, scale = max(|E(0)|, kinetic(0) + |V(0)|).
class EnergyMonitor {
public:
    EnergyMonitor(EnergyFunction energy, const double* y0);
    void observe(const double* y);
    [[nodiscard]] double initial() const { return e0_; }
    [[nodiscard]] double last() const { return last_; }
    [[nodiscard]] double max_relative_drift() const { return max_drift_; }
    [[nodiscard]] long observations() const { return count_; }

private:
    EnergyFunction energy_;
    double e0_ = 0, scale_ = 1, last_ = 0, max_drift_ = 0;
    long count_ = 0;
};

}  // namespace secular::numeric
