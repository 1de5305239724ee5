// The messages of issue 23 for specs a new user writes (tests/specs/bad/messages/), each exact,
// through the CLI (file, line, exit status):
//   - an order-one nonlinearity: one message at the line of the equation, naming the term and
//     saying to scale it by eps (it was a self-contradictory one at the line of `leading`);
//   - a missing time scale: the secular terms at eps^2 name T2 (it printed the terms, 465
//     characters, and "add it to `timescales`");
//   - an unscaled detuning (cos(1.1*t), cos(2.1*t) on a parametric term, cos(Omega*t)): a warning
//     with the resonant form of that spec, 1 + eps*sigma or 2 + eps*sigma (there was none).
#include "shell.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using secular::test::CliRun;

fs::path scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::temp_directory_path() / ("secular_test_messages_" + std::string(info->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

CliRun derive(const std::string& file) {
    return secular::test::run_cli(SECULAR_EXE, "derive tests/specs/bad/messages/" + file, SECULAR_SOURCE_DIR, scratch() / "stderr.txt", 60);
}

TEST(Messages, AnOrderOneNonlinearityIsNamedAtItsEquationWithTheScalingToWrite) {
    const CliRun r = derive("order_one_nonlinearity.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err,
              "tests/specs/bad/messages/order_one_nonlinearity.yaml:9:6: the term -u^3 is nonlinear and of order one, as large as the "
              "oscillator u'' + u itself under the expansion u = u0 + eps*u1: the order-one equation must be linear; a weak "
              "nonlinearity is scaled by eps: write -eps*u^3, or make the amplitude small (u = sqrt(eps)*(u0 + ...))\n");
}

TEST(Messages, AMissingTimeScaleIsNamed) {
    const CliRun r = derive("missing_t2.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err,
              "tests/specs/bad/messages/missing_t2.yaml:8:6: cannot expand: in the equation for u at order eps^2: the secular terms at "
              "the harmonic exp(I*T0), eps^2 above the leading order, need the slow time T2 = eps^2*t to absorb them; the time "
              "scales are T0, T1: add T2 to `timescales` ([T0, T1, T2])\n");
    EXPECT_LT(r.err.size(), 300U);
}

TEST(Messages, AnUnscaledDetuningGetsTheResonantFormOfItsSpec) {
    const std::string tail = "; a detuning written without eps is of order one for the expansion, which treats the forcing as non-resonant. "
                             "To follow the resonance, write its frequency as ";
    const CliRun primary = derive("unscaled_detuning.yaml");
    EXPECT_EQ(primary.status, 0) << primary.err;
    EXPECT_EQ(primary.err,
              "secular derive: warning: tests/specs/bad/messages/unscaled_detuning.yaml:8:6: in the equation for u at order eps: the "
              "forcing cos(11/10*t) (frequency 1.1) is 0.1 from the primary resonance at 1 (the frequency 1 of u0)" + tail +
                  "1 + eps*sigma: cos((1 + eps*sigma)*t), with sigma a new parameter\n");
    const CliRun parametric = derive("unscaled_parametric_detuning.yaml");
    EXPECT_EQ(parametric.status, 0) << parametric.err;
    EXPECT_EQ(parametric.err,
              "secular derive: warning: tests/specs/bad/messages/unscaled_parametric_detuning.yaml:7:6: in the equation for u at order "
              "eps: the forcing cos(21/10*t) (frequency 2.1) is 0.1 from the principal parametric resonance at 2 (twice the "
              "frequency 1 of u0)" + tail + "2 + eps*sigma: cos((2 + eps*sigma)*t), with sigma a new parameter\n");
    const CliRun symbolic = derive("unscaled_frequency_parameter.yaml");
    EXPECT_EQ(symbolic.status, 0) << symbolic.err;
    EXPECT_EQ(symbolic.err,
              "secular derive: warning: tests/specs/bad/messages/unscaled_frequency_parameter.yaml:7:6: in the equation for u at "
              "order eps: the forcing cos(Omega*t) has a correction with the divisor w^2 - omega^2 = 1-Omega^2, zero at Omega = 1 "
              "(the resonance with the frequency 1 of u0): the derivation holds away from it only" + tail +
                  "1 + eps*sigma: cos((1 + eps*sigma)*t), with sigma a new parameter\n");
    // The detuned forms themselves, and the textbook specs, derive without it.
    for (const char* spec : {"tests/specs/textbook/forced_duffing.yaml", "tests/specs/textbook/damped_mathieu.yaml",
                             "tests/specs/textbook/duffing_combination.yaml"}) {
        const CliRun r = secular::test::run_cli(SECULAR_EXE, std::string("derive ") + spec, SECULAR_SOURCE_DIR, scratch() / "stderr.txt", 60);
        EXPECT_EQ(r.status, 0) << spec;
        EXPECT_EQ(r.err.find("detuning written without"), std::string::npos) << spec << ": " << r.err;
    }
}

}  // namespace
