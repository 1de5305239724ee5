// A user's own right-hand sides of the forced Duffing oscillator (tests/specs/textbook/forced_duffing.yaml),
// typed from Nayfeh & Mook 1979, sec. 4.1.4, for `secular compare --handwritten`:
//   u'' + u = eps (-2 mu u' - alpha u^3 + k cos((1 + eps sigma) t)),
//   dA/dT1 = -mu A + (3/2) I alpha |A|^2 A - (I k / 4) exp(I sigma T1).
// p = (eps, mu, alpha, k, sigma), the spec's order; y = (u, u'); z = (Re A, Im A).
#include <cmath>
#include <complex>

extern "C" void secular_full_rhs(double t, const double* y, double* dydt, const double* p) {
    const double eps = p[0], mu = p[1], alpha = p[2], k = p[3], sigma = p[4];
    const double u = y[0], v = y[1];
    dydt[0] = v;
    dydt[1] = -u + eps * (-2 * mu * v - alpha * u * u * u + k * std::cos((1 + eps * sigma) * t));
}

extern "C" void secular_slow_rhs(double T, const double* z, double* dz, const double* p) {
    const double mu = p[1], alpha = p[2], k = p[3], sigma = p[4];
    const std::complex<double> I(0, 1), A(z[0], z[1]);
    const std::complex<double> dA = -mu * A + 1.5 * I * alpha * std::norm(A) * A - I * k / 4.0 * std::exp(I * sigma * T);
    dz[0] = dA.real();
    dz[1] = dA.imag();
}
