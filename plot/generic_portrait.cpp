// Specs that are not the paper's: a phase portrait of the slow flow when it has one amplitude
// and a Hamiltonian (level curves of H in the polar plane, the derived fixed points and the
// flow's direction), at the parameter values of the spec's `certify` section.
#include "plot/generic_portrait.h"

#include "plot/toolkit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

namespace secular::figures::detail {

namespace {

constexpr double pi = std::numbers::pi;

struct GenericModel {
    std::string system, title, slow_time;
    numeric::LambdifiedExpr H, dR, dphi;  // (phi, R)
    std::vector<FixedPointValue> fixed;
    std::string H_text, values_text;
};

FigureRecord generic_portrait(Context& ctx, const GenericModel& m) {
    const auto start = std::chrono::steady_clock::now();
    const std::string name = "portrait_" + m.system;
    FigureRecord r;
    r.label = "portrait:" + m.system;
    r.name = name;
    r.system = m.system;
    r.caption = "Phase portrait of the amplitude equation of " + m.title + " (" + m.values_text + "): level curves of the derived Hamiltonian in the polar plane (phi, R); separatrices red, closed trajectories blue, open black; saddles red, centres blue; arrows from the derived flow.";
    struct P {
        double R, phi, H;
        FixedPointType kind;
    };
    std::vector<P> pts;
    std::vector<double> sep;
    double rfix = 0;
    for (const auto& fp : m.fixed) {
        if (!fp.exists || !fp.values.count("x") || !fp.values.count("y")) continue;
        const double x = fp.values.at("x"), y = fp.values.at("y");
        const double R = std::hypot(x, y), phi = R > 0 ? std::atan2(y, x) : 0;
        pts.push_back({R, phi, m.H({phi, R}), fp.kind});
        rfix = std::max(rfix, R);
        if (fp.kind == FixedPointType::saddle) sep.push_back(pts.back().H);
    }
    const double r_top = rfix > 0 ? 1.4 * rfix : 1.0;
    auto H = [&](double phi, double R) { return m.H({phi, R}); };
    PortraitInput in;
    in.invariant = H;
    in.flow = [&](double phi, double R) { return std::pair<double, double>{m.dphi({phi, R}), m.dR({phi, R})}; };
    in.y0 = 1e-3 * r_top;
    in.y1 = r_top;
    std::vector<Point> seeds;
    for (int k = 0; k < 10; ++k) {
        seeds.push_back({pi / 2, r_top * (k + 0.5) / 10});
        seeds.push_back({0, r_top * (k + 0.5) / 10});
    }
    std::vector<double> avoid = sep;
    for (const auto& p : pts) avoid.push_back(p.H);
    in.levels = seed_levels(H, seeds, avoid, 1e-4);
    in.separatrix_levels = sep;
    const PortraitCurves curves = trace_portrait(in);
    std::vector<std::string> files = write_portrait(ctx.data, name, in, curves);
    DataTable ds({"phi", "R"}), dc({"phi", "R"});
    nlohmann::json jfp = nlohmann::json::array();
    for (const auto& p : pts) {
        (p.kind == FixedPointType::saddle ? ds : dc).row({p.phi, p.R});
        jfp.push_back({{"R", p.R}, {"phi", p.phi}, {"H", p.H}, {"kind", to_string(p.kind)}});
    }
    ds.write(ctx.data / (name + "_saddles.dat"));
    dc.write(ctx.data / (name + "_centres.dat"));
    files.push_back(name + "_saddles.dat");
    files.push_back(name + "_centres.dat");
    r.measured = {{"parameters", m.values_text}, {"H", m.H_text}, {"fixed_points", jfp},
                  {"curves", {{"closed", curves.closed.size()}, {"open", curves.open.size()}, {"separatrix", curves.separatrix.size()}}}};
    r.shows = "phase portrait of the slow flow (level curves of H)";
    std::ostringstream g;
    g << "set encoding utf8\nset title " << quote(m.title + ": " + m.values_text) << "\n";
    write_phase_plane_axes(g, -0.015 * r_top, r_top);
    g << "set key outside right top\n";
    std::vector<std::string> plots;
    auto d = [&](const std::string& f) { return quoted_panel_data(name, f); };
    if (!curves.open.empty()) plots.push_back(d("open") + " using 1:2 with lines lc 'black' title 'open', " + arrows_plot(d("arrows_open"), "black"));
    if (!curves.closed.empty()) plots.push_back(d("closed") + " using 1:2 with lines lc 'blue' title 'closed', " + arrows_plot(d("arrows_closed"), "blue"));
    if (!curves.separatrix.empty()) plots.push_back(d("sep") + " using 1:2 with lines lc 'red' lw 2.5 title 'separatrix', " + arrows_plot(d("arrows_sep"), "red"));
    if (ds.rows()) plots.push_back(ringed_points_plot(d("saddles"), "2.5", "1.7", "red", "'saddles'"));
    if (dc.rows()) plots.push_back(ringed_points_plot(d("centres"), "2.5", "1.7", "blue", "'centres'"));
    if (plots.empty()) plots.push_back("NaN notitle");
    write_plot_command(g, plots);
    finish_panel(ctx, r, PlotScript{name, 1000, 700, g.str()}, files, start);
    return r;
}

}  // namespace

bool generic_tasks(const SystemModel& sm, std::vector<Task>& tasks, std::string& why_not) {
    const Analysis& a = sm.analysis;
    if (a.autonomous.amps.size() != 1 || a.polar.radius.size() != 1) {
        why_not = "not one of the paper's systems, and its slow flow has " + std::to_string(a.autonomous.amps.size()) + " amplitudes (a generic portrait needs one)";
        return false;
    }
    const Invariant* h = nullptr;
    for (const auto& inv : a.invariants) {
        if (inv.name == "H") h = &inv;
    }
    if (!h) {
        why_not = "not one of the paper's systems, and its slow flow has no Hamiltonian to draw a portrait from";
        return false;
    }
    GiNaC::exmap values;
    std::ostringstream vt;
    for (const auto& p : sm.spec.parameters) {
        GiNaC::ex v;
        bool found = false;
        if (sm.spec.certify) {
            const auto it = sm.spec.certify->parameters.find(p);
            if (it != sm.spec.certify->parameters.end()) {
                v = it->second;
                if (!sm.spec.certify->eps.empty()) v = v.subs(sm.spec.small() == sm.spec.certify->eps.front());
                found = GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(v));
            }
        }
        if (!found) {
            why_not = "not one of the paper's systems, and no value for its parameter " + p + " (give one in certify.parameters)";
            return false;
        }
        values[sm.spec.symbols.at(p)] = v;
        vt << (vt.tellp() > 0 ? ", " : "") << p << " = " << GiNaC::evalf(v);
    }
    const GiNaC::ex R = a.polar.radius[0], phi = a.polar.phase[0];
    const auto [eR, ephi] = polar_rates(a, R, phi);
    auto m = std::make_shared<GenericModel>();
    m->system = sm.spec.name;
    m->title = sm.spec.title.empty() ? sm.spec.name : sm.spec.title;
    const std::vector<GiNaC::ex> vars{phi, R};
    try {
        const GiNaC::ex Hp = polar_real(a.autonomous, h->expression, R, phi).subs(values);
        m->H = numeric::LambdifiedExpr(Hp, vars);
        m->dR = numeric::LambdifiedExpr(eR.subs(values), vars);
        m->dphi = numeric::LambdifiedExpr(ephi.subs(values), vars);
        m->H_text = ex_text(Hp);
    } catch (const std::exception& e) {
        std::string what = e.what();
        if (what.rfind("figures: ", 0) == 0) what = what.substr(9);
        why_not = "not one of the paper's systems, and its slow flow cannot be drawn in the (phi, R) plane: " + what;
        return false;
    }
    m->values_text = vt.str().empty() ? "no parameters" : vt.str();
    m->fixed = evaluate_fixed_points(a.fixed_points, values);
    tasks.push_back({{"portrait_" + m->system}, [m](Context& ctx) { return std::vector<FigureRecord>{generic_portrait(ctx, *m)}; }});
    return true;
}

}  // namespace secular::figures::detail
