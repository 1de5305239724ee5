// `secular atlas` (study/atlas.h) on the forced Duffing oscillator (Nayfeh & Mook 1979, sec.
// 4.1.4; tests/specs/textbook/forced_duffing_hysteresis.yaml) over (sigma, eps): the error at
// each point is certify's own (the same number at the same eps), it falls with eps at the order
// certify fits, and the edge of validity is the level curve where the error reaches the
// tolerance. Each check is also shown to reject a corrupted map. Bad axes are usage errors.
#include "study/atlas.h"
#include "study/certification.h"

#include "shell.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using secular::AtlasRequest;

namespace {

const std::string spec_file = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing_hysteresis.yaml";

const secular::Study& study() {
    static const secular::Study s = secular::Study::load(spec_file);
    return s;
}

// sigma in {0.2, 1, 1.8} (1 is certify's), eps in {0.025, 0.05, 0.075, 0.1} (certify's three
// among them): 12 points, under a second.
AtlasRequest request() {
    AtlasRequest r;
    r.x = secular::parse_map_axis("sigma:0.2:1.8:3", "--x");
    r.y = secular::parse_map_axis("eps:0.025:0.1:4", "--y");
    r.tolerance = 0.04;
    r.grid.threads = 2;
    return r;
}

const secular::MapOutcome& outcome() {
    static const secular::MapOutcome o = secular::atlas(study(), request());
    return o;
}

// Edge points that are not where the error reaches the tolerance: each must lie on a grid
// segment between two neighbouring points whose log10 errors straddle log10(tolerance), at the
// linear interpolation of the two.
int edge_violations(const nlohmann::ordered_json& j) {
    const auto xs = j.at("x").at("values").get<std::vector<double>>();
    const auto ys = j.at("y").at("values").get<std::vector<double>>();
    const auto error = j.at("error").get<std::vector<std::vector<double>>>();
    const double level = std::log10(j.at("tolerance").get<double>());
    const auto at = [&](std::size_t i, std::size_t k) { return std::log10(error[k][i]) - level; };
    const double sx = xs.back() - xs.front(), sy = ys.back() - ys.front();
    int bad = 0;
    for (const auto& line : j.at("edge")) {
        for (const auto& p : line) {
            const double x = p.at(0).get<double>(), y = p.at(1).get<double>();
            bool found = false;
            for (std::size_t k = 0; k < ys.size() && !found; ++k) {
                for (std::size_t i = 0; i < xs.size() && !found; ++i) {
                    // Along x from (i, k), and along y.
                    if (i + 1 < xs.size() && std::abs(y - ys[k]) <= 1e-9 * sy && at(i, k) * at(i + 1, k) <= 0) {
                        const double t = at(i, k) / (at(i, k) - at(i + 1, k));
                        found = std::abs(x - (xs[i] + t * (xs[i + 1] - xs[i]))) <= 1e-6 * sx;
                    }
                    if (!found && k + 1 < ys.size() && std::abs(x - xs[i]) <= 1e-9 * sx && at(i, k) * at(i, k + 1) <= 0) {
                        const double t = at(i, k) / (at(i, k) - at(i, k + 1));
                        found = std::abs(y - (ys[k] + t * (ys[k + 1] - ys[k]))) <= 1e-6 * sy;
                    }
                }
            }
            bad += !found;
        }
    }
    return bad;
}

// Grid segments whose errors straddle the tolerance that no edge point crosses.
int uncrossed_segments(const nlohmann::ordered_json& j) {
    const auto xs = j.at("x").at("values").get<std::vector<double>>();
    const auto ys = j.at("y").at("values").get<std::vector<double>>();
    const auto error = j.at("error").get<std::vector<std::vector<double>>>();
    const double tol = j.at("tolerance").get<double>();
    int missing = 0;
    for (std::size_t k = 0; k < ys.size(); ++k) {
        for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
            if ((error[k][i] - tol) * (error[k][i + 1] - tol) >= 0) continue;
            bool crossed = false;
            for (const auto& line : j.at("edge"))
                for (const auto& p : line)
                    crossed = crossed || (std::abs(p.at(1).get<double>() - ys[k]) < 1e-12 && p.at(0).get<double>() >= xs[i] && p.at(0).get<double>() <= xs[i + 1]);
            missing += !crossed;
        }
    }
    return missing;
}

secular::test::ShellRun run(const std::string& args) { return secular::test::run_shell(std::string(SECULAR_EXE) + " " + args + " 2>&1"); }

}  // namespace

TEST(Atlas, EachPointIsCertifysErrorAtThatEps) {
    // certify's runs at sigma = 1 (its own parameters), eps = 0.1, 0.05, 0.025.
    const secular::CertifyOutcome c = secular::certify(study());
    const auto& j = outcome().json;
    const auto error = j.at("error").get<std::vector<std::vector<double>>>();
    const auto ys = j.at("y").at("values").get<std::vector<double>>();
    ASSERT_EQ(j.at("x").at("values").get<std::vector<double>>().at(1), 1.0);
    int matched = 0;
    for (const auto& run : c.result.runs) {
        for (std::size_t k = 0; k < ys.size(); ++k) {
            if (std::abs(ys[k] - run.eps) > 1e-12) continue;
            EXPECT_NEAR(error[k][1], run.phase_error, 1e-12 * run.phase_error) << "eps = " << run.eps;
            ++matched;
        }
    }
    EXPECT_EQ(matched, 3);
}

TEST(Atlas, ErrorFallsWithEpsAtTheOrderCertifyFinds) {
    const secular::CertifyOutcome c = secular::certify(study());
    const auto& j = outcome().json;
    const auto order = j.at("order").get<std::vector<double>>();
    ASSERT_EQ(order.size(), 3u);
    EXPECT_EQ(j.at("expected_order").get<double>(), c.result.expected_order);
    // sigma = 1: over four eps where certify takes three, the same order to 0.05 (0.971 both).
    EXPECT_NEAR(order[1], c.result.phase_fitted_order, 0.05);
    // Every column: certify's rule, the expected order less its tolerance 0.35.
    for (const double o : order) EXPECT_GE(o, c.result.expected_order - c.result.tolerance) << o;
    // And the errors fall with eps in every column.
    const auto error = j.at("error").get<std::vector<std::vector<double>>>();
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t k = 0; k + 1 < error.size(); ++k) EXPECT_LT(error[k][i], error[k + 1][i]);
    // The check catches a wrong order: the fit of the column recomputed from the errors must be
    // the one stored, and a column of errors that does not fall fits an order near 0.
    std::vector<double> eps = j.at("y").at("values").get<std::vector<double>>(), flat;
    for (std::size_t k = 0; k < error.size(); ++k) flat.push_back(error[3][1] * (1 + 0.01 * static_cast<double>(k)));
    EXPECT_LT(secular::numeric::fit_power(eps, flat), c.result.expected_order - c.result.tolerance);
}

TEST(Atlas, EdgeOfValidityLiesWhereTheErrorReachesTheTolerance) {
    const auto& j = outcome().json;
    ASSERT_FALSE(j.at("edge").empty()) << "the tolerance 0.04 lies inside the map's errors";
    EXPECT_EQ(edge_violations(j), 0);
    EXPECT_EQ(uncrossed_segments(j), 0);
    // The error passes the tolerance 0.04 between eps = 0.075 and 0.1 at sigma = 1 and between
    // 0.025 and 0.05 at sigma = 1.8; there, the edge.
    const auto error = j.at("error").get<std::vector<std::vector<double>>>();
    EXPECT_LT(error[2][1], 0.04);
    EXPECT_GT(error[3][1], 0.04);
    EXPECT_LT(error[0][2], 0.04);
    EXPECT_GT(error[1][2], 0.04);
    bool at_1 = false, at_18 = false;
    for (const auto& line : j.at("edge")) {
        for (const auto& p : line) {
            const double x = p.at(0).get<double>(), y = p.at(1).get<double>();
            at_1 = at_1 || (x == 1.0 && y > 0.075 && y < 0.1);
            at_18 = at_18 || (x == 1.8 && y > 0.025 && y < 0.05);
        }
    }
    EXPECT_TRUE(at_1 && at_18) << j.at("edge").dump();
    // The checks catch a wrong edge: moved by a fifth of a cell, or drawn at another tolerance.
    nlohmann::ordered_json moved = j;
    moved["edge"][0][0][1] = moved["edge"][0][0][1].get<double>() + 0.2 * 0.025;
    EXPECT_GT(edge_violations(moved), 0);
    nlohmann::ordered_json other = j;
    other["tolerance"] = 0.03;
    EXPECT_GT(edge_violations(other) + uncrossed_segments(other), 0);
}

TEST(Atlas, SameOutputOnOneWorkerAndOnTwo) {
    AtlasRequest r = request();
    r.grid.threads = 1;
    const secular::MapOutcome one = secular::atlas(study(), r);
    EXPECT_EQ(one.json.at("workers").at("kind"), "serial");
    EXPECT_EQ(one.json.at("workers").at("count"), 1);
    EXPECT_EQ(outcome().json.at("workers").at("kind"), "threads");
    nlohmann::ordered_json a = one.json, b = outcome().json;
    a.erase("workers");
    b.erase("workers");
    EXPECT_EQ(a.dump(), b.dump());
}

TEST(Atlas, WritesTheMapItsJsonAndCsv) {
    const fs::path dir = fs::temp_directory_path() / "secular_test_atlas";
    fs::remove_all(dir);
    AtlasRequest r = request();
    r.figure.output = dir;
    r.figure.render = secular::figures::gnuplot_available();
    const secular::MapOutcome o = secular::atlas(study(), r);
    std::ifstream csv(dir / "atlas.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "sigma,eps,error,modulus_error\r");  // RFC 4180 line ends
    int rows = 0;
    for (std::string line; std::getline(csv, line);) rows += !line.empty();
    EXPECT_EQ(rows, 12);
    EXPECT_TRUE(fs::exists(dir / "atlas.json"));
    EXPECT_TRUE(fs::exists(dir / "data" / "atlas_edge.csv"));
    if (r.figure.render) {
        EXPECT_TRUE(o.rendered) << o.render_message;
        for (const char* f : {"atlas.png", "atlas.svg", "atlas.pdf"}) EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
        // The axes in the spec's TeX names: sigma as σ, eps as ε.
        std::ifstream gp(dir / "atlas.gp");
        const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
        EXPECT_NE(script.find("set xlabel \"σ\""), std::string::npos) << script;
        EXPECT_NE(script.find("set ylabel \"ε\""), std::string::npos) << script;
    }
}

TEST(Atlas, BadAxesAreUsageErrors) {
    const auto message = [](const std::function<void()>& f) {
        try {
            f();
        } catch (const secular::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message([] { (void)secular::parse_map_axis("sigma:0:1", "--x"); }), "--x: expected NAME:LO:HI:N (e.g. sigma:-1:1:20), got 'sigma:0:1'");
    EXPECT_EQ(message([] { (void)secular::parse_map_axis("sigma:0:1:1", "--x"); }), "--x: N of 'sigma:0:1:1' is 1: an axis needs at least 2 values");
    EXPECT_EQ(message([] { (void)secular::parse_map_axis("sigma:1:0:3", "--y"); }), "--y: LO must be below HI, got 'sigma:1:0:3'");
    EXPECT_EQ(message([] { (void)secular::parse_map_axis("sigma:0:x:3", "--x"); }), "--x: HI of 'sigma:0:x:3' is not a finite number: 'x'");
    const auto with = [](const std::string& x, const std::string& y, std::vector<std::string> set = {}) {
        AtlasRequest r = request();
        r.x = secular::parse_map_axis(x, "--x");
        r.y = secular::parse_map_axis(y, "--y");
        r.set = std::move(set);
        return [r] { (void)secular::atlas(study(), r); };
    };
    EXPECT_EQ(message(with("nu:0:1:3", "eps:0.02:0.1:3")),
              "--x: 'nu' is neither a parameter of forced_duffing_hysteresis (mu, alpha, k, sigma) nor its small parameter eps");
    EXPECT_EQ(message(with("sigma:0:1:3", "eps:0.02:0.9:3")), "--y: eps must lie in (0, 0.5], got 0.02:0.9: the expansion is asymptotic in a small eps");
    EXPECT_EQ(message(with("sigma:0:1:3", "sigma:0:1:3")), "--y: 'sigma' is the axis of --x too: give two different axes");
    EXPECT_EQ(message(with("sigma:0:1:3", "eps:0.02:0.1:3", {"sigma=1"})), "--set: sigma is the axis of --x, which gives its values");
    EXPECT_EQ(message([] {
                  AtlasRequest r = request();
                  r.eps = 0.1;
                  (void)secular::atlas(study(), r);
              }),
              "--eps: eps is the axis of --y, which gives its values");
    EXPECT_NE(message(with("sigma:0:1:3", "eps:0.02:0.1:3", {"nope=1"})).find("--set nope=1: unknown parameter 'nope'"), std::string::npos);
    // A spec without a certify section has no horizon: refused naming the file.
    const auto bare = secular::Study::load(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/maps/no_certify.yaml");
    EXPECT_NE(message([&bare] { (void)secular::atlas(bare, request()); }).find("no `certify` section: the atlas integrates over its horizon"), std::string::npos);
    // The command line: exit 2 and the message.
    const auto r = run("atlas " + spec_file + " --x nu:0:1:3 --y eps:0.02:0.1:3");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("'nu' is neither a parameter"), std::string::npos) << r.out;
    const auto n1 = run("atlas " + spec_file + " --x sigma:0:1:1 --y eps:0.02:0.1:3");
    EXPECT_EQ(n1.status, 2) << n1.out;
    EXPECT_NE(n1.out.find("an axis needs at least 2 values"), std::string::npos) << n1.out;
}

// A point whose integration fails (a softening spring, alpha = -40, from u = 3: the solution
// escapes) stops the map with that point named by its place, exit 3, and no files.
TEST(Atlas, FailingPointIsNamedByItsPlace) {
    const fs::path dir = fs::temp_directory_path() / "secular_test_atlas_failing";
    fs::remove_all(dir);
    const auto r = run("atlas " + spec_file + " --x alpha:-40:1:3 --y eps:0.1:0.5:3 --initial u=3 -o " + dir.string());
    EXPECT_EQ(r.status, 3) << r.out;
    EXPECT_NE(r.out.find("numerical failure: grid point 0: at alpha = -40, eps = 0.1: dop853: integration failed"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "atlas.json"));
}
