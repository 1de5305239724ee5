// forced_duffing.cpp with a parameter read from the wrong slot: alpha from p[3] (k's) instead
// of p[2]. The certify values give alpha = k = 1; the random points draw them apart.
#include <cmath>

extern "C" void secular_full_rhs(double t, const double* y, double* dydt, const double* p) {
    const double eps = p[0], mu = p[1], alpha = p[3], k = p[3], sigma = p[4];
    dydt[0] = y[1];
    dydt[1] = -y[0] + eps * (-2 * mu * y[1] - alpha * y[0] * y[0] * y[0] + k * std::cos((1 + eps * sigma) * t));
}
