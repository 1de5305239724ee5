// Steady states of damped, forced and self-excited systems, against published results
// (Nayfeh & Mook 1979; Nayfeh 1981) and against the full equations:
// - the forced Duffing oscillator's frequency response, backbone, peak and folds;
// - its fixed points with their stability where the response is three-valued;
// - the limit cycles of van der Pol and Rayleigh, with the frequency 1 - eps^2/16 from T2,
//   against the period of the full equation's cycle;
// - the free Duffing oscillator's amplitude-dependent frequency to the order carried;
// - the damped Mathieu tongue against the Floquet multipliers of the full equation.
#include "derivation_checks.h"

#include "numeric/floquet.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/print/analysis_printers.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/multiple_scales.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

using GiNaC::ex;
using secular::Analysis;

secular::Spec spec_file(const std::string& relative) { return secular::load_spec(secular::test::source_path(relative)); }

Analysis analyze_spec(const secular::Spec& spec) { return secular::analyze(spec, secular::derive(spec)); }

Analysis analyze_file(const std::string& relative) { return analyze_spec(spec_file(relative)); }

// The spec's text with one certify parameter line replaced.
secular::Spec with_certify(const std::string& relative, const std::string& parameters) {
    std::ifstream in(secular::test::source_path(relative));
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const auto at = yaml.find("  parameters: {");
    const auto end = yaml.find('\n', at);
    yaml.replace(at, end - at, "  parameters: {" + parameters + "}");
    return secular::parse_spec(yaml, relative);
}

double value(const ex& e, const std::map<std::string, double>& values) {
    GiNaC::exmap m;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) m[*it] = values.at(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
    }
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
}

ex named(const ex& e, const std::string& name) {
    const auto s = secular::symbol_named(e, name);
    if (!s) throw std::runtime_error("no symbol " + name + " in " + secular::to_string(e));
    return *s;
}

// N&M 4.1.21 in a = 2|A|: the two branches sigma = 3 alpha a^2/8 -+ sqrt(k^2/(4 a^2) - mu^2).
double branch(double a, int sign, double mu, double alpha, double k) {
    return 3 * alpha * a * a / 8 + sign * std::sqrt(k * k / (4 * a * a) - mu * mu);
}

TEST(ForcedDuffing, FrequencyResponseIsNayfehAndMooks) {
    const Analysis a = analyze_file("tests/specs/textbook/forced_duffing_hysteresis.yaml");
    ASSERT_EQ(a.frequency_response.size(), 1u);
    const auto& r = a.frequency_response[0];
    EXPECT_EQ(r.parameter, "sigma");
    EXPECT_EQ(r.amplitude, "a");
    EXPECT_EQ(r.coordinate, "u");
    EXPECT_EQ(secular::to_string(r.amplitude_scale), "2");
    const ex A = r.amplitude_symbol;
    const ex mu = named(r.relation, "mu"), alpha = named(r.relation, "alpha"), k = named(r.relation, "k"), sigma = named(r.relation, "sigma");
    const ex expected = pow(mu * A, 2) + pow(sigma * A - 3 * alpha * pow(A, 3) / 8, 2) - pow(k, 2) / 4;
    // Proportional by a number: the same curve.
    const ex ratio = (r.relation / expected).normal();
    EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(ratio)) << secular::to_string(ratio);
    // The backbone and the peak.
    EXPECT_TRUE((r.backbone - 3 * alpha * pow(A, 2) / 8).expand().is_zero()) << secular::to_string(r.backbone);
    EXPECT_TRUE((r.peak_amplitude - k / (2 * mu)).normal().is_zero()) << secular::to_string(r.peak_amplitude);
    EXPECT_TRUE((r.peak_parameter - 3 * alpha * pow(k, 2) / (32 * pow(mu, 2))).normal().is_zero()) << secular::to_string(r.peak_parameter);
}

TEST(ForcedDuffing, FoldsAreWhereTheBranchesTurn) {
    // mu 0.1, alpha 1, k 0.3 (the spec's certify values). Both folds are on N&M's branch
    // sigma_+(a), which falls from +infinity at a = 0 to a minimum (the lower fold: sweeping
    // down, the small response jumps up there), then rises to a maximum just below the peak
    // a = k/(2 mu) (the upper fold: sweeping up, the large response jumps down). Each is found
    // here by a golden-section search on the closed form.
    const Analysis a = analyze_file("tests/specs/textbook/forced_duffing_hysteresis.yaml");
    ASSERT_EQ(a.frequency_response.size(), 1u);
    const auto& folds = a.frequency_response[0].folds;
    ASSERT_EQ(folds.size(), 2u);
    const double mu = 0.1, alpha = 1, k = 0.3;
    auto minimum = [&](double direction, double lo, double hi) {  // of direction * sigma_+
        const double g = (std::sqrt(5.0) - 1) / 2;
        for (int i = 0; i < 200; ++i) {
            const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
            if (direction * branch(x1, +1, mu, alpha, k) < direction * branch(x2, +1, mu, alpha, k)) {
                hi = x2;
            } else {
                lo = x1;
            }
        }
        return (lo + hi) / 2;
    };
    const double a_peak = k / (2 * mu);
    const double a_low = minimum(+1, 0.2, 1.2);
    const double a_up = minimum(-1, 1.2, a_peak - 1e-12);
    EXPECT_NEAR(folds[0].amplitude, a_low, 1e-6);
    EXPECT_NEAR(folds[0].parameter, branch(a_low, +1, mu, alpha, k), 1e-9);
    EXPECT_NEAR(folds[1].amplitude, a_up, 1e-6);
    EXPECT_NEAR(folds[1].parameter, branch(a_up, +1, mu, alpha, k), 1e-9);
    EXPECT_LT(folds[0].parameter, folds[1].parameter);
}

TEST(ForcedDuffing, InsideTheLoopTwoStableStatesAndASaddle) {
    // At sigma = 0.6, between the folds: three fixed points, found numerically from the relation.
    const Analysis a = analyze_spec(with_certify("tests/specs/textbook/forced_duffing_hysteresis.yaml", "mu: 0.1, alpha: 1, k: 0.3, sigma: 0.6"));
    ASSERT_EQ(a.fixed_points.size(), 3u);
    int stable = 0, saddles = 0;
    for (const auto& fp : a.fixed_points) {
        ASSERT_FALSE(fp.at.empty());
        const double am = GiNaC::ex_to<GiNaC::numeric>(fp.values.at("a")).to_double();
        // Each on N&M's response: sigma = 0.6 on one of its branches.
        const double s1 = branch(am, +1, 0.1, 1, 0.3), s2 = branch(am, -1, 0.1, 1, 0.3);
        EXPECT_LT(std::min(std::abs(s1 - 0.6), std::abs(s2 - 0.6)), 1e-9) << am;
        ASSERT_EQ(fp.eigenvalues.size(), 2u);
        if (fp.stable && *fp.stable) ++stable;
        if (fp.type == secular::FixedPointType::saddle) ++saddles;
    }
    EXPECT_EQ(stable, 2);
    EXPECT_EQ(saddles, 1);
    // The middle amplitude is the saddle.
    std::vector<std::pair<double, secular::FixedPointType>> by_amplitude;
    for (const auto& fp : a.fixed_points) by_amplitude.push_back({GiNaC::ex_to<GiNaC::numeric>(fp.values.at("a")).to_double(), fp.type});
    std::sort(by_amplitude.begin(), by_amplitude.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    EXPECT_EQ(by_amplitude[1].second, secular::FixedPointType::saddle);
}

TEST(ForcedDuffing, ASofteningSpringBendsTheOtherWay) {
    // alpha < 0 in the same spec: the backbone sigma = 3 alpha a^2/8 leans to negative detuning.
    const Analysis a = analyze_spec(with_certify("tests/specs/textbook/forced_duffing_hysteresis.yaml", "mu: 0.1, alpha: -1, k: 0.3, sigma: -1"));
    ASSERT_EQ(a.frequency_response.size(), 1u);
    const auto& folds = a.frequency_response[0].folds;
    ASSERT_EQ(folds.size(), 2u);
    // The mirror image of the hardening folds: sigma -> -sigma.
    EXPECT_NEAR(folds[0].parameter, -branch(folds[0].amplitude, +1, 0.1, 1, 0.3), 1e-9);
    EXPECT_NEAR(folds[1].parameter, -branch(folds[1].amplitude, +1, 0.1, 1, 0.3), 1e-9);
    EXPECT_GT(folds[0].amplitude, folds[1].amplitude);  // the upper fold is now on the left
    EXPECT_LT(folds[1].parameter, 0);
}

TEST(ForcedDuffing, HeavyDampingHasNoFolds) {
    const Analysis a = analyze_file("tests/specs/textbook/forced_duffing.yaml");  // mu 0.5, k 1
    ASSERT_EQ(a.frequency_response.size(), 1u);
    EXPECT_TRUE(a.frequency_response[0].folds.empty());
    ASSERT_EQ(a.fixed_points.size(), 1u);
    EXPECT_TRUE(a.fixed_points[0].stable.value_or(false));
}

// The period of the full equation's cycle, u'' + u = eps g(u, u'), from two up-crossings of
// u = 0 after the transient (RK4, the last step landed on u = 0 with u as the variable).
template <class G>
double cycle_frequency(double eps, G g) {
    struct S {
        double u, v, t;
    };
    auto f = [&](const S& s) { return S{s.v, -s.u + eps * g(s.u, s.v), 1}; };
    auto ax = [](const S& s, double h, const S& k) { return S{s.u + h * k.u, s.v + h * k.v, s.t + h * k.t}; };
    auto rk4 = [&](const S& s, double h, auto&& rhs) {
        const S k1 = rhs(s), k2 = rhs(ax(s, h / 2, k1)), k3 = rhs(ax(s, h / 2, k2)), k4 = rhs(ax(s, h, k3));
        return S{s.u + h / 6 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u), s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
                 s.t + h / 6 * (k1.t + 2 * k2.t + 2 * k3.t + k4.t)};
    };
    auto by_u = [&](const S& s) {
        const S k = f(s);
        return S{1, k.v / s.v, k.t / s.v};
    };
    const double h = 0.002;
    S s{2, 0, 0};
    while (s.t < 40 / eps) s = rk4(s, h, f);
    std::vector<double> up;
    while (up.size() < 6) {
        const S next = rk4(s, h, f);
        if (s.u < 0 && next.u >= 0 && s.v > 0) {
            s = rk4(s, -s.u, by_u);
            up.push_back(s.t);
            s = rk4(s, h, f);
            continue;
        }
        s = next;
    }
    return 2 * M_PI * 5 / (up.back() - up.front());
}

void expect_van_der_pol_cycle(const Analysis& a, const std::string& what) {
    ASSERT_EQ(a.limit_cycles.size(), 1u) << what;
    const auto& c = a.limit_cycles[0];
    EXPECT_EQ(secular::to_string(c.amplitude.at("u")), "2") << what;
    ASSERT_TRUE(c.stable.has_value()) << what;
    EXPECT_TRUE(*c.stable) << what;
    EXPECT_EQ(secular::to_string(c.exponent), "-1") << what;
    EXPECT_EQ(secular::to_string(c.frequency), "1-1/16*eps^2") << what;
    // The trivial state is an unstable node.
    ASSERT_FALSE(a.fixed_points.empty()) << what;
    EXPECT_EQ(a.fixed_points[0].type, secular::FixedPointType::unstable_node) << what;
}

TEST(SelfExcited, VanDerPolCycleAndItsFrequencyToSecondOrder) {
    expect_van_der_pol_cycle(analyze_file("tests/specs/textbook/van_der_pol_second_order.yaml"), "van der Pol, T2");
    // One slow scale: no frequency correction yet.
    const Analysis first = analyze_file("tests/specs/textbook/van_der_pol.yaml");
    ASSERT_EQ(first.limit_cycles.size(), 1u);
    EXPECT_EQ(secular::to_string(first.limit_cycles[0].frequency), "1");
    // T3 adds nothing at eps^3 (the exact series is 1 - eps^2/16 + 17 eps^4/3072).
    EXPECT_EQ(secular::to_string(analyze_file("tests/specs/textbook/van_der_pol_third_order.yaml").limit_cycles.at(0).frequency),
              "1-1/16*eps^2");
}

TEST(SelfExcited, RayleighHasVanDerPolsCycle) {
    expect_van_der_pol_cycle(analyze_file("tests/specs/textbook/rayleigh.yaml"), "Rayleigh");
}

TEST(SelfExcited, TheFrequencyIsTheFullEquationsToOrderEpsToTheFourth) {
    // The period of the computed cycle against 1 - eps^2/16: off by the eps^4 term only.
    for (const double eps : {0.2, 0.1}) {
        const double vdp = cycle_frequency(eps, [](double u, double v) { return (1 - u * u) * v; });
        const double rayleigh = cycle_frequency(eps, [](double, double v) { return v - v * v * v / 3; });
        const double predicted = 1 - eps * eps / 16;
        EXPECT_LT(std::abs(vdp - predicted), 2 * 17 * std::pow(eps, 4) / 3072) << eps;
        EXPECT_LT(std::abs(rayleigh - predicted), 2 * 17 * std::pow(eps, 4) / 3072) << eps;
        // The first-order answer (frequency 1) is off by eps^2/16: the check can tell.
        EXPECT_GT(std::abs(vdp - 1), eps * eps / 20) << eps;
    }
}

TEST(Conservative, DuffingFrequencyToTheOrderCarried) {
    // Nayfeh 1981 (4.1.27): omega = 1 + 3 eps a^2/8 - 15 eps^2 a^4/256 for u'' + u + eps u^3 = 0.
    const Analysis a = analyze_file("tests/specs/textbook/duffing_second_order.yaml");
    ASSERT_EQ(a.reconstituted.orders, 2);
    EXPECT_EQ(a.reconstituted.coordinate, "u");
    const ex A = a.reconstituted.amplitude_symbol;
    const ex eps = named(a.reconstituted.frequency, "eps");
    EXPECT_TRUE((a.reconstituted.frequency - (1 + 3 * eps * pow(A, 2) / 8 - 15 * pow(eps, 2) * pow(A, 4) / 256)).expand().is_zero())
        << secular::to_string(a.reconstituted.frequency);
    EXPECT_TRUE(a.limit_cycles.empty());  // a centre family, not a cycle
}

// The damped Mathieu equation u'' + 2 eps mu u' + (1 + eps delta1 - eps F cos 2t) u = 0: with
// u = exp(-eps mu t) w, w'' + (1 - eps^2 mu^2 + eps delta1 - eps F cos 2t) w = 0, so the
// multipliers of u are those of w times exp(-eps mu pi). The state is unstable where the
// largest exceeds 1.
double damped_growth(double eps, double mu, double F, double delta) {
    const int steps = 2000;
    secular::floquet::Column column = secular::floquet::unfilled_column(eps, steps, eps);
    column.period = M_PI;
    for (int k = 0; k <= 2 * steps; ++k) {
        column.q0[static_cast<std::size_t>(k)] = 1 - eps * eps * mu * mu - eps * F * std::cos(2 * (k * M_PI / (2 * steps)));
    }
    return std::log(secular::floquet::max_multiplier(secular::floquet::monodromy(column, delta).trace())) - eps * mu * M_PI;
}

double damped_edge(double eps, double mu, double F, double inside, double outside) {
    for (int i = 0; i < 60; ++i) {
        const double mid = (inside + outside) / 2;
        (damped_growth(eps, mu, F, mid) > 0 ? inside : outside) = mid;
    }
    return (inside + outside) / 2;
}

TEST(DampedMathieu, TheTongueIsTheFullEquationsToFirstOrder) {
    const Analysis a = analyze_file("tests/specs/textbook/damped_mathieu.yaml");
    ASSERT_EQ(a.tongues.size(), 1u);
    const auto& t = a.tongues[0];
    const double mu = 0.1, F = 1;
    const double lower = value(t.lower, {{"mu", mu}, {"F", F}}), upper = value(t.upper, {{"mu", mu}, {"F", F}});
    EXPECT_NEAR(upper, 0.5 * std::sqrt(F * F - 16 * mu * mu), 1e-12);
    double previous = 1;
    for (const double eps : {0.04, 0.02, 0.01}) {
        const double up = damped_edge(eps, mu, F, 0, 1);
        const double low = damped_edge(eps, mu, F, 0, -1);
        const double err = std::max(std::abs(up - upper), std::abs(low - lower));
        EXPECT_LT(err, 2 * eps) << eps;  // first order: off by O(eps)
        EXPECT_LT(err, 0.7 * previous) << eps;
        previous = err;
    }
    // Beyond mu = F/4 the first-order tongue is closed, and the full equation is stable at the tip.
    EXPECT_LT(damped_growth(0.02, 0.3, 1, 0), 0);
    EXPECT_GT(damped_growth(0.02, 0.2, 1, 0), 0);
}

TEST(AnalyzeJson, SteadyStateKeys) {
    const auto fd = secular::to_json(analyze_file("tests/specs/textbook/forced_duffing_hysteresis.yaml"));
    ASSERT_EQ(fd["frequency_response"].size(), 1u);
    for (const char* key : {"parameter", "amplitude", "relation"}) EXPECT_TRUE(fd["frequency_response"][0].contains(key)) << key;
    EXPECT_EQ(fd["frequency_response"][0]["folds"].size(), 2u);
    ASSERT_FALSE(fd["fixed_points"].empty());
    for (const auto& fp : fd["fixed_points"]) {
        for (const char* key : {"type", "stable", "eigenvalues"}) EXPECT_TRUE(fp.contains(key)) << key;
    }
    const auto vdp = secular::to_json(analyze_file("tests/specs/textbook/van_der_pol_second_order.yaml"));
    ASSERT_EQ(vdp["limit_cycles"].size(), 1u);
    EXPECT_EQ(vdp["limit_cycles"][0]["amplitude"]["u"], "2");
    EXPECT_EQ(vdp["limit_cycles"][0]["stable"], true);
    EXPECT_EQ(vdp["limit_cycles"][0]["frequency"], "1-1/16*eps^2");
    EXPECT_EQ(vdp["fixed_points"][0]["type"], "unstable node");
    EXPECT_EQ(vdp["fixed_points"][0]["stable"], false);
    const auto dm = secular::to_json(analyze_file("tests/specs/textbook/damped_mathieu.yaml"));
    EXPECT_TRUE(dm["fixed_points"][0]["stable"].is_null());  // depends on det's sign
}

}  // namespace
