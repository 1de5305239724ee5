// The Boost.Odeint back end: controlled steppers driven step by step, so that steps are
// counted, shortened to land on the output times, and failures report the time reached.
#include "numeric/integrator_backends.h"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <vector>

namespace secular::numeric::detail {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// The system as odeint calls it; counts the evaluations. Non-finite derivatives are passed
// through: the driver rejects a step whose result is not finite.
struct CountingSystem {
    const OdeSystem* system;
    long* evals;
    void operator()(const State& x, State& dxdt, double t) const {
        ++*evals;
        system->rhs(t, x.data(), dxdt.data());
    }
};

double max_abs(const State& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

// A first step from the scales of y and f (Hairer, Norsett & Wanner, sec. II.4, simplified);
// the controller corrects it within a few steps.
double first_step(const CountingSystem& sys, const State& y, double t0, double span, const IntegratorOptions& options) {
    if (options.initial_step > 0) return std::min(options.initial_step, span);
    State f(y.size());
    sys(y, f, t0);
    const double d0 = max_abs(y), d1 = max_abs(f);
    double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h = std::min(h, 0.01 * span);
    return std::max(h, 1e-12 * std::max(1.0, std::abs(t0)));
}

template <class Stepper>
void drive(Stepper& stepper, const std::string& method, Run& run) {
    const int n = run.system.dim;
    CountingSystem sys{&run.system, &run.stats.rhs_evals};
    State x(run.y.begin(), run.y.end());
    State saved(x.size());
    double t = run.t0;
    double dt = first_step(sys, x, t, run.t_end - run.t0, run.options);
    const double max_step = run.options.max_step > 0 ? run.options.max_step : std::numeric_limits<double>::infinity();
    std::size_t next = 0;
    int rejected_in_a_row = 0;

    auto fail = [&](const std::string& why) {
        std::copy(x.begin(), x.end(), run.y.begin());
        run.stats.t_reached = t;
        throw IntegrationError(method, t, why);
    };
    auto emit_due = [&]() {
        while (next < run.times.size() && run.times[next] <= t) {
            if (run.sampler) run.sampler(run.times[next], x.data());
            ++next;
        }
    };

    try {
        emit_due();
        while (t < run.t_end) {
            const double target = next < run.times.size() ? std::min(run.times[next], run.t_end) : run.t_end;
            dt = std::min(dt, max_step);
            const bool truncated = dt >= target - t;
            double h = truncated ? target - t : dt;
            const double t_before = t;
            saved = x;
            const odeint::controlled_step_result result = stepper.try_step(sys, x, t, h);
            if (result == odeint::success && all_finite(x.data(), n) && std::isfinite(h)) {
                ++run.stats.steps;
                rejected_in_a_row = 0;
                if (truncated) {
                    t = target;                 // exactly, not t_before + (target - t_before)
                    dt = std::max(dt, h);       // a shortened step says nothing against dt
                } else {
                    dt = h;
                }
                emit_due();
                if (run.stats.steps >= run.options.max_steps && t < run.t_end)
                    fail("too many steps (" + std::to_string(run.options.max_steps) + ")");
            } else {
                if (result == odeint::success) {  // accepted by the error test but not finite
                    x = saved;
                    t = t_before;
                    h = 0.25 * (truncated ? target - t : dt);
                    if constexpr (requires { stepper.reset(); }) stepper.reset();  // FSAL state is stale
                }
                ++run.stats.failed_steps;
                dt = h;
                if (!(dt > 1e-14 * std::max(1.0, std::abs(t))) || !std::isfinite(dt))
                    fail("step size underflow (the solution may blow up or be non-smooth here)");
                if (++rejected_in_a_row > 200) fail("200 rejected steps in a row");
            }
        }
    } catch (const IntegrationError&) {
        throw;
    } catch (const std::exception& e) {
        fail(std::string("the right-hand side threw: ") + e.what());
    }
    std::copy(x.begin(), x.end(), run.y.begin());
    run.stats.t_reached = t;
}

}  // namespace

void integrate_odeint(const std::string& method, Run& run) {
    const double atol = run.options.atol, rtol = run.options.rtol;
    if (method == "rkf78") {
        auto stepper = odeint::make_controlled(atol, rtol, odeint::runge_kutta_fehlberg78<State>());
        drive(stepper, method, run);
    } else if (method == "dopri5") {
        auto stepper = odeint::make_controlled(atol, rtol, odeint::runge_kutta_dopri5<State>());
        drive(stepper, method, run);
    } else {
        odeint::bulirsch_stoer<State> stepper(atol, rtol, 1.0, 1.0);
        drive(stepper, method, run);
    }
}

}  // namespace secular::numeric::detail
