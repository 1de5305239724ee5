// forced_duffing.cpp's slow flow without the damping term -mu A: `secular compare
// --handwritten` must name secular_slow_rhs (the full one, right, must agree).
#include <cmath>
#include <complex>

extern "C" void secular_full_rhs(double t, const double* y, double* dydt, const double* p) {
    const double eps = p[0], mu = p[1], alpha = p[2], k = p[3], sigma = p[4];
    dydt[0] = y[1];
    dydt[1] = -y[0] + eps * (-2 * mu * y[1] - alpha * y[0] * y[0] * y[0] + k * std::cos((1 + eps * sigma) * t));
}

extern "C" void secular_slow_rhs(double T, const double* z, double* dz, const double* p) {
    const double alpha = p[2], k = p[3], sigma = p[4];
    const std::complex<double> I(0, 1), A(z[0], z[1]);
    const std::complex<double> dA = 1.5 * I * alpha * std::norm(A) * A - I * k / 4.0 * std::exp(I * sigma * T);
    dz[0] = dA.real();
    dz[1] = dA.imag();
}
