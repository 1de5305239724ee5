// The integrators of numeric/integrator.h: order, tolerance, output times, failures.
#include "numeric/integrator.h"

#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
