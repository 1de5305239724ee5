// Numerical certification of amplitude equations: for a sequence of epsilon, integrate
// the full equations and the (reconstituted) amplitude equations, measure the slow
// amplitude of the full solution, and fit the order at which their difference falls.
//
// Plain data in, plain data out: the caller (cli/cmd_certify.cpp) supplies the generated
// system, the parameter values and initial states per epsilon, and the predicted order.
#pragma once

#include "numeric/generated_registry.h"
#include "numeric/integrator.h"
#include "parallel/grid.h"

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace secular::numeric {

// One oscillator amplitude: where it sits in the full and the slow state.
struct CertifiedAmplitude {
    std::string name;      // A
    int coordinate = 0;    // index of q in the full state (q at 2c, dq/dt at 2c + 1)
    double frequency = 1;  // w of q = eps^power (A exp(I w t) + c.c.)
    double power = 1;      // the leading power of eps of its coordinate
    int slow_re = 0;       // indices of Re(A), Im(A) in the slow state
    int slow_im = 1;
};

// certify() keeps every sample of both solutions over the horizon, 32 per base period, and
// integrates through all of them: memory and time grow with the number of base periods,
// t_end / period with t_end = horizon / eps^k. A run of more than this many periods is refused
// before any work (1e6 samples, a few hundred MB and seconds to minutes of integration;
// docs/numerics.md). Horizon 1e4 at eps = 0.01 on T1 was 159155 periods, 915 MB.
inline constexpr std::size_t certify_samples_per_period = 32;
inline constexpr double certify_max_periods = 31250;

// The largest error the whole reconstruction (modulus and phase, CertifyRun::phase_error) may
// have at any eps for `certified`, relative to the slow amplitude (docs/numerics.md, The
// verdict): an order fitted on errors of 30 % says nothing about the expansion. The CLI's
// --tolerance and the spec's certify.tolerance change it.
inline constexpr double certify_default_max_error = 0.1;
// The largest eps certify takes: an expansion in eps is asymptotic only where eps^(k+1) is small
// against eps^k; at eps above 1/2 the next term is more than half the last, and a fitted order
// there says nothing (forced Duffing at eps = 0.95, 0.9, 0.85: errors of 33-36 %, order 0.83).
inline constexpr double certify_max_eps = 0.5;

// The number of base periods a run at this eps integrates (possibly huge or infinite).
double certify_periods(double horizon, int slow_timescale, double eps, double period);

struct CertifyInput {
    std::string name;
    const generated::GeneratedSystem* system = nullptr;
    std::vector<double> eps;
    // The parameter array of the generated system (p[0] = eps) and the full initial state.
    std::function<std::vector<double>(double eps)> parameters;
    std::function<std::vector<double>(double eps)> initial_state;
    std::vector<CertifiedAmplitude> amplitudes;
    // Normal modes: the amplitudes' coordinates are modal, eta = P q with P = Phi^-1 (row-major,
    // one row per modal coordinate, one column per physical one), at eps; the full state and the
    // reconstruction are physical. Empty: the coordinates are the full state's own.
    std::function<std::vector<double>(double eps)> projection;
    double horizon = 1;          // in the slow time T_k: t_end = horizon / eps^k
    int slow_timescale = 1;      // k
    double period = 6.283185307179586;  // of the base frequency: the averaging window
    double expected_order = 1;   // predicted order of the error in eps
    bool expected_is_lower_bound = false;
    double tolerance = 0.35;     // |fitted - expected| allowed for `certified`
    double max_error = certify_default_max_error;  // the largest error with the phase allowed
    IntegratorOptions full_options;
    IntegratorOptions slow_options;
    bool refine_initial_amplitudes = true;  // Newton on the reconstruction at t = 0
    // Measure the amplitude equations' solution as the full one is: demodulate its
    // reconstruction in the physical variables (false: take |A| from the slow state).
    bool measure_reconstruction = true;
    std::function<void(double fraction, const std::string& what)> progress;  // may be empty
    // The runs are the points of a grid (parallel/grid.h): on `threads` threads (0: every
    // core), under mpirun over the ranks; the result is the same whatever the workers.
    int threads = 0;
    const parallel::Cluster* cluster = nullptr;
};

struct CertifyRun {
    double eps = 0;
    double error = 0;          // max |R_full - R_slow| / max R_slow over the horizon
    double phase_error = 0;    // max |Z_full - A_slow| / max R_slow (amplitude and phase)
    double t_end = 0;
    double amplitude_max = 0;  // max |q| of the full solution (first amplitude's coordinate)
    double t_peak = 0;         // time of the maximum of the slow amplitude of the full solution
    bool conservative = false; // the system has an energy (its drift is then measured)
    double energy_drift = 0;   // max relative drift of the energy (conservative systems), else 0
    double initial_residual = 0;  // |reconstruct(0, a0) - y0| after the initial map
    double peak_ratio = 0;     // max R_full / max R_slow: tends to 1 unless the amplitude equation errs at O(1)
    IntegrationStats full;
    IntegrationStats slow;
    // The averaged slow amplitude of the first amplitude, for reports and figures.
    std::vector<double> t;
    std::vector<double> r_full;
    std::vector<double> r_slow;
};

struct Scaling {
    double expected = 0;
    double fitted = 0;
    bool holds = false;
};

// The verdict of a certification: a closed set, text only where printed.
enum class Certification { certified, not_certified };
std::string_view to_string(Certification verdict);  // "certified" / "not certified"

struct CertifyResult {
    std::vector<CertifyRun> runs;
    double expected_order = 0;
    bool expected_is_lower_bound = false;
    double fitted_order = 0;        // of the amplitude error (the modulus)
    double phase_fitted_order = 0;  // of the error with the phase
    double tolerance = 0;           // on the orders (CertifyCriteria::tolerance)
    // The order of the error with the phase between each two neighbouring eps, from the
    // largest eps down: each must reach the expected order less the tolerance (the eps lie
    // where the expansion is asymptotic), not only their fit.
    std::vector<double> phase_local_orders;
    double max_error = 0;           // the bound (CertifyCriteria::max_error)
    double largest_error = 0;       // the largest error with the phase over the runs
    bool errors_small = false;      // largest_error <= max_error
    bool errors_decrease = false;   // both errors, the modulus and with the phase
    Scaling amplitude;  // max |q| ~ eps^power
    Scaling time;       // t_peak ~ eps^-k
    Certification verdict = Certification::not_certified;
    std::vector<std::string> notes;
    parallel::WorkersInfo workers{"serial", 1};  // who computed the runs
};

// Least-squares slope of log(y) against log(x).
double fit_power(const std::vector<double>& x, const std::vector<double>& y);

// What the verdict on a set of runs weighs besides the runs themselves (CertifyInput's).
struct CertifyCriteria {
    double expected_order = 1;
    bool expected_is_lower_bound = false;
    double tolerance = 0.35;
    double max_error = certify_default_max_error;
    double amplitude_power = 1;  // max |q| ~ eps^power (the first amplitude's coordinate)
    int slow_timescale = 1;      // t_peak ~ eps^-k
};

// The fits, the scalings, the verdict and its notes for these runs: what certify() ends with,
// apart so that the rules can be tried on constructed runs. `certified` needs both errors, the
// modulus and the whole reconstruction with its phase, to fall as eps does, at the expected
// order less the tolerance (fitted, and between each two neighbouring eps), the largest error
// with the phase to be at most max_error, and the amplitude and time scalings to hold. An
// error that falls faster than predicted certifies with a note; that the leading error term
// vanishes is said only when the error with the phase falls at the next order.
CertifyResult assess(std::vector<CertifyRun> runs, const CertifyCriteria& criteria);

CertifyResult certify(const CertifyInput& input);

// One run of certify() at one eps, on the parameter array p, the full initial state y0 and the
// projection (empty without normal modes) given as numbers: what certify() does for each of
// input.eps, and what a map (study/atlas.h) does at each of its points. input.parameters,
// input.initial_state, input.projection and input.progress are not called, so that a map can
// run it on any thread (the generated code is pure; GiNaC, behind those functions, is not
// thread-safe). `progress` gets the part of the run done, in [0, 1); it may be empty.
CertifyRun certify_run(const CertifyInput& input, double eps, const std::vector<double>& p, const std::vector<double>& y0,
                       const std::vector<double>& projection, const std::function<void(double part, const std::string& what)>& progress = {});

}  // namespace secular::numeric
