// `secular basins` (study/atlas.h) on the forced Duffing oscillator in its bistable range
// (Nayfeh & Mook 1979, sec. 4.1.4; tests/specs/textbook/forced_duffing_hysteresis.yaml: the
// folds at sigma = 0.364 and 0.847): at sigma = 0.6 two attractors, each a stable branch of
// `secular response` at that sigma, each reached from some initial states, every settled state
// near the attractor it is given; beyond the folds one. Bad axes are usage errors.
#include "study/atlas.h"
#include "study/response.h"

#include "shell.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using secular::BasinsRequest;

namespace {

const std::string spec_file = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing_hysteresis.yaml";

const secular::Study& study() {
    static const secular::Study s = secular::Study::load(spec_file);
    return s;
}

BasinsRequest request(const std::string& sigma = "0.6") {
    BasinsRequest r;
    r.set = {"sigma=" + sigma};
    r.x = secular::parse_map_axis("u:-2:2:6", "--x");
    r.y = secular::parse_map_axis("diff(u,t):-2:2:4", "--y");
    r.grid.threads = 2;
    return r;
}

const secular::MapOutcome& outcome() {
    static const secular::MapOutcome o = secular::basins(study(), request());
    return o;
}

// The amplitudes of the stable branches of `secular response` over sigma in [0, 3] at sigma.
std::vector<double> stable_branches_at(double sigma) {
    secular::ResponseRequest r;
    r.parameter = "sigma";
    r.lo = 0;
    r.hi = 3;
    const secular::ResponseOutcome o = secular::frequency_response(study(), r);
    std::vector<double> out;
    for (const auto& b : o.branches) {
        if (!b.stable || !*b.stable) continue;
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const auto& p = b.points[i];
            const auto& q = b.points[i + 1];
            if (sigma < std::min(p.parameter, q.parameter) || sigma > std::max(p.parameter, q.parameter)) continue;
            out.push_back(p.amplitude + (sigma - p.parameter) / (q.parameter - p.parameter) * (q.amplitude - p.amplitude));
            break;
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Attractors whose amplitude matches no stable branch (relative 1e-2: the branches are
// interpolated between the continuation's points over [0, 3]), and branches that none matches.
int unmatched(const nlohmann::ordered_json& attractors, const std::vector<double>& branches) {
    int bad = 0;
    std::vector<bool> used(branches.size(), false);
    for (const auto& a : attractors) {
        const double amp = a.at("amplitude").get<double>();
        bool found = false;
        for (std::size_t b = 0; b < branches.size(); ++b) {
            if (!used[b] && std::abs(amp - branches[b]) <= 1e-2 * branches[b]) {
                used[b] = found = true;
                break;
            }
        }
        bad += !found;
    }
    for (const bool u : used) bad += !u;
    return bad;
}

secular::test::ShellRun run(const std::string& args) { return secular::test::run_shell(std::string(SECULAR_EXE) + " " + args + " 2>&1"); }

}  // namespace

TEST(Basins, TwoAttractorsEachAStableBranchOfResponse) {
    const auto& j = outcome().json;
    const auto& attractors = j.at("attractors");
    ASSERT_EQ(attractors.size(), 2u) << j.dump(2);
    const std::vector<double> branches = stable_branches_at(0.6);
    ASSERT_EQ(branches.size(), 2u);
    EXPECT_EQ(unmatched(attractors, branches), 0) << attractors.dump(2);
    // The check catches a wrong attractor: response's branches at sigma = 0.5 are other amplitudes.
    EXPECT_GT(unmatched(attractors, stable_branches_at(0.5)), 0);
    // And each is on N&M's frequency response (4.1.21), mu^2 a^2 + (sigma a - 3 alpha a^3/8)^2 = k^2/4
    // (mu = 0.1, alpha = 1, k = 0.3), to the continuation's accuracy; a wrong amplitude is not.
    const auto residual = [](double a) { return (0.01 * a * a + std::pow(0.6 * a - 3 * a * a * a / 8, 2) - 0.0225) / 0.0225; };
    for (const auto& a : attractors) EXPECT_LT(std::abs(residual(a.at("amplitude").get<double>())), 1e-5) << a.dump();
    EXPECT_GT(std::abs(residual(1.01 * attractors[1].at("amplitude").get<double>())), 1e-2);
    // The saddle between them (the middle branch) is listed, not an attractor.
    EXPECT_EQ(j.at("unstable_fixed_points").size(), 1u);
    for (const auto& a : attractors) {
        EXPECT_EQ(a.at("kind"), "fixed_point");
        EXPECT_TRUE(a.at("phase").is_number());
    }
}

TEST(Basins, EachAttractorHasABasinAndEveryStateIsNearItsAttractor) {
    const auto& j = outcome().json;
    const auto basin = j.at("basin").get<std::vector<std::vector<int>>>();
    const auto amplitude = j.at("amplitude").get<std::vector<std::vector<double>>>();
    const auto& attractors = j.at("attractors");
    std::vector<int> count(attractors.size(), 0);
    ASSERT_EQ(basin.size(), 4u);
    for (std::size_t k = 0; k < basin.size(); ++k) {
        ASSERT_EQ(basin[k].size(), 6u);
        for (std::size_t i = 0; i < basin[k].size(); ++i) {
            const int b = basin[k][i];
            ASSERT_GE(b, 0) << "no state of this map ends elsewhere";
            ++count[static_cast<std::size_t>(b)];
            // The full equations' steady amplitude within 4 % of the slow flow's at eps = 0.1
            // (measured: 0.6 % and 3.4 %).
            const double predicted = attractors[static_cast<std::size_t>(b)].at("amplitude").get<double>();
            EXPECT_NEAR(amplitude[k][i], predicted, 0.04 * predicted) << "point " << i << ", " << k;
        }
    }
    for (std::size_t a = 0; a < count.size(); ++a) {
        EXPECT_GT(count[a], 0) << "attractor " << a;
        EXPECT_EQ(attractors[a].at("points").get<int>(), count[a]);
    }
    // The state at rest ends on the small attractor (the response's up sweep starts there).
    EXPECT_EQ(basin[1][2] == basin[2][2] ? basin[1][2] : -2, 0) << "near the origin";
}

TEST(Basins, OneAttractorBeyondTheFolds) {
    BasinsRequest r = request("2");
    r.x = secular::parse_map_axis("u:-2:2:3", "--x");
    r.y = secular::parse_map_axis("diff(u,t):-2:2:2", "--y");
    const secular::MapOutcome o = secular::basins(study(), r);
    ASSERT_EQ(o.json.at("attractors").size(), 1u);
    EXPECT_EQ(unmatched(o.json.at("attractors"), stable_branches_at(2)), 0);
    for (const auto& row : o.json.at("basin"))
        for (const auto& b : row) EXPECT_EQ(b.get<int>(), 0);
}

TEST(Basins, SameOutputOnOneWorkerAndOnTwo) {
    BasinsRequest r = request();
    r.grid.threads = 1;
    nlohmann::ordered_json a = secular::basins(study(), r).json, b = outcome().json;
    a.erase("workers");
    b.erase("workers");
    EXPECT_EQ(a.dump(), b.dump());
}

TEST(Basins, WritesTheImageItsJsonAndCsv) {
    const fs::path dir = fs::temp_directory_path() / "secular_test_basins";
    fs::remove_all(dir);
    BasinsRequest r = request();
    r.figure.output = dir;
    r.figure.render = secular::figures::gnuplot_available();
    const secular::MapOutcome o = secular::basins(study(), r);
    std::ifstream csv(dir / "basins.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "u,du_dt,attractor,amplitude,phase\r");  // simulate's names, RFC 4180 line ends
    EXPECT_TRUE(fs::exists(dir / "basins.json"));
    if (r.figure.render) {
        EXPECT_TRUE(o.rendered) << o.render_message;
        for (const char* f : {"basins.png", "basins.svg", "basins.pdf"}) EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
        std::ifstream gp(dir / "basins.gp");
        const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
        EXPECT_NE(script.find("1: amplitude 0.257, phase -2.97 rad"), std::string::npos) << script;
        EXPECT_NE(script.find("set ylabel \"du/dt\""), std::string::npos) << script;
    }
}

TEST(Basins, BadAxesAreUsageErrors) {
    const auto message = [](BasinsRequest r) {
        try {
            (void)secular::basins(study(), r);
        } catch (const secular::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    BasinsRequest r = request();
    r.x = secular::parse_map_axis("v:0:1:3", "--x");
    EXPECT_EQ(message(r), "--x: 'v' is not a state component of forced_duffing_hysteresis (u, diff(u,t))");
    r = request();
    r.y = secular::parse_map_axis("u:0:1:3", "--y");
    EXPECT_EQ(message(r), "--y: 'u' is the axis of --x too: give two different components");
    const auto cli = run("basins " + spec_file + " --set sigma=0.6 --x sigma:0:1:3 --y u:0:1:3");
    EXPECT_EQ(cli.status, 2) << cli.out;
    EXPECT_NE(cli.out.find("'sigma' is not a state component"), std::string::npos) << cli.out;
}

// --match A:PHASE: how near a settled state must be to an attractor. The default (0.1 of the
// amplitude, 0.3 rad) finds every state of the bistable map an attractor; a match far tighter
// than the settling's own accuracy finds none, every state other; the JSON says the match; a
// bad one is a usage error.
TEST(Basins, TheMatchDecidesWhatReachesAnAttractor) {
    EXPECT_EQ(outcome().json.at("other_points").get<int>(), 0);
    EXPECT_EQ(outcome().json.at("tolerances").at("amplitude").get<double>(), 0.1);
    BasinsRequest r = request();
    r.match_amplitude = 1e-12;
    r.match_phase = 1e-12;
    const secular::MapOutcome tight = secular::basins(study(), r);
    EXPECT_EQ(tight.json.at("other_points").get<int>(), 24);
    EXPECT_EQ(tight.json.at("tolerances").at("phase").get<double>(), 1e-12);
    // The states themselves are the same: only their naming moved.
    EXPECT_EQ(tight.json.at("amplitude"), outcome().json.at("amplitude"));
    const auto cli = run("basins " + spec_file + " --set sigma=0.6 --x u:-2:2:3 --y \"diff(u,t):-2:2:3\" --match 0.1");
    EXPECT_EQ(cli.status, 2) << cli.out;
    EXPECT_NE(cli.out.find("--match: expected A:PHASE"), std::string::npos) << cli.out;
    const auto negative = run("basins " + spec_file + " --set sigma=0.6 --x u:-2:2:3 --y \"diff(u,t):-2:2:3\" --match 0.1:-1");
    EXPECT_EQ(negative.status, 2) << negative.out;
    EXPECT_NE(negative.out.find("--match: the match of an attractor must be two positive numbers"), std::string::npos) << negative.out;
}

// Van der Pol (Nayfeh 1981, sec. 6.1.4; tests/specs/textbook/van_der_pol.yaml): the slow flow's
// stable limit cycle, amplitude 2, attracts every state but the one at rest, which stays there
// and is no attractor's: other.
TEST(Basins, LimitCycleAttractsAllButTheStateAtRest) {
    const auto vdp = secular::Study::load(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/van_der_pol.yaml");
    BasinsRequest r;
    r.x = secular::parse_map_axis("u:-3:3:3", "--x");
    r.y = secular::parse_map_axis("diff(u,t):-3:3:3", "--y");
    const auto j = secular::basins(vdp, r).json;
    ASSERT_EQ(j.at("attractors").size(), 1u) << j.dump(2);
    EXPECT_EQ(j.at("attractors")[0].at("kind"), "limit_cycle");
    EXPECT_NEAR(j.at("attractors")[0].at("amplitude").get<double>(), 2.0, 1e-12);
    const auto basin = j.at("basin").get<std::vector<std::vector<int>>>();
    for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(basin[k][i], i == 1 && k == 1 ? -1 : 0) << i << ", " << k;
    EXPECT_EQ(j.at("other_points").get<int>(), 1);
}
