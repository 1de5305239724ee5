// A first-order system y' = f(t, y), as the integrators of numeric/integrator.h take it.
#pragma once

#include <functional>
#include <string>

namespace secular::numeric {

// dydt = f(t, y); both arrays have `dim` entries. May throw: the integrators catch it and
// report an IntegrationError with the time reached.
using RhsFunction = std::function<void(double t, const double* y, double* dydt)>;

// jac[i * dim + j] = d f_i / d y_j (row-major, dim x dim).
using JacobianFunction = std::function<void(double t, const double* y, double* jac)>;

struct OdeSystem {
    int dim = 0;
    RhsFunction rhs;
    JacobianFunction jacobian;  // optional: used by the implicit methods (cvode-bdf) when given
    std::string name;           // for messages
};

}  // namespace secular::numeric
