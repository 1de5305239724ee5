// The figures of Sec. III.A (the dimer in a well, eq:FuscoExact): fig:PortraitPhaseTheo,
// fig:PortraitPhaseCalc and fig:evoltimedata.
//
// From the derivation of derivations/dimer_well.yaml: the reduced (chi, theta) flow of
// analyze at N = 1, the invariant J built from the derived Hamiltonian H and Noether charge N
// (App. A: J = (N^2/2 - 2 Kt N - H)/2 with the engine's H, which is minus the paper's
// eq:constW), the derived fixed points, and the spec's full equations.
#include "numeric/figures_internal.h"
#include "paper/figures/paper_figures.h"

#include "symbolic/slow_flow.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

namespace secular::figures::detail {

namespace {

constexpr double pi = std::numbers::pi;

struct WellModel {
    std::string system;
    CompiledExpr J;              // J(theta, chi, Kt)
    CompiledExpr dchi, dtheta;   // the reduced flow at N = 1, same variables
    CompiledSystem reduced;      // state (chi, theta), parameter Kt
    CompiledSystem full;         // state (x, x', y, y'), parameters (eps, Kt)
    std::string J_text, dchi_text, dtheta_text;
    bool J_matches_paper = false;  // J - eq:valJ == 0 symbolically
    std::map<double, std::vector<FixedPointValue>> fixed;  // by Kt

    [[nodiscard]] double j(double theta, double chi, double kt) const { return J({theta, chi, kt}); }
    [[nodiscard]] std::pair<double, double> flow(double theta, double chi, double kt) const {
        return {dtheta({theta, chi, kt}), dchi({theta, chi, kt})};
    }
};

struct ChiPoint {
    double chi = 0, theta = 0, J = 0, det = 0;
    std::string kind;
};

std::vector<ChiPoint> chi_points(const WellModel& m, double kt) {
    std::vector<ChiPoint> out;
    for (const auto& fp : m.fixed.at(kt)) {
        if (!fp.exists) continue;
        ChiPoint p;
        p.chi = fp.values.at("chi");
        p.theta = std::atan2(fp.values.at("sin_theta"), fp.values.at("cos_theta"));
        p.kind = fp.kind;
        p.det = fp.det;
        p.J = m.j(p.theta, p.chi, kt);
        out.push_back(p);
    }
    return out;
}

double wrap(double a) { return std::remainder(a, 2 * pi); }

// ---- fig:PortraitPhaseTheo --------------------------------------------------------------

FigureRecord portrait(Context& ctx, const WellModel& m, double kt, const std::string& panel) {
    const auto start = std::chrono::steady_clock::now();
    const std::string name = "PortraitPhaseTheo_" + panel;
    FigureRecord r = paper_record(ctx, m.system, "fig:PortraitPhaseTheo", panel, name);
    const auto all = chi_points(m, kt);
    std::vector<ChiPoint> pts, outside;
    for (const auto& p : all) (p.chi >= 0 && p.chi <= 1 ? pts : outside).push_back(p);
    auto J = [&](double th, double chi) { return m.j(th, chi, kt); };
    std::vector<double> sep;
    for (const auto& p : pts) {
        if (p.kind == "saddle") add_distinct_level(sep, p.J);
    }
    PortraitInput in;
    in.invariant = J;
    in.flow = [&](double th, double chi) { return m.flow(th, chi, kt); };
    in.x0 = -pi;
    in.x1 = pi;
    in.y0 = 0.5 / 320;
    in.y1 = 1 - 0.5 / 320;
    std::vector<Point> seeds;
    for (int k = 0; k < 24; ++k) seeds.push_back({0, (k + 0.5) / 24});
    for (int k = 0; k < 6; ++k) seeds.push_back({pi, (k + 0.5) / 6});
    std::vector<double> avoid = sep;
    for (const auto& p : pts) avoid.push_back(p.J);
    avoid.push_back(J(0, 1.0));  // the line chi = 1 (J = 1/8)
    in.levels = seed_levels(J, seeds, avoid, 0.03);
    in.separatrix_levels = sep;
    const PortraitCurves curves = trace_portrait(in);
    std::vector<std::string> files = write_portrait(ctx.data, name, in, curves);
    // The curve where dtheta/dT2 = 0.
    const Grid gth = sample_grid([&](double th, double chi) { return m.flow(th, chi, kt).first; }, in.x0, in.x1, in.nx, in.y0, in.y1, in.ny);
    DataTable zero({"theta", "chi"});
    std::size_t nzero = 0;
    for (const auto& l : contour(gth, 0.0)) {
        for (const auto& p : l.points) zero.row({p.x, p.y});
        zero.gap();
        ++nzero;
    }
    DataTable saddles({"theta", "chi"}), centres({"theta", "chi"}), chi0line({"theta", "chi"});
    // chi = 0 (b = 0) is itself on the separatrix level: J(0, theta) = 1/8 - Kt for every theta.
    if (!sep.empty() && std::abs(J(0.3, 0.0) - J(-2.0, 0.0)) < 1e-12 && std::abs(J(0.0, 0.0) - sep.front()) < 1e-9) {
        chi0line.row({-0.99999 * pi, 0});
        chi0line.row({0.99999 * pi, 0});
    }
    chi0line.write(ctx.data / (name + "_chi0.dat"));
    files.push_back(name + "_chi0.dat");
    for (const auto& p : pts) (p.kind == "saddle" ? saddles : centres).row({p.theta, p.chi});
    zero.write(ctx.data / (name + "_dtheta0.dat"));
    saddles.write(ctx.data / (name + "_saddles.dat"));
    centres.write(ctx.data / (name + "_centres.dat"));
    files.push_back(name + "_dtheta0.dat");
    files.push_back(name + "_saddles.dat");
    files.push_back(name + "_centres.dat");

    nlohmann::json jfp = nlohmann::json::array();
    for (const auto& p : all) {
        nlohmann::json f{{"chi", p.chi}, {"theta", p.theta}, {"J", p.J}, {"kind", p.kind}, {"in_[0,1]", p.chi >= 0 && p.chi <= 1}};
        if (p.kind == "saddle" && !curves.separatrix.empty()) {
            double d = 1e300;
            for (const auto& s : curves.separatrix) d = std::min(d, distance_to(s.line, {p.theta, p.chi}, 2 * pi, 1));
            f["separatrix_distance"] = d;
        }
        jfp.push_back(f);
    }
    const bool ap = kt >= 0 && kt <= 0.5;
    r.measured = {{"Kt", kt},
                  {"regime", ap ? "AP" : "NR"},
                  {"fixed_points", jfp},
                  {"separatrix_levels", sep},
                  {"closed_J_range", level_range_json(curves.closed)},
                  {"open_J_range", level_range_json(curves.open)},
                  {"curves", {{"closed", curves.closed.size()}, {"open", curves.open.size()}, {"separatrix", curves.separatrix.size()}}},
                  {"J", m.J_text},
                  {"J_equals_eq:valJ", m.J_matches_paper},
                  {"paper", ap ? nlohmann::json{{"separatrix_J", 0.125 - kt}, {"node_J", -kt * (kt + 1) / 2}, {"node_chi", 0.5 - kt}, {"closed", {-kt * (kt + 1) / 2, 0.125 - kt}}, {"open", {0.125 - kt, 0.125}}}
                               : nlohmann::json{{"open", {0.125 - kt, 0.125}}, {"all_open", true}}}};
    for (const auto& p : pts) {
        if (p.kind == "centre") r.differences.push_back("the paper calls the fixed point (chi = " + num(p.chi, 4) + ", theta = 0) a node; the derived linearisation has trace 0 and det " + num(p.det, 4) + " > 0: a centre");
    }
    {
        const auto [clo, chi_] = level_range(curves.closed);
        const auto [olo, ohi] = level_range(curves.open);
        const std::string closed_text = level_curves_text(curves.closed, "closed", "J");
        const std::string open_text = level_curves_text(curves.open, "open", "J");
        const std::string k = " (K̃ = " + num(kt, 3) + ")";
        const double jsep = 0.125 - kt, jnode = -kt * (kt + 1) / 2;
        if (ap) {
            std::vector<ChiPoint> sad, cen;
            for (const auto& p : pts) (p.kind == "saddle" ? sad : cen).push_back(p);
            std::string sad_text, cen_text, cen_kinds;
            bool sad_ok = !sad.empty(), cen_ok = cen.size() == 1;
            for (const auto& p : sad) {
                sad_text += (sad_text.empty() ? "" : ", ") + std::string("(chi = ") + num(p.chi, 4) + ", theta = " + num(p.theta, 4) + ", J = " + num(p.J, 5) + ")";
                sad_ok = sad_ok && std::abs(p.J - jsep) < 1e-9;
            }
            for (const auto& p : cen) {
                cen_text += (cen_text.empty() ? "" : ", ") + std::string("(chi = ") + num(p.chi, 4) + ", theta = " + num(p.theta, 4) + ", J = " + num(p.J, 5) + ")";
                if (cen_kinds.find(p.kind) == std::string::npos) cen_kinds += (cen_kinds.empty() ? "" : ", ") + p.kind;
                cen_ok = cen_ok && std::abs(p.J - jnode) < 1e-9 && std::abs(p.chi - (0.5 - kt)) < 1e-9 && std::abs(p.theta) < 1e-9;
            }
            compare(r, "saddle points on the separatrix" + k, "J = 1/8 - K̃ = " + num(jsep, 4), sad_text.empty() ? "none" : sad_text, sad_ok);
            compare(r, "type of the saddle points" + k, "saddle", sad.empty() ? "none" : "saddle", !sad.empty());
            compare(r, "the fixed point eq:fpnode" + k, "chi = 1/2 - K̃ = " + num(0.5 - kt, 4) + ", theta = 0, J = -K̃(K̃+1)/2 = " + num(jnode, 4), cen_text.empty() ? "none" : cen_text, cen_ok);
            compare(r, "type of the fixed point eq:fpnode" + k, "node", cen_kinds.empty() ? "none" : cen_kinds, cen_kinds == "node");
            compare(r, "closed trajectories" + k, num(jnode, 4) + " < J < " + num(jsep, 4), closed_text, !curves.closed.empty() && clo > jnode && chi_ < jsep);
            compare(r, "open trajectories" + k, num(jsep, 4) + " < J < 1/8", open_text, !curves.open.empty() && olo > jsep && ohi < 0.125);
            const double chi_top = upper_root([&](double c) { return m.j(0, c, kt); }, jsep, 1 - 1e-9);
            r.measured["separatrix_chi_max"] = chi_top;
            compare(r, "largest chi on the separatrix" + k, "1 - 2K̃ = " + num(1 - 2 * kt, 4), num(chi_top, 6), std::abs(chi_top - (1 - 2 * kt)) < 1e-6);
        } else {
            compare(r, "fixed points in 0 <= chi <= 1 (NR)" + k, "none", pts.empty() ? "none" : std::to_string(pts.size()), pts.empty());
            compare(r, "trajectories (NR)" + k, "all open, " + num(jsep, 4) + " < J < 1/8", open_text + "; " + closed_text,
                    curves.closed.empty() && !curves.open.empty() && olo > jsep && ohi < 0.125);
        }
    }
    for (const auto& p : outside) r.notes.push_back("the derived " + p.kind + " at chi = " + num(p.chi, 4) + " lies outside [0, 1]: not drawn");
    if (!ap && !curves.closed.empty()) r.differences.push_back("closed trajectories found in the NR case");
    r.notes.push_back("trajectories: level curves of the derived J(chi, theta) (from analyze's H and N), marching squares on 481 x 321; closed/open from each curve's shape");
    r.notes.push_back("the dotted curve is the zero level of the derived dtheta/dT2");
    r.notes.push_back("the lines chi = 0 (J = 1/8 - Kt, the separatrix level) and chi = 1 (J = 1/8) are themselves level sets of J: the grid stops half a cell short of them");
    r.shows = std::string(ap ? "AP" : "NR") + " phase portrait in (theta, chi), Kt = " + num(kt, 3);

    std::ostringstream gp;
    gp << "set encoding utf8\nset title \"" << (panel == "left" ? "AP case" : "NR case") << ",  K̃ = " << num(kt, 2) << "\"\n";
    gp << "set xlabel 'phase difference θ (rad)'\nset ylabel 'χ = b^2/N (dimensionless)'\n";
    gp << "set xrange [-pi:pi]\nset yrange [-0.02:1.02]\n" << pi_tics();
    gp << "set key outside below center horizontal maxcols 3 spacing 1.1 width 1\n";
    std::vector<std::string> plots;
    auto d = [&](const std::string& f) { return quoted_panel_data(name, f); };
    add_portrait_curve_plots(plots, name, curves, curves.separatrix.empty() ? "" : "lw 2.5 title 'separatrix J = " + num(sep.front(), 3) + " = 1/8 - K̃'");
    if (chi0line.rows()) plots.push_back(d("chi0") + " using 1:2 with lines lc 'red' lw 2.5 notitle");
    if (nzero) plots.push_back(d("dtheta0") + " using 1:2 with lines lc 'black' lw 2 dt 3 title 'dθ/dT_2 = 0'");
    if (saddles.rows()) plots.push_back(ringed_points_plot(d("saddles"), "2.6", "1.8", "red", "'saddle points'"));
    if (centres.rows()) plots.push_back(ringed_points_plot(d("centres"), "2.6", "1.8", "blue", "\"centre (paper: 'node')\""));
    write_plot_command(gp, plots);
    finish_panel(ctx, r, PlotScript{name, 1000, 700, gp.str()}, files, start);
    return r;
}

// ---- the runs of fig:PortraitPhaseCalc and fig:evoltimedata ----------------------------

struct TheoryOrbit {
    double chi0 = 0, J = 0;
    double period_T2 = NAN;
    double chi_max = 0, chi_min = 1;
    bool open = false;
    numeric::Trajectory path;  // one period (or what was integrated)
};

TheoryOrbit theory_orbit(const WellModel& m, double kt, double chi0, double horizon = 300) {
    TheoryOrbit o;
    o.chi0 = chi0;
    o.J = m.j(0, chi0, kt);
    const std::vector<double> p{kt};
    for (double T = horizon; T <= 8 * horizon; T *= 2) {
        const std::size_t n = static_cast<std::size_t>(T * 5) + 1;  // maxima by parabolic interpolation
        numeric::Trajectory tr = integrate_uniform(m.reduced, p, {chi0, 0.0}, T, n, 1e-10, 1e-13, "reduced");
        const auto chi = tr.component(0);
        const auto peaks = maxima_times(tr.t, chi, 0.5);
        if (peaks.size() >= 3 || T * 2 > 8 * horizon) {
            o.period_T2 = mean_spacing(peaks);
            o.chi_max = *std::max_element(chi.begin(), chi.end());
            o.chi_min = *std::min_element(chi.begin(), chi.end());
            const auto th = tr.component(1);
            o.open = *std::max_element(th.begin(), th.end()) - *std::min_element(th.begin(), th.end()) > 2 * pi;
            o.path = std::move(tr);
            break;
        }
    }
    return o;
}

struct FullRun {
    double chi0 = 0;
    double eps = 0.224;
    numeric::Trajectory tr;
    Demodulated zx, zy;
    std::vector<double> t, chi, theta;  // the slow variables measured on the full solution
    double period_t = NAN, chi_max = 0;
    double J_mean = 0, J_min = 1e300, J_max = -1e300;
    bool open = false;
    double theta_unwrapped_span = 0;
};

FullRun full_run(const WellModel& m, double kt, double eps, double chi0, double t_end) {
    FullRun f;
    f.chi0 = chi0;
    f.eps = eps;
    const std::size_t per = 32;
    const std::size_t periods = static_cast<std::size_t>(std::ceil(t_end / (2 * pi)));
    // App. B with zero phases: x = y = 0, x' = 2 eps sqrt(1 - chi0), y' = 2 eps sqrt(chi0).
    const std::vector<double> y0{0, 2 * eps * std::sqrt(1 - chi0), 0, 2 * eps * std::sqrt(chi0)};
    f.tr = integrate_uniform(m.full, {eps, kt}, y0, periods * 2 * pi, periods * per + 1, 1e-11, 1e-14, "FuscoExact");
    f.zx = demodulate(f.tr, 0, 1.0, 2 * eps, per);
    f.zy = demodulate(f.tr, 1, 1.0, 2 * eps, per);
    double unwrapped = 0, prev = 0;
    for (std::size_t i = 0; i < f.zx.t.size(); ++i) {
        const double a2 = std::norm(f.zx.z[i]), b2 = std::norm(f.zy.z[i]);
        const double chi = b2 / (a2 + b2);
        const double th = std::arg(f.zy.z[i] * f.zy.z[i] / (f.zx.z[i] * f.zx.z[i]));
        if (i > 0) unwrapped += wrap(th - prev);
        prev = th;
        f.theta_unwrapped_span = std::max(f.theta_unwrapped_span, std::abs(unwrapped));
        f.t.push_back(f.zx.t[i]);
        f.chi.push_back(chi);
        f.theta.push_back(th);
        f.chi_max = std::max(f.chi_max, chi);
        const double J = m.j(th, chi, kt);
        f.J_mean += J;
        f.J_min = std::min(f.J_min, J);
        f.J_max = std::max(f.J_max, J);
    }
    if (!f.t.empty()) f.J_mean /= static_cast<double>(f.t.size());
    f.open = f.theta_unwrapped_span > 2 * pi;
    return f;
}

// (theta, chi) rows with a break where theta wraps.
void add_wrapped(DataTable& t, const std::vector<double>& th, const std::vector<double>& chi, std::size_t stride = 1) {
    double prev = NAN;
    for (std::size_t i = 0; i < th.size(); i += stride) {
        const double w = wrap(th[i]);
        if (std::isfinite(prev) && std::abs(w - prev) > pi) t.gap();
        t.row({w, chi[i]});
        prev = w;
    }
    t.gap();
}

const char* palette(std::size_t k) {
    static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
    return colours[k % 8];
}

std::vector<FigureRecord> calc_and_evol(Context& ctx, const WellModel& m) {
    const double kt = 0.158, eps = 0.224;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<double> chi0s{0.8, 0.64, 0.48, 0.32, 0.16, 0.001};
    const std::vector<double> paper_J{0.013, -0.047, -0.082, -0.091, -0.075, -0.034};
    double j_sep = NAN;
    for (const auto& p : chi_points(m, kt)) {
        if (p.kind == "saddle" && p.chi >= 0 && p.chi <= 1) j_sep = p.J;
    }
    // The separatrix's largest chi (on theta = 0).
    const double chi_sep_max = upper_root([&](double c) { return m.j(0, c, kt); }, j_sep, 1 - 1e-9);

    // ---- top: trajectories, theory (the reduced flow) and numerics ----
    std::vector<TheoryOrbit> theory;
    std::vector<FullRun> runs;
    for (double c : chi0s) {
        theory.push_back(theory_orbit(m, kt, c));
        const double T_t = theory.back().period_T2 / (eps * eps);
        runs.push_back(full_run(m, kt, eps, c, 2.3 * T_t + 4 * pi));
    }
    // The zoom points of fig:evoltimedata on the runs with the caption's J (chi0 = 0.48, 0.001).
    struct Zoom {
        double t = 0, theta = 0, chi = 0;
    };
    auto zoom_of = [&](const FullRun& f, double first_period_t) {
        Zoom z;
        double best = -1;
        for (std::size_t i = 0; i < f.t.size(); ++i) {
            if (f.t[i] > first_period_t) break;
            if (std::abs(f.theta[i]) > best) {
                best = std::abs(f.theta[i]);
                z = {f.t[i], f.theta[i], f.chi[i]};
            }
        }
        return z;
    };

    std::vector<FigureRecord> out;
    FigureRecord top = paper_record(ctx, m.system, "fig:PortraitPhaseCalc", "top", "PortraitPhaseCalc_top");
    FigureRecord bottom = paper_record(ctx, m.system, "fig:PortraitPhaseCalc", "bottom", "PortraitPhaseCalc_bottom");
    std::vector<std::string> top_files, bottom_files;
    nlohmann::json per = nlohmann::json::array();
    DataTable squares({"theta", "chi"});
    std::ostringstream plot_top;
    plot_top << "plot ";
    for (std::size_t k = 0; k < chi0s.size(); ++k) {
        const auto& th = theory[k];
        const auto& f = runs[k];
        DataTable dt({"theta", "chi"}), dn({"theta", "chi"});
        add_wrapped(dt, th.path.component(1), th.path.component(0));
        add_wrapped(dn, f.theta, f.chi, 4);
        const std::string ft = "PortraitPhaseCalc_top_theory_" + std::to_string(k) + ".dat";
        const std::string fn = "PortraitPhaseCalc_top_numerics_" + std::to_string(k) + ".dat";
        dt.write(ctx.data / ft);
        dn.write(ctx.data / fn);
        top_files.push_back(ft);
        top_files.push_back(fn);
        const bool closed_theory = th.J < j_sep;
        const double rounded = std::round(th.J * 1000) / 1000;
        const bool j_agrees = std::abs(rounded - paper_J[k]) < 1e-9;
        nlohmann::json e{{"chi0", chi0s[k]},
                         {"J_derived", th.J},
                         {"J_paper", paper_J[k]},
                         {"J_agrees_to_printed_digits", j_agrees},
                         {"closed_theory", closed_theory},
                         {"open_numerics", f.open},
                         {"J_numerics_mean", f.J_mean},
                         {"J_numerics_range", {f.J_min, f.J_max}},
                         {"chi_at_first_window_numerics", f.chi.empty() ? NAN : f.chi.front()},
                         {"period_t_theory", th.period_T2 / (eps * eps)},
                         {"period_T2_theory", th.period_T2},
                         {"chi_max_theory", th.chi_max}};
        // The period measured on the full solution.
        const auto peaks = maxima_times(f.t, f.chi, 0.5 * th.period_T2 / (eps * eps));
        runs[k].period_t = mean_spacing(peaks);
        e["period_t_numerics"] = runs[k].period_t;
        e["chi_max_numerics"] = f.chi_max;
        per.push_back(e);
        compare(top, "J of the trajectory chi0 = " + num(chi0s[k], 3) + ", theta0 = 0", num(paper_J[k], 3), num(th.J, 4), j_agrees);
        compare(top, "chi0 = " + num(chi0s[k], 3) + ": amplitude equations (dotted) against eq:FuscoExact (solid), closed or open", "the same ('a very good agreement')",
                std::string(closed_theory ? "closed" : "open") + " / " + (f.open ? "open" : "closed"), closed_theory != f.open);
        if (!j_agrees) {
            top.differences.push_back("chi0 = " + num(chi0s[k], 3) + ": the derived J(chi0, theta0 = 0) = " + num(th.J, 5) + " rounds to " + num(rounded, 3) + ", the caption prints J = " + num(paper_J[k], 3));
        }
        if (closed_theory == f.open) {
            top.differences.push_back("chi0 = " + num(chi0s[k], 3) + ": the amplitude equations give a" + std::string(closed_theory ? " closed" : "n open") + " trajectory (J = " + num(th.J, 5) + " vs separatrix " + num(j_sep, 5) + "), the full solution at eps = 0.224 an " + std::string(f.open ? "open" : "closed") + " one");
        }
        plot_top << (k ? ", \\\n     " : "") << quote("data/" + ft) << " using 1:2 with lines lc rgb '" << palette(k) << "' lw 2 dt 3 notitle";
        plot_top << ", \\\n     " << quote("data/" + fn) << " using 1:2 with lines lc rgb '" << palette(k) << "' lw 1.5 title \"χ_0 = " << num(chi0s[k], 3)
                 << ", J = " << num(th.J, 3) << " (paper " << num(paper_J[k], 3) << ")" << (closed_theory ? "" : ", open") << "\"";
    }
    std::vector<Zoom> zooms;
    for (std::size_t k : {std::size_t{2}, std::size_t{5}}) {
        const Zoom z = zoom_of(runs[k], theory[k].period_T2 / (eps * eps));
        zooms.push_back(z);
        squares.row({z.theta, z.chi});
    }
    squares.write(ctx.data / "PortraitPhaseCalc_top_squares.dat");
    top_files.push_back("PortraitPhaseCalc_top_squares.dat");
    plot_top << ", \\\n     " << quote("data/PortraitPhaseCalc_top_squares.dat") << " using 1:2 with points pt 5 ps 2 lc 'black' title 'zooms of fig. evoltimedata'\n";
    top.measured = {{"Kt", kt}, {"eps", eps}, {"theta0", 0}, {"separatrix_J", j_sep}, {"trajectories", per},
                    {"J", m.J_text}, {"J_equals_eq:valJ", m.J_matches_paper}};
    top.notes.push_back("initial conditions (App. B, eq:condinitadim, zero phases): x = y = 0, x' = 2 eps sqrt(1 - chi0), y' = 2 eps sqrt(chi0), so eps^2 = (x'^2 + y'^2)/4 and N = 1; with x = 2 eps a cos(t + phi) the phases are phi0 = psi0 = -pi/2, with the paper's x = 2 eps a sin(t + phi) they vanish: theta0 = 2(psi0 - phi0) = 0 either way (and for either sign of y'(0), theta being twice a phase difference)");
    top.notes.push_back("numerics (solid): eq:FuscoExact as the spec writes it (K = eps^2 Kt), rkf78 rtol 1e-11; chi and theta measured by demodulation: Z_x = (x - i x') exp(-i t)/(2 eps) averaged over one period, likewise Z_y; chi = |Z_y|^2/(|Z_x|^2 + |Z_y|^2), theta = arg(Z_y^2/Z_x^2) (App. C's eq:thetanum)");
    top.notes.push_back("theory (dotted): the derived reduced flow (dchi/dT2, dtheta/dT2) at N = 1 from (chi0, 0), i.e. the level curve J = J(chi0, 0) of eq:equaphase");
    top.shows = "phase trajectories in (theta, chi), theory dotted and full numerics solid, Kt = 0.158, eps = 0.224";

    std::ostringstream gt;
    gt << "set encoding utf8\nset title \"Phase trajectories, K̃ = 0.158, ε = 0.224, θ_0 = 0\\ndotted: amplitude equations; solid: eq:FuscoExact\" font ',12'\n";
    gt << "set xlabel 'phase difference θ (rad)'\nset ylabel 'χ (dimensionless)'\nset xrange [-pi:pi]\nset yrange [0:1]\n" << pi_tics();
    gt << "set key outside right top vertical font ',11' spacing 1.15 width -4\n" << plot_top.str();
    top.compute_s = seconds_since(start);
    finish(ctx, top, PlotScript{top.name, 1100, 700, gt.str()}, top_files);
    out.push_back(top);

    // ---- bottom: the slow period against chi_max ----
    std::vector<double> sweep;
    for (int k = 0; k < 14; ++k) sweep.push_back(std::pow(10.0, -6 + 5.5 * k / 13));   // 1e-6 .. 0.3
    for (int k = 1; k <= 10; ++k) sweep.push_back(0.3 + (chi_sep_max - 0.02 - 0.3) * k / 10);
    for (int k = 0; k < 8; ++k) {
        const double off = std::pow(10.0, -5 + 3.3 * k / 7);
        sweep.push_back(chi_sep_max - off);
        sweep.push_back(chi_sep_max + off);
    }
    for (int k = 1; k <= 10; ++k) sweep.push_back(chi_sep_max + 0.02 + (0.999 - chi_sep_max - 0.02) * k / 10);
    std::sort(sweep.begin(), sweep.end());
    DataTable ds({"chi_max", "period_t", "J", "chi0"});
    nlohmann::json jsweep = nlohmann::json::array();
    std::vector<std::array<double, 4>> closed_branch, open_branch;
    for (double c : sweep) {
        const TheoryOrbit o = theory_orbit(m, kt, c);
        if (std::isfinite(o.period_T2)) (o.J < j_sep ? closed_branch : open_branch).push_back({o.chi_max, o.period_T2 / (eps * eps), o.J, c});
        jsweep.push_back({{"chi0", c}, {"J", o.J}, {"J_minus_separatrix", o.J - j_sep}, {"chi_max", o.chi_max}, {"period_T2", o.period_T2}, {"open", o.J >= j_sep}});
    }
    // Each branch by chi_max (a closed orbit is met twice on theta = 0, at chi0 and at its partner).
    for (auto* branch : {&closed_branch, &open_branch}) {
        std::sort(branch->begin(), branch->end());
        for (const auto& row : *branch) ds.row({row[0], row[1], row[2], row[3]});
        ds.gap();
    }
    DataTable dp({"chi_max_theory", "period_theory", "chi_max_numerics", "period_numerics", "k"});
    for (std::size_t k = 0; k < chi0s.size(); ++k) dp.row({theory[k].chi_max, theory[k].period_T2 / (eps * eps), runs[k].chi_max, runs[k].period_t, static_cast<double>(k)});
    for (std::size_t k = 0; k < chi0s.size(); ++k) {
        const double tt = theory[k].period_T2 / (eps * eps), tn = runs[k].period_t;
        compare(bottom, "slow period T, chi0 = " + num(chi0s[k], 3) + ": eq:FuscoExact against the amplitude equations (taken as within 5%)", "the same ('an excellent agreement')",
                num(tn, 4) + " / " + num(tt, 4) + " (" + (std::isfinite(tn / tt) ? num(100 * (tn / tt - 1), 2) + "%" : std::string("no period measured")) + ")", within(tn, tt, 0.05));
    }
    {
        // The period along each branch of the sweep, ordered by J: on both branches chi_max (on
        // theta = 0, where dchi/dT2 vanishes) grows with J, and J is exact where the sampled
        // chi_max of orbits near the separatrix is not (they all reach 0.6840 to 4 digits).
        auto by_J = [](std::vector<std::array<double, 4>> b) {
            std::sort(b.begin(), b.end(), [](const auto& u, const auto& v) { return u[2] < v[2]; });
            return b;
        };
        const auto cb = by_J(closed_branch), ob = by_J(open_branch);
        auto monotone = [](const std::vector<std::array<double, 4>>& b, int sign) {
            for (std::size_t i = 1; i < b.size(); ++i) {
                if (sign * (b[i][1] - b[i - 1][1]) < -1e-3 * b[i][1]) return false;
            }
            return b.size() >= 3;
        };
        const bool closed_up = monotone(cb, 1), open_down = monotone(ob, -1);
        auto ends = [](const std::vector<std::array<double, 4>>& b) {
            return b.empty() ? std::string("none")
                             : "T = " + num(b.front()[1], 4) + " at chi_max = " + num(b.front()[0], 4) + " ... " + num(b.back()[1], 4) + " at " + num(b.back()[0], 4) + " (" +
                                   std::to_string(b.size()) + " orbits of the sweep, ordered by J)";
        };
        compare(bottom, "T against chi_max, closed trajectories", "increasing", std::string(closed_up ? "increasing: " : "not monotone: ") + ends(cb), closed_up);
        compare(bottom, "T against chi_max, open trajectories", "decreasing", std::string(open_down ? "decreasing: " : "not monotone: ") + ends(ob), open_down);
        double near_T = 0, near_dj = 0, far_T = 1e300;
        for (const auto* b : {&closed_branch, &open_branch}) {
            for (const auto& row : *b) {
                if (row[1] > near_T) {
                    near_T = row[1];
                    near_dj = row[2] - j_sep;
                }
                far_T = std::min(far_T, row[1]);
            }
        }
        compare(bottom, "T at the separatrix", "diverges",
                "T = " + num(near_T, 4) + " at J - J_sep = " + num(near_dj, 2) + ", " + num(near_T / far_T, 3) + " times the shortest period of the sweep (growing like log 1/|J - J_sep|)",
                near_T > 3 * far_T && std::abs(near_dj) < 1e-4);
        compare(bottom, "largest chi on the separatrix", "1 - 2K̃ = " + num(1 - 2 * kt, 4), num(chi_sep_max, 6), std::abs(chi_sep_max - (1 - 2 * kt)) < 1e-6);
    }
    ds.write(ctx.data / "PortraitPhaseCalc_bottom_sweep.dat");
    dp.write(ctx.data / "PortraitPhaseCalc_bottom_points.dat");
    bottom_files = {"PortraitPhaseCalc_bottom_sweep.dat", "PortraitPhaseCalc_bottom_points.dat"};
    bottom.measured = {{"Kt", kt}, {"eps", eps}, {"separatrix_J", j_sep}, {"separatrix_chi_max", chi_sep_max}, {"paper_separatrix_chi_max_1-2Kt", 1 - 2 * kt},
                       {"trajectories", per}, {"theory_sweep", jsweep}};
    bottom.notes.push_back("theory (crosses and gray line): the period of the derived reduced flow from (chi0, 0), time between successive maxima of chi, in t = T2/eps^2; the gray line sweeps chi0 towards the separatrix from both sides");
    bottom.notes.push_back("numerics (open circles): the time between successive maxima of chi(t) measured on the full solution");
    bottom.shows = "slow period against chi_max: numerics (circles), amplitude equations (crosses), divergence at the separatrix";
    std::ostringstream gb;
    gb << "set encoding utf8\nset title 'Slow period against the largest χ, K̃ = 0.158, ε = 0.224'\n";
    gb << "set xlabel 'χ_{max} (dimensionless)'\nset ylabel 'slow period T (dimensionless time t)'\n";
    gb << "set xrange [0:1]\nset yrange [0:*]\nset key outside below center horizontal Left reverse noopaque nobox\n";
    gb << "set arrow 1 from " << chi_sep_max << ", graph 0 to " << chi_sep_max << ", graph 1 nohead lc 'red' dt 2 lw 1.5\n";
    gb << "set label 1 'separatrix, χ_{max} = " << num(chi_sep_max, 3) << "' at " << chi_sep_max + 0.01 << ", graph 0.95 left tc 'red'\n";
    gb << "plot " << quote("data/PortraitPhaseCalc_bottom_sweep.dat") << " using 1:2 with linespoints lc rgb '#999999' pt 7 ps 0.4 lw 1 title 'amplitude equations, χ_0 sweep'";
    for (std::size_t k = 0; k < chi0s.size(); ++k) {
        gb << ", \\\n     " << quote("data/PortraitPhaseCalc_bottom_points.dat") << " every ::" << k << "::" << k << " using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '" << palette(k) << "' " << (k == 0 ? "title 'amplitude equations (crosses)'" : "notitle");
        gb << ", \\\n     " << quote("data/PortraitPhaseCalc_bottom_points.dat") << " every ::" << k << "::" << k << " using 3:4 with points pt 6 ps 2.5 lw 2 lc rgb '" << palette(k) << "' " << (k == 0 ? "title 'eq:FuscoExact (open circles)'" : "notitle");
    }
    gb << "\n";
    bottom.compute_s = seconds_since(start);
    finish(ctx, bottom, PlotScript{bottom.name, 1000, 700, gb.str()}, bottom_files);
    out.push_back(bottom);
    ctx.progress("figures: PortraitPhaseCalc done");

    // ---- fig:evoltimedata ----
    struct Evol {
        std::string panel;
        double chi0;
        std::string why;
    };
    const std::vector<Evol> evols{{"upper", 0.52, "chi0 as printed in the caption (upper plot)"},
                                  {"lower", 0.999, "chi0 as printed in the caption (lower plot)"},
                                  {"upper_by_J", 0.48, "the chi0 of fig:PortraitPhaseCalc with the caption's J = -0.082"},
                                  {"lower_by_J", 0.001, "the chi0 of fig:PortraitPhaseCalc with the caption's J = -0.034"}};
    for (const auto& ev : evols) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::string name = "evoltimedata_" + ev.panel;
        FigureRecord r = paper_record(ctx, m.system, "fig:evoltimedata", ev.panel, name);
        const TheoryOrbit th = theory_orbit(m, kt, ev.chi0);
        const double T_t = th.period_T2 / (eps * eps);
        const double t_end = 2 * T_t;
        const FullRun f = full_run(m, kt, eps, ev.chi0, t_end + 4 * pi);
        const numeric::Trajectory red = integrate_uniform(m.reduced, {kt}, {ev.chi0, 0.0}, eps * eps * t_end, 4001, 1e-11, 1e-14, "reduced");
        const Zoom z2 = zoom_of(f, T_t);
        DataTable dxy({"t", "x", "y"}), denv({"t", "x_amp", "y_amp"});
        for (std::size_t i = 0; i < f.tr.t.size(); i += 2) {
            if (f.tr.t[i] > t_end) break;
            dxy.row({f.tr.t[i], f.tr.at(i, 0), f.tr.at(i, 2)});
        }
        for (std::size_t i = 0; i < red.t.size(); ++i) {
            const double chi = red.at(i, 0);
            denv.row({red.t[i] / (eps * eps), 2 * eps * std::sqrt(std::max(0.0, 1 - chi)), 2 * eps * std::sqrt(std::max(0.0, chi))});
        }
        const double w1a = 0, w1b = 3 * 2 * pi;
        const double w2a = std::max(0.0, z2.t - 1.5 * 2 * pi), w2b = w2a + 3 * 2 * pi;
        DataTable dz({"t", "x", "y"});  // the zoom windows at full sampling (32 per period)
        for (std::size_t i = 0; i < f.tr.t.size(); ++i) {
            const double t = f.tr.t[i];
            if ((t >= w1a && t <= w1b) || (t >= w2a && t <= w2b)) dz.row({t, f.tr.at(i, 0), f.tr.at(i, 2)});
            else if (i > 0 && ((f.tr.t[i - 1] >= w1a && f.tr.t[i - 1] <= w1b) || (f.tr.t[i - 1] >= w2a && f.tr.t[i - 1] <= w2b))) dz.gap();
        }
        dxy.write(ctx.data / (name + "_xy.dat"));
        denv.write(ctx.data / (name + "_envelopes.dat"));
        dz.write(ctx.data / (name + "_zoom.dat"));
        const double J = th.J;
        const bool closed = J < j_sep;
        r.measured = {{"Kt", kt},
                      {"eps", eps},
                      {"chi0", ev.chi0},
                      {"J_derived", J},
                      {"separatrix_J", j_sep},
                      {"closed_theory", closed},
                      {"open_numerics", f.open},
                      {"period_t_theory", T_t},
                      {"zoom_2", {{"t", z2.t}, {"theta", z2.theta}, {"chi", z2.chi}, {"phase_difference_theta/2", z2.theta / 2}}},
                      {"why_this_chi0", ev.why}};
        if (ev.panel == "upper") {
            r.measured["paper"] = {{"chi0", 0.52}, {"J", -0.082}, {"trajectory", "open"}, {"right_zoom", "quadrature, theta = pi"}};
            r.differences.push_back("the caption prints chi0 = 0.52 with J = -0.082; the derived J(0.52, 0) = " + num(J, 4) + " (J = -0.082 is chi0 = 0.48, drawn in evoltimedata_upper_by_J; 0.52 = 1 - 0.48, as if x and y were exchanged)");
            if (closed) r.differences.push_back("the caption calls the upper trajectory open; J = " + num(J, 4) + " < separatrix " + num(j_sep, 4) + ": closed for the amplitude equations" + std::string(f.open ? " (open in the full numerics)" : ", and closed in the full numerics"));
        } else if (ev.panel == "lower") {
            r.measured["paper"] = {{"chi0", 0.999}, {"J", -0.034}, {"trajectory", "closed"}, {"centre_zoom", "phase difference < pi/2"}};
            r.differences.push_back("the caption prints chi0 = 0.999 with J = -0.034; the derived J(0.999, 0) = " + num(J, 4) + " (J = -0.034 is chi0 = 0.001, drawn in evoltimedata_lower_by_J; 0.999 = 1 - 0.001)");
            if (!closed) r.differences.push_back("chi0 = 0.999 gives an open trajectory (J = " + num(J, 4) + " > separatrix " + num(j_sep, 4) + "), the caption says closed");
        } else if (ev.panel == "upper_by_J") {
            r.measured["paper"] = {{"J", -0.082}, {"trajectory", "open"}, {"right_zoom", "quadrature, theta = pi"}};
            if (closed && !f.open) r.differences.push_back("J = " + num(J, 4) + " < separatrix " + num(j_sep, 4) + ": a closed trajectory (amplitude equations and full numerics alike; max |theta| = " + num(std::abs(z2.theta), 3) + "), the caption calls it open with theta = pi");
        } else {
            r.measured["paper"] = {{"J", -0.034}, {"trajectory", "closed"}, {"centre_zoom", "phase difference < pi/2"}};
            if (closed == f.open) r.differences.push_back("J = " + num(J, 5) + " is " + num(j_sep - J, 2) + " below the separatrix " + num(j_sep, 4) + ": closed for the amplitude equations, but the full solution at eps = 0.224 runs open (theta winds)");
        }
        {
            const bool paper_open = ev.panel == "upper" || ev.panel == "upper_by_J";
            const std::string printed_J = paper_open ? "-0.082" : "-0.034";
            compare(r, "J of chi0 = " + num(ev.chi0, 3) + ", theta0 = 0", printed_J, num(J, 4), agrees_to_printed(J, printed_J));
            const std::string topo = std::string(closed ? "closed" : "open") + " (amplitude equations), " + (f.open ? "open" : "closed") + " (eq:FuscoExact)";
            compare(r, "trajectory in fig:PortraitPhaseCalc", paper_open ? "open" : "closed", topo, paper_open ? (!closed && f.open) : (closed && !f.open));
            if (paper_open) {
                compare(r, "right-hand zoom: theta (quadrature; taken as within 5% of pi)", "pi", "largest |theta| of the first slow period: " + num(std::abs(z2.theta), 3),
                        std::abs(std::abs(z2.theta) - pi) <= 0.05 * pi);
            } else {
                compare(r, "centre zoom: phase difference theta/2", "< pi/2", "largest |theta|/2 of the first slow period: " + num(std::abs(z2.theta) / 2, 3),
                        std::abs(z2.theta) / 2 < pi / 2 - 0.05);
            }
        }
        r.notes.push_back(ev.why);
        r.notes.push_back("x(t), y(t): eq:FuscoExact, x = y = 0, x' = 2 eps sqrt(1 - chi0), y' = 2 eps sqrt(chi0); dashed: +-2 eps sqrt(1 - chi(T2)) (magenta) and +-2 eps sqrt(chi(T2)) (cyan) from the derived reduced flow");
        r.notes.push_back("zooms: t in [0, 6 pi] and 3 periods around the largest |theta| of the first slow period (measured on the full solution); y on the right-hand axis of the zooms");
        r.shows = "x(t) blue, y(t) red, amplitude-equation envelopes dashed, zooms on the phase relation, chi0 = " + num(ev.chi0, 3);

        std::ostringstream g;
        g << "set encoding utf8\nset multiplot\n";
        g << "set style line 1 lc rgb '#0050d0' lw 1\nset style line 2 lc rgb '#e00000' lw 1\n";
        // The zooms.
        auto zoom = [&](double a, double b, double ox, const std::string& title) {
            g << "set origin " << ox << ",0.60\nset size 0.48,0.40\n";
            g << "set title " << quote(title) << " font ',11'\nset xrange [" << a << ":" << b << "]\nset xlabel 't' offset 0,0.5\nset xtics 5 font ',11'\n";
            g << "set ylabel 'x' tc rgb '#0050d0' offset 1,0\nset y2label 'y' tc rgb '#e00000' offset -1,0\nset ytics nomirror tc rgb '#0050d0' font ',10'\nset y2tics tc rgb '#e00000' font ',10'\nset autoscale y\nset autoscale y2\nunset key\n";
            g << "plot " << quote("data/" + name + "_zoom.dat") << " using 1:2 with lines ls 1 lw 1.5 axes x1y1, '' using 1:3 with lines ls 2 lw 1.5 axes x1y2\n";
            g << "unset y2tics\nunset y2label\nset ytics mirror tc default\n";
        };
        zoom(w1a, w1b, 0.01, "zoom 1: t = 0, θ = 0 (in phase)");
        zoom(w2a, w2b, 0.51, "zoom 2: θ = " + num(z2.theta, 3) + ", θ/2 = " + num(z2.theta / 2, 3) + " rad");
        g << "set origin 0,0\nset size 1,0.60\n";
        g << "set title \"χ_0 = " << num(ev.chi0, 3) << ",  J = " << num(J, 4) << " (" << (closed ? "closed" : "open") << " for the amplitude equations"
          << (f.open != !closed ? std::string("; ") + (f.open ? "open" : "closed") + " in the full numerics" : "") << "),  K̃ = 0.158, ε = 0.224\" font ',12'\n";
        g << "set xrange [0:" << t_end << "]\nset autoscale y\nset xlabel 'time t (dimensionless)' offset 0,0\nset ylabel 'x, y (dimensionless)' tc default offset 0,0\nset ytics mirror tc default font ',12'\nset xtics autofreq font ',12'\n";
        g << "set key outside right top vertical font ',11'\n";
        g << "set object 1 rect from " << w1a << ", graph 0 to " << w1b << ", graph 1 behind fc rgb '#e8e8e8' fs solid 1.0 noborder\n";
        g << "set object 2 rect from " << w2a << ", graph 0 to " << w2b << ", graph 1 behind fc rgb '#e8e8e8' fs solid 1.0 noborder\n";
        g << "set label 11 'zoom 1' at " << w1b << ", graph 0.95 left font ',10'\nset label 12 'zoom 2' at " << w2b << ", graph 0.95 left font ',10'\n";
        g << "plot " << quote("data/" + name + "_xy.dat") << " using 1:2 with lines ls 1 title 'x(t)', '' using 1:3 with lines ls 2 title 'y(t)', \\\n"
          << "     " << quote("data/" + name + "_envelopes.dat") << " using 1:2 with lines lc rgb 'magenta' lw 2 dt 2 title 'x amplitude (ampl. eq.)', '' using 1:(-$2) with lines lc rgb 'magenta' lw 2 dt 2 notitle, \\\n"
          << "     '' using 1:3 with lines lc rgb 'cyan' lw 2 dt 2 title 'y amplitude (ampl. eq.)', '' using 1:(-$3) with lines lc rgb 'cyan' lw 2 dt 2 notitle\n";
        g << "unset multiplot\n";
        r.compute_s = seconds_since(t0);
        finish(ctx, r, PlotScript{name, 1100, 850, g.str()}, {name + "_xy.dat", name + "_envelopes.dat", name + "_zoom.dat"});
        out.push_back(std::move(r));
    }
    ctx.progress("figures: evoltimedata done");
    return out;
}

}  // namespace

void well_tasks(const SystemModel& sm, std::vector<Task>& tasks) {
    auto m = std::make_shared<WellModel>();
    const Analysis& a = sm.analysis;
    const ReducedForm& red = a.reduced;
    if (!red.found || !red.has_chi || a.autonomous.amps.size() != 2 || red.theta_coefficients.size() != 2 || red.theta_coefficients[1] == 0) {
        throw std::runtime_error("figures: dimer_well: analyze gave no reduced (chi, theta) form");
    }
    const GiNaC::ex kt = sm.spec.symbols.at("Kt");
    const GiNaC::ex chi = red.chi, theta = red.theta;
    const std::vector<GiNaC::ex> vars{theta, chi, kt};
    GiNaC::ex echi, etheta;
    for (const auto& eq : red.chi_equations) {
        const GiNaC::ex rhs = eq.rhs.subs(red.norm == 1);
        if (eq.symbol.is_equal(chi)) echi = rhs;
        if (eq.symbol.is_equal(theta)) etheta = rhs;
    }
    m->system = sm.spec.name;
    m->dchi = CompiledExpr(echi, vars);
    m->dtheta = CompiledExpr(etheta, vars);
    m->reduced = CompiledSystem({echi, etheta}, {chi, theta}, {kt});
    m->full = sm.full;
    // J from the derived H and N = 2|A|^2 + 2|B|^2 (analyze's Noether charge, weight 2):
    // on a^2 = 1 - chi, b^2 = chi (the paper's N = a^2 + b^2 = 1), phi_A = 0, phi_B = theta / k_B.
    const auto& A = a.autonomous.amps[0];
    const auto& B = a.autonomous.amps[1];
    const GiNaC::ex kb = red.theta_coefficients[1];
    const GiNaC::exmap on{{A.a, GiNaC::sqrt(1 - chi)},
                          {A.ab, GiNaC::sqrt(1 - chi)},
                          {B.a, GiNaC::sqrt(chi) * GiNaC::exp(GiNaC::I * theta / kb)},
                          {B.ab, GiNaC::sqrt(chi) * GiNaC::exp(-GiNaC::I * theta / kb)}};
    const GiNaC::ex H = exponentials_to_trig(invariant(a, "H").expression.subs(on, GiNaC::subs_options::no_pattern));
    const GiNaC::ex Nw = invariant(a, "N").expression.subs(on, GiNaC::subs_options::no_pattern).expand();  // = 2 (weight 2)
    const GiNaC::ex Np = (Nw / 2).normal();  // the paper's N = a^2 + b^2
    GiNaC::ex J = ((Np * Np / 2 - 2 * kt * Np - H) / 2).expand();
    if (!J.imag_part().expand().is_zero()) throw std::runtime_error("figures: dimer_well: J is not real");
    J = J.real_part().expand();
    const GiNaC::ex paper = GiNaC::numeric(1, 8) - chi * (1 - chi) * (1 + GiNaC::cos(theta)) / 4 - kt * (1 - chi);
    m->J_matches_paper = (J - paper).expand().is_zero();
    m->J = CompiledExpr(J, vars);
    m->J_text = ex_text(J);
    m->dchi_text = ex_text(echi);
    m->dtheta_text = ex_text(etheta);
    for (double v : {0.2, 0.7, 0.158}) m->fixed[v] = evaluate_fixed_points(a.fixed_points, {{kt, v}});
    tasks.push_back({{"PortraitPhaseTheo_left", "PortraitPhaseTheo_right"}, [m](Context& ctx) { return std::vector<FigureRecord>{portrait(ctx, *m, 0.2, "left"), portrait(ctx, *m, 0.7, "right")}; }});
    tasks.push_back({{"PortraitPhaseCalc_top", "PortraitPhaseCalc_bottom", "evoltimedata_upper", "evoltimedata_lower", "evoltimedata_upper_by_J", "evoltimedata_lower_by_J"},
                     [m](Context& ctx) { return calc_and_evol(ctx, *m); }});
}

}  // namespace secular::figures::detail
