// Floquet's monodromy by Taylor's method on the generated recurrences of the variational
// equations (GeneratedFlow::integrate_variational_taylor, numeric/floquet_system.h): against
// closed forms (the harmonic oscillator's Phi(t) is a rotation; Liouville's det Phi =
// exp(int tr J)), against rk4 at many steps on the damped Mathieu equation (Nayfeh & Mook 1979,
// sec. 5.4.2) and on the sliding dimer along a solution that moves (so that J's entries vary
// along it), a chart whose unstable cells and tongue edges are rk4's, and the refusals. And
// atlas and basins with --method (certify's): taylor's maps are dop853's to the integration's
// accuracy, auto's are dop853's bit for bit (as before the option).
#include "numeric/floquet_system.h"
#include "numeric/jit/compiled_system.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"
#include "study/atlas.h"
#include "tan_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace secular;
namespace fl = secular::floquet;
constexpr double pi = std::numbers::pi;

numeric::CompiledSystem compiled(const std::string& relative) {
    const Spec spec = load_spec(std::string(SECULAR_SOURCE_DIR) + "/" + relative);
    return numeric::CompiledSystem::load(spec, [&spec] { return codegen::build_model(spec, derive(spec)); });
}

fl::MonodromyMethod taylor(double tolerance = 1e-13) { return fl::MonodromyMethod{.method = "taylor", .steps = 0, .tolerance = tolerance}; }
fl::MonodromyMethod rk4(int steps) { return fl::MonodromyMethod{.method = "rk4", .steps = steps, .tolerance = 0}; }

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

// y and Phi = I at t = 0, as the variational entry takes them.
std::vector<double> extended(const std::vector<double>& y0) {
    const std::size_t n = y0.size();
    std::vector<double> z(n + n * n, 0.0);
    std::copy(y0.begin(), y0.end(), z.begin());
    for (std::size_t i = 0; i < n; ++i) z[n + i * n + i] = 1;
    return z;
}

// damped_linear, mu = 0: u'' = -u, Phi(t) = [[cos t, sin t], [-sin t, cos t]] for (u, u').
// With mu = 0.5: tr J = -2 eps mu, det Phi(t) = exp(-2 eps mu t) (Liouville).
TEST(FloquetTaylorClosedForm, HarmonicOscillatorIsARotationAndLiouvilleHolds) {
    const auto code = compiled("tests/specs/textbook/damped_linear.yaml");
    const auto& full = code.system().full();
    ASSERT_TRUE(full.has_variational_taylor()) << full.variational_refusal;
    EXPECT_EQ(code.system().slow().integrate_variational_taylor, nullptr);  // the full flow's only
    numeric::IntegratorOptions o;
    o.rtol = o.atol = 1e-14;
    for (const double t : {1.3, 2 * pi, 25.0}) {
        std::vector<double> z = extended({0.0, 0.0});
        const std::vector<double> p{0.1, 0.0};
        const auto stats = full.integrate_variational_taylor(p.data(), 0, t, z, o, {}, {});
        EXPECT_EQ(stats.method, "taylor");
        const std::vector<double> phi(z.begin() + 2, z.end());
        EXPECT_LT(max_abs_diff(phi, {std::cos(t), std::sin(t), -std::sin(t), std::cos(t)}), 1e-12) << "t = " << t;
        // A rotation by another angle is told apart (the check can fail).
        EXPECT_GT(max_abs_diff(phi, {std::cos(t + 1e-6), std::sin(t + 1e-6), -std::sin(t + 1e-6), std::cos(t + 1e-6)}), 1e-7);
    }
    const double eps = 0.1, mu = 0.5;
    const fl::Multipliers m = fl::multipliers(full, {eps, mu}, {0.3, -0.2}, 2 * pi, taylor());
    EXPECT_NEAR(m.determinant, std::exp(-2 * eps * mu * 2 * pi), 1e-13);
    // Both multipliers of the damped oscillator have |lambda| = exp(-eps mu P) (a complex pair).
    EXPECT_NEAR(m.max_abs, std::exp(-eps * mu * 2 * pi), 1e-12);
    EXPECT_GT(m.steps, 2);
}

// The damped Mathieu equation u'' + 2 eps mu u' + (1 + eps delta1 - eps F cos 2t) u = 0 over
// its period pi, inside the tongue and outside: the Taylor monodromy is rk4's at 4096 steps to
// 1e-10, and its determinant exp(-2 eps mu pi).
TEST(FloquetTaylorAgainstRk4, DampedMathieuMonodromy) {
    const auto code = compiled("tests/specs/textbook/damped_mathieu.yaml");
    const auto& full = code.system().full();
    ASSERT_TRUE(full.has_variational_taylor()) << full.variational_refusal;
    // p = (eps, mu, delta1, F)
    for (const std::vector<double>& p : std::vector<std::vector<double>>{{0.2, 0.1, 0.0, 1.0}, {0.2, 0.1, 0.9, 1.0}, {0.4, 0.05, -0.3, 1.5}}) {
        const fl::Multipliers a = fl::multipliers(full, p, {0, 0}, pi, taylor());
        const fl::Multipliers b = fl::multipliers(full, p, {0, 0}, pi, rk4(4096));
        EXPECT_LT(max_abs_diff(a.monodromy, b.monodromy), 1e-10) << "eps " << p[0] << ", delta1 " << p[2];
        EXPECT_NEAR(a.max_abs, b.max_abs, 1e-10);
        EXPECT_NEAR(a.determinant, std::exp(-2 * p[0] * p[1] * pi), 1e-13);
        // A coarse rk4 is not that close: the comparison would see a wrong monodromy.
        const fl::Multipliers coarse = fl::multipliers(full, p, {0, 0}, pi, rk4(16));
        EXPECT_GT(max_abs_diff(a.monodromy, coarse.monodromy), 1e-7);
    }
    // Inside the tongue (delta1 = 0, F = 1, mu = 0.1: delta1^2 < F^2/4 - 4 mu^2) unstable, outside not.
    EXPECT_GT(fl::multipliers(full, {0.2, 0.1, 0.0, 1.0}, {0, 0}, pi, taylor()).max_abs, 1);
    EXPECT_LT(fl::multipliers(full, {0.2, 0.1, 0.9, 1.0}, {0, 0}, pi, taylor()).max_abs, 1);
}

// The sliding dimer (x'' = -eps^2 sin x cos y, y'' = -(1/4 - eta eps^2) y + ... - eps^2 cos x
// sin y) about a sliding state x' = 1, y = 0.3: J's entries are sin/cos of the moving x(t)
// and y(t) and a polynomial in y, so their recurrences are exercised, not only constants.
TEST(FloquetTaylorAgainstRk4, DimerAlongAMovingSolution) {
    const auto code = compiled("derivations/dimer_sliding.yaml");
    const auto& full = code.system().full();
    ASSERT_TRUE(full.has_variational_taylor()) << full.variational_refusal;
    const std::vector<double> p{0.5, 0.3, 0.2, 1.0 / 3};  // eps, eta, kappa3, kappa4
    const std::vector<double> y0{0.1, 1.0, 0.3, -0.1};
    const double period = 4 * pi;
    const fl::Multipliers a = fl::multipliers(full, p, y0, period, taylor(1e-13));
    const fl::Multipliers b = fl::multipliers(full, p, y0, period, rk4(8192));
    EXPECT_LT(max_abs_diff(a.end, b.end), 1e-9);
    EXPECT_LT(max_abs_diff(a.monodromy, b.monodromy), 1e-9);
    EXPECT_NEAR(a.determinant, 1, 1e-11) << "no damping: det Phi = 1";
    // At another eta the monodromy is another: the tolerance above separates them.
    const fl::Multipliers other = fl::multipliers(full, {0.5, 0.31, 0.2, 1.0 / 3}, y0, period, taylor(1e-13));
    EXPECT_GT(max_abs_diff(a.monodromy, other.monodromy), 1e-6);
    // Fewer steps than rk4's by far: a Taylor step spans a good part of the slow period.
    EXPECT_LT(a.steps, 200);
}

// A chart of the damped Mathieu equation over (delta1, F) at eps = 0.1, mu = 0.1: the same
// unstable cells with taylor at 1e-10 as with rk4 at 256 steps, but for cells at the tongue's
// edge (|exponent| below 1e-6), and in each row the tongue's edges in the same cell.
TEST(FloquetTaylorChart, SameUnstableCellsAndEdgesAsRk4) {
    const auto code = compiled("tests/specs/textbook/damped_mathieu.yaml");
    const auto& full = code.system().full();
    fl::SystemChartOptions o;
    o.x_index = 2;  // delta1
    o.y_index = 3;  // F
    const int n = 41;
    for (int i = 0; i < n; ++i) {
        o.x.push_back(-1 + 2.0 * i / (n - 1));
        o.y.push_back(1.2 * i / (n - 1));
    }
    o.parameters = {0.1, 0.1, 0.0, 0.0};
    o.about = {0, 0};
    o.periods.assign(static_cast<std::size_t>(n * n), pi);
    o.threads = 2;
    o.monodromy = rk4(256);
    const fl::SystemChart a = fl::compute_system_chart(full, o);
    o.monodromy = taylor(1e-10);
    const fl::SystemChart b = fl::compute_system_chart(full, o);
    EXPECT_EQ(a.min_steps, 256);
    EXPECT_GT(b.max_steps, 0);
    EXPECT_LT(b.max_steps, 64);
    int unstable = 0, differ = 0;
    double worst = 0;
    for (std::size_t c = 0; c < a.exponent.size(); ++c) {
        const bool ua = a.max_abs[c] > 1 + 1e-8, ub = b.max_abs[c] > 1 + 1e-8;
        unstable += ua;
        worst = std::max(worst, std::abs(a.exponent[c] - b.exponent[c]));
        if (ua != ub) {
            ++differ;
            EXPECT_LT(std::abs(a.exponent[c]), 1e-6) << "cell " << c << " differs away from an edge";
        }
    }
    EXPECT_GT(unstable, 200);
    EXPECT_LE(differ, 4);
    EXPECT_LT(worst, 1e-7);
    // The tongue's edges row by row: the first and the last unstable cell, within one cell.
    for (int j = 0; j < n; ++j) {
        int first[2] = {-1, -1}, last[2] = {-1, -1};
        for (int k = 0; k < 2; ++k) {
            const auto& ch = k == 0 ? a : b;
            for (int i = 0; i < n; ++i) {
                if (ch.max_abs[static_cast<std::size_t>(j * n + i)] > 1 + 1e-8) {
                    if (first[k] < 0) first[k] = i;
                    last[k] = i;
                }
            }
        }
        EXPECT_LE(std::abs(first[0] - first[1]), 1) << "row " << j;
        EXPECT_LE(std::abs(last[0] - last[1]), 1) << "row " << j;
    }
}

// The refusals: a method that is neither, and taylor on a flow without the entry.
TEST(FloquetTaylorRefusal, UnknownMethodAndAFlowWithoutTheEntry) {
    const auto code = compiled("tests/specs/textbook/damped_mathieu.yaml");
    const auto& full = code.system().full();
    EXPECT_THROW(fl::multipliers(full, {0.1, 0.1, 0.0, 1.0}, {0, 0}, pi, fl::MonodromyMethod{.method = "dop853"}), std::invalid_argument);
    generated::GeneratedFlow without = full;
    without.integrate_variational_taylor = nullptr;
    without.variational_refusal = "tan (no Taylor recurrence here), in tan(u)";
    try {
        fl::check_monodromy(without, taylor());
        ADD_FAILURE() << "no refusal";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "taylor cannot integrate the variational equations of the full flow: tan (no Taylor recurrence here), in tan(u)");
    }
    // A copy whose right-hand side was replaced is not the flow the entry was generated for.
    generated::GeneratedFlow replaced = full;
    replaced.rhs = code.system().slow().rhs;
    EXPECT_THROW(fl::check_monodromy(replaced, taylor()), std::invalid_argument);
}

// The generator: a model with an operation without recurrence (tan) gets no variational entry
// and the reason; the slow flow none either (the full flow's only).
TEST(FloquetTaylorRefusal, TheGeneratorSaysWhy) {
    codegen::Model m = test::tan_model();
    const codegen::Files f = codegen::emit(m);
    EXPECT_NE(f.header.find(".integrate_variational_taylor = nullptr, .variational_refusal = \"tan (no Taylor recurrence here), in tan(u)\""),
              std::string::npos)
        << f.header;
    EXPECT_NE(f.source.find("// full: no variational Taylor entry: tan"), std::string::npos);
    EXPECT_EQ(f.source.find("_variational_jet"), std::string::npos);
    // With cos in place of tan the full flow has its entry, the slow flow still none.
    m.flows[0].rhs[1] = -GiNaC::cos(m.flows[0].state[0]) * m.parameters[0];
    const codegen::Files g = codegen::emit(m);
    EXPECT_NE(g.header.find(".integrate_variational_taylor = &erased::full_integrate_variational_taylor"), std::string::npos) << g.header;
    EXPECT_NE(g.header.find(".integrate_variational_taylor = nullptr, .variational_refusal = \"the variational equations' Taylor recurrences are "
                            "generated for the full flow only (floquet's)\""),
              std::string::npos);
}

// The forced Duffing oscillator of tests/test_atlas.cpp (Nayfeh & Mook 1979, sec. 4.1.4): 12
// points over (sigma, eps), each the asymptotics' error against the full equations.
const Study& hysteresis() {
    static const Study s = Study::load(std::string(SECULAR_SOURCE_DIR) + "/tests/specs/textbook/forced_duffing_hysteresis.yaml");
    return s;
}

std::vector<double> atlas_errors(const std::string& method, const nlohmann::ordered_json** json = nullptr) {
    AtlasRequest r;
    r.x = parse_map_axis("sigma:0.2:1.8:3", "--x");
    r.y = parse_map_axis("eps:0.025:0.1:4", "--y");
    r.tolerance = 0.04;
    r.grid.threads = 2;
    r.method = method;
    static std::deque<MapOutcome> kept;  // the JSON outlives the call (a deque: no reallocation)
    kept.push_back(atlas(hysteresis(), r));
    if (json) *json = &kept.back().json;
    std::vector<double> out;
    for (const auto& row : kept.back().json.at("error")) {
        for (const auto& e : row) out.push_back(e.get<double>());
    }
    return out;
}

TEST(MapsMethod, AtlasByTaylorIsDop853sToTheIntegrationsAccuracy) {
    const nlohmann::ordered_json* jt = nullptr;
    const std::vector<double> t = atlas_errors("taylor", &jt), d = atlas_errors("dop853"), a = atlas_errors("auto");
    ASSERT_EQ(t.size(), 12U);
    EXPECT_EQ(jt->at("method"), "taylor");
    double worst = 0, spread = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        worst = std::max(worst, std::abs(t[i] - d[i]) / d[i]);
        spread = std::max(spread, std::abs(d[i] - d[(i + 1) % d.size()]) / d[i]);
        EXPECT_EQ(a[i], d[i]) << "auto is dop853, bit for bit";
    }
    std::printf("  atlas: taylor against dop853, largest relative difference of the errors %.1e\n", worst);
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(spread, 1e-2);  // the points' errors differ by far more: the comparison sees a wrong map
}

TEST(MapsMethod, BasinsByTaylorAreDop853s) {
    std::vector<nlohmann::ordered_json> maps;
    for (const std::string method : {"taylor", "dop853", "auto"}) {
        BasinsRequest r;
        r.set = {"sigma=0.6"};
        r.x = parse_map_axis("u:-2:2:6", "--x");
        r.y = parse_map_axis("diff(u,t):-2:2:4", "--y");
        r.grid.threads = 2;
        r.method = method;
        maps.push_back(basins(hysteresis(), r).json);
    }
    EXPECT_EQ(maps[0].at("method"), "taylor");
    EXPECT_EQ(maps[0].at("basin"), maps[1].at("basin"));
    ASSERT_EQ(maps[0].at("attractors").size(), 2U);
    double worst = 0;
    const auto& at = maps[0].at("amplitude");
    const auto& ad = maps[1].at("amplitude");
    for (std::size_t j = 0; j < at.size(); ++j) {
        for (std::size_t i = 0; i < at[j].size(); ++i) worst = std::max(worst, std::abs(at[j][i].get<double>() - ad[j][i].get<double>()));
    }
    std::printf("  basins: taylor against dop853, largest difference of the settled amplitudes %.1e\n", worst);
    EXPECT_LT(worst, 1e-6);
    maps[2].erase("method");
    maps[1].erase("method");
    EXPECT_EQ(maps[2].dump(), maps[1].dump()) << "auto is dop853";
}

TEST(MapsMethod, UnknownMethodIsTheRequestsError) {
    AtlasRequest r;
    r.x = parse_map_axis("sigma:0.2:1.8:3", "--x");
    r.y = parse_map_axis("eps:0.025:0.1:4", "--y");
    r.method = "rk4";
    try {
        (void)atlas(hysteresis(), r);
        ADD_FAILURE() << "no refusal";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown integration method 'rk4' (one of: auto, dop853"), std::string::npos) << e.what();
    }
}

}  // namespace
