// Sweeps of the full equations that can be trusted (issue 23, part 1): `response --full` on the
// damped parametrically excited Duffing oscillator (tests/specs/textbook/damped_parametric_duffing.yaml),
//   u'' + 2 eps mu u' + (1 + eps delta1 - eps F cos 2t) u + eps alpha u^3 = 0,
// whose trivial state is invariant and, inside the tongue delta1^2 < F^2/4 - 4 mu^2, unstable.
// The slow flow 2i A' = -2i mu A - delta1 A + F conj(A)/2 - 3 alpha |A|^2 A has there one
// non-trivial amplitude, a = 2|A| with (3/4) alpha a^2 = sqrt(F^2/4 - 4 mu^2) - delta1, stable.
// Started at rest, the full equations stay at rest for ever: the sweep must leave that state with
// a seed perturbation, and say so; with the seed switched off it must flag the state it settles
// on. Also the initial-state and seed options of `simulate`.
#include "derivation_checks.h"
#include "shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string spec = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/damped_parametric_duffing.yaml";
constexpr double mu = 0.1, F = 1, alpha = 1;  // the spec's certify.parameters

// The stable non-trivial amplitude of the slow flow at delta1 (inside the tongue).
double stable_amplitude(double delta1) { return std::sqrt(4.0 / (3 * alpha) * (std::sqrt(F * F / 4 - 4 * mu * mu) - delta1)); }

secular::test::CliRun run(const std::string& args) {
    const fs::path err = fs::temp_directory_path() / ("secular_test_sweeps_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".err");
    return secular::test::run_cli(SECULAR_EXE, args, SECULAR_SOURCE_DIR, err, 120);
}

nlohmann::json json_of(const secular::test::CliRun& r) { return nlohmann::json::parse(r.out); }

std::string sweep(double eps, int points, const std::string& more = "") {
    return "response " + spec + " --parameter delta1 --range=-0.4:0.4 --full --points " + std::to_string(points) + " --eps " + std::to_string(eps) + " " + more;
}

// The largest distance of the sweeps' amplitudes to the stable branch (every point checked).
double worst_distance(const nlohmann::json& j) {
    double worst = 0;
    for (const char* d : {"up", "down"}) {
        for (const auto& p : j.at("full").at(d)) worst = std::max(worst, std::abs(p.at("amplitude").get<double>() - stable_amplitude(p.at("parameter"))));
    }
    return worst;
}

}  // namespace

// The spec's amplitude equation is the known one (worked by hand as for the damped Mathieu
// equation, Nayfeh & Mook 1979, sec. 5.4.2, with the cubic term's -3 alpha |A|^2 A), exactly.
TEST(Sweeps, TheSpecDerivesTheKnownAmplitudeEquation) {
    const auto d = secular::test::derive_file("tests/specs/textbook/damped_parametric_duffing.yaml");
    ASSERT_EQ(d.derivation.equations.size(), 1u);
    ASSERT_TRUE(secular::test::has_equation(d.derivation, "A", 1));
    const auto& eq = *d.derivation.equation("A", 1);
    EXPECT_TRUE(secular::test::same_expression(
        eq.natural_factor * eq.rhs, secular::test::parse("-2*I*mu*A - delta1*A + F*conjugate(A)/2 - 3*alpha*A^2*conjugate(A)", d.symbols)));
}

// Inside the tongue every settled state of both sweeps is the stable non-trivial one, to the
// first order's accuracy: the leading-order amplitude is off by O(eps) (u1's third harmonic and
// the slow flow's neglected O(eps^2) terms); measured 0.08 eps at eps = 0.1, 0.05, 0.025, so
// eps/4 bounds it. The old sweep stayed at rest (1.07 away at delta1 = -0.4).
TEST(Sweeps, InsideTheTongueTheFullSweepLiesOnTheStableBranch) {
    constexpr double eps = 0.05;
    const auto r = run(sweep(eps, 5, "--format json"));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = json_of(r);
    for (const char* d : {"up", "down"}) {
        const auto& pts = j.at("full").at(d);
        ASSERT_EQ(pts.size(), 5u);
        for (const auto& p : pts) {
            const double delta1 = p.at("parameter"), a = p.at("amplitude");
            EXPECT_TRUE(p.at("settled").get<bool>()) << d << " delta1 = " << delta1;
            EXPECT_FALSE(p.at("unstable").get<bool>()) << d << " delta1 = " << delta1;
            EXPECT_FALSE(p.at("at_rest").get<bool>()) << d << " delta1 = " << delta1;
            EXPECT_EQ(p.at("slow_flow_stable"), true) << d << " delta1 = " << delta1;
            EXPECT_NEAR(a, stable_amplitude(delta1), eps / 4) << d << " delta1 = " << delta1;
        }
    }
    // The continuation's own stable branch says the same (its amplitudes are the relation's).
    bool stable_branch = false;
    for (const auto& b : j.at("branches")) {
        if (b.at("stable") != true) continue;
        for (const auto& p : b.at("points")) {
            if (p.at("amplitude").get<double>() < 1e-6) continue;
            stable_branch = true;
            EXPECT_NEAR(p.at("amplitude").get<double>(), stable_amplitude(p.at("parameter")), 1e-8);
        }
    }
    EXPECT_TRUE(stable_branch);
    EXPECT_LT(j.at("max_distance_to_stable").get<double>(), eps / 4);
    // The first state of the up sweep was rest (certify.initial): left with the default seed,
    // which the output states; none of the others needed one.
    EXPECT_TRUE(j.at("full").at("up").at(0).at("seeded").get<bool>());
    EXPECT_FALSE(j.at("full").at("up").at(1).at("seeded").get<bool>());
    EXPECT_EQ(j.at("seed").at("seed"), 1);
    EXPECT_GT(j.at("seed").at("amplitude").get<double>(), 0);
    EXPECT_TRUE(j.at("warnings").empty()) << j.at("warnings").dump();
    // No "jump" 0 -> 0: what the sweeps report is a change on the branch, between two states
    // away from rest.
    for (const char* d : {"up", "down"}) {
        const auto& jump = j.at("jumps").at(d);
        if (jump.is_null()) continue;
        EXPECT_GT(jump.at("before").get<double>(), 0.1) << jump.dump();
        EXPECT_GT(jump.at("after").get<double>(), 0.1) << jump.dump();
    }
}

// The distance to the first-order branch halves with eps: the sweeps' error is the order's.
TEST(Sweeps, TheDistanceToTheBranchFallsLikeEps) {
    const auto a = run(sweep(0.05, 3, "--format json")), b = run(sweep(0.025, 3, "--format json"));
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const double da = worst_distance(json_of(a)), db = worst_distance(json_of(b));
    EXPECT_GT(da / db, 1.6) << da << " " << db;
    EXPECT_LT(da / db, 2.5) << da << " " << db;
}

// With the seed switched off, the sweep started at rest stays at rest; every point is flagged
// (per point, in the warnings, in the text, in the figure's own marker), and no jump is
// reported between two states at rest.
TEST(Sweeps, WithoutASeedTheStateAtRestIsFlaggedUnstable) {
    const fs::path dir = fs::temp_directory_path() / "secular_test_sweeps_noseed";
    fs::remove_all(dir);
    const auto r = run(sweep(0.05, 3, "--seed-amplitude 0 --format json --no-render -o " + dir.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = json_of(r);
    for (const char* d : {"up", "down"}) {
        for (const auto& p : j.at("full").at(d)) {
            EXPECT_TRUE(p.at("unstable").get<bool>()) << p.dump();
            EXPECT_TRUE(p.at("at_rest").get<bool>()) << p.dump();
            EXPECT_EQ(p.at("slow_flow_stable"), false) << p.dump();
            EXPECT_FALSE(p.at("seeded").get<bool>()) << p.dump();
        }
        EXPECT_TRUE(j.at("jumps").at(d).is_null()) << j.at("jumps").dump();
    }
    ASSERT_EQ(j.at("warnings").size(), 2u);
    EXPECT_NE(j.at("warnings")[0].get<std::string>().find("unstable"), std::string::npos);
    EXPECT_NE(j.at("warnings")[0].get<std::string>().find("--seed-amplitude 0"), std::string::npos);
    const std::string script = secular::test::slurp(dir / "response_damped_parametric_duffing.gp");
    EXPECT_NE(script.find("unstable_full.dat"), std::string::npos) << script;
    EXPECT_NE(script.find("on an unstable state"), std::string::npos) << script;
    EXPECT_TRUE(fs::exists(dir / "data" / "response_damped_parametric_duffing_unstable_full.dat"));

    const auto text = run(sweep(0.05, 3, "--seed-amplitude 0"));
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("warning: sweep up: settled on a state the slow flow calls unstable"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("sweep up: no jump"), std::string::npos) << text.out;
}

// The same seed, the same output, byte for byte; the seed used is stated.
TEST(Sweeps, TheSeedIsReproducibleAndStated) {
    const auto a = run(sweep(0.05, 3, "--seed 7")), b = run(sweep(0.05, 3, "--seed 7"));
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
    EXPECT_NE(a.out.find("with a seed perturbation (seed 7, amplitude"), std::string::npos) << a.out;
    // An initial state away from rest needs no seed: it grows by itself.
    const auto c = run(sweep(0.05, 3, "--initial u=0.01 --format json"));
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_FALSE(json_of(c).at("full").at("up").at(0).at("seeded").get<bool>());
    EXPECT_NEAR(json_of(c).at("full").at("up").at(0).at("amplitude").get<double>(), stable_amplitude(-0.4), 0.05 / 4);
}

TEST(Sweeps, BadSweepOptionsAreExitTwoNamingThem) {
    struct Case {
        std::string args, expected;
    };
    for (const Case& c : {Case{"--seed-amplitude -1", "seed amplitude must be a finite number >= 0"},
                          Case{"--seed-amplitude abc", "--seed-amplitude"},
                          Case{"--seed -3", "not a seed"},
                          Case{"--seed 1.5", "not a seed"},
                          Case{"--initial w=1", "'w' is neither a coordinate nor the derivative of one"},
                          Case{"--initial u", "expected NAME=VALUE"}}) {
        const auto r = run(sweep(0.05, 2, c.args));
        EXPECT_EQ(r.status, 2) << c.args << ": " << r.out << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": " << r.err;
    }
    const auto r = run("response " + spec + " --parameter delta1 --range=-0.4:0.4 --seed 3");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("give --full"), std::string::npos) << r.err;
}

// simulate: a seed perturbation added to the initial state, reproducible, stated in the JSON.
// Inside the tongue (delta1 = 0) at rest the full equations stay at rest; seeded they leave it.
TEST(SimulateSeed, APerturbationIsReproducibleAndLeavesTheStateAtRest) {
    const std::string base = "simulate " + spec + " --eps 0.05";
    const auto rest = run(base + " --t-end 1500");
    ASSERT_EQ(rest.status, 0) << rest.err;
    EXPECT_EQ(json_of(rest).at("final").at("u").get<double>(), 0);
    EXPECT_FALSE(json_of(rest).contains("seed"));

    const auto seeded = run(base + " --t-end 1500 --seed-amplitude 1e-3 --seed 5");
    ASSERT_EQ(seeded.status, 0) << seeded.err;
    const auto j = json_of(seeded);
    const auto& d = j.at("seed").at("perturbation");
    const double du = d.at("u"), dv = d.at("diff(u,t)");
    EXPECT_NEAR(std::hypot(du, dv), 1e-3, 1e-15);
    EXPECT_EQ(j.at("seed").at("seed"), 5);
    EXPECT_DOUBLE_EQ(j.at("initial").at("u").get<double>(), du);  // certify.initial is rest
    EXPECT_DOUBLE_EQ(j.at("initial").at("diff(u,t)").get<double>(), dv);
    // Grown by e^(0.0075 t) towards the stable amplitude: far from rest.
    const double u = j.at("final").at("u"), v = j.at("final").at("diff(u,t)");
    EXPECT_GT(std::hypot(u, v), 0.1);

    const auto csv = [&](const std::string& seed) { return run(base + " --t-end 50 --samples 20 --format csv --seed-amplitude 1e-3 --seed " + seed); };
    const auto a = csv("5"), b = csv("5"), c = csv("6");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(a.out, b.out);
    EXPECT_NE(a.out, c.out);
    // Given with the initial state, the perturbation is added to it.
    const auto moved = run(base + " --t-end 1 --initial u=0.5 --seed-amplitude 1e-3 --seed 5");
    ASSERT_EQ(moved.status, 0) << moved.err;
    EXPECT_DOUBLE_EQ(json_of(moved).at("initial").at("u").get<double>(), 0.5 + du);
}

TEST(SimulateSeed, BadValuesAreExitTwoWithAMessage) {
    struct Case {
        std::string args, expected;
    };
    for (const Case& c : {Case{"--seed-amplitude -1e-3", "seed amplitude must be a finite number >= 0"},
                          Case{"--seed-amplitude inf", "not a finite number"},
                          Case{"--seed-amplitude 1e-3 --seed -1", "not a seed"},
                          Case{"--seed-amplitude 1e-3 --seed 99999999999999999999999", "not a seed"},
                          Case{"--seed-amplitude 1e-3 --seed x", "not a seed"},
                          Case{"--seed 4", "give its size with --seed-amplitude"},
                          Case{"--initial v=1", "'v' is neither a coordinate nor the derivative of one"}}) {
        const auto r = run("simulate " + spec + " --eps 0.05 --t-end 1 " + c.args);
        EXPECT_EQ(r.status, 2) << c.args << ": " << r.out << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": " << r.err;
    }
}

// The paper's undamped parametric Duffing oscillator: a conservative slow flow, no attractor.
// Its runs do not settle, so none is flagged or counted as on a branch; with no stable branch
// the distance to one is null (it used to print 0, "at most 0 from a stable branch").
TEST(Sweeps, AConservativeFlowHasNoStableBranchToCompareWith) {
    const auto r = run("response derivations/parametric_duffing.yaml --parameter delta1 --range=-1:1 --full --points 3 --eps 0.04 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = json_of(r);
    EXPECT_TRUE(j.at("max_distance_to_stable").is_null()) << j.at("max_distance_to_stable");
    EXPECT_TRUE(j.at("warnings").empty()) << j.at("warnings").dump();
    for (const auto& p : j.at("full").at("up")) EXPECT_FALSE(p.at("unstable").get<bool>()) << p.dump();
}

// The autoparametric absorber (tests/specs/textbook/absorber_saturation.yaml): x = 0 is an
// invariant subspace of the full equations, so a sweep from rest follows the semi-trivial state
// (y forced, x exactly 0) past its threshold, where the slow flow calls it unstable. Seeded, the
// sweep finds the saturation instead: y's amplitude stops at 2 sqrt(sigma^2 + 4 mu1^2)/a1 =
// 0.5657 whatever F (the semi-trivial y would be F/(4 sqrt(sigma^2 + mu2^2)) = 1.118 F). The
// first order's error: 0.8 eps measured at eps = 0.1, 0.05, 0.025, so eps bounds it.
TEST(Sweeps, TheAbsorberSaturatesPastItsThreshold) {
    const std::string absorber = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/absorber_saturation.yaml";
    const auto d = secular::test::derive_file("tests/specs/textbook/absorber_saturation.yaml");
    ASSERT_EQ(d.derivation.equations.size(), 2u);
    const auto& ea = *d.derivation.equation("A", 1);
    const auto& eb = *d.derivation.equation("B", 1);
    EXPECT_TRUE(secular::test::same_expression(ea.natural_factor * ea.rhs, secular::test::parse("-2*I*mu1*A + a1*conjugate(A)*B", d.symbols)));
    EXPECT_TRUE(secular::test::same_expression(eb.natural_factor * eb.rhs,
                                               secular::test::parse("-4*I*mu2*B + a2*A^2 + F/2*exp(I*sigma*T1)", d.symbols)));

    constexpr double eps = 0.05, sigma = 0.2, mu1 = 0.1, a1 = 1;
    const double saturated = 2 * std::sqrt(sigma * sigma + 4 * mu1 * mu1) / a1;
    const auto r = run("response " + absorber + " --parameter F --range 0:2 --full --points 5 --coordinate y --eps 0.05 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = json_of(r);
    for (const char* dir : {"up", "down"}) {
        for (const auto& p : j.at("full").at(dir)) {
            if (p.at("parameter").get<double>() < 1) continue;  // below or at the threshold (0.506)
            EXPECT_NEAR(p.at("amplitude").get<double>(), saturated, eps) << dir << " " << p.dump();
            EXPECT_EQ(p.at("slow_flow_stable"), true) << dir << " " << p.dump();
        }
    }
    // The up sweep's first value past the threshold left the semi-trivial state with a seed.
    EXPECT_TRUE(j.at("full").at("up").at(2).at("seeded").get<bool>()) << j.at("full").at("up").dump();
    EXPECT_TRUE(j.at("warnings").empty()) << j.at("warnings").dump();
}
