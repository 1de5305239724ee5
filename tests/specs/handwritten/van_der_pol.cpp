// A user's own right-hand sides of the van der Pol oscillator (tests/specs/textbook/van_der_pol.yaml),
// Nayfeh 1981, sec. 6.1.4: u'' + u = eps (1 - u^2) u', dA/dT1 = A/2 - |A|^2 A / 2.
// No `extern "C"` here: secular declares the two functions with C linkage before the file.
#include <complex>

void secular_full_rhs(double, const double* y, double* dydt, const double* p) {
    dydt[0] = y[1];
    dydt[1] = -y[0] + p[0] * (1 - y[0] * y[0]) * y[1];
}

void secular_slow_rhs(double, const double* z, double* dz, const double*) {
    const std::complex<double> A(z[0], z[1]);
    const std::complex<double> dA = A / 2.0 - std::norm(A) * A / 2.0;
    dz[0] = dA.real();
    dz[1] = dA.imag();
}
