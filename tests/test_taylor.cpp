// Taylor's method on the recurrences generated from a spec (numeric/taylor.h, symbolic/codegen/codegen.cpp):
// against closed-form solutions (the harmonic oscillator, exponential growth, a polynomial ODE
// of Bernoulli's kind), against the generated DOP853 on the paper's and the textbook specs,
// dense output (sampling does not change the steps), and its refusals.
#include "numeric/generated_integrate.h"
#include "numeric/generated_registry.h"
#include "numeric/jit/compiled_system.h"
#include "numeric/taylor.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"
#include "shell.h"
#include "tan_model.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace secular;
using namespace secular::numeric;
namespace fs = std::filesystem;

CompiledSystem compiled(const std::string& relative) {
    const Spec spec = load_spec(std::string(SECULAR_SOURCE_DIR) + "/" + relative);
    return CompiledSystem::load(spec, [&spec] { return codegen::build_model(spec, derive(spec)); });
}

IntegratorOptions at(const std::string& method, double tol) {
    IntegratorOptions o;
    o.method = method;
    o.rtol = tol;
    o.atol = tol;
    return o;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

// damped_linear: u'' = -u - 2 eps mu u'. With mu = 0 the harmonic oscillator, u = cos t;
// sampled at 401 times between the steps (dense output), long steps.
TEST(TaylorClosedForm, HarmonicOscillatorIsCosineAtEverySample) {
    const CompiledSystem c = compiled("tests/specs/textbook/damped_linear.yaml");
    const auto& full = c.system().full();
    ASSERT_TRUE(full.has_taylor()) << full.taylor_refusal;
    const std::vector<double> p{0.1, 0.0};
    const std::vector<double> times = uniform_times(0, 200, 401);
    IntegrationStats stats;
    const Trajectory tr = integrate_flow_trajectory(full, p, 0, {1.0, 0.0}, times, at("taylor", 1e-14), &stats);
    ASSERT_EQ(tr.t.size(), times.size());
    double worst = 0;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
        worst = std::max(worst, std::abs(tr.at(i, 0) - std::cos(tr.t[i])));
        worst = std::max(worst, std::abs(tr.at(i, 1) + std::sin(tr.t[i])));
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_EQ(stats.method, "taylor");
    // Steps of about 1 (order 18 at 1e-14): far fewer than the 400 output intervals.
    EXPECT_LT(stats.steps, 300);
    EXPECT_GT(stats.steps, 100);
}

// Negative damping: u = exp(s t) (cos(w t) - (s/w) sin(w t)), s = -eps mu, w = sqrt(1 - s^2),
// growing by e^20; and the slow flow a' = -eps mu a, pure exponential growth.
TEST(TaylorClosedForm, ExponentialGrowth) {
    const CompiledSystem c = compiled("tests/specs/textbook/damped_linear.yaml");
    const double eps = 0.1, mu = -0.5, s = -eps * mu, w = std::sqrt(1 - s * s), t_end = 400;
    const std::vector<double> p{eps, mu};
    std::vector<double> y{1.0, 0.0};
    integrate_flow(c.system().full(), p, 0, t_end, y, at("taylor", 1e-15));
    const double u = std::exp(s * t_end) * (std::cos(w * t_end) - s / w * std::sin(w * t_end));
    const double du = std::exp(s * t_end) * (-(s * s / w + w) * std::sin(w * t_end));
    const double scale = std::exp(s * t_end);
    EXPECT_LT(std::abs(y[0] - u) / scale, 1e-11) << y[0] << " vs " << u;
    EXPECT_LT(std::abs(y[1] - du) / scale, 1e-11) << y[1] << " vs " << du;

    const auto& slow = c.system().slow();
    ASSERT_TRUE(slow.has_taylor()) << slow.taylor_refusal;
    std::vector<double> a{0.3, -0.2};
    integrate_flow(slow, p, 0, t_end, a, at("taylor", 1e-15));
    EXPECT_NEAR(a[0] / (0.3 * std::exp(s * t_end)), 1.0, 1e-12);
    EXPECT_NEAR(a[1] / (-0.2 * std::exp(s * t_end)), 1.0, 1e-12);
}

// van der Pol's slow flow from a real amplitude, A' = eps (A/2 - |A|^2 A/2): its radius obeys
// Bernoulli's cubic R' = eps (R/2 - R^3/2), R(t)^2 = 1 / (1 + (1/R0^2 - 1) e^{-eps t}); Im(A) stays 0.
TEST(TaylorClosedForm, PolynomialBernoulliEquation) {
    const CompiledSystem c = compiled("tests/specs/textbook/van_der_pol.yaml");
    const generated::GeneratedFlow& slow = c.system().slow();
    ASSERT_TRUE(slow.has_taylor()) << slow.taylor_refusal;
    const double r0 = 0.05, eps = 0.1;
    const std::vector<double> times = uniform_times(0, 300, 301);
    const Trajectory tr = integrate_flow_trajectory(slow, {eps}, 0, {r0, 0.0}, times, at("taylor", 1e-14));
    double worst = 0;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
        const double exact = 1 / std::sqrt(1 + (1 / (r0 * r0) - 1) * std::exp(-eps * tr.t[i]));
        worst = std::max(worst, std::abs(tr.at(i, 0) - exact));
        EXPECT_EQ(tr.at(i, 1), 0.0);
    }
    EXPECT_LT(worst, 1e-12);
    // The analysis' forms have no Taylor entry (compile time), and say so.
    const generated::GeneratedFlow* polar = c.system().flow("slow_polar");
    ASSERT_NE(polar, nullptr);
    EXPECT_FALSE(polar->has_taylor());
    EXPECT_EQ(polar->taylor_refusal, "Taylor recurrences are generated for the full and slow flows only");
}

// The full and slow flows of the paper's systems (sin, cos, products, the parametric forcing
// cos(2t), slow phase factors cos(eps^2 t)) have a Taylor entry, and it agrees with the
// generated DOP853 at a tight tolerance.
TEST(TaylorAgainstDop853, PaperSystemsFullAndSlowFlows) {
    for (const auto& sys : generated::generated_systems()) {
        for (const auto& flow : {sys.full(), sys.slow()}) {
            SCOPED_TRACE(std::string(sys.name) + " " + std::string(flow.name));
            ASSERT_TRUE(flow.has_taylor()) << flow.taylor_refusal;
            std::vector<double> p(sys.parameters.size(), 0.3);
            p[0] = 0.1;
            std::vector<double> y0(flow.dimension());
            for (std::size_t i = 0; i < y0.size(); ++i) y0[i] = 0.1 + 0.05 * static_cast<double>(i);
            std::vector<double> a = y0, b = y0;
            integrate_flow(flow, p, 0, 50, a, at("dop853", 1e-14));
            const IntegrationStats s = integrate_flow(flow, p, 0, 50, b, at("taylor", 1e-14));
            EXPECT_EQ(s.method, "taylor");
            double scale = 1;
            for (const double v : a) scale = std::max(scale, std::abs(v));
            EXPECT_LT(max_abs_diff(a, b) / scale, 1e-9) << "scale " << scale;
        }
    }
}

// Dense output: the output times are read off the series, so sampling 2000 times changes
// neither the steps nor the end state (DOP853 lands on each and takes more steps).
TEST(TaylorDenseOutput, SamplingChangesNeitherStepsNorEndState) {
    const generated::GeneratedSystem* sys = generated::find_generated_system("dimer_well");
    ASSERT_NE(sys, nullptr);
    const std::vector<double> p{0.224, 0.158};
    const std::vector<double> y0{0.0, 0.32305739428157343, 0.0, 0.3103835047163428};
    std::vector<double> plain = y0, sampled = y0;
    const IntegrationStats a = integrate_flow(sys->full(), p, 0, 2000, plain, at("taylor", 1e-13));
    long samples = 0;
    const IntegrationStats b = integrate_flow(sys->full(), p, 0, 2000, sampled, at("taylor", 1e-13), uniform_times(0, 2000, 2001),
                                              [&samples](double, const double*) { ++samples; });
    EXPECT_EQ(samples, 2001);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(plain, sampled);
    std::vector<double> reference = y0;
    integrate_flow(sys->full(), p, 0, 2000, reference, at("dop853", 1e-14));
    EXPECT_LT(max_abs_diff(plain, reference), 1e-9);
}

// DOP853's dense output (IntegratorOptions::dense_output, Hairer's contd8, what simulate
// uses): the harmonic oscillator's 2001 samples, most of them between steps, are cos t and
// -sin t to the tolerance's order; the steps and the end state are those of the run without
// samples (the samples land on nothing), through the generated entry and through integrate().
TEST(Dop853DenseOutput, HarmonicOscillatorBetweenTheSteps) {
    const CompiledSystem c = compiled("tests/specs/textbook/damped_linear.yaml");
    const auto& full = c.system().full();
    const std::vector<double> p{0.1, 0.0};
    const std::vector<double> times = uniform_times(0, 200, 2001);
    IntegratorOptions o = at("dop853", 1e-12);
    o.dense_output = true;
    for (const bool compiled_in : {true, false}) {
        SCOPED_TRACE(compiled_in ? "the flow's compiled-in dop853" : "integrate() on the rhs");
        IntegrationStats sampled_stats, plain_stats;
        std::vector<double> plain{1.0, 0.0};
        Trajectory tr;
        if (compiled_in) {
            tr = integrate_flow_trajectory(full, p, 0, {1.0, 0.0}, times, o, &sampled_stats);
            plain_stats = integrate_flow(full, p, 0, 200, plain, o);
        } else {
            const OdeSystem system = ode_of(full, p);
            tr = integrate_trajectory(system, 0, {1.0, 0.0}, times, o, &sampled_stats);
            plain_stats = integrate(system, 0, 200, plain, o);
        }
        ASSERT_EQ(tr.t.size(), times.size());
        double worst = 0;
        for (std::size_t i = 0; i < tr.t.size(); ++i) {
            EXPECT_EQ(tr.t[i], times[i]);
            worst = std::max(worst, std::abs(tr.at(i, 0) - std::cos(tr.t[i])));
            worst = std::max(worst, std::abs(tr.at(i, 1) + std::sin(tr.t[i])));
        }
        // The end state's own error at 1e-12 over 32 periods is a few 1e-11: the samples
        // between the steps are as good.
        EXPECT_LT(worst, 1e-10);
        EXPECT_LT(sampled_stats.steps, 1500);  // fewer steps than the 2000 output intervals: most samples are interpolated
        EXPECT_EQ(sampled_stats.steps, plain_stats.steps);
        EXPECT_EQ(std::vector<double>(tr.state(tr.t.size() - 1), tr.state(tr.t.size() - 1) + 2), plain);
        // The dense output's 3 evaluations, in the steps that hold a sample only.
        EXPECT_GT(sampled_stats.rhs_evals, plain_stats.rhs_evals);
        EXPECT_LE(sampled_stats.rhs_evals, plain_stats.rhs_evals + 3 * sampled_stats.steps);
    }
    // Landing (the default, certify's) takes a step to each output time.
    IntegrationStats landed;
    integrate_flow_trajectory(full, p, 0, {1.0, 0.0}, times, at("dop853", 1e-12), &landed);
    EXPECT_GE(landed.steps, 2000);
}

// Exponential growth by e^20 (negative damping, as TaylorClosedForm.ExponentialGrowth): the
// dense output's relative error between the steps stays at the tolerance's order.
TEST(Dop853DenseOutput, ExponentialGrowthBetweenTheSteps) {
    const CompiledSystem c = compiled("tests/specs/textbook/damped_linear.yaml");
    const double eps = 0.1, mu = -0.5, s = -eps * mu, w = std::sqrt(1 - s * s);
    const std::vector<double> times = uniform_times(0, 400, 4001);
    IntegratorOptions o = at("dop853", 1e-13);
    o.dense_output = true;
    const Trajectory tr = integrate_flow_trajectory(c.system().full(), {eps, mu}, 0, {1.0, 0.0}, times, o);
    double worst = 0;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
        const double t = tr.t[i], scale = std::exp(s * t);
        const double u = scale * (std::cos(w * t) - s / w * std::sin(w * t));
        worst = std::max(worst, std::abs(tr.at(i, 0) - u) / scale);
    }
    EXPECT_LT(worst, 1e-10);
}

TEST(TaylorRefusal, IntegrateOnABareRightHandSideIsRefused) {
    OdeSystem s;
    s.dim = 1;
    s.rhs = [](double, const double* y, double* f) { f[0] = y[0]; };
    std::vector<double> y{1};
    EXPECT_THROW(integrate(s, 0, 1, y, at("taylor", 1e-10)), std::invalid_argument);
}

TEST(TaylorRefusal, OrderFromTheTolerance) {
    EXPECT_EQ(taylor_detail::order_for(1e-15), 19);  // -ln(1e-15)/2 + 1 = 18.3
    EXPECT_EQ(taylor_detail::order_for(1e-8), 11);
    EXPECT_EQ(taylor_detail::order_for(0.5), 4);
    EXPECT_EQ(taylor_detail::order_for(1e-300), taylor_detail::max_order);
}

// The textbook specs through `secular simulate`: taylor and dop853 end at the same state
// (both at 1e-13 over the certify horizon), on flows with sinh (sin and cos: the paper's systems above), a forcing
// cos(w t) (forced Duffing), a parametric cos(2 t) (Mathieu, second tongue), velocity products (van der Pol),
// and tanh, a quotient and a square root (tests/specs/taylor/tanh_oscillator.yaml).
TEST(TaylorAgainstDop853, TextbookSpecsThroughSimulate) {
    const fs::path tmp = fs::temp_directory_path();
    for (const std::string name : {"textbook/sinh_oscillator", "textbook/forced_duffing", "textbook/mathieu_second_tongue",
                                   "textbook/van_der_pol", "taylor/tanh_oscillator"}) {
        SCOPED_TRACE(name);
        const std::string spec = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/" + name + ".yaml";
        std::vector<double> finals[2];
        int i = 0;
        for (const std::string method : {"dop853", "taylor"}) {
            const test::CliRun r = test::run_cli(SECULAR_EXE, "simulate " + test::quoted(spec) + " --method " + method + " --rtol 1e-13 --atol 1e-13",
                                                 SECULAR_SOURCE_DIR, tmp / "taylor_simulate.err", 120);
            ASSERT_EQ(r.status, 0) << test::slurp(tmp / "taylor_simulate.err");
            ASSERT_NE(r.out.find("\"method\": \"" + method + "\""), std::string::npos) << r.out;
            // The final state's numbers, in order.
            const std::size_t at_final = r.out.find("\"final\"");
            ASSERT_NE(at_final, std::string::npos);
            const std::size_t close = r.out.find('}', at_final);
            std::string block = r.out.substr(at_final, close - at_final);
            for (std::size_t pos = block.find("\": "); pos != std::string::npos; pos = block.find("\": ", pos + 1)) {
                finals[i].push_back(std::strtod(block.c_str() + pos + 3, nullptr));
            }
            ++i;
        }
        ASSERT_EQ(finals[0].size(), finals[1].size());
        ASSERT_GE(finals[0].size(), 3U);  // the "final" key itself, then the state
        EXPECT_LT(max_abs_diff(finals[0], finals[1]), 1e-8);
    }
}

// certify --method taylor: both runs by Taylor's method, the verdict of the default's.
TEST(TaylorCertify, VanDerPolKeepsItsVerdict) {
    const fs::path tmp = fs::temp_directory_path();
    const std::string spec = test::quoted(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/van_der_pol.yaml");
    const test::CliRun r = test::run_cli(SECULAR_EXE, "certify " + spec + " --method taylor --strict", SECULAR_SOURCE_DIR, tmp / "taylor_certify.err", 120);
    EXPECT_EQ(r.status, 0) << test::slurp(tmp / "taylor_certify.err");
    EXPECT_NE(r.out.find("verdict: certified"), std::string::npos) << r.out;
}

// response --full --method taylor: the sweeps by Taylor's method give dop853's amplitudes to the
// integration's accuracy (auto is dop853, bit for bit), and the method is in the JSON; taylor
// refused before any sweep on a spec with an operation that has no recurrence, and --method
// without --full.
TEST(TaylorResponse, TheSweepsAgreeWithDop853AndTheRefusalsComeFirst) {
    const fs::path tmp = fs::temp_directory_path();
    const fs::path err = tmp / "taylor_response.err";
    const std::string run = "response " + test::quoted(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing_hysteresis.yaml") +
                            " --parameter sigma --range -0.5:1.5 --eps 0.05 --full --points 8 --format json --method ";
    std::map<std::string, nlohmann::json> j;
    for (const char* m : {"auto", "dop853", "taylor"}) {
        const test::CliRun r = test::run_cli(SECULAR_EXE, run + m, SECULAR_SOURCE_DIR, err, 120);
        ASSERT_EQ(r.status, 0) << test::slurp(err);
        j[m] = nlohmann::json::parse(r.out);
        EXPECT_EQ(j[m].at("method"), m);
    }
    double largest = 0;
    for (const char* way : {"up", "down"}) {
        const auto& a = j["auto"].at("full").at(way);
        const auto& d = j["dop853"].at("full").at(way);
        const auto& t = j["taylor"].at("full").at(way);
        ASSERT_EQ(a.size(), 8U);
        ASSERT_EQ(t.size(), 8U);
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].at("amplitude").get<double>(), d[i].at("amplitude").get<double>()) << way << " " << i;
            const double x = d[i].at("amplitude").get<double>(), y = t[i].at("amplitude").get<double>();
            largest = std::max(largest, std::abs(x - y) / std::max(std::abs(x), 1e-12));
        }
    }
    EXPECT_LT(largest, 1e-7);
    EXPECT_GT(largest, 0) << "taylor gave dop853's numbers bit for bit: was it run?";
    const std::string power = "response " + test::quoted(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/taylor/power_exponent_mathieu.yaml") +
                              " --parameter delta1 --range -1:1 --set mu=0.1 --set F=1 --points 5";
    const test::CliRun refused = test::run_cli(SECULAR_EXE, power + " --full --method taylor", SECULAR_SOURCE_DIR, err, 120);
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(test::slurp(err).find("--method: taylor cannot integrate the full equations of power_exponent_mathieu: a power with a non-constant "
                                    "exponent, 2^(eps*u); use --method dop853"),
              std::string::npos)
        << test::slurp(err);
    EXPECT_EQ(test::slurp(err).find("sweep up"), std::string::npos) << "a sweep ran before the refusal";
    const test::CliRun alone = test::run_cli(SECULAR_EXE, power + " --method taylor", SECULAR_SOURCE_DIR, err, 120);
    EXPECT_EQ(alone.status, 2);
    EXPECT_NE(test::slurp(err).find("give --full"), std::string::npos) << test::slurp(err);
}

// floquet --method taylor: the monodromy by the generated variational recurrences (JSON: the
// method and its tolerance); refused with the reason, exit 2 and no JSON, on a spec with a power
// of variable exponent (no recurrence), which auto charts by rk4 instead; each method's option
// refused with the other; a method floquet has not named.
TEST(TaylorRefusal, FloquetRefusesTaylorWithTheReason) {
    const fs::path tmp = fs::temp_directory_path();
    const fs::path out = tmp / "taylor_floquet_refused";
    const fs::path err = tmp / "taylor_floquet.err";
    const auto chart = [&](const std::string& spec, const std::string& axes) {
        return "floquet " + test::quoted(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/" + spec + ".yaml") + " " + axes + " --grid 4 --no-render -o " +
               test::quoted(out.string());
    };
    const auto json = [&](const std::string& name) { return test::slurp(out / ("floquet_" + name + ".json")); };
    const std::string power = chart("taylor/power_exponent_mathieu", "--x delta1:-0.5:0.5 --y F:0:1 --set mu=0.1 --eps 0.05");
    fs::remove_all(out);
    const test::CliRun refused = test::run_cli(SECULAR_EXE, power + " --method taylor", SECULAR_SOURCE_DIR, err, 120);
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(test::slurp(err).find("--method: taylor cannot integrate the variational equations of power_exponent_mathieu: a power with a "
                                    "non-constant exponent, 2^(eps*u); use --method rk4"),
              std::string::npos)
        << test::slurp(err);
    EXPECT_FALSE(fs::exists(out / "floquet_power_exponent_mathieu.json"));
    const test::CliRun fallback = test::run_cli(SECULAR_EXE, power, SECULAR_SOURCE_DIR, err, 120);
    ASSERT_EQ(fallback.status, 0) << test::slurp(err);
    EXPECT_NE(json("power_exponent_mathieu").find("\"method\": \"rk4\""), std::string::npos);
    EXPECT_NE(json("power_exponent_mathieu").find("the monodromy by rk4: the variational equations have no Taylor recurrences"), std::string::npos);

    const std::string mathieu = chart("textbook/mathieu_first_tongue", "--x delta1:-0.5:0.5 --y eps:0:0.3 --set F=1");
    const test::CliRun taylor = test::run_cli(SECULAR_EXE, mathieu + " --method taylor --tolerance 1e-11", SECULAR_SOURCE_DIR, err, 60);
    ASSERT_EQ(taylor.status, 0) << test::slurp(err);
    EXPECT_NE(json("mathieu_first_tongue").find("\"method\": \"taylor\""), std::string::npos);
    EXPECT_NE(json("mathieu_first_tongue").find("\"tolerance\": 1e-11"), std::string::npos);
    EXPECT_EQ(json("mathieu_first_tongue").find("steps_per_period\": 256"), std::string::npos);
    const test::CliRun rk4 = test::run_cli(SECULAR_EXE, mathieu + " --steps 64", SECULAR_SOURCE_DIR, err, 60);  // --steps: rk4
    ASSERT_EQ(rk4.status, 0) << test::slurp(err);
    EXPECT_NE(json("mathieu_first_tongue").find("\"method\": \"rk4\""), std::string::npos);
    EXPECT_NE(json("mathieu_first_tongue").find("\"steps_per_period\": 64"), std::string::npos);
    for (const auto& [options, why] : std::vector<std::pair<std::string, std::string>>{
             {"--method taylor --steps 64", "--steps: the Runge-Kutta steps of --method rk4; taylor chooses its steps from --tolerance"},
             {"--method rk4 --tolerance 1e-10", "--tolerance: the tolerance of --method taylor; rk4 takes fixed steps (--steps)"},
             {"--method taylor --tolerance 0.5", "--tolerance: must lie in [1e-16, 1e-3], got 0.5"},
             {"--method dop853", "floquet integrates with rk4 (fixed steps, --steps), taylor (--tolerance) or auto, got 'dop853'"}}) {
        const test::CliRun bad = test::run_cli(SECULAR_EXE, mathieu + " " + options, SECULAR_SOURCE_DIR, err, 60);
        EXPECT_EQ(bad.status, 2) << options;
        EXPECT_NE(test::slurp(err).find(why), std::string::npos) << options << ": " << test::slurp(err);
    }
    fs::remove_all(out);
}

// An operation without a recurrence (tan: no spec may use it today, so a model built by hand):
// no Taylor entry, and the refusal names it; the other flow keeps its entry.
TEST(TaylorRefusal, AnOperationWithoutRecurrenceHasNoEntry) {
    codegen::Model m = test::tan_model();
    const codegen::Files f = codegen::emit(m);
    EXPECT_NE(f.header.find(".integrate_taylor = nullptr, .taylor_refusal = \"tan (no Taylor recurrence here), in tan(u)\""), std::string::npos)
        << f.header;
    EXPECT_NE(f.source.find("// full: no Taylor entry: tan"), std::string::npos);
    EXPECT_NE(f.header.find(".integrate_taylor = &erased::slow_integrate_taylor"), std::string::npos) << f.header;
}

}  // namespace
