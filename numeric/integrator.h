// Integration of first-order systems y' = f(t, y) (numeric/ode_system.h).
//
// Methods, chosen by name (IntegratorOptions::method; `secular simulate --method`):
//   dop853             our own Dormand-Prince 8(5,3) (Hairer's dop853), FSAL, fixed-size state
//                      for small dims, steps shortened to land on the output times (or,
//                      with IntegratorOptions::dense_output, its 7th-order dense output)
//                      (numeric/dop853.h: header-only, templated on the right-hand side;
//                      integrate_dop853 there takes any callable and skips the std::function).
//   rkf78              Boost.Odeint runge_kutta_fehlberg78, controlled (8th order, 7th-order
//                      error estimate), steps shortened to land on the output times.
//   dopri5             Boost.Odeint runge_kutta_dopri5, controlled, same driver.
//   bulirsch-stoer     Boost.Odeint bulirsch_stoer (extrapolation), same driver.
//   cvode-adams        SUNDIALS CVODE, Adams-Moulton (orders 1-12), fixed-point iteration.
//   cvode-bdf          SUNDIALS CVODE, BDF (orders 1-5), Newton with a dense linear solver
//                      (the system's Jacobian when given, else difference quotients): stiff.
//   arkode-rkf78       SUNDIALS ARKODE ERKStep with our own Fehlberg 7(8) table padded with
//                      one zero stage (see docs/numerics.md: Debian's ARKODE 6.4.1 wrongly
//                      reuses the last stage of tables whose last node is 1, llnl/sundials#311).
//   arkode-dp5         ARKODE's ARKODE_DORMAND_PRINCE_7_4_5 (genuinely FSAL, unaffected).
//   arkode-fehlberg78-builtin, arkode-verner65-builtin
//                      ARKODE's own ARKODE_FEHLBERG_13_7_8 / ARKODE_VERNER_8_5_6 tables as
//                      shipped: affected by that bug, kept to demonstrate it (tests, bench).
//   taylor             Taylor's method on the recurrences generated from a spec's expressions
//                      (numeric/taylor.h): only for generated flows, through integrate_flow
//                      (numeric/generated_integrate.h); integrate() refuses it.
//   auto               the default: dop853 for small systems (dim <= 64), cvode-adams above
//                      (chosen by measurement, docs/numerics.md).
//
// All methods count every evaluation of the right-hand side (including difference-quotient
// Jacobians) and every accepted step, and measure the wall time.
#pragma once

#include "numeric/ode_system.h"

#include <ctime>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace secular::numeric {

struct IntegratorOptions {
    std::string method = "auto";
    double rtol = 1e-10;
    double atol = 1e-12;
    long max_steps = 50'000'000;  // accepted steps, over the whole interval
    double initial_step = 0;      // 0: chosen by the method
    double max_step = 0;          // 0: unlimited
    // dop853 only: the output times are read off Hairer's 7th-order dense output (contd8; 3
    // more evaluations in a step that holds an output time) instead of landed on, so the steps
    // and the end state do not depend on the output times. `secular simulate` sets it (its ~20
    // samples a period shortened a fifth of the steps); certify keeps landing, so that its
    // sampled numbers stay those of the steps (docs/taylor.md). taylor always reads its series.
    bool dense_output = false;
};

struct IntegrationStats {
    std::string method;  // the resolved name (never "auto")
    long rhs_evals = 0;
    long steps = 0;         // accepted steps
    long failed_steps = 0;  // rejected by the error test (or a failed corrector)
    long jacobian_evals = 0;
    double wall_s = 0;
    // The process's CPU time during the call (std::clock): on a shared machine the wall time
    // counts the other processes' turns too.
    double cpu_s = 0;
    double t_reached = 0;
    // dop853: the time at which Hairer's stiffness test (|h lambda| past the stability boundary
    // on 15 accepted steps, tested every 1000 steps and then on each) first fired; -1: never.
    // An implicit method (cvode-bdf) then takes far fewer steps.
    double stiff_from = -1;
};

// The integrator could not reach the requested time: step size underflow, too many steps,
// a non-finite state, a right-hand side that threw. t() is the time reached: the end of the
// last accepted step (odeint, CVODE), ARKODE's current time (possibly a stage time).
class IntegrationError : public std::runtime_error {
public:
    // Inline (as the class), so that generated code compiled at run time needs nothing of
    // the tool's library (numeric/jit/).
    IntegrationError(const std::string& method, double t, const std::string& message)
        : std::runtime_error(describe(method, t, message)), method_(method), t_(t), reason_(message) {}
    [[nodiscard]] double t() const { return t_; }
    [[nodiscard]] const std::string& method() const { return method_; }
    [[nodiscard]] const std::string& reason() const { return reason_; }

private:
    static std::string describe(const std::string& method, double t, const std::string& message) {
        std::ostringstream os;
        os.precision(17);
        os << method << ": integration failed at t = " << t << ": " << message;
        return os.str();
    }
    std::string method_;
    double t_;
    std::string reason_;
};

// std::clock() in seconds, for IntegrationStats::cpu_s.
inline double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Called at each requested output time with the state there (dim entries).
using Sampler = std::function<void(double t, const double* y)>;

// Integrate from t0 to t_end (t_end > t0). `y` holds the initial state on entry and the state
// at t_end on exit. `times` (non-decreasing, within [t0, t_end]) are the output times:
// `sampler` is called at each, in order. Throws IntegrationError (y is then the state at
// the time reached) and std::invalid_argument for an unknown method or bad arguments.
IntegrationStats integrate(const OdeSystem& system, double t0, double t_end, std::vector<double>& y,
                           const IntegratorOptions& options, const std::vector<double>& times = {},
                           const Sampler& sampler = {});

// The states at the given times (row i at times[i]), with t_end = times.back().
struct Trajectory {
    int dim = 0;
    std::vector<double> t;
    std::vector<double> y;  // t.size() rows of dim entries
    [[nodiscard]] const double* state(std::size_t i) const { return y.data() + i * static_cast<std::size_t>(dim); }
    [[nodiscard]] double at(std::size_t i, int component) const { return y[i * static_cast<std::size_t>(dim) + static_cast<std::size_t>(component)]; }
    // One component as a series (e.g. a coordinate for numeric/envelope.h).
    [[nodiscard]] std::vector<double> component(int index) const;
};

Trajectory integrate_trajectory(const OdeSystem& system, double t0, const std::vector<double>& y0,
                                const std::vector<double>& times, const IntegratorOptions& options,
                                IntegrationStats* stats = nullptr);

// n >= 2 equally spaced times from t0 to t1 inclusive.
std::vector<double> uniform_times(double t0, double t1, std::size_t n);

// The method names accepted by IntegratorOptions::method ("auto" included).
const std::vector<std::string>& method_names();
// What "auto" means for this system.
std::string default_method(const OdeSystem& system);

}  // namespace secular::numeric
