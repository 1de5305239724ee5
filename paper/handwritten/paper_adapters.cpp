// Adapters from the engine's variables to the paper's (see handwritten.h). The parameter
// relations used here are the paper's own: delta = eps delta1 (eq:devechmul), K = eps^2 Kt
// (sec:wellcalc), eq:devpara for the sliding dimer, T_k = eps^k t for the physical time.
#include "paper/handwritten/paper_adapters.h"

#include "paper/handwritten/paper_equations.h"

#include <cmath>

namespace secular::handwritten {

namespace {

// ---- parametric_duffing: parameters (eps, delta1) -----------------------------------------

constexpr std::string_view duffing_parameters[] = {"eps", "delta1"};
constexpr std::string_view duffing_full[] = {"u", "diff(u,t)"};
constexpr std::string_view duffing_slow[] = {"Re(A)", "Im(A)"};
constexpr std::string_view duffing_polar[] = {"R", "phi"};

void duffing_full_rhs(double t, const double* y, double* dydt, const double* p) {
    pendulum(t, y, dydt, PendulumParameters{.eps = p[0], .delta = p[0] * p[1]});
}
void duffing_slow_rhs(double, const double* a, double* dadt, const double* p) {
    const complex dA = p[0] * amplitudeparametric({a[0], a[1]}, p[1]);  // dA/dt = eps dA/dT1
    dadt[0] = dA.real();
    dadt[1] = dA.imag();
}
void duffing_autonomous_rhs(double, const double* a, double* dadT, const double* p) {
    const complex dA = amplitudeparametric({a[0], a[1]}, p[1]);
    dadT[0] = dA.real();
    dadT[1] = dA.imag();
}
void duffing_polar_rhs(double, const double* x, double* dxdT, const double* p) { equaparametric(x, dxdT, p[1]); }

// ---- dimer_well: parameters (eps, Kt) -------------------------------------------------------

constexpr std::string_view well_parameters[] = {"eps", "Kt"};
constexpr std::string_view well_full[] = {"x", "diff(x,t)", "y", "diff(y,t)"};
constexpr std::string_view well_slow[] = {"Re(A)", "Im(A)", "Re(B)", "Im(B)"};
constexpr std::string_view well_polar[] = {"R_A", "phi_A", "R_B", "phi_B"};
constexpr std::string_view well_reduced[] = {"R_A", "R_B", "theta"};
constexpr std::string_view well_chi[] = {"chi", "theta", "N"};
constexpr FixedInput well_norm_one[] = {{"N", 1.0}};
constexpr FixedInput well_at_rest[] = {{"diff(x,t)", 0.0}, {"diff(y,t)", 0.0}};

void well_full_rhs(double, const double* y, double* dydt, const double* p) { FuscoExact(y, dydt, p[0] * p[0] * p[1]); }
void well_amplitudes(const double* a, double* out, double Kt, double factor) {
    complex dA, dB;
    Amplitude({a[0], a[1]}, {a[2], a[3]}, Kt, dA, dB);
    out[0] = factor * dA.real();
    out[1] = factor * dA.imag();
    out[2] = factor * dB.real();
    out[3] = factor * dB.imag();
}
void well_slow_rhs(double, const double* a, double* dadt, const double* p) { well_amplitudes(a, dadt, p[1], p[0] * p[0]); }
void well_autonomous_rhs(double, const double* a, double* dadT, const double* p) { well_amplitudes(a, dadT, p[1], 1.0); }
void well_polar_rhs(double, const double* x, double* dxdT, const double* p) {
    // a = R_A, phi = phi_A, b = R_B, psi = phi_B, theta = 2(psi - phi).
    const double a = x[0], phi = x[1], b = x[2], psi = x[3];
    const double r[3] = {a, b, 2 * (psi - phi)};
    double d[3];
    equaampldim3(r, d, p[1]);
    const double dphi = phases_dphi(a, b, r[2]);
    dxdT[0] = d[0];
    dxdT[1] = dphi;
    dxdT[2] = d[1];
    dxdT[3] = dphi + d[2] / 2;  // psi = phi + theta/2
}
void well_reduced_rhs(double, const double* x, double* dxdT, const double* p) { equaampldim3(x, dxdT, p[1]); }
void well_chi_rhs(double, const double* x, double* dxdT, const double* p) {
    equaamplchi(x, dxdT, p[1]);  // x[2] = N = 1 (fixed)
    dxdT[2] = 0;                 // eq:norme: N is constant
}
void well_initial(double, const double* y, double* a, const double* p) {
    const WellInitial w = condinitadim(y[0], y[1], y[2], y[3], p[0]);
    // eq:chgtvarequaampl with eq:defxi: A = sqrt(N(1 - chi0)) e^{i phi0}, B = sqrt(N chi0) e^{i psi0}
    const complex A = std::polar(std::sqrt(w.N * (1 - w.chi0)), w.phi0);
    const complex B = std::polar(std::sqrt(w.N * w.chi0), w.psi0);
    a[0] = A.real();
    a[1] = A.imag();
    a[2] = B.real();
    a[3] = B.imag();
}
void well_energy(double, const double* y, double* e, const double* p) {
    e[0] = potadim(y[0], y[2], p[0] * p[0] * p[1]) / 2;  // at rest; halved, see the mapping
}

// ---- dimer_sliding: parameters (eps, eta, kappa3, kappa4) ------------------------------------

constexpr std::string_view sliding_parameters[] = {"eps", "eta", "kappa3", "kappa4"};
constexpr std::string_view sliding_full[] = {"x", "diff(x,tau)", "y", "diff(y,tau)"};
constexpr std::string_view sliding_slow[] = {"Re(B)", "Im(B)"};
constexpr std::string_view sliding_autonomous[] = {"Re(D)", "Im(D)"};
constexpr FixedInput sliding_y_at_rest[] = {{"diff(y,tau)", 0.0}};

void sliding_full_rhs(double, const double* y, double* dydt, const double* p) {
    eqmvyanhaadim(y, dydt, devpara(p[0], p[1], p[2], p[3]));
}
void sliding_slow_rhs(double tau, const double* b, double* dbdt, const double* p) {
    const double eps2 = p[0] * p[0];
    const complex dB = eps2 * formenormaleB(eps2 * tau, {b[0], b[1]}, p[1], kappa_formenormaleB(p[2], p[3]));
    dbdt[0] = dB.real();
    dbdt[1] = dB.imag();
}
void sliding_autonomous_rhs(double, const double* d, double* dddT, const double* p) {
    const complex dD = formenormaleD({d[0], d[1]}, p[1], kappa_formenormaleB(p[2], p[3]));
    dddT[0] = dD.real();
    dddT[1] = dD.imag();
}
void sliding_rotor_rate(double, const double*, double* rate, const double* p) { rate[0] = A0_sliding(p[0]); }
void sliding_initial(double, const double* y, double* b, const double* p) {
    const complex B = sliding_initial_B(y[2], p[0]);  // dy/dtau(0) = 0 (fixed)
    b[0] = B.real();
    b[1] = B.imag();
}

constexpr HandwrittenFunction table[] = {
    // sec:duffing
    {.system = "parametric_duffing",
     .function = "full_rhs",
     .label = "eq:pendulum",
     .printed = "u'' + [1 + delta - eps cos(2t)] u - u^3 = 0",
     .mapping = "delta = eps*delta1 (eq:devechmul); y = (u, du/dt)",
     .parameters = duffing_parameters,
     .inputs = duffing_full,
     .fixed = {},
     .evaluate = &duffing_full_rhs},
    {.system = "parametric_duffing",
     .function = "slow_rhs",
     .label = "eq:amplitudeparametric",
     .printed = "2i dA/dT1 = -delta1 A + conj(A)/2 + 3|A|^2 A",
     .mapping = "dA/dt = eps dA/dT1; A = Re(A) + i Im(A)",
     .parameters = duffing_parameters,
     .inputs = duffing_slow,
     .fixed = {},
     .evaluate = &duffing_slow_rhs},
    {.system = "parametric_duffing",
     .function = "slow_autonomous_rhs",
     .label = "eq:amplitudeparametric",
     .printed = "2i dA/dT1 = -delta1 A + conj(A)/2 + 3|A|^2 A",
     .mapping = "A = Re(A) + i Im(A), in T1",
     .parameters = duffing_parameters,
     .inputs = duffing_slow,
     .fixed = {},
     .evaluate = &duffing_autonomous_rhs},
    {.system = "parametric_duffing",
     .function = "slow_polar_rhs",
     .label = "eq:equaparametric",
     .printed = "dR/dT1 = -R/4 sin 2phi, dphi/dT1 = delta1/2 - cos(2phi)/4 - 3R^2/2",
     .mapping = "A = R e^{i phi}: the paper's (R, phi) are the engine's (R, phi)",
     .parameters = duffing_parameters,
     .inputs = duffing_polar,
     .fixed = {},
     .evaluate = &duffing_polar_rhs},
    // sec:well
    {.system = "dimer_well",
     .function = "full_rhs",
     .label = "eq:FuscoExact",
     .printed = "x'' = -sin x cos y, y'' = -2K y - cos x sin y",
     .mapping = "K = eps^2 Kt (sec:wellcalc); y = (x, dx/dt, y, dy/dt)",
     .parameters = well_parameters,
     .inputs = well_full,
     .fixed = {},
     .evaluate = &well_full_rhs},
    {.system = "dimer_well",
     .function = "energy",
     .label = "eq:potadim",
     .printed = "U(x, y) = 2(1 - cos x cos y + K y^2)",
     .mapping = "at rest (dx/dt = dy/dt = 0), K = eps^2 Kt; the engine's energy is that of x'' = f(x), "
                "the paper's U that of the two particles (kinetic energy x'^2 + y'^2): engine = U/2",
     .parameters = well_parameters,
     .inputs = well_full,
     .fixed = well_at_rest,
     .evaluate = &well_energy,
     .tolerance = 1e-10,
     .tolerance_reason = "1 - cos x cos y cancels near the bottom of the well (relative rounding "
                         "1e-16/(x^2 + y^2)), in the printed form and in the generated closed form alike"},
    {.system = "dimer_well",
     .function = "slow_rhs",
     .label = "eq:Amplitude",
     .printed = "2i dA/dT2 = |A|^2 A/2 + |B|^2 A + B^2 conj(A)/2, 2i dB/dT2 = -2Kt B + |B|^2 B/2 + |A|^2 B + A^2 conj(B)/2",
     .mapping = "d/dt = eps^2 d/dT2; A = Re(A) + i Im(A), B = Re(B) + i Im(B)",
     .parameters = well_parameters,
     .inputs = well_slow,
     .fixed = {},
     .evaluate = &well_slow_rhs},
    {.system = "dimer_well",
     .function = "slow_autonomous_rhs",
     .label = "eq:Amplitude",
     .printed = "2i dA/dT2 = |A|^2 A/2 + |B|^2 A + B^2 conj(A)/2, 2i dB/dT2 = -2Kt B + |B|^2 B/2 + |A|^2 B + A^2 conj(B)/2",
     .mapping = "A = Re(A) + i Im(A), B = Re(B) + i Im(B), in T2",
     .parameters = well_parameters,
     .inputs = well_slow,
     .fixed = {},
     .evaluate = &well_autonomous_rhs},
    {.system = "dimer_well",
     .function = "slow_polar_rhs",
     .label = "eq:equaampldim3+eq:phases",
     .printed = "a' = b^2 a/4 sin theta, b' = -a^2 b/4 sin theta, theta' = 2Kt + (b^2 - a^2)(1 + cos theta)/2; "
                "phi' = -[a^2/4 + b^2/2 + b^2/4 cos theta], psi = phi + theta/2",
     .mapping = "A = a e^{i phi}, B = b e^{i psi} (eq:chgtvarequaampl): a = R_A, phi = phi_A, b = R_B, psi = phi_B, "
                "theta = 2(phi_B - phi_A)",
     .parameters = well_parameters,
     .inputs = well_polar,
     .fixed = {},
     .evaluate = &well_polar_rhs},
    {.system = "dimer_well",
     .function = "slow_reduced_rhs",
     .label = "eq:equaampldim3",
     .printed = "a' = b^2 a/4 sin theta, b' = -a^2 b/4 sin theta, theta' = 2Kt + (b^2 - a^2)(1 + cos theta)/2",
     .mapping = "a = R_A, b = R_B, theta = 2(psi - phi) = the engine's theta = 2 phi_B - 2 phi_A",
     .parameters = well_parameters,
     .inputs = well_reduced,
     .fixed = {},
     .evaluate = &well_reduced_rhs},
    {.system = "dimer_well",
     .function = "slow_chi_rhs",
     .label = "eq:equaamplchi",
     .printed = "chi' = -chi(1 - chi) sin theta/2, theta' = 2Kt + (2chi - 1)(1 + cos theta)/2",
     .mapping = "a^2 = N(1 - chi), b^2 = N chi (eq:defxi) with the paper's N = 1 (App:constanteN); dN/dT2 = 0 (eq:norme)",
     .parameters = well_parameters,
     .inputs = well_chi,
     .fixed = well_norm_one,
     .evaluate = &well_chi_rhs},
    {.system = "dimer_well",
     .function = "initial_amplitudes",
     .label = "eq:condinitadim",
     .printed = "x0 = 2eps sqrt(N(1-chi0)) cos phi0, dx0 = -2eps sqrt(N(1-chi0)) sin phi0, "
                "y0 = 2eps sqrt(N chi0) cos psi0, dy0 = -2eps sqrt(N chi0) sin psi0 (with eq:manip2, eq:valchi)",
     .mapping = "inverted for (N, chi0, phi0, psi0); A = sqrt(N(1-chi0)) e^{i phi0}, B = sqrt(N chi0) e^{i psi0}",
     .parameters = well_parameters,
     .inputs = well_full,
     .fixed = {},
     .evaluate = &well_initial},
    // sec:sliding
    {.system = "dimer_sliding",
     .function = "full_rhs",
     .label = "eq:eqmvyanhaadim",
     .printed = "x'' = -sin x cos y/V0^2, y'' = -K2/V0^2 y + K3/V0^2 y^2 - K4/V0^2 y^3 - cos x sin y/V0^2 (in tau)",
     .mapping = "eq:devpara: V0 = 1/eps, K2 = V0^2 (1/4 - eta eps^2), K3 = V0^2 kappa3, K4 = V0^2 kappa4; "
                "y = (x, dx/dtau, y, dy/dtau)",
     .parameters = sliding_parameters,
     .inputs = sliding_full,
     .fixed = {},
     .evaluate = &sliding_full_rhs},
    {.system = "dimer_sliding",
     .function = "rotor_rates",
     .label = "eq:dimereO3#A0",
     .printed = "A0 = 1 - eps^2 + O(eps^4)",
     .mapping = "the rotor rate of X0 = A0 T0",
     .parameters = sliding_parameters,
     .inputs = {},
     .fixed = {},
     .evaluate = &sliding_rotor_rate},
    {.system = "dimer_sliding",
     .function = "slow_rhs",
     .label = "eq:formenormaleB",
     .printed = "dB/dT2 = -i eta B + i kappa B^2 conj(B) + i conj(B)/2 e^{-i T2}, kappa = 3 kappa4 - 40 kappa3^2/3",
     .mapping = "d/dtau = eps^2 d/dT2, T2 = eps^2 tau; B = Re(B) + i Im(B)",
     .parameters = sliding_parameters,
     .inputs = sliding_slow,
     .fixed = {},
     .evaluate = &sliding_slow_rhs},
    {.system = "dimer_sliding",
     .function = "slow_autonomous_rhs",
     .label = "eq:formenormaleD",
     .printed = "dD/dT2 = i(1/2 - eta) D + i kappa |D|^2 D + i conj(D)/2, kappa = 3 kappa4 - 40 kappa3^2/3",
     .mapping = "B = e^{-i T2/2} D in both; D = Re(D) + i Im(D)",
     .parameters = sliding_parameters,
     .inputs = sliding_autonomous,
     .fixed = {},
     .evaluate = &sliding_autonomous_rhs},
    {.system = "dimer_sliding",
     .function = "initial_amplitudes",
     .label = "fig:DimereSliding#R0",
     .printed = "phi(0) = Arg(B) = 0, R(0) = y(0)/(2 eps)",
     .mapping = "B(0) = R(0) e^{i phi(0)}; the caption's dy/dtau(0) = 0",
     .parameters = sliding_parameters,
     .inputs = sliding_full,
     .fixed = sliding_y_at_rest,
     .evaluate = &sliding_initial},
};

}  // namespace

std::span<const HandwrittenFunction> paper_functions() { return table; }

}  // namespace secular::handwritten
