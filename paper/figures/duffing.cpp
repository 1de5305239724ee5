// The figures of Sec. II (the parametrically forced Duffing oscillator, eq:pendulum):
// fig:portraitmathieu (a, b, c), fig:compaMathieu (left, right), fig:Tonguenonlin,
// fig:energtrans, and the Floquet chart of the Mathieu equation beyond the paper.
//
// Everything comes from the derivation of derivations/parametric_duffing.yaml: the polar
// form dR/dT1, dphi/dT1 and the Hamiltonian H of analyze (in polar form), its fixed points
// and their classification, its tongue in delta1, and the spec's full equation.
#include "plot/floquet_figures.h"
#include "plot/toolkit.h"
#include "paper/figures/paper_figures.h"
#include "paper/floquet_families.h"

#include "numeric/floquet.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>

namespace secular::figures::detail {

namespace {

constexpr double pi = std::numbers::pi;

struct DuffingModel {
    std::string system;
    numeric::LambdifiedExpr H;         // H(phi, R, delta1)
    numeric::LambdifiedExpr dR, dphi;  // the polar flow, same variables
    numeric::LambdifiedSystem polar;   // state (R, phi), parameter delta1
    numeric::LambdifiedSystem full;    // state (u, u'), parameters (eps, delta1)
    std::string H_text, dR_text, dphi_text;
    double tongue_lower = 0, tongue_upper = 0;  // in delta1
    std::string tongue_text;
    std::map<double, std::vector<FixedPointValue>> fixed;  // by delta1

    [[nodiscard]] double h(double phi, double R, double d1) const { return H({phi, R, d1}); }
    [[nodiscard]] std::pair<double, double> flow(double phi, double R, double d1) const {
        return {dphi({phi, R, d1}), dR({phi, R, d1})};
    }
};

struct PolarPoint {
    double R = 0, phi = 0;
    FixedPointType kind = FixedPointType::undetermined;
    double H = 0;
    double det = 0;
};

std::vector<PolarPoint> polar_points(const DuffingModel& m, double d1) {
    std::vector<PolarPoint> out;
    for (const auto& fp : m.fixed.at(d1)) {
        if (!fp.exists) continue;
        const double x = fp.values.at("x"), y = fp.values.at("y");
        PolarPoint p;
        p.R = std::hypot(x, y);
        p.phi = p.R > 0 ? std::atan2(y, x) : 0;
        p.kind = fp.kind;
        p.det = fp.det;
        p.H = m.h(p.phi, p.R, d1);
        out.push_back(p);
    }
    return out;
}

std::string gp_color(FixedPointType kind) { return kind == FixedPointType::saddle ? "red" : "blue"; }

// The largest root R of H(R, phi) = level at each phi: the branch R_+(phi).
std::vector<Point> upper_branch(const DuffingModel& m, double d1, double level, double r_max, int n) {
    std::vector<Point> pts;
    for (int i = 0; i < n; ++i) {
        const double phi = -pi + 2 * pi * i / (n - 1);
        const double r = upper_root([&](double R) { return m.h(phi, R, d1); }, level, r_max, 120);
        pts.push_back({phi, r});
    }
    return pts;
}

// ---- fig:portraitmathieu --------------------------------------------------------------

FigureRecord portrait(Context& ctx, const DuffingModel& m, double d1, const std::string& panel) {
    const auto start = std::chrono::steady_clock::now();
    const std::string name = "portraitmathieu_" + panel;
    FigureRecord r = paper_record(ctx, m.system, "fig:portraitmathieu", panel, name);
    const auto pts = polar_points(m, d1);
    auto H = [&](double phi, double R) { return m.h(phi, R, d1); };

    std::vector<double> sep_levels;
    std::vector<PolarPoint> saddles, centres;
    for (const auto& p : pts) {
        if (p.kind == FixedPointType::saddle) {
            saddles.push_back(p);
            add_distinct_level(sep_levels, p.H);
        } else {
            centres.push_back(p);
        }
    }
    double rfix = 0;
    for (const auto& p : pts) rfix = std::max(rfix, p.R);
    double rsep = 0;
    for (double s : sep_levels) {
        const double x = upper_root([&](double R) { return H(pi / 2, R); }, s, 3.0);
        if (std::isfinite(x)) rsep = std::max(rsep, x);
    }
    const double r_top = std::max({0.6, 1.3 * rfix, 1.2 * rsep});

    const bool green = panel == "b";
    const double h_green = 1e-4 / 6;
    PortraitInput in;
    in.invariant = H;
    in.flow = [&](double phi, double R) { return m.flow(phi, R, d1); };
    in.x0 = -pi;
    in.x1 = pi;
    in.y0 = 1e-3 * r_top;
    in.y1 = r_top;
    std::vector<Point> seeds;
    for (int k = 0; k < 11; ++k) seeds.push_back({pi / 2, r_top * (k + 0.5) / 11});
    for (int k = 0; k < 5; ++k) seeds.push_back({0, r_top * (k + 0.5) / 11});
    std::vector<double> avoid = sep_levels;
    for (const auto& c : centres) avoid.push_back(c.H);
    if (green) avoid.push_back(h_green);
    in.levels = seed_levels(H, seeds, avoid, 0.004);
    in.separatrix_levels = sep_levels;
    if (green) in.highlight_levels = {h_green};
    const PortraitCurves curves = trace_portrait(in);
    std::vector<std::string> files = write_portrait(ctx.data, name, in, curves);

    DataTable fs_saddle({"phi", "R"}), fs_centre({"phi", "R"}), origin({"phi", "R"});
    std::string origin_kind;  // printed, and compared with the paper's word
    std::optional<FixedPointType> origin_type;
    for (const auto& p : pts) {
        if (p.R < 1e-12) {
            origin_kind = to_string(p.kind);
            origin_type = p.kind;
            continue;
        }
        DataTable& t = p.kind == FixedPointType::saddle ? fs_saddle : fs_centre;
        t.row({p.phi, p.R});
        if (std::abs(std::abs(p.phi) - pi) < 1e-9) t.row({-p.phi, p.R});
    }
    origin.row({-0.99999 * pi, 0});  // inside the x range: gnuplot drops a segment whose ends are both out
    origin.row({0.99999 * pi, 0});
    fs_saddle.write(ctx.data / (name + "_saddles.dat"));
    fs_centre.write(ctx.data / (name + "_centres.dat"));
    origin.write(ctx.data / (name + "_origin.dat"));
    files.push_back(name + "_saddles.dat");
    files.push_back(name + "_centres.dat");
    files.push_back(name + "_origin.dat");

    // Measurements: where the separatrix passes, the H ranges of closed and open curves.
    nlohmann::json jfp = nlohmann::json::array();
    for (const auto& p : pts) {
        nlohmann::json f{{"R", p.R}, {"phi", p.phi}, {"H", p.H}, {"kind", to_string(p.kind)}};
        double dist = 1e300;
        for (const auto& s : curves.separatrix) {
            if (p.R < 1e-12) dist = std::min(dist, s.line.min_y() / r_top);
            else dist = std::min(dist, distance_to(s.line, {p.phi, p.R}, 2 * pi, r_top));
        }
        if (!curves.separatrix.empty() && p.kind == FixedPointType::saddle) f["separatrix_distance"] = dist;
        jfp.push_back(f);
    }
    r.measured["delta1"] = d1;
    r.measured["fixed_points"] = jfp;
    r.measured["separatrix_levels"] = sep_levels;
    r.measured["closed_H_range"] = level_range_json(curves.closed);
    r.measured["open_H_range"] = level_range_json(curves.open);
    r.measured["curves"] = {{"closed", curves.closed.size()}, {"open", curves.open.size()}, {"separatrix", curves.separatrix.size()}};
    r.measured["H"] = m.H_text;
    r.measured["flow"] = {{"dR/dT1", m.dR_text}, {"dphi/dT1", m.dphi_text}};

    // The paper's text (Sec. II.B) for this panel, against the tool.
    const double hnp = -(d1 + 0.5) * (d1 + 0.5) / 6, hsp = -(d1 - 0.5) * (d1 - 0.5) / 6;
    nlohmann::json paper;
    if (d1 < -0.5) {
        paper = {{"fixed_points", "A = 0 only, 'a node'"}, {"trajectories", "all open, R_+(phi), H > 0"}};
        if (origin_kind != "node") {
            r.differences.push_back("A = 0: the paper says 'a node' (for delta1 outside the tongue); the derived linearisation has trace 0 and det > 0: a " + origin_kind + " (a conservative flow has no nodes)");
        }
        if (!curves.closed.empty()) r.differences.push_back("closed curves found where the paper has only open ones");
    } else if (d1 < 0.5) {
        paper = {{"nodal_points", {{"R", std::sqrt((d1 + 0.5) / 3)}, {"phi", {"pi/2", "3pi/2"}}, {"H_NP", hnp}}},
                 {"separatrix", "H = 0 through A = 0"},
                 {"closed", {hnp, 0.0}}};
        for (const auto& c : centres) {
            if (std::abs(c.R - std::sqrt((d1 + 0.5) / 3)) > 1e-9 || std::abs(c.H - hnp) > 1e-9) {
                r.differences.push_back("a centre at R = " + num(c.R, 6) + ", H = " + num(c.H, 6) + " where the paper has R = " + num(std::sqrt((d1 + 0.5) / 3), 6) + ", H_NP = " + num(hnp, 6));
            }
        }
        for (const auto& c : centres) {
            if (c.R > 1e-12 && c.phi > 0) r.differences.push_back("the paper's 'nodal points' at phi = pi/2 and 3pi/2 are " + to_string(c.kind) + "s of the derived flow (trace 0, det " + num(c.det, 4) + " > 0); 3pi/2 is drawn as -pi/2 on [-pi, pi]");
        }
    } else {
        paper = {{"saddle_points", {{"R", std::sqrt((d1 - 0.5) / 3)}, {"phi", {"0", "pi"}}, {"H_SP", hsp}}},
                 {"nodal_points", {{"R", std::sqrt((d1 + 0.5) / 3)}, {"H_NP", hnp}}},
                 {"closed", {hnp, hsp}}};
        for (const auto& s : saddles) {
            if (std::abs(s.R - std::sqrt((d1 - 0.5) / 3)) > 1e-9 || std::abs(s.H - hsp) > 1e-9) {
                r.differences.push_back("a saddle at R = " + num(s.R, 6) + ", H = " + num(s.H, 6) + " where the paper has R = " + num(std::sqrt((d1 - 0.5) / 3), 6) + ", H_SP = " + num(hsp, 6));
            }
        }
        r.differences.push_back("the paper's 'nodal points' (and A = 0, 'a node') are centres of the derived flow (trace 0, det > 0)");
    }
    r.measured["paper"] = paper;
    if (green) {
        const double r0 = upper_root([&](double R) { return H(0, R); }, h_green, 1.0);
        r.measured["green"] = {{"H", h_green}, {"R_at_phi0", r0}, {"paper_R0", 8.16e-3}};
    }
    // Against the paper's text (Sec. II.B), item by item.
    {
        const std::string ctx_d1 = " (delta1 = " + num(d1, 3) + ")";
        compare(r, "type of the fixed point A = 0" + ctx_d1, std::abs(d1) < 0.5 ? "saddle" : "node", origin_kind.empty() ? "not found" : origin_kind,
                origin_kind == (std::abs(d1) < 0.5 ? "saddle" : "node"));
        auto positions = [&](const std::vector<PolarPoint>& v) {
            std::string s;
            for (const auto& p : v) {
                if (p.R < 1e-12) continue;
                s += (s.empty() ? "" : ", ") + std::string("[") + num(p.R, 4) + ", " + num(p.phi, 4) + "]";
            }
            return s.empty() ? std::string("none") : s;
        };
        auto kinds = [&](const std::vector<PolarPoint>& v) {
            std::string s;
            for (const auto& p : v) {
                if (p.R < 1e-12 || s.find(to_string(p.kind)) != std::string::npos) continue;
                s += (s.empty() ? "" : ", ") + to_string(p.kind);
            }
            return s.empty() ? std::string("none") : s;
        };
        // The same point on the circle (3 pi/2 is -pi/2 on [-pi, pi]).
        auto at = [&](const std::vector<PolarPoint>& v, double R, double phi) {
            for (const auto& p : v) {
                if (std::abs(p.R - R) < 1e-9 && std::abs(std::remainder(p.phi - phi, 2 * pi)) < 1e-9) return true;
            }
            return false;
        };
        std::vector<PolarPoint> others;
        for (const auto& p : pts) {
            if (p.R > 1e-12) others.push_back(p);
        }
        const auto [clo, chi] = level_range(curves.closed);
        const auto [olo, ohi] = level_range(curves.open);
        const std::string closed_text = level_curves_text(curves.closed, "closed", "H");
        const std::string open_text = level_curves_text(curves.open, "open", "H");
        if (d1 < -0.5) {
            compare(r, "fixed points besides A = 0" + ctx_d1, "none", positions(others), others.empty());
            compare(r, "trajectories" + ctx_d1, "all open (R_+, H > 0)", open_text + "; " + closed_text, curves.closed.empty() && !curves.open.empty() && olo > 0);
        } else {
            const double Rn = std::sqrt((d1 + 0.5) / 3);
            compare(r, "nodal points (R, phi)" + ctx_d1, "[sqrt((delta1+1/2)/3), pi/2], [.., 3pi/2] = [" + num(Rn, 4) + ", 1.571], [" + num(Rn, 4) + ", 4.712]",
                    positions(centres), at(centres, Rn, pi / 2) && at(centres, Rn, 3 * pi / 2));
            double h_centre = NAN;
            for (const auto& c : centres) {
                if (c.R > 1e-12) h_centre = c.H;
            }
            compare(r, "H at the nodal points, H_NP" + ctx_d1, "-(delta1+1/2)^2/6 = " + num(hnp, 5), num(h_centre, 6), std::abs(h_centre - hnp) < 1e-9);
            compare(r, "type of the nodal points" + ctx_d1, "node", kinds(centres), kinds(centres) == "node");
            if (d1 < 0.5) {
                compare(r, "separatrix" + ctx_d1, "H = 0, through A = 0", sep_levels.size() == 1 ? "H = " + num(sep_levels[0], 3) + " (the level of the saddle A = 0)" : std::to_string(sep_levels.size()) + " separatrix levels",
                        sep_levels.size() == 1 && std::abs(sep_levels[0]) < 1e-12);
                compare(r, "closed trajectories" + ctx_d1, "H_NP < H < 0 (" + num(hnp, 4) + " < H < 0)", closed_text, !curves.closed.empty() && clo > hnp && chi < 0);
                compare(r, "open trajectories" + ctx_d1, "H > 0", open_text, !curves.open.empty() && olo > 0);
                if (green) {
                    const double r0 = upper_root([&](double R) { return H(0, R); }, h_green, 1.0);
                    compare(r, "green trajectory H = 1e-4/6: R(phi = 0)", "8.16e-3", num(r0, 5), agrees_to_printed(r0, "8.16e-3"));
                }
            } else {
                const double Rs = std::sqrt((d1 - 0.5) / 3);
                compare(r, "saddle points (R, phi)" + ctx_d1, "[sqrt((delta1-1/2)/3), 0], [.., pi] = [" + num(Rs, 4) + ", 0], [" + num(Rs, 4) + ", 3.142]", positions(saddles),
                        at(saddles, Rs, 0) && at(saddles, Rs, pi));
                double h_saddle = NAN;
                for (const auto& c : saddles) h_saddle = c.H;
                compare(r, "H at the saddle points, H_SP" + ctx_d1, "-(delta1-1/2)^2/6 = " + num(hsp, 5), num(h_saddle, 6), std::abs(h_saddle - hsp) < 1e-9);
                compare(r, "closed trajectories" + ctx_d1, "H_NP < H < H_SP (" + num(hnp, 4) + " < H < " + num(hsp, 4) + ")", closed_text, !curves.closed.empty() && clo > hnp && chi < hsp);
                compare(r, "open trajectories" + ctx_d1, "H > H_SP (" + num(hsp, 4) + ")", open_text, !curves.open.empty() && olo > hsp);
            }
        }
    }
    r.notes.push_back("trajectories are level curves of the derived H(R, phi) (analyze's Hamiltonian in polar form), traced by marching squares on a 481 x 321 grid; closed/open is read from each curve's shape (a loop, or a curve ending on the border), not from the level");
    r.notes.push_back("levels: H at seed points on phi = pi/2 and phi = 0; separatrices: H at the derived saddle points");
    r.notes.push_back("arrows: the derived flow (dphi/dT1, dR/dT1) at 30% and 70% of each curve's length");
    r.notes.push_back("A = 0 is the whole line R = 0 in these coordinates: drawn as a thick line coloured by its type");
    r.shows = "level curves of the derived H at delta1 = " + num(d1, 3) + "; separatrix red, closed blue, open black" + std::string(green ? ", green H = 1e-4/6" : "");

    // The script.
    std::ostringstream gp;
    gp << "set encoding utf8\n";
    { char b[32]; std::snprintf(b, sizeof b, "%.2f", d1); gp << "set title \"(" << panel << ")  δ_1 = " << b << "\"\n"; }
    write_phase_plane_axes(gp, -0.015 * r_top, r_top);
    gp << "set key outside below center horizontal maxcols 3 spacing 1.1 width 1\nset border lw 1\n";
    std::vector<std::string> plots;
    auto d = [&](const std::string& f) { return quoted_panel_data(name, f); };
    std::string levels;
    for (double s : sep_levels) levels += (levels.empty() ? "" : ", ") + num(s, 3);
    add_portrait_curve_plots(plots, name, curves, "lw 4.5 title 'separatrix H = " + levels + "'");
    if (!curves.highlight.empty()) {
        plots.push_back(d("hl") + " using 1:2 with lines lc '#00a000' lw 1.8 title 'H = 10^{-4}/6'");
        plots.push_back(arrows_plot(d("arrows_hl"), "#009900"));
    }
    if (origin_type) {
        plots.push_back(d("origin") + " using 1:2 with lines lc '" + gp_color(*origin_type) + "' lw 6 title 'A = 0 (R = 0): " + origin_kind + "'");
    }
    if (fs_saddle.rows()) plots.push_back(ringed_points_plot(d("saddles"), "2.5", "1.7", "red", "'saddle points'"));
    if (fs_centre.rows()) plots.push_back(ringed_points_plot(d("centres"), "2.5", "1.7", "blue", "\"centres (paper: 'nodal points')\""));
    write_plot_command(gp, plots);
    finish_panel(ctx, r, PlotScript{name, 1000, 700, gp.str()}, files, start);
    return r;
}

// ---- fig:compaMathieu ------------------------------------------------------------------

struct CompaRun {
    double eps = 0;
    double u_max = 0;            // max |u| of the full solution
    double envelope_max = 0;     // 2 sqrt(eps) R_max from the amplitude equation
    double R_max_slow = 0;
    double R_max_full = 0;       // demodulated
    double t_peak_full = 0, t_peak_slow = 0;
    double period_full = 0, period_slow = 0;  // in t
    double error = 0;            // max |R_full - R_slow| / R_max
};

std::vector<FigureRecord> compa(Context& ctx, const DuffingModel& m) {
    const double d1 = 0.25, h0 = 1e-4 / 6;
    const double r0 = upper_root([&](double R) { return m.h(0, R, d1); }, h0, 1.0);
    // The slow period of this trajectory, from the amplitude equation.
    const std::vector<double> pd{d1};
    numeric::Trajectory probe = integrate_uniform(m.polar, pd, {r0, 0.0}, 400, 8001, 1e-11, 1e-14, "polar");
    const auto peaks = maxima_times(probe.t, probe.component(0), 1.0);
    const double period_T1 = mean_spacing(peaks);
    const double first_peak_T1 = peaks.empty() ? 50 : peaks.front();
    const double horizon_T1 = std::isfinite(period_T1) ? first_peak_T1 + 1.25 * period_T1 : 120;

    std::vector<FigureRecord> out;
    std::vector<CompaRun> runs;
    for (double eps : {0.01, 0.001}) {
        const auto start = std::chrono::steady_clock::now();
        const std::string panel = eps == 0.01 ? "left" : "right";
        const std::string name = "compaMathieu_" + panel;
        FigureRecord r = paper_record(ctx, m.system, "fig:compaMathieu", panel, name);
        CompaRun run;
        run.eps = eps;
        const double t_end_raw = horizon_T1 / eps;
        const std::size_t per_period = 16;  // the window average is exact for harmonics below 16
        const std::size_t periods = static_cast<std::size_t>(std::ceil(t_end_raw / (2 * pi)));
        const double t_end = periods * 2 * pi;
        const std::vector<double> p{eps, d1};
        const double se = std::sqrt(eps);
        const numeric::Trajectory full = integrate_uniform(m.full, p, {2 * se * r0, 0.0}, t_end, periods * per_period + 1, 1e-10, 1e-14, name);
        const numeric::Trajectory slow = integrate_uniform(m.polar, pd, {r0, 0.0}, eps * t_end, 20001, 1e-11, 1e-14, "polar");
        const Demodulated dm = demodulate(full, 0, 1.0, 2 * se, per_period);
        for (std::size_t i = 0; i < full.t.size(); ++i) run.u_max = std::max(run.u_max, std::abs(full.at(i, 0)));
        std::vector<double> rs = slow.component(0);
        for (double x : rs) run.R_max_slow = std::max(run.R_max_slow, x);
        run.envelope_max = 2 * se * run.R_max_slow;
        // Slow R at the demodulation times (linear interpolation on the fine T1 grid).
        auto r_slow_at = [&](double t) { return interpolate_uniform(rs, eps * t / (eps * t_end)); };
        std::vector<double> rf;
        for (std::size_t i = 0; i < dm.t.size(); ++i) {
            rf.push_back(std::abs(dm.z[i]));
            run.R_max_full = std::max(run.R_max_full, rf.back());
            run.error = std::max(run.error, std::abs(rf.back() - r_slow_at(dm.t[i])));
        }
        run.error /= run.R_max_slow;
        const double min_sep = 0.5 * period_T1 / eps;
        const auto pf = maxima_times(dm.t, rf, min_sep);
        std::vector<double> ts;
        for (double T : slow.t) ts.push_back(T / eps);
        const auto ps = maxima_times(ts, rs, min_sep);
        run.t_peak_full = pf.empty() ? 0 : pf.front();
        run.t_peak_slow = ps.empty() ? 0 : ps.front();
        run.period_full = mean_spacing(pf);
        run.period_slow = period_T1 / eps;
        runs.push_back(run);

        // Data: u through its min/max per bin, the envelope +-2 sqrt(eps) R(eps t).
        DataTable tu({"t", "u"});
        add_minmax_bins(tu, full.t, full.component(0), 1200);
        DataTable te({"t", "plus", "minus"});
        for (std::size_t i = 0; i < slow.t.size(); i += 5) te.row({slow.t[i] / eps, 2 * se * rs[i], -2 * se * rs[i]});
        DataTable td({"t", "demodulated"});
        for (std::size_t i = 0; i < dm.t.size(); i += std::max<std::size_t>(1, dm.t.size() / 1500)) td.row({dm.t[i], 2 * se * rf[i]});
        tu.write(ctx.data / (name + "_u.dat"));
        te.write(ctx.data / (name + "_envelope.dat"));
        td.write(ctx.data / (name + "_demodulated.dat"));

        r.measured = {{"eps", eps},
                      {"delta1", d1},
                      {"H", h0},
                      {"R0", r0},
                      {"paper_R0", 8.16e-3},
                      {"u0", 2 * se * r0},
                      {"u_max_full", run.u_max},
                      {"envelope_max_amplitude_equation", run.envelope_max},
                      {"R_max_amplitude_equation", run.R_max_slow},
                      {"R_max_demodulated_full", run.R_max_full},
                      {"paper_R_max", std::sqrt((2 * d1 + 1) / 3)},
                      {"t_first_peak_full", run.t_peak_full},
                      {"t_first_peak_amplitude_equation", run.t_peak_slow},
                      {"slow_period_full", run.period_full},
                      {"slow_period_amplitude_equation", run.period_slow},
                      {"max_relative_error_R", run.error},
                      {"t_end", t_end}};
        r.notes.push_back("u(t): eq:pendulum as the spec writes it, rkf78 (rtol 1e-10), u(0) = 2 sqrt(eps) R(0), u'(0) = 0; drawn through its minimum and maximum in each of 1200 time bins (the fast oscillation cannot be resolved at this width, as in the paper)");
        r.notes.push_back("thick black: +-2 sqrt(eps) R(eps t) from the derived polar flow dR/dT1, dphi/dT1 with R(0) from H(R, 0) = 1e-4/6, phi(0) = 0");
        r.notes.push_back("orange dashed: the slow amplitude measured on u(t) (demodulated, averaged over one period 2 pi)");
        r.notes.push_back("horizon: the first maximum plus 1.25 slow periods of the amplitude equation");
        r.shows = "u(t) (gray) and 2 sqrt(eps) R(eps t) (thick black), eps = " + num(eps, 3);
        if (std::abs(r0 - 8.16e-3) > 0.5e-5) r.differences.push_back("R(0) = " + num(r0, 5) + " where the paper gives 8.16e-3");
        {
            const double rmax_paper = std::sqrt((2 * d1 + 1) / 3);
            compare(r, "R(0) on H = 1e-4/6, phi(0) = 0", "8.16e-3", num(r0, 5), agrees_to_printed(r0, "8.16e-3"));
            compare(r, "R_max of the amplitude equation (paper: ≈, taken as within 1%)", "sqrt((2 delta1+1)/3) = " + num(rmax_paper, 4), num(run.R_max_slow, 5), within(run.R_max_slow, rmax_paper, 0.01));
            compare(r, "R_max of the full solution, demodulated (paper: ≈, taken as within 1%)", "sqrt((2 delta1+1)/3) = " + num(rmax_paper, 4), num(run.R_max_full, 5), within(run.R_max_full, rmax_paper, 0.01));
            compare(r, "slow amplitude of u(t) against the amplitude equation (taken as: max relative error < 5%)", "well described by the amplitude equation",
                    "max relative error " + num(run.error, 2), run.error < 0.05);
        }

        std::ostringstream gp;
        gp << "set encoding utf8\n";
        gp << "set title \"(" << panel << ")  ε = " << num(eps, 3) << ",  δ_1 = 0.25,  H = 10^{-4}/6,  φ(0) = 0,  R(0) = " << num(r0, 3) << "\"\n";
        gp << "set ylabel 'u (dimensionless)'\n";
        gp << "set xrange [0:" << t_end << "]\n";
        // The key and the measured numbers outside the data (an opaque key hid a peak).
        const double ymax = 1.1 * std::max(run.u_max, run.envelope_max);
        gp << "set yrange [" << -ymax << ":" << ymax << "]\n";
        gp << "set key outside below center horizontal Left reverse noopaque nobox maxcols 2\n";
        gp << "set xlabel \"time t (dimensionless)\\n\\nmax |u| = " << num(run.u_max, 4) << ",  2√ε R_{max} = " << num(run.envelope_max, 4)
           << ",  R_{max} = " << num(run.R_max_slow, 4) << " (paper: √((2δ_1+1)/3) = " << num(std::sqrt((2 * d1 + 1) / 3), 4) << ")\"\n";
        gp << "plot " << quote("data/" + name + "_u.dat") << " using 1:2 with lines lc rgb '#a0a0a0' lw 1 title 'u(t), eq:pendulum', \\\n"
           << "     " << quote("data/" + name + "_envelope.dat") << " using 1:2 with lines lc 'black' lw 3.5 title '±2√ε R(εt), amplitude equation', \\\n"
           << "     " << quote("data/" + name + "_envelope.dat") << " using 1:3 with lines lc 'black' lw 3.5 notitle, \\\n"
           << "     " << quote("data/" + name + "_demodulated.dat") << " using 1:2 with lines lc rgb '#e07000' lw 1.5 dt 2 title 'slow amplitude measured on u(t)'\n";
        finish_panel(ctx, r, PlotScript{name, 1000, 700, gp.str()}, {name + "_u.dat", name + "_envelope.dat", name + "_demodulated.dat"}, start);
        out.push_back(std::move(r));
    }
    // The scalings between the two panels.
    const double amp_ratio = runs[0].u_max / runs[1].u_max;
    const double time_ratio = runs[1].t_peak_full / runs[0].t_peak_full;
    nlohmann::json scaling = {{"u_max_ratio", amp_ratio},
                              {"expected_u_max_ratio_sqrt10", std::sqrt(10.0)},
                              {"t_peak_ratio", time_ratio},
                              {"expected_t_peak_ratio", 10.0}};
    for (auto& r : out) {
        r.measured["scaling_left_right"] = scaling;
        if (std::abs(amp_ratio / std::sqrt(10.0) - 1) > 0.05) r.differences.push_back("the amplitude ratio between the panels is " + num(amp_ratio, 4) + ", not sqrt(10)");
        if (std::abs(time_ratio / 10 - 1) > 0.05) r.differences.push_back("the peak-time ratio between the panels is " + num(time_ratio, 4) + ", not 10");
        compare(r, "amplitude scales as sqrt(eps): max|u| at eps = 0.01 over eps = 0.001 (taken as within 1%)", "sqrt(10) = 3.162", num(amp_ratio, 4), within(amp_ratio, std::sqrt(10.0), 0.01));
        compare(r, "time scales as 1/eps: first peak time at eps = 0.001 over eps = 0.01 (taken as within 1%)", "10", num(time_ratio, 4), within(time_ratio, 10, 0.01));
        write_sidecar(ctx, r);
    }
    return out;
}

// ---- fig:Tonguenonlin ------------------------------------------------------------------

FigureRecord tongue_portrait(Context& ctx, const DuffingModel& m) {
    const auto start = std::chrono::steady_clock::now();
    const std::string name = "Tonguenonlin";
    FigureRecord r = paper_record(ctx, m.system, "fig:Tonguenonlin", "", name);
    const std::vector<double> d1s{0.49, 0.25, 0, -0.25, -0.4, -0.49};
    const double R0 = 1e-4;
    const int n = 1441;
    nlohmann::json per = nlohmann::json::array();
    std::vector<double> maxima;
    bool all_left = true;
    std::vector<std::string> files;
    std::ostringstream labels;
    DataTable arrows_black({"x", "y", "dx", "dy"}), arrows_red({"x", "y", "dx", "dy"});
    for (std::size_t k = 0; k < d1s.size(); ++k) {
        const double d1 = d1s[k];
        const double h = m.h(0, R0, d1);
        auto curve = upper_branch(m, d1, h, 1.2, n);
        DataTable t({"phi", "R"});
        Polyline line;
        double rmax = 0, phimax = 0;
        bool left = true;
        for (const auto& p : curve) {
            t.row({p.x, p.y});
            line.points.push_back(p);
            if (p.y > rmax) {
                rmax = p.y;
                phimax = p.x;
            }
            left = left && m.flow(p.x, p.y, d1).first < 0;
        }
        all_left = all_left && left;
        const double r_half = upper_root([&](double R) { return m.h(pi / 2, R, d1); }, h, 1.2);
        const double r_mhalf = upper_root([&](double R) { return m.h(-pi / 2, R, d1); }, h, 1.2);
        maxima.push_back(r_half);
        const std::string f = name + "_" + std::to_string(k) + ".dat";
        t.write(ctx.data / f);
        files.push_back(f);
        add_arrows(d1 == 0 ? arrows_red : arrows_black, line, {0.15, 0.37, 0.63, 0.85},
                   [&](double x, double y) { return m.flow(x, y, d1); }, 2 * pi, 0.95, 0.78, 0.028);
        per.push_back({{"delta1", d1},
                       {"H", h},
                       {"R_at_pi_over_2", r_half},
                       {"R_at_minus_pi_over_2", r_mhalf},
                       {"R_max", rmax},
                       {"phi_of_max", phimax},
                       {"separatrix_max_sqrt((2delta1+1)/3)", std::sqrt((2 * d1 + 1) / 3)},
                       {"dphi/dT1 < 0 everywhere", left}});
        labels << "set label " << k + 1 << " \"δ_1 = " << num(d1, 2) << "\" at " << pi / 2 << ", " << r_half + 0.04 << " center front"
               << (d1 == 0 ? " tc 'red'" : "") << "\n";
    }
    arrows_black.write(ctx.data / (name + "_arrows_black.dat"));
    arrows_red.write(ctx.data / (name + "_arrows_red.dat"));
    files.push_back(name + "_arrows_black.dat");
    files.push_back(name + "_arrows_red.dat");
    // The paper: the maximum increases with delta1 (the list is by decreasing delta1).
    bool increasing = true;
    for (std::size_t k = 1; k < maxima.size(); ++k) increasing = increasing && maxima[k] < maxima[k - 1];
    r.measured = {{"R0", R0}, {"phi0", 0}, {"trajectories", per}, {"maximum_increases_with_delta1", increasing},
                  {"travelled_right_to_left", all_left}};
    for (std::size_t k = 0; k < d1s.size(); ++k) {
        const double sep_max = std::sqrt((2 * d1s[k] + 1) / 3);
        compare(r, "R(pi/2) at delta1 = " + num(d1s[k], 2) + " (paper: very close to R_max; taken as within 1%)", "≈ sqrt((2 delta1+1)/3) = " + num(sep_max, 4), num(maxima[k], 5),
                within(maxima[k], sep_max, 0.01));
    }
    {
        std::string list;
        for (std::size_t k = maxima.size(); k > 0; --k) list += (k == maxima.size() ? "" : increasing ? " < " : ", ") + num(maxima[k - 1], 4);
        compare(r, "R(±pi/2) against delta1 in [-1/2, 1/2]", "increasing", std::string(increasing ? "increasing: " : "not increasing: ") + list + " for delta1 = -0.49 ... 0.49", increasing);
        compare(r, "travel direction for increasing time", "decreasing phi (right to left)", all_left ? "dphi/dT1 < 0 at every point of the six curves" : "dphi/dT1 >= 0 somewhere", all_left);
    }
    if (!increasing) r.differences.push_back("R(pi/2) does not increase with delta1");
    if (!all_left) r.differences.push_back("dphi/dT1 is not negative along every trajectory");
    r.notes.push_back("each curve: the largest root R of the derived H(R, phi) = H(1e-4, 0) at each phi (the branch R_+)");
    r.notes.push_back("arrows: the derived flow (dphi/dT1, dR/dT1)");
    r.shows = "R_+(phi) through (R0 = 1e-4, phi0 = 0) for six delta1, delta1 = 0 in red";

    std::ostringstream gp;
    gp << "set encoding utf8\nset title 'Trajectories R_+(φ) through (R_0 = 10^{-4}, φ_0 = 0)'\n";
    write_phase_plane_axes(gp, 0, 0.95);
    gp << "set key top left\n" << labels.str();
    gp << "plot ";
    for (std::size_t k = 0; k < d1s.size(); ++k) {
        const bool red = d1s[k] == 0;
        gp << (k ? ", \\\n     " : "") << quote("data/" + files[k]) << " using 1:2 with lines lc '" << (red ? "red" : "black") << "' lw "
           << (red ? 2.5 : 1.5) << " " << (k == 0 ? "title 'δ_1 ≠ 0'" : red ? "title 'δ_1 = 0'" : "notitle");
    }
    gp << ", \\\n     " << arrows_plot(quoted_panel_data(name, "arrows_black"), "black");
    gp << ", \\\n     " << arrows_plot(quoted_panel_data(name, "arrows_red"), "red") << "\n";
    finish_panel(ctx, r, PlotScript{name, 1000, 700, gp.str()}, files, start);
    return r;
}

// ---- fig:energtrans --------------------------------------------------------------------

FigureRecord energy_transfer(Context& ctx, const DuffingModel& m) {
    const auto start = std::chrono::steady_clock::now();
    const std::string name = "energtrans";
    FigureRecord r = paper_record(ctx, m.system, "fig:energtrans", "", name);
    const double d1 = 0.25, h = 1e-3 / 6, h_green = 1e-4 / 6;
    const int n = 1441;
    const auto curve = upper_branch(m, d1, h, 1.2, n);
    const auto green = upper_branch(m, d1, h_green, 1.2, n);
    DataTable t({"phi", "R"}), tg({"phi", "R"}), gain({"phi", "zero", "R"}), loss({"phi", "zero", "R"});
    Polyline line;
    int agree = 0, total = 0;
    double avg_phi = 0, rmax = 0, phimax = 0;
    int last = 0;
    for (std::size_t i = 0; i < curve.size(); ++i) {
        const auto& p = curve[i];
        t.row({p.x, p.y});
        tg.row({green[i].x, green[i].y});
        line.points.push_back(p);
        const double drdt = m.flow(p.x, p.y, d1).second;
        const int s = drdt > 0 ? 1 : -1;
        if (p.y > rmax) {
            rmax = p.y;
            phimax = p.x;
        }
        // The caption's criterion: increasing amplitude where sin 2 phi < 0.
        const double s2 = std::sin(2 * p.x);
        if (std::abs(s2) > 1e-9) {
            ++total;
            agree += (s2 < 0) == (s > 0);
        }
        if (i > 0 && s != last) {
            (last > 0 ? gain : loss).row({p.x, 0, p.y});
            (last > 0 ? gain : loss).gap();
        }
        (s > 0 ? gain : loss).row({p.x, 0, p.y});
        last = s;
        if (i > 0) avg_phi += -p.y * p.y * s2 * (p.x - curve[i - 1].x);
    }
    avg_phi /= 2 * pi;
    // The energy transfer averaged over the slow time along the trajectory.
    const std::vector<double> pd{d1};
    const double r0 = curve[static_cast<std::size_t>(n / 2)].y;
    const numeric::Trajectory probe = integrate_uniform(m.polar, pd, {r0, 0.0}, 300, 30001, 1e-11, 1e-14, "polar");
    const auto rr = probe.component(0);
    const auto peaks = maxima_times(probe.t, rr, 1.0);
    double avg_time = std::nan("");
    if (peaks.size() >= 2) {
        double s = 0;
        double len = 0;
        for (std::size_t i = 1; i < probe.t.size(); ++i) {
            if (probe.t[i] < peaks[0] || probe.t[i] > peaks[1]) continue;
            const double R = probe.at(i, 0), ph = probe.at(i, 1);
            const double dt = probe.t[i] - probe.t[i - 1];
            s += -R * R * std::sin(2 * ph) * dt;
            len += dt;
        }
        avg_time = s / len;
    }
    DataTable arrows({"x", "y", "dx", "dy"});
    add_arrows(arrows, line, {0.06, 0.19, 0.31, 0.44, 0.56, 0.69, 0.81, 0.94}, [&](double x, double y) { return m.flow(x, y, d1); }, 2 * pi, 0.8, 0.78, 0.03);
    const std::vector<std::string> files{name + "_curve.dat", name + "_green.dat", name + "_gain.dat", name + "_loss.dat", name + "_arrows.dat"};
    t.write(ctx.data / files[0]);
    tg.write(ctx.data / files[1]);
    gain.write(ctx.data / files[2]);
    loss.write(ctx.data / files[3]);
    arrows.write(ctx.data / files[4]);
    r.measured = {{"delta1", d1},
                  {"H", h},
                  {"R_max", rmax},
                  {"phi_of_max", phimax},
                  {"R_at_phi0", curve[static_cast<std::size_t>(n / 2)].y},
                  {"increasing_where_sin2phi_negative_fraction", total ? static_cast<double>(agree) / total : 0},
                  {"mean_of_-R^2_sin2phi_over_phi", avg_phi},
                  {"mean_of_-R^2_sin2phi_over_one_slow_period", avg_time},
                  {"slow_period_T1", mean_spacing(peaks)}};
    {
        bool left = true;
        for (const auto& p : curve) left = left && m.flow(p.x, p.y, d1).first < 0;
        compare(r, "R increases (energy from the source) where", "sin 2phi < 0",
                "dR/dT1 > 0 exactly where sin 2phi < 0 at " + std::to_string(agree) + " of " + std::to_string(total) + " sampled phi", total > 0 && agree == total);
        compare(r, "travel direction on R_+(phi)", "dphi/dT1 < 0", left ? "dphi/dT1 < 0 at every sampled phi" : "dphi/dT1 >= 0 somewhere", left);
        compare(r, "largest R reached at", "phi = pi/2 (and -pi/2)", "|phi| = " + num(std::abs(phimax), 4) + " (grid step " + num(2 * pi / (n - 1), 2) + ")",
                std::abs(std::abs(phimax) - pi / 2) <= 2 * pi / (n - 1));
        compare(r, "<<dH/dt>>: -R^2 sin 2phi averaged over phi along R_+", "0", num(avg_phi, 2), std::abs(avg_phi) < 1e-9);
        compare(r, "-R^2 sin 2phi averaged over one slow period (time average)", "0 ('on the average, the energy is conserved')", num(avg_time, 2), std::abs(avg_time) < 1e-6);
        compare(r, "H of this trajectory, said to be the green line of fig:portraitmathieu (b)", "caption: 1e-3/6; text and fig:compaMathieu: 1e-4/6 for that green line",
                "the two differ: drawn here H = 1e-3/6 (black) and the green line's 1e-4/6 (green dashed)", false);
    }
    r.differences.push_back("the caption calls this trajectory (H = 1e-3/6) the green line of fig:portraitmathieu (b), but the text and fig:compaMathieu put H = 1e-4/6 on that green line; both are drawn (the green dashed one is H = 1e-4/6); the text's 'solid green line in Fig. compaMathieu-(b)' refers to a panel that does not exist");
    if (agree != total) r.differences.push_back("the sign of the derived dR/dT1 does not match sin 2phi < 0 everywhere");
    r.notes.push_back("gray shading from the sign of the derived dR/dT1 (medium gray: increasing, energy from the source; light gray: decreasing); the caption's sin 2phi < 0 criterion agrees at the fraction of points given");
    r.notes.push_back("the energy transfer <dH/dt> = -eps^2 R^2 sin 2phi averages to zero over phi (the paper's double average) and over one slow period along the trajectory (the time average)");
    r.shows = "R_+(phi) for delta1 = 0.25, H = 1e-3/6, arrows, shading by energy transfer";

    std::ostringstream gp;
    gp << "set encoding utf8\nset title 'Energy transfer along R_+(φ),  δ_1 = 0.25,  H = 10^{-3}/6'\n";
    write_phase_plane_axes(gp, 0, 0.85);
    gp << "set key outside below center horizontal Left reverse noopaque nobox maxcols 2\n";
    gp << "plot " << quote("data/" + files[2]) << " using 1:2:3 with filledcurves fc rgb '#909090' fs solid 1.0 noborder title 'R increases: sin 2φ < 0, energy from the source', \\\n"
       << "     " << quote("data/" + files[3]) << " using 1:2:3 with filledcurves fc rgb '#d8d8d8' fs solid 1.0 noborder title 'R decreases: sin 2φ > 0, energy back to the source', \\\n"
       << "     " << quote("data/" + files[0]) << " using 1:2 with lines lc 'black' lw 2.5 title 'R_+(φ), H = 10^{-3}/6', \\\n"
       << "     " << quote("data/" + files[1]) << " using 1:2 with lines lc '#009900' lw 1.5 dt 2 title 'H = 10^{-4}/6 (the green curve of fig. portraitmathieu (b))', \\\n"
       << "     " << arrows_plot(quote("data/" + files[4]), "black") << "\n";
    finish_panel(ctx, r, PlotScript{name, 1000, 700, gp.str()}, files, start);
    return r;
}

}  // namespace

void duffing_tasks(const SystemModel& sm, std::vector<Task>& tasks, bool floquet, int floquet_grid) {
    auto m = std::make_shared<DuffingModel>();
    const Analysis& a = sm.analysis;
    if (a.polar.radius.size() != 1) throw std::runtime_error("figures: parametric_duffing: expected one amplitude");
    const GiNaC::ex R = a.polar.radius[0], phi = a.polar.phase[0];
    const GiNaC::ex d1 = sm.spec.symbols.at("delta1");
    const std::vector<GiNaC::ex> vars{phi, R, d1};
    const GiNaC::ex Hp = polar_real(a.autonomous, invariant(a, "H").expression, R, phi);
    m->system = sm.spec.name;
    m->H = numeric::LambdifiedExpr(Hp, vars);
    const auto [eR, ephi] = polar_rates(a, R, phi);
    m->dR = numeric::LambdifiedExpr(eR, vars);
    m->dphi = numeric::LambdifiedExpr(ephi, vars);
    m->polar = numeric::LambdifiedSystem({eR, ephi}, {R, phi}, {d1});
    m->full = sm.full;
    m->H_text = ex_text(Hp);
    m->dR_text = ex_text(eR);
    m->dphi_text = ex_text(ephi);
    for (double v : {-0.6, 0.25, 0.75}) m->fixed[v] = evaluate_fixed_points(a.fixed_points, {{d1, v}});
    if (!a.tongues.empty()) {
        const TongueBounds t = tongue_bounds(a.tongues[0], "delta1");
        m->tongue_lower = t.lower;
        m->tongue_upper = t.upper;
        m->tongue_text = t.text;
    }
    tasks.push_back({{"portraitmathieu_a"}, [m](Context& ctx) { return std::vector<FigureRecord>{portrait(ctx, *m, -0.6, "a")}; }});
    tasks.push_back({{"portraitmathieu_b"}, [m](Context& ctx) { return std::vector<FigureRecord>{portrait(ctx, *m, 0.25, "b")}; }});
    tasks.push_back({{"portraitmathieu_c"}, [m](Context& ctx) { return std::vector<FigureRecord>{portrait(ctx, *m, 0.75, "c")}; }});
    tasks.push_back({{"compaMathieu_left", "compaMathieu_right"}, [m](Context& ctx) { return compa(ctx, *m); }});
    tasks.push_back({{"Tonguenonlin"}, [m](Context& ctx) { return std::vector<FigureRecord>{tongue_portrait(ctx, *m)}; }});
    tasks.push_back({{"energtrans"}, [m](Context& ctx) { return std::vector<FigureRecord>{energy_transfer(ctx, *m)}; }});
    if (floquet && !a.tongues.empty()) {
        FloquetPlot fp;
        fp.system = sm.spec.name;
        fp.family = paper::mathieu_family();
        fp.name = "floquet_mathieu";
        fp.parameter_label = "detuning δ = ε δ_1";
        const double lo = m->tongue_lower, hi = m->tongue_upper;
        fp.tongue_text = "amplitude equation: " + m->tongue_text + ", times ε";
        fp.tongue_lower = [lo](double eps) { return lo * eps; };
        fp.tongue_upper = [hi](double eps) { return hi * eps; };
        fp.p_min = -0.8;
        fp.p_max = 0.8;
        fp.eps_min = 0;
        fp.eps_max = 1.2;
        fp.grid = floquet_grid;
        fp.display = "u'' + (1 + δ − ε cos 2t) u = 0  (eq:pendulum linearised about u = 0)";
        fp.centre = 0;
        fp.time_power = a.flow.timescale;
        fp.growth_centre = tongue_growth_at_centre(a.tongues[0], d1);
        fp.reference_text = "next order (Mathieu a_1, b_1 = 1 ± q - q^2/8, q = ε/2): -ε^2/32";
        fp.reference_lower = [](double eps) { return -eps * eps / 32; };
        fp.reference_upper = [](double eps) { return -eps * eps / 32; };
        tasks.push_back({{fp.name, fp.name + "_gap"}, [fp](Context& ctx) { return floquet_figures(ctx, fp); }});
    }
}

}  // namespace secular::figures::detail
