// `secular response --full --over Q:LO:HI:N` (study/response.h): the full equations' sweeps up and
// down in sigma at several forcing amplitudes k, on the forced Duffing oscillator (Nayfeh & Mook
// 1979, sec. 4.1.4; tests/specs/textbook/forced_duffing_hysteresis.yaml, mu = 0.1, alpha = 1),
// each value of k one point of the grid runner. What the map must show:
//  - the two sweeps differ (hysteresis) only between the slow flow's two folds, the fold curves
//    of the two-parameter fold condition (within a grid step: the jump is seen at the grid value
//    past the fold), and nowhere below the cusp k_c = (256 sqrt(3) mu^3 / (27 alpha))^(1/2);
//  - there is hysteresis well inside the cusp (the check cannot pass on an empty map);
//  - a row is exactly the plain `--full` run at its value of k (the same sweeps, number for number);
//  - bad requests are usage errors naming the option.
// Each check of the map is also shown to reject a corrupted map.
#include "study/response.h"

#include "shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const std::string spec_file = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing_hysteresis.yaml";
constexpr double mu = 0.1, alpha = 1;  // the spec's certify.parameters

const secular::Study& study() {
    static const secular::Study s = secular::Study::load(spec_file);
    return s;
}

secular::ResponseRequest map_request(int points, double k_lo, double k_hi, int rows) {
    secular::ResponseRequest r;
    r.parameter = "sigma";
    r.lo = -1;
    r.hi = 3;
    r.eps = 0.05;
    r.full = true;
    r.points = points;
    r.over = "k";
    r.over_lo = k_lo;
    r.over_hi = k_hi;
    r.over_n = rows;
    r.grid.threads = 2;
    return r;
}

// sigma in [-1, 3] at 21 values, k from 0.05 (below the cusp, 0.128) to 0.65 at 6 values.
const secular::ResponseOutcome& map() {
    static const secular::ResponseOutcome o = secular::frequency_response(study(), map_request(21, 0.05, 0.65, 6));
    return o;
}

// The sigma where the fold curves cross k (linear between their points), sorted.
std::vector<double> crossings(const nlohmann::ordered_json& curves, double k) {
    std::vector<double> out;
    for (const auto& c : curves) {
        const auto& pts = c.at("points");
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            const double k0 = pts[i].at("k"), k1 = pts[i + 1].at("k"), s0 = pts[i].at("sigma"), s1 = pts[i + 1].at("sigma");
            if ((k0 - k) * (k1 - k) <= 0 && k0 != k1) out.push_back(s0 + (k - k0) / (k1 - k0) * (s1 - s0));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Cells with hysteresis outside the folds at their k (more than a grid step beyond the two
// crossings of the fold curves), or at a k with fewer than two crossings.
int outside_folds(const nlohmann::ordered_json& j) {
    const auto sigmas = j.at("values").get<std::vector<double>>();
    const auto ks = j.at("over").at("values").get<std::vector<double>>();
    const double step = sigmas[1] - sigmas[0];
    int bad = 0;
    for (std::size_t row = 0; row < ks.size(); ++row) {
        const std::vector<double> c = crossings(j.at("fold_curves"), ks[row]);
        for (std::size_t i = 0; i < sigmas.size(); ++i) {
            if (!j.at("hysteresis")[row][i].get<bool>()) continue;
            // Past the top of the range the upper fold is not crossed: bounded by the range then.
            const double lo = c.empty() ? INFINITY : c.front(), hi = c.size() >= 2 ? c[1] : sigmas.back();
            bad += !(sigmas[i] >= lo - step && sigmas[i] <= hi + step);
        }
    }
    return bad;
}

}  // namespace

TEST(ResponseMap, HysteresisOnlyBetweenTheSlowFlowsFolds) {
    const auto& j = map().json;
    ASSERT_EQ(j.at("over").at("name"), "k");
    ASSERT_EQ(j.at("hysteresis").size(), 6u);
    ASSERT_EQ(j.at("hysteresis")[0].size(), 21u);
    EXPECT_EQ(outside_folds(j), 0) << j.at("hysteresis").dump();
    // A corrupted map: hysteresis put at sigma = -1 (far left of every fold) in the top row.
    auto bad = j;
    bad["hysteresis"][5][0] = true;
    EXPECT_EQ(outside_folds(bad), 1);
    // Corrupted folds: the slow flow's region moved 3 grid steps right is caught.
    auto moved = j;
    for (auto& c : moved["fold_curves"])
        for (auto& p : c["points"]) p["sigma"] = p["sigma"].get<double>() + 0.6;
    EXPECT_GT(outside_folds(moved), 0);
}

TEST(ResponseMap, NoHysteresisBelowTheCuspAndSomeWellInside) {
    const auto& o = map();
    const double k_c = std::sqrt(256 * std::sqrt(3.0) * mu * mu * mu / (27 * alpha));
    // The cusp of the fold curves is N&M's, so that "inside the folds" is the known region.
    ASSERT_EQ(o.fold_curves.size(), 1u);
    ASSERT_TRUE(o.fold_curves[0].cusp);
    EXPECT_NEAR(o.fold_curves[0].cusp->p, std::sqrt(3.0) * mu, 1e-7);
    EXPECT_NEAR(o.fold_curves[0].cusp->q, k_c, 1e-8);
    ASSERT_EQ(o.rows.size(), 6u);
    int below = 0, inside = 0;
    for (const auto& row : o.rows) {
        const auto count = std::count(row.hysteresis.begin(), row.hysteresis.end(), true);
        if (row.value < k_c) {
            EXPECT_EQ(count, 0) << "k = " << row.value;
            EXPECT_TRUE(row.folds.empty()) << "k = " << row.value;
            ++below;
        }
        // Well inside: at k = 0.29 and above the folds are at least 0.4 apart (two grid steps).
        if (row.value > 0.25) {
            EXPECT_GE(count, 2) << "k = " << row.value;
            ++inside;
        }
        // The sweeps agree wherever one state is stable alone: at the ends of the range.
        EXPECT_FALSE(row.hysteresis.front());
        // Every settled point of a sweep is measured; both sweeps have every grid value.
        EXPECT_EQ(row.up.size(), 21u);
        EXPECT_EQ(row.down.size(), 21u);
    }
    EXPECT_EQ(below, 1);
    EXPECT_EQ(inside, 4);
    EXPECT_GT(o.json.at("hysteresis_cells").get<int>(), 8);
    EXPECT_EQ(o.json.at("workers").at("kind"), "threads");
}

// One value of k is the plain run at that k, point for point (the same numbers, bit for bit).
TEST(ResponseMap, ARowIsThePlainFullRunAtItsValue) {
    const secular::ResponseOutcome m = secular::frequency_response(study(), map_request(12, 0.3, 0.5, 2));
    secular::ResponseRequest plain = map_request(12, 0, 1, 2);
    plain.over.clear();
    plain.set["k"] = 0.5;
    const secular::ResponseOutcome p = secular::frequency_response(study(), plain);
    ASSERT_EQ(m.rows.size(), 2u);
    const auto& row = m.json.at("sweeps")[1];
    ASSERT_EQ(row.at("k").get<double>(), 0.5);
    EXPECT_EQ(row.at("up"), p.json.at("full").at("up"));
    EXPECT_EQ(row.at("down"), p.json.at("full").at("down"));
    EXPECT_EQ(row.at("jumps"), p.json.at("jumps"));
    ASSERT_EQ(m.rows[1].folds.size(), p.folds.size());
    for (std::size_t i = 0; i < p.folds.size(); ++i) EXPECT_EQ(m.rows[1].folds[i], p.folds[i].parameter);
    // The other row is another k: its sweeps differ (the comparison can fail).
    EXPECT_NE(m.json.at("sweeps")[0].at("up"), p.json.at("full").at("up"));
    // The map's columns are the sweeps' amplitudes, the down sweep's turned to increasing sigma.
    for (std::size_t i = 0; i < 12; ++i) {
        EXPECT_EQ(m.json.at("up")[1][i].get<double>(), p.up[i].amplitude);
        EXPECT_EQ(m.json.at("down")[1][i].get<double>(), p.down[11 - i].amplitude);
    }
}

TEST(ResponseMap, FilesAndFigure) {
    const fs::path dir = fs::temp_directory_path() / "secular_test_response_map";
    fs::remove_all(dir);
    const auto r = secular::test::run_cli(SECULAR_EXE,
                                          "response " + spec_file + " --parameter sigma --range -1:3 --eps 0.05 --full --points 6 --over k:0.1:0.5:3 --threads 2 -o " +
                                              dir.string(),
                                          SECULAR_SOURCE_DIR, dir.string() + ".err", 120);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("hysteresis of the full equations in (sigma, k)"), std::string::npos) << r.out;
    const std::string stem = "response_forced_duffing_hysteresis_over_k";
    for (const std::string f : {".json", ".csv", ".gp", ".png", ".svg"}) EXPECT_TRUE(fs::exists(dir / (stem + f))) << f;
    EXPECT_TRUE(fs::exists(dir / "data" / (stem + "_cells.dat")));
    EXPECT_TRUE(fs::exists(dir / "data" / (stem + "_fold_curves.dat")));
    EXPECT_TRUE(fs::exists(dir / "data" / (stem + "_cusps.dat")));
    std::ifstream csv(dir / (stem + ".csv"));
    std::string header;
    std::getline(csv, header);
    if (!header.empty() && header.back() == '\r') header.pop_back();  // RFC 4180's line ends
    EXPECT_EQ(header, "sigma,k,up,down,hysteresis,up_settled,down_settled");
    std::ifstream in(dir / (stem + ".json"));
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("over").at("values").size(), 3u);
    EXPECT_EQ(j.at("values").size(), 6u);
    EXPECT_EQ(j.at("up").size(), 3u);
    EXPECT_EQ(j.at("workers").at("count"), 2);
    EXPECT_EQ(j.at("files").back(), stem + ".json");
    // The labels are quoted user text (σ from the built-in TeX names).
    std::ifstream gp(dir / (stem + ".gp"));
    std::stringstream script;
    script << gp.rdbuf();
    EXPECT_NE(script.str().find("set xlabel \"σ\""), std::string::npos) << script.str();
    fs::remove_all(dir);
}

TEST(ResponseMap, BadRequestsAreUsageErrors) {
    const std::string base = "response " + spec_file + " --parameter sigma --range -1:3 --points 4 ";
    const struct {
        std::string args, message;
    } cases[] = {
        {"--over k:0:1:3", "--over maps the sweeps of the full equations: give --full"},
        {"--full --over k:0:1:3 --set k=0.3", "--set k: it is the parameter of --over, which gives its values"},
        {"--full --over sigma:0:1:3", "--over sigma: it is the parameter of the range; give another"},
        {"--full --over nope:0:1:3", "--over nope: unknown parameter"},
        {"--full --over k:0:1:1", "an axis needs at least 2 values"},
        {"--full --over k:1:0:3", "LO must be below HI"},
        {"--full --over k:0:1:3 --curve k:0:1", "leave out --curve"},
        {"--full --threads 2", "--threads sets the workers of --over's map: give --over"},
    };
    for (const auto& c : cases) {
        const fs::path err = fs::temp_directory_path() / "secular_test_response_map_bad.err";
        const auto r = secular::test::run_cli(SECULAR_EXE, base + c.args, SECULAR_SOURCE_DIR, err, 60);
        std::ifstream e(err);
        std::stringstream text;
        text << e.rdbuf();
        EXPECT_EQ(r.status, 2) << c.args << "\n" << text.str();
        EXPECT_NE(text.str().find(c.message), std::string::npos) << c.args << "\n" << text.str();
    }
}
