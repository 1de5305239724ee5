// The paper's equations, typed from the printed text (see paper_equations.h).
#include "paper/handwritten/paper_equations.h"

#include <cmath>

namespace secular::handwritten {

namespace {
constexpr complex i{0, 1};
}

// eq:pendulum
void pendulum(double t, const double* y, double* dydt, const PendulumParameters& p) {
    const double u = y[0];
    dydt[0] = y[1];
    dydt[1] = -(1 + p.delta - p.eps * std::cos(2 * t)) * u + u * u * u;
}

// eq:amplitudeparametric
complex amplitudeparametric(complex A, double delta1) {
    const double A2 = std::norm(A);  // |A|^2
    return (-delta1 * A + std::conj(A) / 2.0 + 3.0 * A2 * A) / (2.0 * i);
}

// eq:equaparametric
void equaparametric(const double* x, double* dxdT1, double delta1) {
    const double R = x[0], phi = x[1];
    dxdT1[0] = -R / 4 * std::sin(2 * phi);
    dxdT1[1] = delta1 / 2 - std::cos(2 * phi) / 4 - 3.0 / 2.0 * R * R;
}

// eq:FuscoExact
void FuscoExact(const double* y, double* dydt, double K) {
    const double x = y[0], yy = y[2];
    dydt[0] = y[1];
    dydt[1] = -std::sin(x) * std::cos(yy);
    dydt[2] = y[3];
    dydt[3] = -2 * K * yy - std::cos(x) * std::sin(yy);
}

// eq:potadim
double potadim(double x, double y, double K) { return 2 * (1 - std::cos(x) * std::cos(y) + K * y * y); }

// eq:Amplitude
void Amplitude(complex A, complex B, double Kt, complex& dAdT2, complex& dBdT2) {
    const double A2 = std::norm(A), B2 = std::norm(B);
    dAdT2 = (A2 * A / 2.0 + B2 * A + B * B * std::conj(A) / 2.0) / (2.0 * i);
    dBdT2 = (-2 * Kt * B + B2 * B / 2.0 + A2 * B + A * A * std::conj(B) / 2.0) / (2.0 * i);
}

// eq:equaampldim3
void equaampldim3(const double* x, double* dxdT2, double Kt) {
    const double a = x[0], b = x[1], theta = x[2];
    dxdT2[0] = b * b * a / 4 * std::sin(theta);
    dxdT2[1] = -a * a * b / 4 * std::sin(theta);
    dxdT2[2] = 2 * Kt + (b * b - a * a) * (1 + std::cos(theta)) / 2;
}

// eq:phases
double phases_dphi(double a, double b, double theta) { return -(a * a / 4 + b * b / 2 + b * b / 4 * std::cos(theta)); }

// eq:equaamplchi
void equaamplchi(const double* x, double* dxdT2, double Kt) {
    const double chi = x[0], theta = x[1];
    dxdT2[0] = -chi * (1 - chi) * std::sin(theta) / 2;
    dxdT2[1] = 2 * Kt + (2 * chi - 1) * (1 + std::cos(theta)) / 2;
}

// eq:condinitadim, eq:manip2, eq:valchi
WellInitial condinitadim(double x0, double dx0, double y0, double dy0, double eps) {
    WellInitial w;
    const double sum = x0 * x0 + dx0 * dx0 + y0 * y0 + dy0 * dy0;
    w.N = sum / (4 * eps * eps);             // eq:manip2
    w.chi0 = (y0 * y0 + dy0 * dy0) / sum;    // eq:valchi
    w.phi0 = std::atan2(-dx0, x0);           // x0 ~ cos phi0, dx0 ~ -sin phi0
    w.psi0 = std::atan2(-dy0, y0);
    return w;
}

// eq:eqmvyanhaadim
void eqmvyanhaadim(const double* y, double* dydtau, const SlidingParameters& p) {
    const double x = y[0], yy = y[2], V02 = p.V0 * p.V0;
    dydtau[0] = y[1];
    dydtau[1] = -1 / V02 * std::sin(x) * std::cos(yy);
    dydtau[2] = y[3];
    dydtau[3] = -p.K2 / V02 * yy + p.K3 / V02 * yy * yy - p.K4 / V02 * yy * yy * yy - 1 / V02 * std::cos(x) * std::sin(yy);
}

// eq:devpara
SlidingParameters devpara(double eps, double eta, double kappa3, double kappa4) {
    SlidingParameters p;
    p.V0 = 1 / eps;  // eps^2 = 1/V0^2
    const double V02 = p.V0 * p.V0;
    p.K2 = (1.0 / 4.0 - eta * eps * eps) * V02;
    p.K3 = kappa3 * V02;
    p.K4 = kappa4 * V02;
    return p;
}

// eq:formenormaleB
double kappa_formenormaleB(double kappa3, double kappa4) { return 3 * kappa4 - 40 * kappa3 * kappa3 / 3; }

// before eq:formenormaleB
double A0_sliding(double eps) { return 1 - eps * eps; }

// eq:formenormaleB
complex formenormaleB(double T2, complex B, double eta, double kappa) {
    return -i * eta * B + i * kappa * B * B * std::conj(B) + i * std::conj(B) / 2.0 * std::exp(-i * T2);
}

// eq:formenormaleD
complex formenormaleD(complex D, double eta, double kappa) {
    return i * (1.0 / 2.0 - eta) * D + i * kappa * std::norm(D) * D + i * std::conj(D) / 2.0;
}

// fig:DimereSliding
complex sliding_initial_B(double y0, double eps) { return {y0 / (2 * eps), 0.0}; }  // R(0) e^{i phi(0)}, phi(0) = 0

}  // namespace secular::handwritten
