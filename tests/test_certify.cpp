// Numerical certification (numeric/certify.h) on the compiled parametric Duffing
// oscillator: the derived amplitude equation certifies at order 1, and the same equation
// with one wrong coefficient does not.
#include "numeric/certify.h"
#include "numeric/generated_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using secular::numeric::CertifyInput;

const secular::generated::GeneratedSystem& duffing() {
    const auto* sys = secular::generated::find_generated_system("parametric_duffing");
    if (!sys) throw std::runtime_error("parametric_duffing is not compiled in");
    return *sys;
}

// The derived slow flow with the coefficient of delta1 A changed by 10 % (a typo of the
// kind a hand derivation makes): dA/dt gains eps * 0.05 * I * delta1 * A.
void wrong_slow_rhs(double t, const double* a, double* dadt, const double* p) {
    duffing().slow().rhs(t, a, dadt, p);
    const double eps = p[0];
    const double delta1 = p[1];
    dadt[0] += -eps * 0.05 * delta1 * a[1];
    dadt[1] += eps * 0.05 * delta1 * a[0];
}

CertifyInput input_for(const secular::generated::GeneratedSystem& sys) {
    CertifyInput in;
    in.name = "parametric_duffing";
    in.system = &sys;
    in.eps = {0.04, 0.02, 0.01};
    // delta1 = 0.25, u(0) = 2 sqrt(eps) 0.00816, as the paper's fig:compaMathieu.
    in.parameters = [](double eps) { return std::vector<double>{eps, 0.25}; };
    in.initial_state = [](double eps) { return std::vector<double>{2 * std::sqrt(eps) * 0.00816, 0}; };
    in.amplitudes = {{"A", 0, 1.0, 0.5, 0, 1}};
    in.horizon = 60;
    in.slow_timescale = 1;
    in.expected_order = 1;
    in.full_options.rtol = 1e-11;
    in.full_options.atol = 1e-13;
    in.slow_options = in.full_options;
    return in;
}

TEST(Certify, TheDerivedEquationCertifiesAtOrderOne) {
    const auto r = secular::numeric::certify(input_for(duffing()));
    EXPECT_EQ(secular::numeric::to_string(r.verdict), "certified");
    EXPECT_NEAR(r.fitted_order, 1.0, 0.35);
    EXPECT_TRUE(r.errors_decrease);
    EXPECT_NEAR(r.amplitude.fitted, 0.5, 0.1);  // u ~ sqrt(eps)
    EXPECT_NEAR(r.time.fitted, -1.0, 0.2);      // slow time ~ 1/eps
    for (const auto& run : r.runs) EXPECT_LT(run.error, 0.05) << "eps = " << run.eps;
}

TEST(Certify, AWrongCoefficientFailsCertification) {
    const auto& sys = duffing();
    std::vector<secular::generated::GeneratedFlow> flows(sys.flows.begin(), sys.flows.end());
    flows[1].rhs = &wrong_slow_rhs;
    secular::generated::GeneratedSystem wrong = sys;
    wrong.flows = flows;
    const auto r = secular::numeric::certify(input_for(wrong));
    EXPECT_EQ(secular::numeric::to_string(r.verdict), "not certified");
    // The error no longer falls with eps: a wrong coefficient is an O(1) error on the slow scale.
    EXPECT_LT(r.fitted_order, 0.65);
}

TEST(Certify, FitPowerRecoversAnExponent) {
    const std::vector<double> x{0.1, 0.05, 0.025};
    std::vector<double> y;
    for (double v : x) y.push_back(3 * std::pow(v, 1.7));
    EXPECT_NEAR(secular::numeric::fit_power(x, y), 1.7, 1e-12);
}


// ---------------------------------------------------------------------------------------
// The verdict on constructed runs (numeric::assess): errors error(eps), phase errors
// phase(eps), the amplitude ~ eps^(1/2) and the peak at 10/eps, inside the horizon 100/eps.

std::vector<secular::numeric::CertifyRun> runs(double order, double phase_order) {
    std::vector<secular::numeric::CertifyRun> out;
    for (const double eps : {0.04, 0.02, 0.01}) {
        secular::numeric::CertifyRun r;
        r.eps = eps;
        r.error = 0.3 * std::pow(eps, order);
        r.phase_error = 0.3 * std::pow(eps, phase_order);
        r.amplitude_max = std::sqrt(eps);
        r.t_peak = 10 / eps;
        r.t_end = 100 / eps;
        r.peak_ratio = 1;
        out.push_back(r);
    }
    return out;
}

secular::numeric::CertifyCriteria expecting(double order) {
    secular::numeric::CertifyCriteria c;
    c.expected_order = order;
    c.amplitude_power = 0.5;
    return c;
}

bool has_note(const secular::numeric::CertifyResult& r, const std::string& part) {
    for (const auto& n : r.notes) {
        if (n.find(part) != std::string::npos) return true;
    }
    return false;
}

TEST(CertifyVerdict, AnErrorThatFallsFasterThanPredictedCertifiesWithANote) {
    const auto r = secular::numeric::assess(runs(2.9, 2.9), expecting(2));
    EXPECT_NEAR(r.fitted_order, 2.9, 1e-9);
    EXPECT_EQ(secular::numeric::to_string(r.verdict), "certified");
    EXPECT_TRUE(has_note(r, "fitted 2.9 above the expected 2")) << testing::PrintToString(r.notes);
    EXPECT_TRUE(has_note(r, "the leading error term vanishes for this system")) << testing::PrintToString(r.notes);
}

TEST(CertifyVerdict, AModulusThatFallsFasterThanItsPhaseSaysSo) {
    // A frequency correction omitted: the phase error at the predicted order, the modulus faster.
    const auto r = secular::numeric::assess(runs(3, 2), expecting(2));
    EXPECT_EQ(secular::numeric::to_string(r.verdict), "certified");
    EXPECT_TRUE(has_note(r, "the omitted scale corrects the phase, not the modulus")) << testing::PrintToString(r.notes);
}

TEST(CertifyVerdict, AnErrorThatFallsSlowerThanPredictedDoesNotCertify) {
    const auto at_rate = secular::numeric::assess(runs(1.7, 1.7), expecting(2));  // within the tolerance 0.35
    EXPECT_EQ(secular::numeric::to_string(at_rate.verdict), "certified") << testing::PrintToString(at_rate.notes);
    EXPECT_FALSE(has_note(at_rate, "above the expected"));
    const auto r = secular::numeric::assess(runs(1.2, 1.2), expecting(2));
    EXPECT_EQ(secular::numeric::to_string(r.verdict), "not certified");
    EXPECT_TRUE(has_note(r, "below the expected 2")) << testing::PrintToString(r.notes);
}

TEST(CertifyVerdict, AnErrorThatDoesNotFallDoesNotCertifyHoweverItIsFitted) {
    // Errors rising with eps falling fit a negative order; one that falls fast and then
    // stalls fits high but is not monotone.
    EXPECT_EQ(secular::numeric::to_string(secular::numeric::assess(runs(-1, -1), expecting(1)).verdict), "not certified");
    auto stalled = runs(4, 4);
    stalled.back().error = stalled[1].error * 1.01;
    stalled.back().phase_error = stalled.back().error;
    const auto r = secular::numeric::assess(stalled, expecting(1));
    EXPECT_EQ(secular::numeric::to_string(r.verdict), "not certified");
    EXPECT_FALSE(r.errors_decrease);
}

}  // namespace
