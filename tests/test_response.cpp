// `secular response` on the forced damped Duffing oscillator (Nayfeh & Mook 1979, sec. 4.1.4),
// u'' + u = eps (-2 mu u' - alpha u^3 + k cos((1 + eps sigma) t)), u = u0 + eps u1.
//
// analyze gives, in the frame A = D exp(I sigma T1), D = R exp(I phi):
//   dR/dT1 = -k/4 sin(phi) - mu R,   R dphi/dT1 = -k/4 cos(phi) + 3/2 alpha R^3 - sigma R,
// so at a fixed point mu^2 R^2 + R^2 (sigma - 3/2 alpha R^2)^2 = k^2/16. The amplitude of u is
// a = 2R (no eps scaling in this spec's expansion): mu^2 a^2 + (sigma a - 3/8 alpha a^3)^2 = k^2/4,
// N&M's (4.1.32); the peak a = k/(2 mu) at sigma = 3/8 alpha a^2 on the backbone.
#include "shell.h"
#include "numeric/continuation.h"
#include "study/response.h"
#include "study/study.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using secular::ResponseOutcome;
using secular::ResponseRequest;

const std::string spec_file = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing.yaml";
constexpr double mu = 0.1, k = 0.5, alpha = 1;

// The relation and its derivative in a.
double relation(double a, double sigma) { return mu * mu * a * a + std::pow(sigma * a - 3 * alpha * a * a * a / 8, 2) - k * k / 4; }
double relation_da(double a, double sigma) {
    return 2 * mu * mu * a + 2 * (sigma * a - 3 * alpha * a * a * a / 8) * (sigma - 9 * alpha * a * a / 8);
}

// sigma on the two sides of the backbone, sigma_pm(a) = 3/8 alpha a^2 +- sqrt(k^2/(4 a^2) - mu^2),
// and the a where d sigma_pm / da = 0, by bisection on the derivative over [lo, hi].
double dsigma(double a, int side) {
    const double root = std::sqrt(k * k / (4 * a * a) - mu * mu);
    return 3 * alpha * a / 4 - side * k * k / (4 * a * a * a * root);
}
double fold_amplitude(int side, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((dsigma(mid, side) > 0) == (dsigma(lo, side) > 0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
double sigma_at(double a, int side) { return 3 * alpha * a * a / 8 + side * std::sqrt(k * k / (4 * a * a) - mu * mu); }

ResponseRequest request() {
    ResponseRequest r;
    r.parameter = "sigma";
    r.lo = -1;
    r.hi = 3;
    r.set = {{"mu", mu}, {"k", k}, {"alpha", alpha}};
    r.eps = 0.1;
    return r;
}

const ResponseOutcome& outcome() {
    static const ResponseOutcome o = secular::frequency_response(secular::Study::load(spec_file), request());
    return o;
}

using Outcome = secular::test::ShellRun;
Outcome run(const std::string& args) {
    const std::string command = std::string(SECULAR_EXE) + " " + args + " 2>&1";
    return secular::test::run_shell(command);
}

}  // namespace

TEST(Response, EveryPointSatisfiesTheFrequencyResponseRelation) {
    const auto& o = outcome();
    EXPECT_EQ(o.coordinate, "u");
    ASSERT_FALSE(o.branches.empty());
    std::size_t points = 0;
    for (const auto& b : o.branches) {
        for (const auto& p : b.points) {
            EXPECT_NEAR(relation(p.amplitude, p.parameter), 0, 1e-8) << "sigma = " << p.parameter << ", a = " << p.amplitude;
            ++points;
        }
    }
    EXPECT_GT(points, 100u);  // resolved, not sampled at a few values
}

TEST(Response, PeakIsKOverTwoMuOnTheBackbone) {
    const auto& o = outcome();
    const double peak = k / (2 * mu), sigma_peak = 3 * alpha * peak * peak / 8;
    double highest = 0, at = 0;
    for (const auto& b : o.branches) {
        for (const auto& p : b.points) {
            if (p.amplitude > highest) {
                highest = p.amplitude;
                at = p.parameter;
            }
        }
    }
    EXPECT_LE(highest, peak + 1e-9);
    EXPECT_NEAR(highest, peak, 2e-3);  // the points near the peak, which is between two of them
    EXPECT_NEAR(at, sigma_peak, 0.02);
    // The peak itself is a solution of the continued system (Newton there from the nearest point).
    EXPECT_NEAR(relation(peak, sigma_peak), 0, 1e-12);
}

TEST(Response, FoldsAreWhereDSigmaDaVanishes) {
    const auto& o = outcome();
    ASSERT_EQ(o.folds.size(), 2u);
    // Both on the high side of the backbone: the minimum of sigma_+(a) (the lower fold) and
    // its maximum just below the peak (the upper fold).
    const double a_low = fold_amplitude(+1, 0.3, 1.5), a_high = fold_amplitude(+1, 2.0, k / (2 * mu) - 1e-12);
    EXPECT_NEAR(o.folds[0].parameter, sigma_at(a_low, +1), 1e-8);
    EXPECT_NEAR(o.folds[0].amplitude, a_low, 1e-6);
    EXPECT_NEAR(o.folds[1].parameter, sigma_at(a_high, +1), 1e-8);
    EXPECT_NEAR(o.folds[1].amplitude, a_high, 1e-6);
    for (const auto& f : o.folds) {
        EXPECT_NEAR(relation(f.amplitude, f.parameter), 0, 1e-9);
        EXPECT_NEAR(relation_da(f.amplitude, f.parameter), 0, 1e-6);
    }
}

TEST(Response, MiddleBranchBetweenTheFoldsIsUnstable) {
    const auto& o = outcome();
    ASSERT_EQ(o.branches.size(), 3u);
    const auto is_fold = [&o](const secular::ResponsePoint& p) {
        for (const auto& f : o.folds)
            if (std::abs(f.parameter - p.parameter) < 1e-12 && std::abs(f.amplitude - p.amplitude) < 1e-12) return true;
        return false;
    };
    int unstable = 0;
    for (const auto& b : o.branches) {
        ASSERT_TRUE(b.stable.has_value());
        const bool between = is_fold(b.points.front()) && is_fold(b.points.back());
        EXPECT_EQ(*b.stable, !between);
        unstable += *b.stable ? 0 : 1;
    }
    EXPECT_EQ(unstable, 1);
}

TEST(Response, JsonHasTheContractKeys) {
    const auto& j = outcome().json;
    for (const char* key : {"parameter", "coordinate", "eps", "branches", "folds"}) EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j.at("parameter"), "sigma");
    EXPECT_FALSE(j.contains("full"));
    const auto& p = j.at("branches").at(0).at("points").at(0);
    EXPECT_TRUE(p.contains("parameter") && p.contains("amplitude"));
    EXPECT_TRUE(j.at("branches").at(0).at("stable").is_boolean());
}

TEST(Response, BadRequestsAreInputErrors) {
    const auto study = secular::Study::load(spec_file);
    ResponseRequest r = request();
    r.parameter = "omega";
    EXPECT_THROW(secular::frequency_response(study, r), secular::InputError);
    r = request();
    r.lo = 3;
    r.hi = -1;
    EXPECT_THROW(secular::frequency_response(study, r), secular::InputError);
    r = request();
    r.set["nope"] = 1;
    EXPECT_THROW(secular::frequency_response(study, r), secular::InputError);
}

TEST(Response, CliErrorsExitTwoNamingTheProblem) {
    Outcome r = run("response " + spec_file + " --parameter omega --range=-1:3");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("omega"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("unknown parameter"), std::string::npos) << r.out;
    r = run("response " + spec_file + " --parameter sigma --range 3:1");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("LO < HI"), std::string::npos) << r.out;
    r = run("response " + spec_file + " --parameter sigma --range=-1:3 --set nope=1");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("nope"), std::string::npos) << r.out;
}

// The hysteresis loop of the full equations: sweeping up, the response falls off the upper
// branch near the upper fold; sweeping down, it climbs onto it near the lower fold; the steady
// amplitudes lie near the stable branches (the distance is O(eps): docs/response.md).
TEST(Response, FullSweepsJumpNearTheFolds) {
    const std::string dir = std::string(SECULAR_BINARY_DIR) + "/test-response";
    const Outcome r = run("response " + spec_file + " --parameter sigma --range=-1:3 --set mu=0.1 --set k=0.5 --set alpha=1 --eps 0.025 --full --points 21 --format json -o " + dir);
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out.substr(r.out.find("{\n")));
    ASSERT_TRUE(j.contains("full"));
    EXPECT_EQ(j.at("full").at("up").size(), 21u);
    EXPECT_EQ(j.at("full").at("down").size(), 21u);
    const double step = 0.2;
    const auto& folds = j.at("folds");
    ASSERT_EQ(folds.size(), 2u);
    const double lower = folds[0].at("parameter"), upper = folds[1].at("parameter");
    const auto& up = j.at("jumps").at("up");
    const auto& down = j.at("jumps").at("down");
    // Up: a fall (before > after) at most 3 grid steps below the upper fold; down: a rise
    // within 1.5 steps of the lower fold.
    EXPECT_GT(up.at("before").get<double>(), up.at("after").get<double>() + 1);
    EXPECT_NEAR(0.5 * (up.at("from").get<double>() + up.at("to").get<double>()), upper, 3 * step);
    EXPECT_LT(down.at("before").get<double>() + 0.5, down.at("after").get<double>());
    EXPECT_NEAR(0.5 * (down.at("from").get<double>() + down.at("to").get<double>()), lower, 1.5 * step);
    EXPECT_LT(j.at("max_distance_to_stable").get<double>(), 0.04);
    for (const char* f : {"response_forced_duffing.png", "response_forced_duffing.svg", "response_forced_duffing.json"}) {
        bool listed = false;
        for (const auto& x : j.at("files")) listed = listed || x == f;
        EXPECT_TRUE(listed) << f;
    }
}

TEST(Continuation, CircleIsOneClosedCurve) {
    // x^2 + p^2 = 1 (m = 1): one closed curve, found from two sample values, with its folds at p = -+1.
    secular::numeric::ContinuationProblem pb;
    pb.dim = 1;
    pb.residual = [](const double* x, double p, double* f) { f[0] = x[0] * x[0] + p * p - 1; };
    pb.jacobian = [](const double* x, double p, double* jx, double* jp) {
        jx[0] = 2 * x[0];
        jp[0] = 2 * p;
    };
    secular::numeric::ContinuationOptions o;
    o.lo = -2;
    o.hi = 2;
    o.samples = 4;  // -2, -2/3, 2/3, 2: not on a fold
    const auto c = secular::numeric::continue_solutions(pb, o);
    EXPECT_EQ(c.curves, 1u);
    ASSERT_EQ(c.folds.size(), 2u);
    for (const auto& f : c.folds) {
        EXPECT_NEAR(std::abs(f.p), 1, 1e-10);
        EXPECT_NEAR(f.x[0], 0, 1e-6);
    }
}
