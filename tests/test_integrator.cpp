// The integrators of numeric/integrator.h: order, tolerance, output times, failures; and the
// templated DOP853 of numeric/dop853.h against the same through integrate().
#include "numeric/dop853.h"
#include "numeric/generated_integrate.h"
#include "numeric/generated_registry.h"
#include "numeric/integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace secular::numeric;

// y'' = -y as (y, y'), y(0) = 0, y'(0) = 1: y = sin t.
OdeSystem harmonic() {
    OdeSystem s;
    s.dim = 2;
    s.rhs = [](double, const double* y, double* f) {
        f[0] = y[1];
        f[1] = -y[0];
    };
    s.jacobian = [](double, const double*, double* j) {
        j[0] = 0; j[1] = 1;
        j[2] = -1; j[3] = 0;
    };
    return s;
}

double harmonic_error(const std::vector<double>& y, double t) {
    return std::hypot(y[0] - std::sin(t), y[1] - std::cos(t));
}

const std::vector<std::string> all_methods{"dop853", "rkf78", "dopri5", "bulirsch-stoer", "cvode-adams", "cvode-bdf",
                                           "arkode-rkf78", "arkode-dp5"};

// The error of one run with steps fixed at h (tolerances so loose that every step passes,
// first and largest step h).
double fixed_step_error(const std::string& method, double h, double t_end) {
    IntegratorOptions o;
    o.method = method;
    o.rtol = 1e3;
    o.atol = 1e3;
    o.initial_step = h;
    o.max_step = h;
    std::vector<double> y{0, 1};
    integrate(harmonic(), 0, t_end, y, o);
    return harmonic_error(y, t_end);
}

double measured_order(const std::string& method, double h) {
    const double e1 = fixed_step_error(method, h, 10);
    const double e2 = fixed_step_error(method, h / 2, 10);
    return std::log2(e1 / e2);
}

TEST(Integrator, OrderOfTheExplicitRungeKuttaMethods) {
    EXPECT_NEAR(measured_order("dop853", 0.5), 8, 0.6);
    EXPECT_NEAR(measured_order("rkf78", 0.5), 8, 0.6);
    EXPECT_NEAR(measured_order("arkode-rkf78", 0.5), 8, 0.6);
    EXPECT_NEAR(measured_order("dopri5", 0.1), 5, 0.5);
    EXPECT_NEAR(measured_order("arkode-dp5", 0.1), 5, 0.5);
}

TEST(Integrator, OurFehlbergTableAvoidsArkodeLastStageReuse) {
    // Debian's ARKODE 6.4.1 reuses the last stage of tables whose last node is 1 even when
    // the table is not FSAL (llnl/sundials#311), so its own such tables lose order. If the
    // first two expectations fail, the bug is fixed and the built-in tables are usable.
    // Measured on y'' = -y with steps 0.25 and 0.125: the built-in Fehlberg 7(8) is of order
    // about 7 instead of 8 and its Verner 6(5) of order about 3 instead of 6.
    const double fehlberg = measured_order("arkode-fehlberg78-builtin", 0.25);
    const double verner = measured_order("arkode-verner65-builtin", 0.25);
    const double ours = measured_order("arkode-rkf78", 0.25);
    EXPECT_LT(fehlberg, 7.3) << "ARKODE_FEHLBERG_13_7_8 measured order " << fehlberg;
    EXPECT_LT(verner, 4.5) << "ARKODE_VERNER_8_5_6 measured order " << verner;
    EXPECT_GT(ours, 7.7);
}

TEST(Integrator, ToleranceIsRespected) {
    for (const auto& method : all_methods) {
        for (double tol : {1e-6, 1e-9}) {
            IntegratorOptions o;
            o.method = method;
            o.rtol = tol;
            o.atol = tol;
            std::vector<double> y{0, 1};
            const IntegrationStats s = integrate(harmonic(), 0, 20, y, o);
            // Global error over ~3 periods: a few tens of tol for the one-step methods; CVODE's
            // local control is looser (measured: ~300 tol at 1e-9).
            const double factor = method.rfind("cvode", 0) == 0 ? 2000 : 100;
            EXPECT_LT(harmonic_error(y, 20), factor * tol) << method << " tol " << tol;
            EXPECT_GT(s.rhs_evals, 0) << method;
            EXPECT_GT(s.steps, 0) << method;
            EXPECT_EQ(s.method, method);
            EXPECT_DOUBLE_EQ(s.t_reached, 20) << method;
        }
    }
}

TEST(Integrator, ErrorFallsWithTheTolerance) {
    for (const auto& method : all_methods) {
        auto error = [&](double tol) {
            IntegratorOptions o;
            o.method = method;
            o.rtol = tol;
            o.atol = tol;
            std::vector<double> y{0, 1};
            integrate(harmonic(), 0, 20, y, o);
            return harmonic_error(y, 20);
        };
        EXPECT_LT(error(1e-10), error(1e-6) / 100) << method;
    }
}

TEST(Integrator, SamplesAtTheRequestedTimes) {
    const std::vector<double> times = uniform_times(0, 7, 36);
    for (const auto& method : all_methods) {
        IntegratorOptions o;
        o.method = method;
        o.rtol = 1e-10;
        o.atol = 1e-10;
        IntegrationStats stats;
        const Trajectory tr = integrate_trajectory(harmonic(), 0, {0, 1}, times, o, &stats);
        ASSERT_EQ(tr.t.size(), times.size()) << method;
        for (std::size_t i = 0; i < times.size(); ++i) {
            EXPECT_EQ(tr.t[i], times[i]) << method;
            EXPECT_NEAR(tr.at(i, 0), std::sin(times[i]), 1e-7) << method << " at t = " << times[i];
            EXPECT_NEAR(tr.at(i, 1), std::cos(times[i]), 1e-7) << method << " at t = " << times[i];
        }
        EXPECT_EQ(tr.component(0).size(), times.size());
    }
}

TEST(Integrator, AutoIsTheMeasuredDefault) {
    IntegratorOptions o;  // method "auto"
    std::vector<double> y{0, 1};
    const IntegrationStats s = integrate(harmonic(), 0, 1, y, o);
    EXPECT_EQ(s.method, "dop853");
    EXPECT_EQ(default_method(harmonic()), "dop853");
}

TEST(Integrator, BlowUpIsReportedWithTheTimeReached) {
    // y' = y^2, y(0) = 1: y = 1/(1 - t), which blows up at t = 1.
    OdeSystem s;
    s.dim = 1;
    s.rhs = [](double, const double* y, double* f) { f[0] = y[0] * y[0]; };
    s.jacobian = [](double, const double* y, double* j) { j[0] = 2 * y[0]; };
    for (const auto& method : all_methods) {
        IntegratorOptions o;
        o.method = method;
        o.rtol = 1e-8;
        o.atol = 1e-8;
        o.max_steps = 200000;
        std::vector<double> y{1};
        try {
            integrate(s, 0, 2, y, o);
            ADD_FAILURE() << method << " integrated through the blow-up";
        } catch (const IntegrationError& e) {
            EXPECT_EQ(e.method(), method);
            EXPECT_GT(e.t(), 0.99) << method << ": " << e.what();
            EXPECT_LE(e.t(), 1.0 + 1e-6) << method << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos) << e.what();
        }
    }
}

TEST(Integrator, AThrowingRightHandSideIsAnIntegrationError) {
    OdeSystem s = harmonic();
    s.rhs = [](double t, const double* y, double* f) {
        if (t > 0.5) throw std::runtime_error("no values beyond 0.5");
        f[0] = y[1];
        f[1] = -y[0];
    };
    for (const auto& method : all_methods) {
        IntegratorOptions o;
        o.method = method;
        std::vector<double> y{0, 1};
        try {
            integrate(s, 0, 1, y, o);
            ADD_FAILURE() << method;
        } catch (const IntegrationError& e) {
            EXPECT_NE(std::string(e.what()).find("no values beyond 0.5"), std::string::npos) << method << ": " << e.what();
            // The time reached: the last accepted step (odeint, CVODE) or ARKODE's current
            // time, which may be the stage being evaluated.
            EXPECT_GT(e.t(), 0.0) << method;
            EXPECT_LE(e.t(), 0.51) << method;
        }
    }
}

TEST(Integrator, BadArgumentsAreRejected) {
    IntegratorOptions o;
    std::vector<double> y{0, 1};
    o.method = "euler";
    EXPECT_THROW(integrate(harmonic(), 0, 1, y, o), std::invalid_argument);
    o.method = "rkf78";
    EXPECT_THROW(integrate(harmonic(), 1, 0, y, o), std::invalid_argument);
    std::vector<double> short_state{0};
    EXPECT_THROW(integrate(harmonic(), 0, 1, short_state, o), std::invalid_argument);
    EXPECT_THROW(integrate(harmonic(), 0, 1, y, o, {2.0}), std::invalid_argument);
    o.rtol = 0;
    EXPECT_THROW(integrate(harmonic(), 0, 1, y, o), std::invalid_argument);
}

TEST(Integrator, BdfHandlesAStiffProblem) {
    // y' = -1000 (y - cos t) - sin t, y(0) = 1: y = cos t; explicit methods need ~1000 steps
    // per unit time for stability, BDF a few dozen.
    OdeSystem s;
    s.dim = 1;
    s.rhs = [](double t, const double* y, double* f) { f[0] = -1000 * (y[0] - std::cos(t)) - std::sin(t); };
    s.jacobian = [](double, const double*, double* j) { j[0] = -1000; };
    IntegratorOptions o;
    o.rtol = 1e-8;
    o.atol = 1e-10;
    o.method = "cvode-bdf";
    std::vector<double> y{1};
    const IntegrationStats bdf = integrate(s, 0, 10, y, o);
    EXPECT_NEAR(y[0], std::cos(10.0), 1e-6);
    EXPECT_GT(bdf.jacobian_evals, 0);
    o.method = "rkf78";
    y = {1};
    const IntegrationStats rk = integrate(s, 0, 10, y, o);
    EXPECT_NEAR(y[0], std::cos(10.0), 1e-6);
    EXPECT_LT(bdf.steps * 5, rk.steps) << "bdf " << bdf.steps << " rkf78 " << rk.steps;
}

// The templated stepper (numeric/dop853.h) on a concrete callable against integrate()'s
// dop853 on the same function behind OdeSystem's std::function: the same arithmetic, so the
// same numbers to rounding and exactly the same counts.
void expect_same_run(const OdeSystem& system, const std::vector<double>& y0, double t_end, double tol,
                     const std::vector<double>& times = {}) {
    IntegratorOptions o;
    o.method = "dop853";
    o.rtol = tol;
    o.atol = tol;
    std::vector<double> y_erased = y0, y_direct = y0;
    std::vector<double> samples_erased, samples_direct;
    const IntegrationStats erased = integrate(system, 0, t_end, y_erased, o, times, [&](double t, const double* y) {
        samples_erased.push_back(t);
        samples_erased.insert(samples_erased.end(), y, y + system.dim);
    });
    const RhsFunction& f = system.rhs;
    const IntegrationStats direct = integrate_dop853([&f](double t, const double* y, double* dydt) { f(t, y, dydt); }, system.dim, 0,
                                                     t_end, y_direct, o, times, [&](double t, const double* y) {
                                                         samples_direct.push_back(t);
                                                         samples_direct.insert(samples_direct.end(), y, y + system.dim);
                                                     });
    EXPECT_EQ(direct.method, "dop853");
    EXPECT_EQ(direct.rhs_evals, erased.rhs_evals);
    EXPECT_EQ(direct.steps, erased.steps);
    EXPECT_EQ(direct.failed_steps, erased.failed_steps);
    EXPECT_EQ(direct.t_reached, erased.t_reached);
    EXPECT_GT(direct.steps, 10);
    for (std::size_t i = 0; i < y0.size(); ++i) EXPECT_NEAR(y_direct[i], y_erased[i], 1e-14 * (1 + std::abs(y_erased[i]))) << i;
    ASSERT_EQ(samples_direct.size(), samples_erased.size());
    ASSERT_EQ(samples_direct.size(), times.size() * (1 + y0.size()));
    for (std::size_t i = 0; i < samples_direct.size(); ++i)
        EXPECT_NEAR(samples_direct[i], samples_erased[i], 1e-14 * (1 + std::abs(samples_erased[i]))) << i;
}

// A pendulum pair in the style of the paper's dimer, dim 4 (fixed-size storage) and, with a
// fifth, decoupled linear unknown, dim 5 (storage sized at run time).
OdeSystem coupled_pendula(int dim) {
    OdeSystem s;
    s.dim = dim;
    s.rhs = [dim](double, const double* y, double* f) {
        f[0] = y[1];
        f[1] = -std::sin(y[0]) * std::cos(y[2]);
        f[2] = y[3];
        f[3] = -0.02 * y[2] - std::cos(y[0]) * std::sin(y[2]);
        if (dim == 5) f[4] = -0.1 * y[4];
    };
    return s;
}

TEST(Dop853Template, SameResultAsThroughIntegrate) {
    expect_same_run(harmonic(), {0, 1}, 20, 1e-10);
    expect_same_run(coupled_pendula(4), {0.3, 0.2, 0.1, 0.25}, 200, 1e-12);
    expect_same_run(coupled_pendula(5), {0.3, 0.2, 0.1, 0.25, 1.0}, 200, 1e-12);
    // Output times: landed on exactly by both.
    expect_same_run(coupled_pendula(4), {0.3, 0.2, 0.1, 0.25}, 50, 1e-11, uniform_times(0, 50, 37));
}

TEST(Dop853Template, SameResultOnTheGeneratedRightHandSide) {
    // The build-time generated dimer (numeric/generated_registry.h) handed over as a plain
    // function pointer, against the same function behind an OdeSystem.
    const auto* dimer = secular::generated::find_generated_system("dimer_well");
    ASSERT_NE(dimer, nullptr);
    const auto& full = dimer->full();
    ASSERT_EQ(full.dimension(), 4u);
    const double eps = 0.224;
    static const double p[2] = {eps, 0.158};
    OdeSystem system;
    system.dim = 4;
    system.rhs = [&full](double t, const double* y, double* f) { full.rhs(t, y, f, p); };
    const std::vector<double> y0{0, 2 * eps * std::sqrt(0.52), 0, 2 * eps * std::sqrt(0.48)};
    IntegratorOptions o;
    o.rtol = o.atol = 1e-12;
    std::vector<double> y_erased = y0, y_direct = y0;
    const IntegrationStats erased = integrate(system, 0, 500, y_erased, o);
    const IntegrationStats direct = integrate_dop853(GeneratedRhs{full.rhs, p}, 4, 0, 500, y_direct, o);
    EXPECT_EQ(erased.method, "dop853");
    EXPECT_EQ(direct.rhs_evals, erased.rhs_evals);
    EXPECT_EQ(direct.steps, erased.steps);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(y_direct[static_cast<std::size_t>(i)], y_erased[static_cast<std::size_t>(i)], 1e-14) << i;
}

// The generated flows' compiled-in DOP853 (GeneratedFlow::integrate_dop853, the stepper
// instantiated in the generated source on the flow's inlined rhs), the tool's default path
// (numeric/generated_integrate.h), against integrate() with dop853 on an OdeSystem around
// the same flow's rhs: the same template, so the same steps, counts and numbers.
TEST(GeneratedIntegrate, CompiledInEntryMatchesIntegrateOnTheDimer) {
    const auto* dimer = secular::generated::find_generated_system("dimer_well");
    ASSERT_NE(dimer, nullptr);
    const auto& full = dimer->full();
    ASSERT_NE(full.integrate_dop853, nullptr);
    const double eps = 0.224;
    const std::vector<double> p{eps, 0.158};
    const std::vector<double> y0{0, 2 * eps * std::sqrt(0.52), 0, 2 * eps * std::sqrt(0.48)};
    IntegratorOptions o;
    o.method = "dop853";
    o.rtol = o.atol = 1e-12;
    const std::vector<double> times = uniform_times(0, 500, 101);
    std::vector<double> y_erased = y0, y_compiled = y0;
    std::vector<double> s_erased, s_compiled;
    const IntegrationStats erased = integrate(ode_of(full, p), 0, 500, y_erased, o, times, [&](double t, const double* y) {
        s_erased.push_back(t);
        s_erased.insert(s_erased.end(), y, y + 4);
    });
    const IntegrationStats compiled = full.integrate_dop853(p.data(), 0, 500, y_compiled, o, times, [&](double t, const double* y) {
        s_compiled.push_back(t);
        s_compiled.insert(s_compiled.end(), y, y + 4);
    });
    EXPECT_EQ(compiled.method, "dop853");
    EXPECT_EQ(compiled.rhs_evals, erased.rhs_evals);
    EXPECT_EQ(compiled.steps, erased.steps);
    EXPECT_EQ(compiled.failed_steps, erased.failed_steps);
    EXPECT_EQ(compiled.t_reached, erased.t_reached);
    EXPECT_GT(compiled.steps, 1000);
    double scale = 0;
    for (double v : y_erased) scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(y_compiled[i], y_erased[i], 1e-12 * scale) << i;
    ASSERT_EQ(s_compiled.size(), s_erased.size());
    for (std::size_t i = 0; i < s_compiled.size(); ++i) EXPECT_NEAR(s_compiled[i], s_erased[i], 1e-12 * (1 + std::abs(s_erased[i]))) << i;

    // Through the helper: auto and dop853 take the compiled-in entry, the same run (here
    // without output times).
    std::vector<double> y_plain = y0;
    const IntegrationStats plain = integrate(ode_of(full, p), 0, 500, y_plain, o);
    for (const char* method : {"auto", "dop853"}) {
        IntegratorOptions om = o;
        om.method = method;
        EXPECT_TRUE(uses_compiled_in(full, om)) << method;
        std::vector<double> y = y0;
        const IntegrationStats s = integrate_flow(full, p, 0, 500, y, om);
        EXPECT_EQ(s.method, "dop853");
        EXPECT_EQ(s.rhs_evals, plain.rhs_evals) << method;
        EXPECT_EQ(s.steps, plain.steps) << method;
        for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(y[i], y_plain[i], 1e-12 * scale) << method << " " << i;
    }
    // The trajectory helper against integrate_trajectory (t0 among the times: the initial state).
    IntegrationStats st_erased, st_compiled;
    const Trajectory tr_erased = integrate_trajectory(ode_of(full, p), 0, y0, times, o, &st_erased);
    const Trajectory tr_compiled = integrate_flow_trajectory(full, p, 0, y0, times, o, &st_compiled);
    EXPECT_EQ(st_compiled.rhs_evals, st_erased.rhs_evals);
    ASSERT_EQ(tr_compiled.t, tr_erased.t);
    ASSERT_EQ(tr_compiled.y.size(), tr_erased.y.size());
    for (std::size_t i = 0; i < tr_compiled.y.size(); ++i) EXPECT_NEAR(tr_compiled.y[i], tr_erased.y[i], 1e-12 * scale) << i;
}

TEST(GeneratedIntegrate, OtherMethodsFallBackToIntegrate) {
    const auto* dimer = secular::generated::find_generated_system("dimer_well");
    ASSERT_NE(dimer, nullptr);
    const auto& full = dimer->full();
    const std::vector<double> p{0.224, 0.158};
    const std::vector<double> y0{0, 0.3, 0, 0.3};
    for (const char* method : {"rkf78", "cvode-adams"}) {
        IntegratorOptions o;
        o.method = method;
        o.rtol = o.atol = 1e-10;
        EXPECT_FALSE(uses_compiled_in(full, o)) << method;
        std::vector<double> y_helper = y0, y_direct = y0;
        const IntegrationStats helper = integrate_flow(full, p, 0, 100, y_helper, o);
        const IntegrationStats direct = integrate(ode_of(full, p), 0, 100, y_direct, o);
        EXPECT_EQ(helper.method, method);
        EXPECT_EQ(helper.rhs_evals, direct.rhs_evals) << method;
        EXPECT_EQ(helper.steps, direct.steps) << method;
        for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(y_helper[i], y_direct[i]) << method << " " << i;
    }
    // A copy of the flow with another rhs: the compiled-in entry (of the original) is not used.
    secular::generated::GeneratedFlow other = full;
    other.rhs = [](double, const double* x, double* f, const double*) {
        f[0] = x[1];
        f[1] = -x[0];
        f[2] = x[3];
        f[3] = -x[2];
    };
    IntegratorOptions dop;
    dop.method = "dop853";
    EXPECT_TRUE(full.has_compiled_integrator());
    EXPECT_FALSE(other.has_compiled_integrator());
    EXPECT_FALSE(uses_compiled_in(other, dop));
    std::vector<double> y_other{0, 1, 0, 1};
    integrate_flow(other, p, 0, 1, y_other, dop);
    EXPECT_NEAR(y_other[0], std::sin(1.0), 1e-8);  // the harmonic oscillator, not the dimer
    IntegratorOptions bad;
    bad.method = "no-such-method";
    std::vector<double> y = y0;
    EXPECT_THROW(integrate_flow(full, p, 0, 1, y, bad), std::invalid_argument);
    // The compiled-in entry checks its arguments as integrate() does.
    IntegratorOptions o;
    EXPECT_THROW(full.integrate_dop853(p.data(), 1, 0, y, o, {}, {}), std::invalid_argument);
    std::vector<double> short_state{0, 0.3};
    EXPECT_THROW(full.integrate_dop853(p.data(), 0, 1, short_state, o, {}, {}), std::invalid_argument);
}

TEST(GeneratedIntegrate, EveryFlowHasItsCompiledInEntry) {
    // Every flow of every generated system, a short run from a generic state: the compiled-in
    // entry and integrate() on the OdeSystem agree (or both fail).
    ASSERT_FALSE(secular::generated::generated_systems().empty());
    for (const auto& sys : secular::generated::generated_systems()) {
        const std::vector<double> p(sys.parameters.size(), 0.1);
        for (const auto& flow : sys.flows) {
            ASSERT_TRUE(flow.has_compiled_integrator()) << sys.name << " " << flow.name;
            if (flow.dimension() == 0) continue;
            const std::vector<double> y0(flow.dimension(), 0.3);
            IntegratorOptions o;
            o.method = "dop853";
            o.rtol = o.atol = 1e-11;
            std::vector<double> y_erased = y0, y_compiled = y0;
            bool erased_ok = true, compiled_ok = true;
            IntegrationStats erased, compiled;
            try {
                erased = integrate(ode_of(flow, p), 0, 2, y_erased, o);
            } catch (const IntegrationError&) {
                erased_ok = false;
            }
            try {
                compiled = flow.integrate_dop853(p.data(), 0, 2, y_compiled, o, {}, {});
            } catch (const IntegrationError&) {
                compiled_ok = false;
            }
            const std::string what = std::string(sys.name) + " " + std::string(flow.name);
            ASSERT_EQ(compiled_ok, erased_ok) << what;
            EXPECT_EQ(compiled.rhs_evals, erased.rhs_evals) << what;
            EXPECT_EQ(compiled.steps, erased.steps) << what;
            for (std::size_t i = 0; i < y0.size(); ++i) EXPECT_NEAR(y_compiled[i], y_erased[i], 1e-12 * (1 + std::abs(y_erased[i]))) << what << " " << i;
        }
    }
}

// The error of the templated stepper with steps fixed at h on y'' = -y up to t = 10.
double templated_fixed_step_error(double h) {
    IntegratorOptions o;
    o.rtol = 1e3;
    o.atol = 1e3;
    o.initial_step = h;
    o.max_step = h;
    std::vector<double> y{0, 1};
    integrate_dop853(
        [](double, const double* x, double* f) {
            f[0] = x[1];
            f[1] = -x[0];
        },
        2, 0, 10, y, o);
    return harmonic_error(y, 10);
}

TEST(Dop853Template, ReachesItsOrder) {
    // Order 8 from halving the step, at two step sizes (steps 0.5/0.25 and 0.25/0.125); a
    // wrong coefficient in the unrolled stage sums drops it to 1-5.
    const double e1 = templated_fixed_step_error(0.5), e2 = templated_fixed_step_error(0.25), e3 = templated_fixed_step_error(0.125);
    EXPECT_NEAR(std::log2(e1 / e2), 8, 0.6) << e1 << " " << e2;
    EXPECT_NEAR(std::log2(e2 / e3), 8, 0.6) << e2 << " " << e3;
    EXPECT_LT(e3, 1e-9);
    // The error estimators: loose tolerance, few steps; tight, many and accurate.
    for (double tol : {1e-6, 1e-12}) {
        IntegratorOptions o;
        o.rtol = o.atol = tol;
        std::vector<double> y{0, 1};
        integrate_dop853(
            [](double, const double* x, double* f) {
                f[0] = x[1];
                f[1] = -x[0];
            },
            2, 0, 20, y, o);
        EXPECT_LT(harmonic_error(y, 20), 100 * tol) << tol;
    }
}

TEST(Dop853Template, FailuresAndBadArguments) {
    IntegratorOptions o;
    std::vector<double> y{1};
    auto blow_up = [](double, const double* x, double* f) { f[0] = x[0] * x[0]; };
    try {
        integrate_dop853(blow_up, 1, 0, 2, y, o);
        ADD_FAILURE() << "integrated through the blow-up of y' = y^2 at t = 1";
    } catch (const IntegrationError& e) {
        EXPECT_EQ(e.method(), "dop853");
        EXPECT_GT(e.t(), 0.99);
        EXPECT_LE(e.t(), 1.0 + 1e-6);
    }
    y = {1};
    auto throws = [](double t, const double* x, double* f) {
        if (t > 0.5) throw std::runtime_error("no values beyond 0.5");
        f[0] = -x[0];
    };
    EXPECT_THROW(integrate_dop853(throws, 1, 0, 1, y, o), IntegrationError);
    y = {1};
    EXPECT_THROW(integrate_dop853(blow_up, 1, 1, 0, y, o), std::invalid_argument);
    EXPECT_THROW(integrate_dop853(blow_up, 2, 0, 1, y, o), std::invalid_argument);
    EXPECT_THROW(integrate_dop853(blow_up, 1, 0, 1, y, o, {2.0}), std::invalid_argument);
    y = {std::numeric_limits<double>::quiet_NaN()};
    EXPECT_THROW(integrate_dop853(blow_up, 1, 0, 1, y, o), std::invalid_argument);
}

}  // namespace
