// The paper's equations typed by hand, literally as printed (typos included), in the paper's
// own variables and parameters. Each function carries the paper's label. They are compared
// with the generated code by `secular compare` (numeric/compare.h) through the adapters of
// paper/handwritten/paper_adapters.cpp, which map the engine's variables to the paper's.
//
// Nothing here is derived or corrected: where the printed form is wrong, `compare` reports it.
#pragma once

#include <complex>

namespace secular::handwritten {

using complex = std::complex<double>;

// ---- Sec. II, the parametrically forced Duffing oscillator ------------------------------

// eq:pendulum: d^2u/dt^2 + [1 + delta - eps cos(2t)] u - u^3 = 0.   y = (u, du/dt)
struct PendulumParameters {
    double eps = 0;
    double delta = 0;
};
void pendulum(double t, const double* y, double* dydt, const PendulumParameters& p);

// eq:amplitudeparametric: 2 i dA/dT1 = -delta1 A + conj(A)/2 + 3 |A|^2 A.
complex amplitudeparametric(complex A, double delta1);  // dA/dT1

// eq:equaparametric: dR/dT1 = -R/4 sin 2phi,  dphi/dT1 = delta1/2 - cos(2phi)/4 - 3/2 R^2.
// x = (R, phi)
void equaparametric(const double* x, double* dxdT1, double delta1);

// ---- Sec. III.A, the dimer in a well -------------------------------------------------------

// eq:FuscoExact: x'' = -sin x cos y,  y'' = -2 K y - cos x sin y.   y = (x, dx/dt, y, dy/dt)
void FuscoExact(const double* y, double* dydt, double K);

// eq:potadim: U(x, y) = 2 (1 - cos x cos y + K y^2).
double potadim(double x, double y, double K);

// eq:Amplitude: 2 i dA/dT2 = |A|^2 A/2 + |B|^2 A + B^2 conj(A)/2,
//               2 i dB/dT2 = -2 Kt B + |B|^2 B/2 + |A|^2 B + A^2 conj(B)/2.
void Amplitude(complex A, complex B, double Kt, complex& dAdT2, complex& dBdT2);

// eq:equaampldim3: da/dT2 = b^2 a/4 sin theta,  db/dT2 = -a^2 b/4 sin theta,
//                  dtheta/dT2 = 2 Kt + (b^2 - a^2)(1 + cos theta)/2.   x = (a, b, theta)
void equaampldim3(const double* x, double* dxdT2, double Kt);

// eq:phases, differentiated: dphi/dT2 = -[a^2/4 + b^2/2 + b^2/4 cos theta], psi = phi + theta/2.
// Returns dphi/dT2.
double phases_dphi(double a, double b, double theta);

// eq:equaamplchi (N = 1): dchi/dT2 = -chi (1 - chi) sin theta / 2,
//                         dtheta/dT2 = 2 Kt + (2 chi - 1)(1 + cos theta)/2.   x = (chi, theta)
void equaamplchi(const double* x, double* dxdT2, double Kt);

// App. B, eq:condinitadim with eq:manip2 and eq:valchi: the dimensionless initial conditions
// (x0, dx0, y0, dy0) give N, chi0, phi0, psi0 through
//   x0 = 2 eps sqrt(N(1 - chi0)) cos phi0,  dx0 = -2 eps sqrt(N(1 - chi0)) sin phi0,
//   y0 = 2 eps sqrt(N chi0) cos psi0,       dy0 = -2 eps sqrt(N chi0) sin psi0,
//   x0^2 + dx0^2 + y0^2 + dy0^2 = 4 eps^2 N,  chi0 = (y0^2 + dy0^2)/(x0^2 + dx0^2 + y0^2 + dy0^2).
struct WellInitial {
    double N = 0, chi0 = 0, phi0 = 0, psi0 = 0;
};
WellInitial condinitadim(double x0, double dx0, double y0, double dy0, double eps);

// ---- Sec. III.B, the sliding dimer ----------------------------------------------------------

// eq:eqmvyanhaadim (in tau = V0 t): x'' = -sin x cos y / V0^2,
//   y'' = -K2/V0^2 y + K3/V0^2 y^2 - K4/V0^2 y^3 - cos x sin y / V0^2.   y = (x, dx/dtau, y, dy/dtau)
struct SlidingParameters {
    double V0 = 1, K2 = 0, K3 = 0, K4 = 0;
};
void eqmvyanhaadim(const double* y, double* dydtau, const SlidingParameters& p);

// eq:devpara with eps^2 = 1/V0^2: K2/V0^2 = 1/4 - eta eps^2, K3/V0^2 = kappa3, K4/V0^2 = kappa4.
SlidingParameters devpara(double eps, double eta, double kappa3, double kappa4);

// eq:formenormaleB: kappa = 3 kappa4 - 40 kappa3^2/3.
double kappa_formenormaleB(double kappa3, double kappa4);

// Before eq:formenormaleB: A0 = 1 - eps^2 + O(eps^4).
double A0_sliding(double eps);

// eq:formenormaleB: dB/dT2 = -i eta B + i kappa B^2 conj(B) + i conj(B)/2 exp(-i T2).
complex formenormaleB(double T2, complex B, double eta, double kappa);

// eq:formenormaleD: dD/dT2 = i (1/2 - eta) D + i kappa |D|^2 D + i conj(D)/2  (B = exp(-i T2/2) D).
complex formenormaleD(complex D, double eta, double kappa);

// fig:DimereSliding (caption): phi(0) = Arg(B) = 0 and R(0) = y(0)/(2 eps), for dy/dtau(0) = 0.
complex sliding_initial_B(double y0, double eps);

}  // namespace secular::handwritten
