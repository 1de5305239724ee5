// Continuation in two parameters and the steady states of multi-amplitude slow flows
// (issue 23, part 3).
//
// The forced damped Duffing oscillator (tests/specs/textbook/forced_duffing.yaml, Nayfeh & Mook
// 1979, sec. 4.1): at first order the amplitude a of u satisfies
//   f(rho) = rho (mu^2 + (sigma - beta rho)^2) = k^2/4,  rho = a^2, beta = 3 alpha/8.
// A fold (saddle-node) is where also df/drho = 0: mu^2 + sigma^2 - 4 beta rho sigma + 3 beta^2 rho^2 = 0,
// rho_pm = (2 sigma +- sqrt(sigma^2 - 3 mu^2))/(3 beta), k_pm^2 = 4 f(rho_pm): two fold curves in the
// (sigma, k) plane that meet at the cusp sigma_c = sqrt(3) mu, rho_c = 16 sqrt(3) mu/(9 alpha),
// k_c^2 = 256 sqrt(3) mu^3/(27 alpha) (N&M's (4.1.37)-(4.1.38), worked again here).
//
// The autoparametric absorber (tests/specs/textbook/absorber_saturation.yaml, after N&M 1979,
// sec. 6.5, and Nayfeh, "Nonlinear Interactions", 2000, ch. 4): in the frame A = D e^{i sigma T1/2},
// B = E e^{i sigma T1}, the semi-trivial state D = 0 has 2|E| = F/(4 sqrt(sigma^2 + mu2^2)); a coupled
// state needs |E| = sqrt(sigma^2 + 4 mu1^2)/a1 (D's equation is linear in D: det = 0), so 2|E| =
// 2 sqrt(sigma^2 + 4 mu1^2)/a1 whatever F (saturation); the pitchfork where the two meet, F_c = 8 sqrt((sigma^2 + mu2^2)(sigma^2 + 4 mu1^2))/a1;
// and with Gamma = 4 (sigma - 2 i mu1)(sigma - i mu2)/a1, |D|^2 = (Re Gamma +- sqrt(F^2/4 - Im Gamma^2))/a2,
// the coupled states exist from F = 2 |Im Gamma| (a fold), the minus one up to F_c.
#include "shell.h"
#include "numeric/continuation.h"
#include "study/response.h"
#include "study/study.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/algebra/ginac_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using secular::FoldCurve;
using secular::ResponseOutcome;
using secular::ResponseRequest;

const std::string duffing = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing.yaml";
const std::string absorber = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/absorber_saturation.yaml";
constexpr double mu = 0.1, alpha = 1;

double f_of(double rho, double sigma, double m) {
    const double beta = 3 * alpha / 8;
    return rho * (m * m + std::pow(sigma - beta * rho, 2));
}

// The largest distance of a continued fold curve from the closed form with damping m: at each
// point, |k - k_pm(sigma)| for the nearer of the two closed-form folds at that sigma (the fold
// condition's rho_pm, then k = 2 sqrt(f)). Away from the cusp (within 1e-3 in sigma the roots
// rho_pm are a square root's: ill-conditioned, and the cusp is checked by itself).
double distance_to_closed_form(const FoldCurve& c, double m) {
    const double beta = 3 * alpha / 8;
    double worst = 0;
    for (const auto& p : c.points) {
        const double disc = p.p * p.p - 3 * m * m;
        if (disc < 0) return INFINITY;  // a fold where the closed form has none
        if (p.p - std::sqrt(3.0) * m < 1e-3) continue;
        double best = INFINITY;
        for (const int side : {+1, -1}) {
            const double rho = (2 * p.p + side * std::sqrt(disc)) / (3 * beta);
            best = std::min(best, std::abs(2 * std::sqrt(f_of(rho, p.p, m)) - p.q));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

ResponseRequest duffing_request() {
    ResponseRequest r;
    r.parameter = "sigma";
    r.lo = -1;
    r.hi = 3;
    r.set = {{"mu", mu}, {"k", 0.5}, {"alpha", alpha}};
    r.eps = 0.1;
    r.curve = "k";
    r.curve_lo = 0;
    r.curve_hi = 1;
    return r;
}

const ResponseOutcome& fold_outcome() {
    static const ResponseOutcome o = secular::frequency_response(secular::Study::load(duffing), duffing_request());
    return o;
}

secular::test::ShellRun run(const std::string& args) { return secular::test::run_shell(std::string(SECULAR_EXE) + " " + args + " 2>&1"); }

// A GiNaC expression of the analysis evaluated at named values.
double value_of(const GiNaC::ex& e, const std::map<std::string, double>& values) {
    GiNaC::exmap m;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        const auto v = values.find(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
        if (v != values.end()) m[*it] = v->second;
    }
    const GiNaC::ex n = GiNaC::evalf(e.subs(m));
    return GiNaC::is_a<GiNaC::numeric>(n) ? GiNaC::ex_to<GiNaC::numeric>(n).real().to_double() : NAN;
}

double threshold_closed_form(const std::map<std::string, double>& v) {
    const double s = v.at("sigma"), m1 = v.at("mu1"), m2 = v.at("mu2"), a1 = v.at("a1");
    return 8 * std::sqrt((s * s + m2 * m2) * (s * s + 4 * m1 * m1)) / a1;
}
double saturation_closed_form(const std::map<std::string, double>& v) {
    return 2 * std::sqrt(v.at("sigma") * v.at("sigma") + 4 * v.at("mu1") * v.at("mu1")) / v.at("a1");
}

// The absorber spec with another certify value of F (a copy in the build's temporary folder).
std::string absorber_at(double forcing) {
    std::ifstream in(absorber);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto at = s.find("F: 1,");
    EXPECT_NE(at, std::string::npos);
    std::ostringstream f;
    f << "F: " << forcing << ",";
    s.replace(at, 5, f.str());
    const fs::path dir = fs::temp_directory_path() / "secular_continuation2";
    fs::create_directories(dir);
    const fs::path file = dir / ("absorber_F" + std::to_string(static_cast<int>(forcing * 1000)) + ".yaml");
    std::ofstream(file) << s;
    return file.string();
}

}  // namespace

// --- the fold curves of the forced Duffing oscillator ---------------------------------------

TEST(FoldCurves, DuffingFoldCurveIsTheClosedFormsAndEndsAtTheCusp) {
    const auto& o = fold_outcome();
    ASSERT_EQ(o.fold_curves.size(), 1u);
    const FoldCurve& c = o.fold_curves.front();
    ASSERT_GT(c.points.size(), 100u);
    // Every point against the closed form. Newton converges to 1e-11 (relative) on the curve;
    // 1e-7 in k leaves the conditioning near the cusp a factor 1e4.
    const double d = distance_to_closed_form(c, mu);
    EXPECT_LT(d, 1e-7);
    // The check catches a wrong curve: the closed form of another damping is far from it.
    EXPECT_GT(distance_to_closed_form(c, 1.05 * mu), 1e-3);
    // Both folds: points on each side of the cusp's amplitude.
    ASSERT_TRUE(c.cusp.has_value());
    const double sc = std::sqrt(3.0) * mu, kc = std::sqrt(256 * std::sqrt(3.0) * mu * mu * mu / (27 * alpha));
    const double ac = std::sqrt(16 * std::sqrt(3.0) * mu / (9 * alpha));
    // The cusp is refined by bisection on dk/ds along the curve (to 1e-14 in arclength).
    EXPECT_NEAR(c.cusp->p, sc, 1e-7);
    EXPECT_NEAR(c.cusp->q, kc, 1e-8);
    EXPECT_NEAR(c.cusp->amplitude, ac, 1e-6);
    EXPECT_EQ(c.cusp->kind, "cusp");
    int above = 0, below = 0;
    for (const auto& p : c.points) {
        EXPECT_TRUE(p.kind == "fold" || p.kind == "cusp") << p.kind;
        (p.amplitude > ac ? above : below) += 1;
        EXPECT_GE(p.q, kc - 1e-9);  // no fold below the cusp's forcing: no hysteresis there
    }
    EXPECT_GT(above, 20);
    EXPECT_GT(below, 5);  // the lower fold (the jump up), short in arclength: sigma in [0.17, 0.84]
    // Between the folds: three fixed points, two of them stable.
    ASSERT_TRUE(c.inside.has_value());
    EXPECT_EQ(c.inside->fixed_points, 3);
    EXPECT_EQ(c.inside->stable, 2);
}

TEST(FoldCurves, TheFoldCurveCrossesTheOneParameterFolds) {
    // At the response's k = 0.5 the two folds in sigma are on the fold curve.
    const auto& o = fold_outcome();
    ASSERT_EQ(o.folds.size(), 2u);
    const auto& c = o.fold_curves.front();
    for (const auto& f : o.folds) {
        double best = INFINITY;
        for (std::size_t i = 0; i + 1 < c.points.size(); ++i) {
            const auto& u = c.points[i];
            const auto& v = c.points[i + 1];
            if ((u.q - 0.5) * (v.q - 0.5) > 0 || u.q == v.q) continue;
            best = std::min(best, std::abs(u.p + (0.5 - u.q) / (v.q - u.q) * (v.p - u.p) - f.parameter));
        }
        EXPECT_LT(best, 1e-3) << "fold at sigma = " << f.parameter;  // linear interpolation between points 1e-2 apart
    }
}

TEST(FoldCurves, CommandLineJsonFigureAndBadRequests) {
    const fs::path dir = fs::temp_directory_path() / "secular_continuation2" / "fold_figure";
    fs::remove_all(dir);
    const auto ok = run("response " + duffing + " --set mu=0.1 --set k=0.5 --set alpha=1 --parameter sigma --range -1:3 --curve k:0:1 --format json --no-render -o " + dir.string());
    ASSERT_EQ(ok.status, 0) << ok.out;
    const auto j = nlohmann::json::parse(ok.out.substr(ok.out.find('{')));
    ASSERT_EQ(j.at("fold_curves").size(), 1u);
    EXPECT_EQ(j["curve"]["parameter"], "k");
    const auto& cusp = j["fold_curves"][0]["cusp"];
    EXPECT_NEAR(cusp["sigma"].template get<double>(), std::sqrt(3.0) * mu, 1e-7);
    EXPECT_EQ(cusp["kind"], "cusp");
    EXPECT_EQ(j["fold_curves"][0]["inside"]["fixed_points"], 3);
    // The data beside the figure, with a header any CSV reader takes.
    std::ifstream csv(dir / "response_forced_duffing_fold_curves.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "sigma,k,amplitude,kind,curve");
    std::ifstream gp(dir / "response_forced_duffing_fold_curves.gp");
    std::stringstream script;
    script << gp.rdbuf();
    EXPECT_NE(script.str().find("filledcurves"), std::string::npos);
    EXPECT_NE(script.str().find("hysteresis: 3 fixed points, 2 stable"), std::string::npos);
    // Bad requests: exit 2 naming the option.
    for (const auto& [args, words] : std::vector<std::pair<std::string, std::string>>{
             {"--curve k", "expected Q:LO:HI"},
             {"--curve sigma:0:1", "it is the parameter of the range"},
             {"--curve nope:0:1", "unknown parameter"},
             {"--curve k:1:0", "expected Q:LO:HI"}}) {
        const auto bad = run("response " + duffing + " --set mu=0.1 --set k=0.5 --set alpha=1 --parameter sigma --range -1:3 " + args);
        EXPECT_EQ(bad.status, 2) << args << ": " << bad.out;
        EXPECT_NE(bad.out.find(words), std::string::npos) << args << ": " << bad.out;
    }
}

// --- the amplitude against the forcing -----------------------------------------------------

TEST(AmplitudeResponse, ForcedDuffingInKHasTheClosedFormFolds) {
    ResponseRequest r;
    r.parameter = "k";
    r.lo = 0;
    r.hi = 4;
    r.set = {{"mu", mu}, {"sigma", 2.0}, {"alpha", alpha}};
    r.eps = 0.1;
    const ResponseOutcome o = secular::frequency_response(secular::Study::load(duffing), r);
    std::size_t points = 0;
    for (const auto& b : o.branches) {
        for (const auto& p : b.points) {
            EXPECT_NEAR(f_of(p.amplitude * p.amplitude, 2.0, mu), p.parameter * p.parameter / 4, 1e-8) << "k = " << p.parameter;
            ++points;
        }
    }
    EXPECT_GT(points, 100u);
    ASSERT_EQ(o.folds.size(), 2u);
    const double beta = 3 * alpha / 8, disc = std::sqrt(4 - 3 * mu * mu);
    const double k_low = 2 * std::sqrt(f_of((4 + disc) / (3 * beta), 2, mu)), k_high = 2 * std::sqrt(f_of((4 - disc) / (3 * beta), 2, mu));
    EXPECT_NEAR(o.folds[0].parameter, k_low, 1e-8);   // 0.46174: the upper branch ends
    EXPECT_NEAR(o.folds[1].parameter, k_high, 1e-8);  // 3.5654: the lower branch ends
    // Stable, unstable, stable: the hysteresis in the forcing.
    ASSERT_EQ(o.branches.size(), 3u);
    EXPECT_EQ(o.branches[1].stable, false);
}

// --- the duplicated folds ---------------------------------------------------------------------

TEST(FoldDedupe, EachCurveTracedOnceAndEachFoldListedOnce) {
    // Before: every branch and fold twice at mu = 0.05, k = 0.2 (a start root near the upper fold
    // not recognised as on the curve already traced).
    ResponseRequest r;
    r.parameter = "sigma";
    r.lo = -1;
    r.hi = 3;
    r.set = {{"mu", 0.05}, {"k", 0.2}, {"alpha", alpha}};
    r.eps = 0.1;
    const ResponseOutcome o = secular::frequency_response(secular::Study::load(duffing), r);
    EXPECT_EQ(o.branches.size(), 3u);
    ASSERT_EQ(o.folds.size(), 2u);
    const auto distinct = [](const std::vector<secular::ResponsePoint>& folds) {
        for (std::size_t i = 0; i < folds.size(); ++i)
            for (std::size_t j = i + 1; j < folds.size(); ++j)
                if (std::abs(folds[i].parameter - folds[j].parameter) <= secular::numeric::fold_merge_tolerance * (1 + std::abs(folds[i].parameter))) return false;
        return true;
    };
    EXPECT_TRUE(distinct(o.folds));
    auto twice = o.folds;
    twice.push_back(o.folds.front());
    EXPECT_FALSE(distinct(twice));  // the check sees a duplicate
    // The folds are N&M's at these values (the same closed form as above).
    const double beta = 3 * alpha / 8;
    for (const auto& f : o.folds) {
        const double rho = f.amplitude * f.amplitude;
        EXPECT_NEAR(0.05 * 0.05 + f.parameter * f.parameter - 4 * beta * rho * f.parameter + 3 * beta * beta * rho * rho, 0, 1e-8);
    }
}

// --- the backbone of the order continued ------------------------------------------------------

TEST(Backbone, OrderTwoResponseDrawsTheOrderTwoBackbone) {
    const std::string spec = std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing_second_order.yaml";
    const auto study = secular::Study::load(spec);
    GiNaC::exmap values;
    for (const auto& [name, v] : std::map<std::string, double>{{"mu", 0.5}, {"k", 1}, {"alpha", 1}}) values[study.spec().symbols.at(name)] = v;
    values[study.spec().small()] = 0.1;
    const auto two = secular::backbone_of(study.analysis(), values, "sigma", "u", 1.2, 2);
    const auto one = secular::backbone_of(study.analysis(), values, "sigma", "u", 1.2, 1);
    EXPECT_EQ(two.order, 2);
    EXPECT_EQ(one.order, 1);
    ASSERT_TRUE(two.peak && one.peak);
    // analyze's order-2 peak (Newton on the reconstituted relation): a = 0.965416 at sigma = 0.317986;
    // the first order's a = k/(2 mu) = 1 at sigma = 3/8.
    EXPECT_NEAR(two.peak->second, 0.965416, 1e-6);
    EXPECT_NEAR(two.peak->first, 0.317986, 1e-6);
    EXPECT_NEAR(one.peak->second, 1.0, 1e-12);
    EXPECT_NEAR(one.peak->first, 0.375, 1e-12);
    // The figure's key says which.
    for (const int order : {0, 1}) {
        ResponseRequest r;
        r.parameter = "sigma";
        r.lo = -1;
        r.hi = 2;
        r.eps = 0.1;
        r.order = order;
        r.render = false;
        r.output = fs::temp_directory_path() / "secular_continuation2" / ("backbone" + std::to_string(order));
        secular::frequency_response(study, r);
        std::ifstream gp(r.output / "response_forced_duffing_second_order.gp");
        std::stringstream script;
        script << gp.rdbuf();
        EXPECT_NE(script.str().find(order == 0 ? "\"backbone (order 2)\"" : "\"backbone\""), std::string::npos) << script.str();
    }
}

// --- the absorber: fixed points, pitchfork, saturation ----------------------------------------

TEST(Absorber, AnalyzeFindsTheSemiTrivialAndCoupledStatesOnce) {
    const auto study = secular::Study::load(absorber);
    const auto& a = study.analysis();
    EXPECT_TRUE(a.fixed_points_skipped.empty()) << a.fixed_points_skipped;
    // F = 1, past the threshold 0.506: the semi-trivial state (a saddle) and one coupled state
    // (a stable focus) with its mirror image D -> -D, listed once.
    ASSERT_EQ(a.fixed_points.size(), 2u);
    const auto& semi = a.fixed_points[0];
    const auto& coupled = a.fixed_points[1];
    EXPECT_EQ(semi.kind, "semi-trivial (D = 0, only E excited)");
    EXPECT_EQ(semi.type, secular::FixedPointType::saddle);
    EXPECT_EQ(semi.stable, false);
    EXPECT_NE(semi.note.find("the trivial state is not a fixed point"), std::string::npos) << semi.note;
    EXPECT_EQ(coupled.kind, "coupled");
    EXPECT_EQ(coupled.type, secular::FixedPointType::stable_focus);
    EXPECT_EQ(coupled.copies, 2);
    EXPECT_NE(coupled.note.find("D -> -D"), std::string::npos);
    const std::map<std::string, double> v{{"F", 1}, {"sigma", 0.2}, {"mu1", 0.1}, {"mu2", 0.1}, {"a1", 1}, {"a2", 1}};
    const auto amp = [](const secular::FixedPoint& fp, const std::string& c) { return value_of(fp.values.at("amplitude of " + c), {}); };
    EXPECT_NEAR(amp(semi, "y"), 1.0 / (4 * std::sqrt(0.2 * 0.2 + 0.1 * 0.1)), 1e-9);
    EXPECT_NEAR(amp(coupled, "y"), saturation_closed_form(v), 1e-9);
    const double re = 4 * (0.04 - 2 * 0.01) / 1, im = -4 * 0.2 * 0.3;
    EXPECT_NEAR(amp(coupled, "x"), 2 * std::sqrt(re + std::sqrt(0.25 - im * im)), 1e-9);
}

TEST(Absorber, BetweenTheFoldAndThePitchforkThreeStates) {
    // F = 0.49, in (2 |Im Gamma|, F_c) = (0.48, 0.506): the semi-trivial state is stable, and the
    // two coupled states (each with its mirror image) are a stable focus and a saddle.
    const auto study = secular::Study::load(absorber_at(0.49));
    const auto& a = study.analysis();
    ASSERT_EQ(a.fixed_points.size(), 3u);
    EXPECT_EQ(a.fixed_points[0].stable, true);
    int stable = 0, saddles = 0;
    for (std::size_t i = 1; i < 3; ++i) {
        EXPECT_EQ(a.fixed_points[i].kind, "coupled");
        EXPECT_EQ(a.fixed_points[i].copies, 2);
        stable += a.fixed_points[i].stable == true ? 1 : 0;
        saddles += a.fixed_points[i].type == secular::FixedPointType::saddle ? 1 : 0;
    }
    EXPECT_EQ(stable, 1);
    EXPECT_EQ(saddles, 1);
}

TEST(Absorber, PitchforkThresholdAndSaturationInClosedForm) {
    const auto study = secular::Study::load(absorber);
    const auto& a = study.analysis();
    ASSERT_EQ(a.pitchforks.size(), 1u);
    const auto& p = a.pitchforks.front();
    EXPECT_EQ(p.about, "D = 0");
    EXPECT_EQ(p.excited, "E");
    EXPECT_EQ(p.coordinate, "y");
    EXPECT_EQ(p.parameter, "F");
    ASSERT_FALSE(p.threshold.is_zero());
    ASSERT_FALSE(p.saturation.is_zero());
    ASSERT_TRUE(p.threshold_value && p.saturation_value);
    EXPECT_NEAR(*p.threshold_value, 0.5059644256, 1e-9);
    EXPECT_NEAR(*p.saturation_value, 0.5656854249, 1e-9);
    // The expressions against the closed forms at other values than the certify ones.
    for (const auto& v : std::vector<std::map<std::string, double>>{
             {{"sigma", 0.2}, {"mu1", 0.1}, {"mu2", 0.1}, {"a1", 1}, {"a2", 1}},
             {{"sigma", -0.7}, {"mu1", 0.03}, {"mu2", 0.4}, {"a1", 2.5}, {"a2", 0.3}},
             {{"sigma", 1.3}, {"mu1", 0.25}, {"mu2", 0.05}, {"a1", 0.6}, {"a2", 4}}}) {
        EXPECT_NEAR(value_of(p.threshold, v), threshold_closed_form(v), 1e-9 * threshold_closed_form(v));
        EXPECT_NEAR(value_of(p.saturation, v), saturation_closed_form(v), 1e-9 * saturation_closed_form(v));
        // The semi-trivial amplitude equals the saturation exactly at the threshold.
        auto at = v;
        at["F"] = threshold_closed_form(v);
        EXPECT_NEAR(value_of(p.semi_trivial, at), saturation_closed_form(v), 1e-9);
    }
    // The comparison catches a wrong closed form: mu1 and mu2 swapped.
    const std::map<std::string, double> v{{"sigma", -0.7}, {"mu1", 0.03}, {"mu2", 0.4}, {"a1", 2.5}, {"a2", 0.3}};
    auto swapped = v;
    std::swap(swapped["mu1"], swapped["mu2"]);
    EXPECT_GT(std::abs(value_of(p.threshold, v) - threshold_closed_form(swapped)), 1e-2);
}

TEST(Absorber, ResponseInTheForcingSaturatesAtTheClosedForm) {
    ResponseRequest r;
    r.parameter = "F";
    r.lo = 0;
    r.hi = 2;
    r.coordinate = "y";
    const ResponseOutcome o = secular::frequency_response(secular::Study::load(absorber), r);
    const std::map<std::string, double> v{{"sigma", 0.2}, {"mu1", 0.1}, {"mu2", 0.1}, {"a1", 1}};
    // Past the threshold, the stable states have y at the saturation amplitude, whatever F.
    int saturated = 0;
    for (const auto& b : o.branches) {
        if (b.stable != true) continue;
        for (const auto& p : b.points) {
            if (p.parameter > threshold_closed_form(v) + 1e-6) {
                EXPECT_NEAR(p.amplitude, saturation_closed_form(v), 1e-8) << "F = " << p.parameter;
                ++saturated;
            }
        }
    }
    EXPECT_GT(saturated, 40);
    // The pitchfork, named, at F_c; one fold (the coupled states' birth at 2 |Im Gamma| = 0.48),
    // its mirror image listed once.
    ASSERT_EQ(o.bifurcations.size(), 1u);
    EXPECT_NEAR(o.bifurcations[0].parameter, threshold_closed_form(v), 1e-8);
    EXPECT_EQ(o.bifurcations[0].kind.rfind("pitchfork", 0), 0u) << o.bifurcations[0].kind;
    ASSERT_EQ(o.folds.size(), 1u);
    EXPECT_NEAR(o.folds[0].parameter, 0.48, 1e-8);
    EXPECT_NE(o.json.dump().find("symmetric copies listed once"), std::string::npos);
}

TEST(Absorber, AnalyzeTextNamesThePitchforkAndTheSaturation) {
    const auto r = run("analyze " + absorber);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out.find("none computed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("pitchfork at F = "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("= 0.5059644"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("saturation: on every coupled state the amplitude of y is"), std::string::npos) << r.out;
    const auto j = run("analyze " + absorber + " --format json");
    ASSERT_EQ(j.status, 0);
    const auto parsed = nlohmann::json::parse(j.out);
    EXPECT_EQ(parsed["fixed_points"].size(), 2u);
    EXPECT_EQ(parsed["fixed_points"][1]["copies"], 2);
    EXPECT_NEAR(parsed["pitchforks"][0]["saturation_value"].template get<double>(), 0.5656854249, 1e-9);
}
