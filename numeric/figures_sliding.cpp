// The figures of Sec. III.B (the sliding dimer, eq:eqmvyanhaadim): fig:DimereSlidingRP and
// fig:DimereSliding, and the Floquet chart of the relative motion linearised about the
// sliding solution beyond the paper.
//
// From the derivation of derivations/dimer_sliding.yaml: the polar form of the autonomous
// amplitude equation (D = R exp(I phi) in the rotating frame B = D exp(-I T2/2), so that
// |B| = R), its tongue in eta, and the spec's full equations.
#include "numeric/figures_internal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

namespace secular::figures::detail {

namespace {

constexpr double pi = std::numbers::pi;

struct SlidingModel {
    std::string system;
    CompiledSystem polar;  // state (R, phi), parameters (eta, kappa3, kappa4)
    CompiledSystem full;   // state (x, x', y, y'), parameters (eps, eta, kappa3, kappa4)
    std::string dR_text, dphi_text, frame_text, H_text;
    double kappa = 1;      // the derived coefficient of R^2 in dphi/dT2 at (kappa3, kappa4)
    double kappa3 = 0, kappa4 = 1.0 / 3;
    double dkappa_dkappa4 = 3;  // to shift kappa by 1/4 through kappa4 (the back-reaction model)
    double tongue_lower = 0, tongue_upper = 1;
    std::string tongue_text;
    double growth_centre = 0.5;
    int timescale = 2;
};

struct SlidingRun {
    double eps = 0, eta = 0, y0 = 0;
    numeric::Trajectory full;
    numeric::Trajectory slow;  // R, phi in T2
    Demodulated z;
    double y_max = 0, amp_R_max = 0, demod_R_max = 0;
    double t_peak_full = 0, t_peak_slow = 0;
    double error = 0;
};

// The slow period and first peak of the amplitude equation from (R0, 0).
std::pair<double, double> slow_period(const SlidingModel& m, double eta, double R0) {
    const std::vector<double> p{eta, m.kappa3, m.kappa4};
    const numeric::Trajectory tr = integrate_uniform(m.polar, p, {R0, 0.0}, 400, 16001, 1e-11, 1e-15, "polar");
    const auto peaks = maxima_times(tr.t, tr.component(0), 1.0);
    return {peaks.empty() ? NAN : peaks.front(), mean_spacing(peaks)};
}

SlidingRun run(const SlidingModel& m, double eps, double eta, double y0, double t_end) {
    SlidingRun r;
    r.eps = eps;
    r.eta = eta;
    r.y0 = y0;
    const double base = 4 * pi;  // the period of y's leading frequency 1/2
    const std::size_t per = 24;  // per period 4 pi: x's frequency 1 is the 2nd harmonic
    const std::size_t periods = static_cast<std::size_t>(std::ceil(t_end / base));
    const double te = periods * base;
    r.full = integrate_uniform(m.full, {eps, eta, m.kappa3, m.kappa4}, {0, 1, y0, 0}, te, periods * per + 1, 1e-11, 1e-15, "eqmvyanhaadim");
    const double R0 = y0 / (2 * eps);
    r.slow = integrate_uniform(m.polar, {eta, m.kappa3, m.kappa4}, {R0, 0.0}, eps * eps * te, 8001, 1e-11, 1e-15, "polar");
    r.z = demodulate(r.full, 1, 0.5, 2 * eps, per);
    for (std::size_t i = 0; i < r.full.t.size(); ++i) r.y_max = std::max(r.y_max, std::abs(r.full.at(i, 2)));
    const auto rs = r.slow.component(0);
    for (double x : rs) r.amp_R_max = std::max(r.amp_R_max, x);
    std::vector<double> rd;
    for (const auto& z : r.z.z) rd.push_back(std::abs(z));
    for (double x : rd) r.demod_R_max = std::max(r.demod_R_max, x);
    std::vector<double> ts;
    for (double T : r.slow.t) ts.push_back(T / (eps * eps));
    const auto pf = maxima_times(r.z.t, rd, 0.25 * te);
    const auto ps = maxima_times(ts, rs, 0.25 * te);
    r.t_peak_full = pf.empty() ? NAN : pf.front();
    r.t_peak_slow = ps.empty() ? NAN : ps.front();
    for (std::size_t i = 0; i < r.z.t.size(); ++i) {
        const double pos = r.z.t[i] / te * (static_cast<double>(rs.size()) - 1);
        const std::size_t k = std::min(static_cast<std::size_t>(pos), rs.size() - 2);
        const double f = pos - static_cast<double>(k);
        r.error = std::max(r.error, std::abs(rd[i] - (rs[k] * (1 - f) + rs[k + 1] * f)));
    }
    if (r.amp_R_max > 0) r.error /= r.amp_R_max;
    return r;
}

FigureRecord record(const SlidingModel& m, const std::string& label, const std::string& panel, const std::string& name) {
    FigureRecord r;
    r.label = label;
    r.panel = panel;
    r.name = name;
    r.system = m.system;
    r.caption = paper_captions().at(label);
    return r;
}

std::vector<FigureRecord> sliding_rp(Context& ctx, const SlidingModel& m) {
    const double eps = 0.1, y0 = 0.001;
    const auto [first, period] = slow_period(m, 0.5, y0 / (2 * eps));
    const double t_end = (first + 1.0 * period) / (eps * eps);
    struct Panel {
        std::string panel;
        double eta;
        double paper_spring;
    };
    const std::vector<Panel> panels{{"left", 1.25, 0.2375}, {"center", 0.5, 0.245}, {"right", -0.5, 0.255}};
    std::vector<FigureRecord> out;
    for (const auto& pn : panels) {
        const auto start = std::chrono::steady_clock::now();
        const std::string name = "DimereSlidingRP_" + pn.panel;
        FigureRecord r = record(m, "fig:DimereSlidingRP", pn.panel, name);
        const SlidingRun s = run(m, eps, pn.eta, y0, t_end);
        const double spring = 0.25 - eps * eps * pn.eta;
        const bool inside = pn.eta > m.tongue_lower && pn.eta < m.tongue_upper;
        DataTable dy({"t", "1000y"});
        std::vector<double> yv;
        for (std::size_t i = 0; i < s.full.t.size(); ++i) yv.push_back(1000 * s.full.at(i, 2));
        add_minmax_bins(dy, s.full.t, yv, 1500);
        dy.write(ctx.data / (name + "_y.dat"));
        const double amp = s.y_max / y0;
        r.measured = {{"eps", eps},
                      {"eta", pn.eta},
                      {"kappa3", m.kappa3},
                      {"kappa4", m.kappa4},
                      {"kappa_derived", m.kappa},
                      {"spring_constant_1/4-eps^2_eta", spring},
                      {"paper_spring_constant", pn.paper_spring},
                      {"inside_derived_tongue", inside},
                      {"y0", y0},
                      {"y_max", s.y_max},
                      {"amplification_y_max/y0", amp},
                      {"amplification_amplitude_equation_2epsRmax/y0", 2 * eps * s.amp_R_max / y0},
                      {"paper_amplification", pn.eta == 0.5 ? nlohmann::json(100) : nlohmann::json("none")},
                      {"t_end", s.full.t.back()}};
        if (std::abs(spring - pn.paper_spring) > 1e-12) r.differences.push_back("1/4 - eps^2 eta = " + num(spring, 6) + " where the caption prints " + num(pn.paper_spring, 6));
        if (pn.eta == 0.5 && std::abs(amp / 100 - 1) > 0.2) {
            r.differences.push_back("y_max/y(0) = " + num(amp, 4) + " where the text says 'an amplitude amplification by a factor 100' (the amplitude equation gives 2 eps R_max/y(0) = " + num(2 * eps * s.amp_R_max / y0, 4) + ")");
        }
        if (pn.eta != 0.5 && amp > 5) r.differences.push_back("y is amplified " + num(amp, 3) + " times outside the tongue");
        r.notes.push_back("kappa3 = 0, kappa4 = 1/3, so kappa = 3 kappa4 - 40 kappa3^2/3 = 1 (the derived coefficient of R^2 in dphi/dT2 at these values: " + num(m.kappa, 6) + ")");
        r.notes.push_back("eq:eqmvyanhaadim as the spec writes it, in tau = V0 t (the paper's t here), rkf78 rtol 1e-11; y drawn through its min and max in 1500 time bins");
        r.notes.push_back("the same horizon for the three panels: the first maximum plus one slow period of the amplitude equation at eta = 1/2");
        r.shows = "10^3 y(t), eps = 0.1, eta = " + num(pn.eta, 3) + (inside ? " (inside the tongue)" : " (outside the tongue)");
        std::ostringstream g;
        g << "set encoding utf8\nset title \"1/4 - ε^2η = " << num(spring, 4) << " (η = " << num(pn.eta, 3) << ", " << (inside ? "inside" : "outside") << " the tongue 0 < η < 1)\" font ',12'\n";
        g << "set xlabel 'time t (dimensionless, ẋ(0) = 1)'\nset ylabel '10^3 y (dimensionless)'\nset xrange [0:" << s.full.t.back() << "]\n";
        const double ytop = 1300 * s.y_max;
        g << "set yrange [" << -ytop << ":" << ytop << "]\nset key top left opaque box\n";
        g << "set label 1 \"y_{max}/y(0) = " << num(amp, 3) << (pn.eta == 0.5 ? " (paper: ≈ 100)" : "") << "\" at graph 0.98, graph 0.07 right front boxed\n";
        g << "plot " << quote("data/" + name + "_y.dat") << " using 1:2 with lines lc rgb '#0050d0' lw 1 title '10^3 y(t), eq:eqmvyanhaadim'\n";
        r.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        finish(ctx, r, PlotScript{name, 1000, 700, g.str()}, {name + "_y.dat"});
        out.push_back(std::move(r));
        ctx.progress("figures: " + name + " done");
    }
    return out;
}

std::vector<FigureRecord> sliding(Context& ctx, const SlidingModel& m) {
    struct Panel {
        std::string panel;
        double eps, y0, paper;
    };
    const std::vector<Panel> panels{{"top", 0.2, 0.001, 200}, {"middle", 0.1, 0.001, 100}, {"bottom", 0.032, 0.0001, 350}};
    std::vector<FigureRecord> out;
    nlohmann::json scaling = nlohmann::json::array();
    for (const auto& pn : panels) {
        const auto start = std::chrono::steady_clock::now();
        const std::string name = "DimereSliding_" + pn.panel;
        FigureRecord r = record(m, "fig:DimereSliding", pn.panel, name);
        const double R0 = pn.y0 / (2 * pn.eps);
        const auto [first, period] = slow_period(m, 0.5, R0);
        const double t_end = (first + 1.0 * period) / (pn.eps * pn.eps);
        const SlidingRun s = run(m, pn.eps, 0.5, pn.y0, t_end);
        DataTable dy({"t", "y"}), de({"t", "2epsR", "2epsR_kappa_plus_quarter"});
        add_minmax_bins(dy, s.full.t, s.full.component(2), 2000);
        // The same amplitude equation with kappa + 1/4 (see the notes): kappa4 shifted.
        const numeric::Trajectory shifted = integrate_uniform(m.polar, {0.5, m.kappa3, m.kappa4 + 0.25 / m.dkappa_dkappa4}, {R0, 0.0}, s.slow.t.back(), s.slow.t.size(), 1e-11, 1e-15, "polar");
        double shifted_max = 0;
        for (std::size_t i = 0; i < shifted.t.size(); ++i) shifted_max = std::max(shifted_max, shifted.at(i, 0));
        for (std::size_t i = 0; i < s.slow.t.size(); i += 2) de.row({s.slow.t[i] / (pn.eps * pn.eps), 2 * pn.eps * s.slow.at(i, 0), 2 * pn.eps * shifted.at(i, 0)});
        const double R_full = s.y_max / (2 * pn.eps);
        const double kappa_eff = 2 * 0.5 / (R_full * R_full);
        dy.write(ctx.data / (name + "_y.dat"));
        de.write(ctx.data / (name + "_R.dat"));
        const double amp = s.y_max / pn.y0;
        const double amp_eq = 2 * pn.eps * s.amp_R_max / pn.y0;
        r.measured = {{"eps", pn.eps},
                      {"eta", 0.5},
                      {"kappa_derived", m.kappa},
                      {"y0", pn.y0},
                      {"R0", R0},
                      {"y_max", s.y_max},
                      {"amplification_y_max/y0", amp},
                      {"amplification_amplitude_equation_2epsRmax/y0", amp_eq},
                      {"paper_amplification", pn.paper},
                      {"R_max_amplitude_equation", s.amp_R_max},
                      {"R_max_demodulated_full", s.demod_R_max},
                      {"t_peak_full", s.t_peak_full},
                      {"t_peak_amplitude_equation", s.t_peak_slow},
                      {"eps2_t_peak_full", pn.eps * pn.eps * s.t_peak_full},
                      {"max_relative_error_R", s.error},
                      {"R_max_full_y_max/(2eps)", R_full},
                      {"kappa_effective_2eta/R_max_full^2", kappa_eff},
                      {"amplification_with_kappa_plus_quarter", 2 * pn.eps * shifted_max / pn.y0},
                      {"t_end", s.full.t.back()}};
        scaling.push_back({{"eps", pn.eps}, {"y_max", s.y_max}, {"y_max/eps", s.y_max / pn.eps}, {"eps2_t_peak", pn.eps * pn.eps * s.t_peak_full}});
        if (std::abs(amp / pn.paper - 1) > 0.2) {
            r.differences.push_back("y_max/y(0) = " + num(amp, 4) + " where the caption gives " + num(pn.paper, 3) + " (the amplitude equation: " + num(amp_eq, 4) + ")");
        }
        r.differences.push_back("the full solution peaks at R = y_max/(2 eps) = " + num(R_full, 4) + ", the amplitude equation at " + num(s.amp_R_max, 4) + ": an O(1) error (" + num(100 * (1 - R_full / s.amp_R_max), 3) + "%) that does not fall with eps; the peak fits kappa_eff = 2 eta/R_max^2 = " + num(kappa_eff, 4) + " instead of kappa = " + num(m.kappa, 4));
        r.differences.push_back("the caption's red curve is 'R(t) = |B(t)|'; drawn here as 2 eps R, the amplitude of y = eps (B exp(i tau/2) + c.c.), so that it is comparable with y (R itself is 1/(2 eps) = " + num(1 / (2 * pn.eps), 3) + " times larger)");
        r.notes.push_back("kappa3 = 0, kappa4 = 1/3 (kappa = 1); x(0) = 0, x'(0) = 1, y(0) = " + num(pn.y0, 2) + ", y'(0) = 0; amplitude equation from R(0) = y(0)/(2 eps), phi(0) = arg B(0) = 0 (B = D at T2 = 0)");
        r.notes.push_back("horizon: the first maximum plus one slow period of the amplitude equation; y drawn through its min and max in 2000 time bins");
        r.notes.push_back("magenta dashed (not in the paper): the same derived amplitude equation with kappa + 1/4. This is the prediction of docs/findings.md (energy conservation): the relative motion's energy eps^2 R^2/2 is taken from the sliding motion, x' = 1 - eps^2 - eps^2 R^2/2 + ..., so the forcing phase (A0 - 1) T0 drifts by an extra -R^2 T2/2, which adds R^2/4 to dphi/dT2. The expansion with A0 constant on T2 (eq:formenormaleB, and the engine's) leaves this term out. It is a hypothesis that this figure checks against the full numerics, not a derivation");
        r.shows = "y(t) (blue) and 2 eps R(eps^2 t) (red), eta = 1/2, eps = " + num(pn.eps, 3);
        std::ostringstream g;
        g << "set encoding utf8\nset title \"ε = " << num(pn.eps, 3) << ",  η = 1/2,  κ = 1,  y(0) = " << num(pn.y0, 2) << "\" font ',12'\n";
        g << "set xlabel 'time t (dimensionless, ẋ(0) = 1)'\nset ylabel 'y (dimensionless)'\nset xrange [0:" << s.full.t.back() << "]\n";
        const double ymax = 1.3 * std::max(s.y_max, 2 * pn.eps * s.amp_R_max);
        g << "set yrange [" << -ymax << ":" << ymax << "]\nset key top left opaque box\n";
        g << "set label 1 \"y_{max}/y(0) = " << num(amp, 3) << " (paper: " << num(pn.paper, 3) << "; amplitude equation: " << num(amp_eq, 3) << ")\" at graph 0.98, graph 0.07 right front boxed\n";
        g << "plot " << quote("data/" + name + "_y.dat") << " using 1:2 with lines lc rgb '#0050d0' lw 1 title 'y(t), eq:eqmvyanhaadim', \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:2 with lines lc rgb '#e00000' lw 2.5 title '2εR(ε^2t), R = |B|, eq:formenormaleD', \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:(-$2) with lines lc rgb '#e00000' lw 2.5 notitle, \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:3 with lines lc rgb '#c000c0' lw 1.8 dt 2 title 'same with κ + 1/4 (rotor back-reaction; not in the paper)', \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:(-$3) with lines lc rgb '#c000c0' lw 1.8 dt 2 notitle\n";
        r.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        finish(ctx, r, PlotScript{name, 1000, 700, g.str()}, {name + "_y.dat", name + "_R.dat"});
        out.push_back(std::move(r));
        ctx.progress("figures: " + name + " done");
    }
    for (auto& r : out) {
        r.measured["scaling"] = scaling;
        write_sidecar(ctx, r);
    }
    return out;
}

}  // namespace

void sliding_tasks(const SystemModel& sm, std::vector<Task>& tasks, bool floquet, int floquet_grid) {
    auto m = std::make_shared<SlidingModel>();
    const Analysis& a = sm.analysis;
    if (a.polar.radius.size() != 1) throw std::runtime_error("figures: dimer_sliding: expected one amplitude");
    const GiNaC::ex R = a.polar.radius[0], phi = a.polar.phase[0];
    const GiNaC::ex eta = sm.spec.symbols.at("eta"), k3 = sm.spec.symbols.at("kappa3"), k4 = sm.spec.symbols.at("kappa4");
    GiNaC::ex eR, ephi;
    for (const auto& eq : a.polar.equations) {
        if (eq.symbol.is_equal(R)) eR = eq.rhs;
        if (eq.symbol.is_equal(phi)) ephi = eq.rhs;
    }
    m->system = sm.spec.name;
    m->polar = CompiledSystem({eR, ephi}, {R, phi}, {eta, k3, k4});
    m->full = sm.full;
    auto str = [](const GiNaC::ex& e) {
        std::ostringstream os;
        os << e;
        return os.str();
    };
    m->dR_text = str(eR);
    m->dphi_text = str(ephi);
    const GiNaC::ex kappa = (ephi.diff(GiNaC::ex_to<GiNaC::symbol>(R), 2) / 2).subs(R == 0).subs(GiNaC::lst{k3 == 0, k4 == GiNaC::numeric(1, 3)});
    m->kappa = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(kappa)).to_double();
    const GiNaC::ex kappa_sym = (ephi.diff(GiNaC::ex_to<GiNaC::symbol>(R), 2) / 2).subs(R == 0);
    m->dkappa_dkappa4 = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(kappa_sym.diff(GiNaC::ex_to<GiNaC::symbol>(k4)).subs(GiNaC::lst{k3 == 0, k4 == GiNaC::numeric(1, 3)}))).to_double();
    m->H_text = str(polar_real(a.autonomous, invariant(a, "H").expression, R, phi));
    m->timescale = a.flow.timescale;
    if (!a.tongues.empty()) {
        m->tongue_lower = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(a.tongues[0].lower)).to_double();
        m->tongue_upper = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(a.tongues[0].upper)).to_double();
        m->tongue_text = str(a.tongues[0].lower) + " < eta < " + str(a.tongues[0].upper);
        const GiNaC::ex det = a.tongues[0].determinant.subs(eta == (a.tongues[0].lower + a.tongues[0].upper) / 2);
        m->growth_centre = std::sqrt(-GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(det)).to_double());
    }
    tasks.push_back({{"DimereSlidingRP_left", "DimereSlidingRP_center", "DimereSlidingRP_right"}, [m](Context& ctx) { return sliding_rp(ctx, *m); }});
    tasks.push_back({{"DimereSliding_top", "DimereSliding_middle", "DimereSliding_bottom"}, [m](Context& ctx) { return sliding(ctx, *m); }});
    if (floquet && !a.tongues.empty()) {
        FloquetPlot fp;
        fp.system = sm.spec.name;
        fp.family = "sliding_dimer";
        fp.name = "floquet_sliding_dimer";
        fp.parameter_label = "detuning η (K_2/V_0^2 = 1/4 - ηε^2)";
        const double lo = m->tongue_lower, hi = m->tongue_upper;
        fp.tongue_text = "amplitude equation: " + m->tongue_text;
        fp.tongue_lower = [lo](double) { return lo; };
        fp.tongue_upper = [hi](double) { return hi; };
        fp.p_min = -1.5;
        fp.p_max = 2.5;
        fp.eps_min = 0;
        fp.eps_max = 0.45;
        fp.grid = floquet_grid;
        fp.display = "y'' + (1/4 − ηε^2 + ε^2 cos x(τ)) y = 0,  x'' = −ε^2 sin x, x(0) = 0, x'(0) = 1";
        fp.extra_text = "1/4 − ηε^2 = 0 (no restoring force)";
        fp.eps_label = "ε = 1/V_0 (dimensionless)";
        fp.extra_line = [](double eps) { return eps > 0 ? 0.25 / (eps * eps) : NAN; };
        fp.reference_text = "exact edges η = 0 (y = sin(x/2)) and η = 1 (y = cos(x/2)): gap 0";
        fp.reference_lower = [](double) { return 0.0; };
        fp.reference_upper = [](double) { return 0.0; };
        fp.centre = 0.5 * (lo + hi);
        fp.growth_centre = m->growth_centre;
        fp.time_power = m->timescale;
        tasks.push_back({{fp.name, fp.name + "_gap"}, [fp](Context& ctx) { return floquet_figures(ctx, fp); }});
    }
}

}  // namespace secular::figures::detail
