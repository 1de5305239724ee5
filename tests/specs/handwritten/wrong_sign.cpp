// forced_duffing.cpp with one sign wrong: + alpha u^3 (a softening spring) where the spec has -.
// `secular compare --handwritten` must name secular_full_rhs.
#include <cmath>

extern "C" void secular_full_rhs(double t, const double* y, double* dydt, const double* p) {
    const double eps = p[0], mu = p[1], alpha = p[2], k = p[3], sigma = p[4];
    dydt[0] = y[1];
    dydt[1] = -y[0] + eps * (-2 * mu * y[1] + alpha * y[0] * y[0] * y[0] + k * std::cos((1 + eps * sigma) * t));
}
