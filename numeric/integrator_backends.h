// Internal to the numeric module: the back ends behind integrate() (numeric/integrator.h).
#pragma once

#include "numeric/integrator.h"

#include <cmath>
#include <string>
#include <vector>

namespace secular::numeric::detail {

// One call of integrate(), validated: t_end > t0, times sorted within [t0, t_end],
// y.size() == system.dim, tolerances positive. Back ends fill stats (except wall_s and method).
struct Run {
    const OdeSystem& system;
    double t0;
    double t_end;
    std::vector<double>& y;
    const IntegratorOptions& options;
    const std::vector<double>& times;
    const Sampler& sampler;
    IntegrationStats& stats;
};

void integrate_odeint(const std::string& method, Run& run);       // rkf78, dopri5, bulirsch-stoer
void integrate_cvode(bool bdf, Run& run);                         // cvode-adams, cvode-bdf
void integrate_arkode(const std::string& method, Run& run);       // arkode-*
void integrate_explicit(const std::string& method, Run& run);     // dop853 (our own)

inline bool all_finite(const double* y, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(y[i])) return false;
    return true;
}

}  // namespace secular::numeric::detail
