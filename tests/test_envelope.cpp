// Envelope extraction (numeric/envelope.h) on signals whose exact envelope is known: the
// paper's App. C method against the averaged complex amplitude of the state.
#include "numeric/envelope.h"
#include "numeric/integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>

namespace {

using namespace secular::numeric;
using cd = std::complex<double>;

// max |A_measured - A_exact| / max |A_exact| over the slow grid.
double relative_error(const EnvelopeSeries& e, const std::function<cd(double)>& exact) {
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k < e.t.size(); ++k) {
        worst = std::max(worst, std::abs(e.amplitude[k] - exact(e.t[k])));
        scale = std::max(scale, std::abs(exact(e.t[k])));
    }
    return worst / scale;
}

TEST(Envelope, DampedLinearOscillator) {
    // q'' + 2 mu q' + q = 0 is exactly q = A e^{it} + c.c. with
    // A(t) = (R/2) exp(-mu t + i (wd - 1) t + i phi0), wd = sqrt(1 - mu^2).
    const double mu = 0.01, wd = std::sqrt(1 - mu * mu), R = 0.3, phi0 = 0.4;
    OdeSystem s;
    s.dim = 2;
    s.rhs = [mu](double, const double* y, double* f) {
        f[0] = y[1];
        f[1] = -y[0] - 2 * mu * y[1];
    };
    const double q0 = R * std::cos(phi0), v0 = -R * (mu * std::cos(phi0) + wd * std::sin(phi0));
    IntegratorOptions o;
    o.rtol = o.atol = 1e-12;
    const std::vector<double> times = fast_period_times(1.0, 0, 300);
    const Trajectory tr = integrate_trajectory(s, 0, {q0, v0}, times, o);
    const CoordinateSamples samples{tr.t, tr.component(0), tr.component(1)};
    auto exact = [&](double t) { return std::polar(R / 2 * std::exp(-mu * t), (wd - 1) * t + phi0); };

    EnvelopeOptions plain;
    plain.drift_correction = false;
    const double state = relative_error(envelope_state(samples, 1.0), exact);
    const double average = relative_error(envelope_state(samples, 1.0, plain), exact);
    const double paper = relative_error(envelope_paper(samples, 1.0), exact);
    std::printf("damped oscillator: relative envelope error, state %.2e, plain average %.2e, paper %.2e\n", state,
                average, paper);
    EXPECT_LT(state, 2e-5);
    EXPECT_LT(state * 100, paper);
    EXPECT_LT(state * 100, average);
}

TEST(Envelope, SlowModulationWithHarmonics) {
    // q = A e^{i w t} + c.c. + eps (0.2 cos(3 w t + 0.3) + 0.05), with A slowly modulated in
    // modulus and phase (time scale 1/eps), q' its exact derivative: what a multiple-scales
    // solution with a cubic and a quadratic correction looks like.
    const double w = 1.0, eps = 0.05;
    auto A = [&](double t) { return std::polar(0.5 * (1 + 0.3 * std::sin(eps * t)), 0.8 * std::sin(0.5 * eps * t)); };
    auto dA = [&](double t) {
        const double r = 0.5 * (1 + 0.3 * std::sin(eps * t)), dr = 0.5 * 0.3 * eps * std::cos(eps * t);
        const double p = 0.8 * std::sin(0.5 * eps * t), dp = 0.8 * 0.5 * eps * std::cos(0.5 * eps * t);
        return std::polar(1.0, p) * (dr + cd(0, 1) * r * dp);
    };
    CoordinateSamples s;
    s.t = fast_period_times(w, 0, 400);
    for (double t : s.t) {
        const cd e = std::polar(1.0, w * t);
        s.q.push_back(2 * std::real(A(t) * e) + eps * (0.2 * std::cos(3 * w * t + 0.3) + 0.05));
        s.dq.push_back(2 * std::real((dA(t) + cd(0, w) * A(t)) * e) - eps * 0.2 * 3 * w * std::sin(3 * w * t + 0.3));
    }
    EnvelopeOptions plain;
    plain.drift_correction = false;
    const double state = relative_error(envelope_state(s, w), A);
    const double average = relative_error(envelope_state(s, w, plain), A);
    const double paper = relative_error(envelope_paper(s, w), A);
    std::printf("modulated signal with harmonics: relative envelope error, state %.2e, plain average %.2e, paper %.2e\n",
                state, average, paper);
    EXPECT_LT(state, 5e-4);
    EXPECT_LT(state * 20, paper);
    EXPECT_LT(state * 20, average);
}

TEST(Envelope, RelativePhaseIsTheArgumentOfTheSquaredRatio) {
    EnvelopeSeries a, b;
    for (int k = 0; k < 5; ++k) {
        a.t.push_back(k);
        b.t.push_back(k);
        a.amplitude.push_back(std::polar(0.3, 0.1 * k));
        b.amplitude.push_back(std::polar(0.2, 0.1 * k + 0.25));
    }
    for (double theta : relative_phase(a, b)) EXPECT_NEAR(theta, 0.5, 1e-14);
    const auto phase = b.phase();
    EXPECT_NEAR(phase[4], 0.65, 1e-14);
    EXPECT_NEAR(b.modulus()[2], 0.2, 1e-15);
}

TEST(Envelope, SamplingAndGrid) {
    const auto t = fast_period_times(2.0, 0, 10, 16);
    EXPECT_NEAR(t[1] - t[0], M_PI / 16, 1e-15);
    EXPECT_LE(t.back(), 10);
    CoordinateSamples s;
    s.t = t;
    s.q.assign(t.size(), 0.0);
    const auto grid = default_slow_times(s, 2.0);
    ASSERT_FALSE(grid.empty());
    EXPECT_NEAR(grid.front(), M_PI / 2, 1e-12);
    EXPECT_THROW(envelope_state(CoordinateSamples{{0, 1}, {0, 1}, {0, 1}}, 1.0), std::invalid_argument);
}

}  // namespace
