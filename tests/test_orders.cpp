// analyze's steady states through every order the spec carries (the reconstituted flow,
// symbolic/engine/reconstitution.h), against numbers from the full equations and no multiple-scales
// tool:
// - van der Pol to T3: the limit cycle's exponent through order 3 against the Floquet
//   exponent of the full equation's cycle (Liouville's formula along the numerical cycle);
// - the forced Duffing oscillator to T2: the peak of the second-order frequency response
//   against the peak of the full equations' response (periodic orbits by shooting), which it
//   approaches at eps^2 where the first order's approaches at eps; `secular response` continues
//   the second-order flow by default, the first with --order 1;
// - the Floquet chart's overlay: the Mathieu tongue of the first order and of the fifth, the
//   fifth's edges on the chart's (the full equation's) boundary where the first's are off.
#include "derivation_checks.h"
#include "van_der_pol_cycle.h"

#include "symbolic/analysis/analysis.h"
#include "symbolic/print/analysis_printers.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/multiple_scales.h"
#include "study/floquet_chart.h"
#include "study/response.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

namespace {

using GiNaC::ex;
using secular::test::vdp_cycle_exponent;
using secular::Analysis;

Analysis analyze_file(const std::string& relative) {
    const secular::Spec spec = secular::load_spec(secular::test::source_path(relative));
    return secular::analyze(spec, secular::derive(spec));
}

double value(const ex& e, const std::map<std::string, double>& values) {
    GiNaC::exmap m;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) m[*it] = values.at(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
    }
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
}

double fitted(const std::array<double, 2>& error, const std::array<double, 2>& eps) {
    return std::log(error[0] / error[1]) / std::log(eps[0] / eps[1]);
}

// ---------------------------------------------------------------------------------------

// The exponent analyze gives is on T1: eps times it is the exponent in t. The exact one is
// -eps - eps^3/16 + O(eps^5); the first order's (-eps) is off by eps^3, the third order's by eps^5.
TEST(AllOrders, VanDerPolCycleExponentThroughEpsCubed) {
    const Analysis a = analyze_file("tests/specs/textbook/van_der_pol_third_order.yaml");
    ASSERT_EQ(a.limit_cycles.size(), 1u);
    const secular::LimitCycle& c = a.limit_cycles.front();
    EXPECT_EQ(c.orders, 3);
    EXPECT_EQ(secular::to_string(c.exponent), "-1");
    EXPECT_EQ(secular::to_string(c.exponent_series), "-1-1/16*eps^2");
    const std::array<double, 2> eps{0.2, 0.1};
    std::array<double, 2> first{}, all{};
    for (std::size_t i = 0; i < 2; ++i) {
        const double exact = vdp_cycle_exponent(eps[i]);
        first[i] = std::abs(eps[i] * value(c.exponent, {}) - exact);
        all[i] = std::abs(eps[i] * value(c.exponent_series, {{"eps", eps[i]}}) - exact);
        std::printf("  eps = %.2f: exact exponent %.10f, error of order 1 %.3e, of order 3 %.3e\n", eps[i], exact, first[i], all[i]);
    }
    std::printf("  fitted: order 1 %.2f, order 3 %.2f\n", fitted(first, eps), fitted(all, eps));
    EXPECT_GT(fitted(first, eps), 2.6);
    EXPECT_LT(fitted(first, eps), 3.4);
    EXPECT_GT(fitted(all, eps), 4.5);
    EXPECT_LT(all[1], 0.01 * first[1]);
    // Labelled with its order in the text and the JSON.
    EXPECT_NE(secular::format_text(a, "vdp").find("through order 3: -1-1/16*eps^2"), std::string::npos);
    const auto j = secular::to_json(a);
    EXPECT_EQ(j["limit_cycles"][0]["exponent_series"], "-1-1/16*eps^2");
    EXPECT_EQ(j["limit_cycles"][0]["order"], 3);
}

// ---------------------------------------------------------------------------------------
// The forced Duffing oscillator u'' + u = eps (-2 mu u' - alpha u^3 + k cos(W t)), W = 1 + eps
// sigma, at mu = 0.5, alpha = 1, k = 1 (single-valued response, no folds).

struct Duffing {
    double eps, mu = 0.5, alpha = 1, k = 1;
};

// The periodic orbit at the forcing period (Newton on the period map, with the variational
// equations; from y), and the amplitude of its first harmonic, 2 |(1/P) int u e^{-i W t} dt|:
// the normal form's corrections carry no first harmonic, so this is a = 2|A| exactly.
double harmonic_amplitude(const Duffing& d, double sigma, std::array<double, 2>& y) {
    const double w = 1 + d.eps * sigma, period = 2 * std::numbers::pi / w;
    constexpr int steps = 2000;
    const double h = period / steps;
    using S = std::array<double, 6>;  // u, v, and the 2 x 2 variational matrix
    auto f = [&](double t, const S& s) {
        const double du = -1 + d.eps * (-3 * d.alpha * s[0] * s[0]), dv = -2 * d.eps * d.mu;
        return S{s[1], -s[0] + d.eps * (-2 * d.mu * s[1] - d.alpha * s[0] * s[0] * s[0] + d.k * std::cos(w * t)),
                 s[4], s[5], du * s[2] + dv * s[4], du * s[3] + dv * s[5]};
    };
    auto add = [](const S& a, double c, const S& b) {
        S r;
        for (std::size_t i = 0; i < 6; ++i) r[i] = a[i] + c * b[i];
        return r;
    };
    std::complex<double> c1;
    for (int iteration = 0; iteration < 30; ++iteration) {
        S s{y[0], y[1], 1, 0, 0, 1};
        c1 = 0;
        for (int n = 0; n < steps; ++n) {
            const double t = n * h;
            c1 += s[0] * std::exp(std::complex<double>(0, -w * t));  // trapezoid on a periodic function
            const S k1 = f(t, s), k2 = f(t + h / 2, add(s, h / 2, k1)), k3 = f(t + h / 2, add(s, h / 2, k2)), k4 = f(t + h, add(s, h, k3));
            for (std::size_t i = 0; i < 6; ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        }
        const double r0 = s[0] - y[0], r1 = s[1] - y[1];
        const double m00 = s[2] - 1, m01 = s[3], m10 = s[4], m11 = s[5] - 1, det = m00 * m11 - m01 * m10;
        y[0] -= (m11 * r0 - m01 * r1) / det;
        y[1] -= (-m10 * r0 + m00 * r1) / det;
        if (std::hypot(r0, r1) < 1e-13) break;
    }
    return 2 * std::abs(c1) / steps;
}

// The peak of the full equations' response: the largest first-harmonic amplitude over sigma,
// by golden section (each orbit from the last one found).
std::array<double, 2> full_peak(const Duffing& d) {
    std::array<double, 2> y{0, 0};
    // Onto the orbit near the first-order peak from rest (a few decay times), then polished.
    {
        const double w = 1 + d.eps * 0.375, h = 0.01;
        double t = 0;
        for (; t < 25 / (d.eps * d.mu); t += h) {
            auto f = [&](double tt, double u, double v) { return -u + d.eps * (-2 * d.mu * v - d.alpha * u * u * u + d.k * std::cos(w * tt)); };
            const double k1u = y[1], k1v = f(t, y[0], y[1]);
            const double k2u = y[1] + h / 2 * k1v, k2v = f(t + h / 2, y[0] + h / 2 * k1u, y[1] + h / 2 * k1v);
            const double k3u = y[1] + h / 2 * k2v, k3v = f(t + h / 2, y[0] + h / 2 * k2u, y[1] + h / 2 * k2v);
            const double k4u = y[1] + h * k3v, k4v = f(t + h, y[0] + h * k3u, y[1] + h * k3v);
            y[0] += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
            y[1] += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
        // Back to the phase of t = 0 of the forcing: integrate on to a whole number of periods.
        const double period = 2 * std::numbers::pi / w;
        const double end = std::ceil(t / period) * period;
        const double rest = end - t;
        const int n = static_cast<int>(std::ceil(rest / h));
        const double hh = rest / std::max(n, 1);
        for (int i = 0; i < n; ++i, t += hh) {
            auto f = [&](double tt, double u, double v) { return -u + d.eps * (-2 * d.mu * v - d.alpha * u * u * u + d.k * std::cos(w * tt)); };
            const double k1u = y[1], k1v = f(t, y[0], y[1]);
            const double k2u = y[1] + hh / 2 * k1v, k2v = f(t + hh / 2, y[0] + hh / 2 * k1u, y[1] + hh / 2 * k1v);
            const double k3u = y[1] + hh / 2 * k2v, k3v = f(t + hh / 2, y[0] + hh / 2 * k2u, y[1] + hh / 2 * k2v);
            const double k4u = y[1] + hh * k3v, k4v = f(t + hh, y[0] + hh * k3u, y[1] + hh * k3v);
            y[0] += hh / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
            y[1] += hh / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
    }
    const double g = (std::sqrt(5.0) - 1) / 2;
    double lo = 0.1, hi = 0.6;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = harmonic_amplitude(d, x1, y), f2 = harmonic_amplitude(d, x2, y);
    while (hi - lo > 1e-8) {
        if (f1 > f2) {
            hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = harmonic_amplitude(d, x1, y);
        } else {
            lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = harmonic_amplitude(d, x2, y);
        }
    }
    return {std::max(f1, f2), 0.5 * (lo + hi)};
}

// The peak of a relation F(a, sigma) = 0: F = dF/dsigma = 0, by Newton from the first order's.
std::array<double, 2> relation_peak(const secular::FrequencyResponse& r, const std::map<std::string, double>& values) {
    const ex a = r.amplitude_symbol;
    const ex s = *secular::symbol_named(r.relation, r.parameter);
    GiNaC::exmap m;
    for (auto it = r.relation.preorder_begin(); it != r.relation.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it) || it->is_equal(a) || it->is_equal(s)) continue;
        m[*it] = values.at(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
    }
    const ex F = r.relation.subs(m).expand(), Fs = F.diff(GiNaC::ex_to<GiNaC::symbol>(s));
    const ex J[2][2] = {{F.diff(GiNaC::ex_to<GiNaC::symbol>(a)), Fs}, {Fs.diff(GiNaC::ex_to<GiNaC::symbol>(a)), Fs.diff(GiNaC::ex_to<GiNaC::symbol>(s))}};
    auto at = [&](const ex& e, double av, double sv) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(GiNaC::lst{a == av, s == sv}))).to_double(); };
    double av = 1, sv = 0.375;
    for (int i = 0; i < 50; ++i) {
        const double f0 = at(F, av, sv), f1 = at(Fs, av, sv);
        const double j00 = at(J[0][0], av, sv), j01 = at(J[0][1], av, sv), j10 = at(J[1][0], av, sv), j11 = at(J[1][1], av, sv);
        const double det = j00 * j11 - j01 * j10;
        const double da = (j11 * f0 - j01 * f1) / det, ds = (-j10 * f0 + j00 * f1) / det;
        av -= da;
        sv -= ds;
        if (std::hypot(da, ds) < 1e-14) break;
    }
    return {av, sv};
}

// At eps = 0.1, 0.05, 0.025: the first order's peak (a = k/(2 mu) = 1 at sigma = 3/8) is off the
// full equations' by O(eps) in both a and sigma, the second order's by O(eps^2).
TEST(AllOrders, ForcedDuffingSecondOrderPeakApproachesTheFullEquations) {
    const Analysis a = analyze_file("tests/specs/textbook/forced_duffing_second_order.yaml");
    ASSERT_EQ(a.frequency_response.size(), 1u);
    ASSERT_EQ(a.reconstituted.orders, 2);
    ASSERT_EQ(a.reconstituted.frequency_response.size(), 1u);
    const secular::FrequencyResponse& first = a.frequency_response.front();
    const secular::FrequencyResponse& second = a.reconstituted.frequency_response.front();
    EXPECT_EQ(secular::to_string(first.peak_amplitude), "1/2*k*mu^(-1)");
    EXPECT_TRUE(second.relation.has(GiNaC::ex_to<GiNaC::symbol>(*secular::symbol_named(second.relation, "eps"))));
    const std::array<double, 3> eps{0.1, 0.05, 0.025};
    std::array<std::array<double, 3>, 2> error_a{}, error_s{};
    for (std::size_t i = 0; i < eps.size(); ++i) {
        const Duffing d{eps[i]};
        const auto full = full_peak(d);
        const std::map<std::string, double> values{{"eps", eps[i]}, {"mu", d.mu}, {"alpha", d.alpha}, {"k", d.k}};
        const std::array<double, 2> one{value(first.peak_amplitude, values), value(first.peak_parameter, values)};
        const auto two = relation_peak(second, values);
        error_a[0][i] = std::abs(one[0] - full[0]);
        error_s[0][i] = std::abs(one[1] - full[1]);
        error_a[1][i] = std::abs(two[0] - full[0]);
        error_s[1][i] = std::abs(two[1] - full[1]);
        std::printf("  eps = %.3f: full peak a = %.8f at sigma = %.8f; order 1 off by %.3e, %.3e; order 2 by %.3e, %.3e\n", eps[i], full[0], full[1],
                    error_a[0][i], error_s[0][i], error_a[1][i], error_s[1][i]);
    }
    for (int order = 0; order < 2; ++order) {
        const double ra = fitted({error_a[order][1], error_a[order][2]}, {eps[1], eps[2]});
        const double rs = fitted({error_s[order][1], error_s[order][2]}, {eps[1], eps[2]});
        std::printf("  order %d: fitted rate %.2f (amplitude), %.2f (sigma)\n", order + 1, ra, rs);
        EXPECT_GT(ra, order + 0.8) << "order " << order + 1;
        EXPECT_LT(ra, order + 1.3) << "order " << order + 1;
        EXPECT_GT(rs, order + 0.8) << "order " << order + 1;
        EXPECT_LT(rs, order + 1.3) << "order " << order + 1;
        EXPECT_LT(error_a[1][2], 0.2 * error_a[0][2]);
    }
    // analyze's own peak at the certify eps (0.1) is the relation's.
    const auto two = relation_peak(second, {{"eps", 0.1}, {"mu", 0.5}, {"alpha", 1}, {"k", 1}});
    EXPECT_NEAR(value(second.peak_amplitude, {}), two[0], 1e-9);
    EXPECT_NEAR(value(second.peak_parameter, {}), two[1], 1e-9);
    const auto j = secular::to_json(a);
    EXPECT_EQ(j["frequency_response"][0]["order"], 1);
    EXPECT_EQ(j["reconstituted"]["frequency_response"][0]["order"], 2);
    EXPECT_EQ(j["reconstituted"]["fixed_points"][0]["order"], 2);
    EXPECT_NE(secular::format_text(a, "fd").find("frequency response through order 2"), std::string::npos);
}

// `secular response` continues the reconstituted flow by default (its largest amplitude is the
// second-order peak), the first-order flow with order 1, and refuses an order the spec does not carry.
TEST(AllOrders, ResponseContinuesEveryOrderByDefault) {
    const auto study = secular::Study::load(secular::test::source_path("tests/specs/textbook/forced_duffing_second_order.yaml"));
    secular::ResponseRequest r;
    r.parameter = "sigma";
    r.lo = 0;
    r.hi = 0.8;
    r.eps = 0.1;
    auto peak = [](const secular::ResponseOutcome& o) {
        double best = 0;
        for (const auto& b : o.branches) {
            for (const auto& p : b.points) best = std::max(best, p.amplitude);
        }
        return best;
    };
    const secular::ResponseOutcome all = secular::frequency_response(study, r);
    EXPECT_EQ(all.order, 2);
    EXPECT_EQ(all.json["order"], 2);
    const auto& second = study.analysis().reconstituted.frequency_response.at(0);
    const auto two = relation_peak(second, {{"eps", 0.1}, {"mu", 0.5}, {"alpha", 1}, {"k", 1}});
    EXPECT_NEAR(peak(all), two[0], 2e-4);  // the continuation's points straddle the peak
    r.order = 1;
    const secular::ResponseOutcome one = secular::frequency_response(study, r);
    EXPECT_EQ(one.order, 1);
    EXPECT_NEAR(peak(one), 1.0, 2e-4);  // k / (2 mu)
    r.order = 3;
    EXPECT_THROW(secular::frequency_response(study, r), secular::InputError);
}

// The Floquet chart of the Mathieu equation at eps = 0.3 carries the tongue of each order; the
// fifth order's edge at F = 3 is within a cell of the chart's stability boundary, the first
// order's 15 cells off (A&S: lower edge -1.5797 against -1.5 at q = 0.45).
TEST(AllOrders, FloquetOverlayDrawsTheTongueOfEachOrder) {
    const auto study = secular::Study::load(secular::test::source_path("tests/specs/textbook/mathieu_first_tongue.yaml"));
    secular::FloquetRequest r;
    r.x = {"delta1", -1.7, -1.4};
    r.y = {"F", 2.9, 3};
    r.grid = 61;  // cells 0.005 wide in delta1
    r.steps = 128;
    r.eps = 0.3;
    r.render = false;
    r.output = std::filesystem::temp_directory_path() / "secular_test_orders_floquet";
    const secular::FloquetOutcome o = secular::floquet_chart(study, r);
    const auto& tongues = o.json["tongues"];
    ASSERT_EQ(tongues.size(), 2u);
    EXPECT_EQ(tongues[0]["order"], 1);
    EXPECT_EQ(tongues[1]["order"], 5);
    // The chart's unstable cells on the top row (F = 3): the leftmost one's delta1.
    const auto& x = o.json["x"]["values"];
    const auto& m = o.json["max_abs_multiplier"];
    const std::size_t n = x.size(), top = (o.json["y"]["values"].size() - 1) * n;
    double left = NAN;
    for (std::size_t i = 0; i < n; ++i) {
        if (m[top + i].get<double>() > 1 + 1e-6) {
            left = x[i].get<double>();
            break;
        }
    }
    const double first = tongues[0]["lower"].back().get<double>(), fifth = tongues[1]["lower"].back().get<double>();
    std::printf("  F = 3, eps = 0.3: chart's lower edge %.4f (cell 0.005), order 1 %.4f, order 5 %.4f\n", left, first, fifth);
    EXPECT_NEAR(fifth, -1.5797, 1e-3);
    EXPECT_LT(std::abs(left - fifth), 0.006);
    EXPECT_GT(std::abs(left - first), 0.07);
}

}  // namespace
