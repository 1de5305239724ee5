// The figures of Sec. III.B (the sliding dimer, eq:eqmvyanhaadim): fig:DimereSlidingRP and
// fig:DimereSliding, and the Floquet chart of the relative motion linearised about the
// sliding solution beyond the paper.
//
// From the derivation of derivations/dimer_sliding.yaml: the polar form of the autonomous
// amplitude equation (D = R exp(I phi) in the rotating frame B = D exp(-I T2/2), so that
// |B| = R), its tongue in eta, and the spec's full equations. Beside them in fig:DimereSliding,
// the consistent expansion derivations/dimer_sliding_phase.yaml (the rotor phase Theta(T2) a
// slow unknown) through its generated code (numeric/generated_registry.h), when compiled in.
#include "plot/floquet_figures.h"
#include "plot/toolkit.h"
#include "paper/figures/paper_figures.h"
#include "paper/floquet_families.h"
#include "numeric/generated_integrate.h"
#include "numeric/generated_registry.h"
#include "numeric/jit/compiled_system.h"
#include "symbolic/engine/multiple_scales.h"

#include <filesystem>
#include <optional>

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
    numeric::LambdifiedSystem polar;  // state (R, phi), parameters (eta, kappa3, kappa4)
    numeric::LambdifiedSystem full;   // state (x, x', y, y'), parameters (eps, eta, kappa3, kappa4)
    std::string dR_text, dphi_text, frame_text, H_text;
    double kappa = 1;      // the derived coefficient of R^2 in dphi/dT2 at (kappa3, kappa4)
    double kappa3 = 0, kappa4 = 1.0 / 3;
    double dkappa_dkappa4 = 3;  // to shift kappa by 1/4 through kappa4 (the back-reaction model)
    double tongue_lower = 0, tongue_upper = 1;
    std::string tongue_text;
    double growth_centre = 0.5;
    int timescale = 2;
    // The consistent expansion (derivations/dimer_sliding_phase.yaml: the rotor phase
    // Theta(T2) a slow unknown), compiled in from its generated code; null when absent.
    const generated::GeneratedSystem* phase = nullptr;
    std::optional<numeric::CompiledSystem> phase_code;  // keeps `phase` loaded
    int phase_re = -1, phase_im = -1;  // Re(B), Im(B) in its slow state
};

// The consistent expansion's slow flow (in tau) from the full initial state (0, 1, y0, 0),
// through its generated initial_amplitudes: 2 eps |B| at n times from 0 to t_end.
struct ConsistentRun {
    std::vector<double> t, amplitude;  // 2 eps |B|
    double R_max = 0;                  // max |B|
    double t_peak = NAN;
};

ConsistentRun consistent_run(const SlidingModel& m, double eps, double eta, double y0, double t_end, std::size_t n) {
    const generated::GeneratedSystem& g = *m.phase;
    std::vector<double> p;
    for (const auto name : g.parameters) {
        if (name == "eps") p.push_back(eps);
        else if (name == "eta") p.push_back(eta);
        else if (name == "kappa3") p.push_back(m.kappa3);
        else if (name == "kappa4") p.push_back(m.kappa4);
        else throw std::runtime_error("figures: dimer_sliding_phase: unexpected parameter " + std::string(name));
    }
    const generated::GeneratedFlow& flow = g.slow();
    const std::vector<double> full0{0, 1, y0, 0};
    std::vector<double> a0(flow.dimension());
    g.initial_amplitudes(full0.data(), a0.data(), p.data());
    numeric::IntegratorOptions opt;
    opt.method = "rkf78";
    opt.rtol = 1e-11;
    opt.atol = 1e-15;
    // rkf78: integrate() on an OdeSystem; dop853 or auto would take the flow's compiled-in DOP853.
    const numeric::Trajectory tr = numeric::integrate_flow_trajectory(flow, p, 0, a0, numeric::uniform_times(0, t_end, n), opt,
                                                                      nullptr, "dimer_sliding_phase slow flow");
    ConsistentRun c;
    std::vector<double> rb;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
        const double b = std::hypot(tr.at(i, m.phase_re), tr.at(i, m.phase_im));
        c.t.push_back(tr.t[i]);
        c.amplitude.push_back(2 * eps * b);
        rb.push_back(b);
        c.R_max = std::max(c.R_max, b);
    }
    const auto peaks = maxima_times(c.t, rb, 0.25 * t_end);
    if (!peaks.empty()) c.t_peak = peaks.front();
    return c;
}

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
    for (std::size_t i = 0; i < r.z.t.size(); ++i) r.error = std::max(r.error, std::abs(rd[i] - interpolate_uniform(rs, r.z.t[i] / te)));
    if (r.amp_R_max > 0) r.error /= r.amp_R_max;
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
        FigureRecord r = paper_record(ctx, m.system, "fig:DimereSlidingRP", pn.panel, name);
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
        {
            const std::string at = " (eta = " + num(pn.eta, 3) + ")";
            std::ostringstream ps;
            ps << pn.paper_spring;
            compare(r, "spring constant 1/4 - eps^2 eta" + at, ps.str(), num(spring, 6), agrees_to_printed(spring, ps.str()));
            const bool paper_inside = pn.eta >= 0 && pn.eta <= 1;  // eq:resparadim, 0 <= eta <= 1
            compare(r, "inside the tongue eq:resparadim" + at, paper_inside ? "inside" : "outside",
                    std::string(inside ? "inside" : "outside") + " the derived tongue " + (m.tongue_text.empty() ? std::string("(none)") : m.tongue_text), inside == paper_inside);
            if (pn.eta == 0.5) {
                compare(r, "amplification y_max/y(0)" + at, "100", num(amp, 3), agrees_to_printed(amp, "100"));
                const double amp_eq = 2 * eps * s.amp_R_max / y0;
                compare(r, "amplification of the paper's amplitude equation, 2 eps R_max/y(0)" + at, "100", num(amp_eq, 3), agrees_to_printed(amp_eq, "100"));
            } else {
                compare(r, "amplification y_max/y(0)" + at + " (taken as: below 5)", "none (no parametric resonance)", num(amp, 3), amp < 5);
            }
        }
        r.notes.push_back("kappa3 = 0, kappa4 = 1/3, so kappa = 3 kappa4 - 40 kappa3^2/3 = 1 (the derived coefficient of R^2 in dphi/dT2 at these values: " + num(m.kappa, 6) + ")");
        r.notes.push_back("eq:eqmvyanhaadim as the spec writes it, in tau = V0 t (the paper's t here), rkf78 rtol 1e-11; y drawn through its min and max in 1500 time bins");
        r.notes.push_back("the same horizon for the three panels: the first maximum plus one slow period of the amplitude equation at eta = 1/2");
        r.shows = "10^3 y(t), eps = 0.1, eta = " + num(pn.eta, 3) + (inside ? " (inside the tongue)" : " (outside the tongue)");
        std::ostringstream g;
        g << "set encoding utf8\nset title \"1/4 - ε^2η = " << num(spring, 4) << " (η = " << num(pn.eta, 3) << ", " << (inside ? "inside" : "outside") << " the tongue 0 < η < 1)\" font ',12'\n";
        g << "set xlabel 'time t (dimensionless, ẋ(0) = 1)'\nset ylabel '10^3 y (dimensionless)'\nset xrange [0:" << s.full.t.back() << "]\n";
        const double ytop = 1300 * s.y_max;
        g << "set yrange [" << -ytop << ":" << ytop << "]\nset key outside below center horizontal Left reverse noopaque nobox\n";
        g << "set label 1 \"y_{max}/y(0) = " << num(amp, 3) << (pn.eta == 0.5 ? " (paper: ≈ 100)" : "") << "\" at graph 0.98, graph 0.07 right front boxed\n";
        g << "plot " << quote("data/" + name + "_y.dat") << " using 1:2 with lines lc rgb '#0050d0' lw 1 title '10^3 y(t), eq:eqmvyanhaadim'\n";
        finish_panel(ctx, r, PlotScript{name, 1000, 700, g.str()}, {name + "_y.dat"}, start);
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<FigureRecord> sliding(Context& ctx, const SlidingModel& m) {
    struct Panel {
        std::string panel;
        double eps, y0, paper;
        std::string paper_text;
    };
    const std::vector<Panel> panels{{"top", 0.2, 0.001, 200, "200"}, {"middle", 0.1, 0.001, 100, "100"}, {"bottom", 0.032, 0.0001, 350, "350"}};
    const bool have_phase = m.phase != nullptr;
    std::vector<FigureRecord> out;
    nlohmann::json scaling = nlohmann::json::array();
    std::vector<double> y_over_eps, eps2_tpeak, growth;
    for (const auto& pn : panels) {
        const auto start = std::chrono::steady_clock::now();
        const std::string name = "DimereSliding_" + pn.panel;
        FigureRecord r = paper_record(ctx, m.system, "fig:DimereSliding", pn.panel, name);
        const double R0 = pn.y0 / (2 * pn.eps);
        const auto [first, period] = slow_period(m, 0.5, R0);
        const double t_end = (first + 1.0 * period) / (pn.eps * pn.eps);
        const SlidingRun s = run(m, pn.eps, 0.5, pn.y0, t_end);
        DataTable dy({"t", "y"}), de({"t", "2epsR", have_phase ? "2eps|B|_consistent" : "2epsR_kappa_plus_quarter"});
        add_minmax_bins(dy, s.full.t, s.full.component(2), 2000);
        // The same amplitude equation with kappa + 1/4 (the energy argument of docs/findings.md): kappa4 shifted.
        const numeric::Trajectory shifted = integrate_uniform(m.polar, {0.5, m.kappa3, m.kappa4 + 0.25 / m.dkappa_dkappa4}, {R0, 0.0}, s.slow.t.back(), s.slow.t.size(), 1e-11, 1e-15, "polar");
        double shifted_max = 0;
        for (std::size_t i = 0; i < shifted.t.size(); ++i) shifted_max = std::max(shifted_max, shifted.at(i, 0));
        // The consistent expansion, on the same times as the polar flow (in tau).
        ConsistentRun cons;
        if (have_phase) cons = consistent_run(m, pn.eps, 0.5, pn.y0, s.slow.t.back() / (pn.eps * pn.eps), s.slow.t.size());
        for (std::size_t i = 0; i < s.slow.t.size(); i += 2) {
            const double third = have_phase ? cons.amplitude[i] : 2 * pn.eps * shifted.at(i, 0);
            de.row({s.slow.t[i] / (pn.eps * pn.eps), 2 * pn.eps * s.slow.at(i, 0), third});
        }
        const double R_full = s.y_max / (2 * pn.eps);
        const double kappa_eff = 2 * 0.5 / (R_full * R_full);
        dy.write(ctx.data / (name + "_y.dat"));
        de.write(ctx.data / (name + "_R.dat"));
        const double amp = s.y_max / pn.y0;
        const double amp_eq = 2 * pn.eps * s.amp_R_max / pn.y0;
        const double amp_shift = 2 * pn.eps * shifted_max / pn.y0;
        const double amp_cons = have_phase ? 2 * pn.eps * cons.R_max / pn.y0 : NAN;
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
                      {"amplification_with_kappa_plus_quarter", amp_shift},
                      {"t_end", s.full.t.back()}};
        if (have_phase) {
            r.measured["consistent_expansion"] = {{"spec", "derivations/dimer_sliding_phase.yaml"},
                                                  {"generated", std::string(m.phase->spec_file)},
                                                  {"R_max", cons.R_max},
                                                  {"amplification_2eps|B|max/y0", amp_cons},
                                                  {"t_peak", cons.t_peak},
                                                  {"R_max_full_over_consistent", R_full / cons.R_max}};
        } else {
            r.measured["consistent_expansion"] = nullptr;
        }
        scaling.push_back({{"eps", pn.eps}, {"y_max", s.y_max}, {"y_max/eps", s.y_max / pn.eps}, {"eps2_t_peak", pn.eps * pn.eps * s.t_peak_full}});
        y_over_eps.push_back(s.y_max / pn.eps);
        eps2_tpeak.push_back(pn.eps * pn.eps * s.t_peak_full);
        // The exponential growth rate in T2 = eps^2 t, on the demodulated |B| between 5 R0 and
        // 50 R0 (still linear: R^2 < 0.01), where the decaying mode has died out.
        {
            double t1 = NAN, t2 = NAN, b1 = 0, b2 = 0;
            for (std::size_t i = 0; i < s.z.t.size(); ++i) {
                const double b = std::abs(s.z.z[i]);
                if (!std::isfinite(t1) && b > 5 * R0) {
                    t1 = s.z.t[i];
                    b1 = b;
                }
                if (!std::isfinite(t2) && b > 50 * R0) {
                    t2 = s.z.t[i];
                    b2 = b;
                    break;
                }
            }
            const double rate = std::isfinite(t2) ? std::log(b2 / b1) / (pn.eps * pn.eps * (t2 - t1)) : NAN;
            growth.push_back(rate);
            r.measured["growth_rate_T2_full"] = rate;
            r.measured["growth_rate_T2_amplitude_equation"] = m.growth_centre;
        }
        if (std::abs(amp / pn.paper - 1) > 0.2) {
            r.differences.push_back("y_max/y(0) = " + num(amp, 4) + " where the caption gives " + num(pn.paper, 3) + " (the amplitude equation: " + num(amp_eq, 4) + ")");
        }
        r.differences.push_back("the full solution peaks at R = y_max/(2 eps) = " + num(R_full, 4) + ", the amplitude equation at " + num(s.amp_R_max, 4) + ": an O(1) error (" + num(100 * (1 - R_full / s.amp_R_max), 3) + "%) that does not fall with eps; the peak fits kappa_eff = 2 eta/R_max^2 = " + num(kappa_eff, 4) + " instead of kappa = " + num(m.kappa, 4));
        r.differences.push_back("the caption's red curve is 'R(t) = |B(t)|'; drawn here as 2 eps R, the amplitude of y = eps (B exp(i tau/2) + c.c.), so that it is comparable with y (R itself is 1/(2 eps) = " + num(1 / (2 * pn.eps), 3) + " times larger)");
        const std::string at = " (eps = " + num(pn.eps, 3) + ")";
        compare(r, "y_max/y(0) of the full solution" + at, pn.paper_text, num(amp, 3), agrees_to_printed(amp, pn.paper_text));
        compare(r, "y_max/y(0) of the paper's amplitude equation eq:formenormaleD, 2 eps R_max/y(0)" + at, pn.paper_text, num(amp_eq, 3), agrees_to_printed(amp_eq, pn.paper_text));
        compare(r, "peak of eq:formenormaleD against the full solution" + at + " (taken as: within 5%)", "'very well predicted by the asymptotic analysis, and the smaller eps the better'",
                "R_max = " + num(s.amp_R_max, 4) + " (amplitude equation) against y_max/(2 eps) = " + num(R_full, 4) + " (full solution): " + num(100 * (s.amp_R_max / R_full - 1), 3) + "% too high",
                within(s.amp_R_max, R_full, 0.05));
        if (have_phase) {
            compare(r, "y_max/y(0) of the consistent expansion (rotor phase Theta(T2), not in the paper)" + at, pn.paper_text,
                    num(amp_cons, 3) + " (full solution " + num(amp, 3) + ", " + num(100 * (amp_cons / amp - 1), 2) + "%)", agrees_to_printed(amp_cons, pn.paper_text));
        }
        r.notes.push_back("kappa3 = 0, kappa4 = 1/3 (kappa = 1); x(0) = 0, x'(0) = 1, y(0) = " + num(pn.y0, 2) + ", y'(0) = 0; amplitude equation from R(0) = y(0)/(2 eps), phi(0) = arg B(0) = 0 (B = D at T2 = 0)");
        r.notes.push_back("horizon: the first maximum plus one slow period of the amplitude equation; y drawn through its min and max in 2000 time bins");
        if (have_phase) {
            r.notes.push_back("magenta dashed (not in the paper): 2 eps |B| from the consistent expansion derivations/dimer_sliding_phase.yaml, whose rotor phase X0 = T0 + Theta(T2) is a slow unknown (the sliding rate changes as the relative motion takes energy, docs/findings.md); its generated slow flow (Theta, Theta_T2, Re B, Im B) integrated in tau from its generated initial_amplitudes at x = 0, x' = 1, y = y(0), y' = 0; it certifies at order 1.93 (secular certify), the paper's expansion does not");
            r.notes.push_back("the earlier ad-hoc model, the paper's amplitude equation with kappa + 1/4, is kept as a number: amplification_with_kappa_plus_quarter = " + num(amp_shift, 4));
        } else {
            r.notes.push_back("magenta dashed (not in the paper): the same derived amplitude equation with kappa + 1/4. This is the prediction of docs/findings.md (energy conservation): the relative motion's energy eps^2 R^2/2 is taken from the sliding motion, x' = 1 - eps^2 - eps^2 R^2/2 + ..., so the forcing phase (A0 - 1) T0 drifts by an extra -R^2 T2/2, which adds R^2/4 to dphi/dT2. The expansion with A0 constant on T2 (eq:formenormaleB, and the engine's) leaves this term out. It is a hypothesis that this figure checks against the full numerics, not a derivation (derivations/dimer_sliding_phase.yaml was not found beside the spec)");
        }
        r.shows = "y(t) (blue) and 2 eps R(eps^2 t) (red), eta = 1/2, eps = " + num(pn.eps, 3) + (have_phase ? "; consistent expansion 2 eps |B| (magenta dashed)" : "; kappa + 1/4 (magenta dashed)");
        std::ostringstream g;
        g << "set encoding utf8\nset title \"ε = " << num(pn.eps, 3) << ",  η = 1/2,  κ = 1,  y(0) = " << num(pn.y0, 2) << "\" font ',12'\n";
        g << "set xlabel 'time t (dimensionless, ẋ(0) = 1)'\nset ylabel 'y (dimensionless)'\nset xrange [0:" << s.full.t.back() << "]\n";
        // Room above the curves for the key, below them for the label.
        const double ymax = std::max(s.y_max, 2 * pn.eps * s.amp_R_max);
        g << "set yrange [" << -1.35 * ymax << ":" << 1.75 * ymax << "]\nset key outside below center horizontal Left reverse noopaque nobox\n";
        g << "set label 1 \"y_{max}/y(0) = " << num(amp, 3) << " (paper: " << num(pn.paper, 3) << "; amplitude equation: " << num(amp_eq, 3);
        if (have_phase) g << "; consistent: " << num(amp_cons, 3);
        g << ")\" at graph 0.98, graph 0.07 right front boxed\n";
        const std::string third = have_phase ? "consistent expansion, rotor phase Θ(T_2) (not in the paper)" : "same with κ + 1/4 (rotor back-reaction; not in the paper)";
        g << "plot " << quote("data/" + name + "_y.dat") << " using 1:2 with lines lc rgb '#0050d0' lw 1 title 'y(t), eq:eqmvyanhaadim', \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:2 with lines lc rgb '#e00000' lw 2.5 title '2εR(ε^2t), R = |B|, eq:formenormaleD', \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:(-$2) with lines lc rgb '#e00000' lw 2.5 notitle, \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:3 with lines lc rgb '#c000c0' lw 1.8 dt 2 title '2ε|B|, " << third << "', \\\n"
          << "     " << quote("data/" + name + "_R.dat") << " using 1:(-$3) with lines lc rgb '#c000c0' lw 1.8 dt 2 notitle\n";
        finish_panel(ctx, r, PlotScript{name, 1000, 700, g.str()}, {name + "_y.dat", name + "_R.dat"}, start);
        out.push_back(std::move(r));
    }
    // The scalings the text states, across the three panels.
    auto spread = [](const std::vector<double>& v) {
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        return *hi / *lo - 1;
    };
    auto list = [](const std::vector<double>& v) {
        std::string s;
        for (double x : v) s += (s.empty() ? "" : ", ") + num(x, 4);
        return s;
    };
    const double sy = spread(y_over_eps);
    bool growth_ok = true;
    for (double g : growth) growth_ok = growth_ok && within(g, m.growth_centre, 0.05);
    for (auto& r : out) {
        r.measured["scaling"] = scaling;
        compare(r, "maximum amplitude scales as eps: y_max/eps at eps = 0.2, 0.1, 0.032 (taken as: equal within 5%)", "constant", list(y_over_eps) + " (spread " + num(100 * sy, 2) + "%)", sy <= 0.05);
        compare(r, "amplification time scales as 1/eps^2: exponential growth rate of |B| in T2 = eps^2 t at eps = 0.2, 0.1, 0.032 (taken as: each within 5% of the amplitude equation's)",
                "the same for the three (amplitude equation: " + num(m.growth_centre, 3) + ")",
                list(growth) + " (eps^2 t_peak = " + list(eps2_tpeak) + " also depends on R(0) = y(0)/(2 eps), which differs between the panels)", growth_ok);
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
    const auto [eR, ephi] = polar_rates(a, R, phi);
    m->system = sm.spec.name;
    m->polar = numeric::LambdifiedSystem({eR, ephi}, {R, phi}, {eta, k3, k4});
    m->full = sm.full;
    m->dR_text = ex_text(eR);
    m->dphi_text = ex_text(ephi);
    const GiNaC::ex kappa = (ephi.diff(GiNaC::ex_to<GiNaC::symbol>(R), 2) / 2).subs(R == 0).subs(GiNaC::lst{k3 == 0, k4 == GiNaC::numeric(1, 3)});
    m->kappa = ex_double(kappa);
    const GiNaC::ex kappa_sym = (ephi.diff(GiNaC::ex_to<GiNaC::symbol>(R), 2) / 2).subs(R == 0);
    m->dkappa_dkappa4 = ex_double(kappa_sym.diff(GiNaC::ex_to<GiNaC::symbol>(k4)).subs(GiNaC::lst{k3 == 0, k4 == GiNaC::numeric(1, 3)}));
    m->H_text = ex_text(polar_real(a.autonomous, invariant(a, "H").expression, R, phi));
    m->timescale = a.flow.timescale;
    // The consistent expansion beside the spec, its generated code compiled at run time
    // (numeric/jit/), when it is there.
    const std::filesystem::path consistent = std::filesystem::path(sm.spec.file).parent_path() / "dimer_sliding_phase.yaml";
    if (std::filesystem::exists(consistent)) {
        const Spec phase_spec = load_spec(consistent);
        m->phase_code = numeric::CompiledSystem::load(phase_spec, [&phase_spec] { return codegen::build_model(phase_spec, derive(phase_spec)); });
    }
    if (const generated::GeneratedSystem* g = m->phase_code ? &m->phase_code->system() : nullptr; g && g->flows.size() >= 2 && g->initial_amplitudes) {
        const generated::GeneratedFlow& slow = g->slow();
        for (std::size_t i = 0; i < slow.kinds.size(); ++i) {
            if (slow.kinds[i] == generated::StateKind::amplitude_re && m->phase_re < 0) m->phase_re = static_cast<int>(i);
            if (slow.kinds[i] == generated::StateKind::amplitude_im && m->phase_im < 0) m->phase_im = static_cast<int>(i);
        }
        bool names = true;
        for (const auto n : g->parameters) names = names && (n == "eps" || n == "eta" || n == "kappa3" || n == "kappa4");
        if (m->phase_re >= 0 && m->phase_im >= 0 && names && g->parameters.size() == 4) m->phase = g;
    }
    if (!a.tongues.empty()) {
        const TongueBounds t = tongue_bounds(a.tongues[0], "eta");
        m->tongue_lower = t.lower;
        m->tongue_upper = t.upper;
        m->tongue_text = t.text;
        m->growth_centre = tongue_growth_at_centre(a.tongues[0], eta);
    }
    tasks.push_back({{"DimereSlidingRP_left", "DimereSlidingRP_center", "DimereSlidingRP_right"}, [m](Context& ctx) { return sliding_rp(ctx, *m); }});
    tasks.push_back({{"DimereSliding_top", "DimereSliding_middle", "DimereSliding_bottom"}, [m](Context& ctx) { return sliding(ctx, *m); }});
    if (floquet && !a.tongues.empty()) {
        FloquetPlot fp;
        fp.system = sm.spec.name;
        fp.family = paper::sliding_dimer_family();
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
