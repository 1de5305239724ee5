// Numerical certification (numeric/certify.h) on the compiled parametric Duffing
// oscillator: the derived amplitude equation certifies at order 1, and the same equation
// with one wrong coefficient does not.
#include "numeric/certify.h"
#include "numeric/generated_registry.h"

#include <gtest/gtest.h>

#include <cmath>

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
    EXPECT_EQ(r.verdict, "certified");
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
    EXPECT_EQ(r.verdict, "not certified");
    // The error no longer falls with eps: a wrong coefficient is an O(1) error on the slow scale.
    EXPECT_LT(r.fitted_order, 0.65);
}

TEST(Certify, FitPowerRecoversAnExponent) {
    const std::vector<double> x{0.1, 0.05, 0.025};
    std::vector<double> y;
    for (double v : x) y.push_back(3 * std::pow(v, 1.7));
    EXPECT_NEAR(secular::numeric::fit_power(x, y), 1.7, 1e-12);
}

}  // namespace
