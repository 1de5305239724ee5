// Phase portraits as level curves of a derived invariant (plot/portrait.h).
#include "plot/portrait.h"

#include "plot/toolkit.h"

#include <algorithm>
#include <cmath>

namespace secular::figures::detail {

PortraitCurves trace_portrait(const PortraitInput& in) {
    PortraitCurves out;
    out.grid = sample_grid(in.invariant, in.x0, in.x1, in.nx, in.y0, in.y1, in.ny);
    auto keep = [](const Polyline& l) { return l.points.size() >= 4; };
    for (double level : in.levels) {
        for (auto& l : contour(out.grid, level)) {
            if (!keep(l)) continue;
            (l.closed ? out.closed : out.open).push_back({level, std::move(l)});
        }
    }
    for (double level : in.separatrix_levels) {
        for (auto& l : contour(out.grid, level)) {
            if (keep(l)) out.separatrix.push_back({level, std::move(l)});
        }
    }
    for (double level : in.highlight_levels) {
        for (auto& l : contour(out.grid, level)) {
            if (keep(l)) out.highlight.push_back({level, std::move(l)});
        }
    }
    return out;
}

std::vector<std::string> write_portrait(const fs::path& data_dir, const std::string& stem, const PortraitInput& in,
                                        const PortraitCurves& c) {
    std::vector<std::string> files;
    const double sx = in.x1 - in.x0, sy = in.y1 - in.y0;
    // Arrows closer than 3% of the plot (screen units) to one already placed are dropped.
    std::vector<Point> placed;
    auto emit = [&](const std::vector<LevelCurve>& curves, const std::string& kind) {
        DataTable lines({"x", "y", "level"});
        DataTable arrows({"x", "y", "dx", "dy"});
        for (const auto& lc : curves) {
            for (const auto& p : lc.line.points) lines.row({p.x, p.y, lc.level});
            lines.gap();
            // Candidates: the top and bottom of a loop, the quarter points of an open curve.
            std::vector<Point> at;
            if (lc.line.closed) {
                const auto& pts = lc.line.points;
                const auto hi = std::max_element(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.y < b.y; });
                const auto lo = std::min_element(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.y < b.y; });
                at = {*hi, *lo};
            } else {
                for (double f : {0.25, 0.75}) {
                    const double x = in.x0 + f * sx;
                    const Point* best = nullptr;
                    for (const auto& p : lc.line.points) {
                        if (!best || std::abs(p.x - x) < std::abs(best->x - x)) best = &p;
                    }
                    if (best && std::abs(best->x - x) < 0.02 * sx) at.push_back(*best);
                }
            }
            for (const auto& q : at) {
                bool near = false;
                for (const auto& p : placed) near = near || std::hypot((p.x - q.x) / sx, (p.y - q.y) / sy * in.aspect) < 0.03;
                if (near) continue;
                placed.push_back(q);
                add_arrow(arrows, q, in.flow, sx, sy, in.aspect);
            }
        }
        const std::string f = stem + "_" + kind + ".dat";
        const std::string fa = stem + "_arrows_" + kind + ".dat";
        lines.write(data_dir / f);
        arrows.write(data_dir / fa);
        files.push_back(f);
        files.push_back(fa);
    };
    emit(c.separatrix, "sep");  // first: their arrows win over nearby ones
    emit(c.highlight, "hl");
    emit(c.closed, "closed");
    emit(c.open, "open");
    return files;
}

std::vector<double> seed_levels(const std::function<double(double, double)>& f, const std::vector<Point>& seeds,
                                const std::vector<double>& avoid, double min_gap) {
    std::vector<double> v;
    for (const auto& s : seeds) {
        const double x = f(s.x, s.y);
        if (std::isfinite(x)) v.push_back(x);
    }
    if (v.empty()) return v;
    std::sort(v.begin(), v.end());
    double lo = v.front(), hi = v.back();
    for (double a : avoid) {
        lo = std::min(lo, a);
        hi = std::max(hi, a);
    }
    const double gap = min_gap * std::max(hi - lo, 1e-300);
    std::vector<double> out;
    for (double x : v) {
        bool ok = out.empty() || x - out.back() > gap;
        for (double a : avoid) ok = ok && std::abs(x - a) > gap;
        if (ok) out.push_back(x);
    }
    return out;
}

std::pair<double, double> level_range(const std::vector<LevelCurve>& curves) {
    double lo = 1e300, hi = -1e300;
    for (const auto& c : curves) {
        lo = std::min(lo, c.level);
        hi = std::max(hi, c.level);
    }
    return {lo, hi};
}

nlohmann::json level_range_json(const std::vector<LevelCurve>& curves) {
    const auto [lo, hi] = level_range(curves);
    return curves.empty() ? nlohmann::json(nullptr) : nlohmann::json::array({lo, hi});
}

std::string level_curves_text(const std::vector<LevelCurve>& curves, const std::string& kind, const std::string& invariant) {
    if (curves.empty()) return "no " + kind + " curve";
    const auto [lo, hi] = level_range(curves);
    return std::to_string(curves.size()) + " " + kind + " curves, " + invariant + " in [" + num(lo, 4) + ", " + num(hi, 4) + "]";
}

void add_distinct_level(std::vector<double>& levels, double level) {
    bool dup = false;
    for (double s : levels) dup = dup || std::abs(s - level) < 1e-12;
    if (!dup) levels.push_back(level);
}

void add_portrait_curve_plots(std::vector<std::string>& plots, const std::string& name, const PortraitCurves& curves,
                              const std::string& separatrix_style) {
    auto d = [&](const std::string& suffix) { return quoted_panel_data(name, suffix); };
    if (!curves.open.empty()) {
        plots.push_back(d("open") + " using 1:2 with lines lc 'black' lw 1.2 title 'open'");
        plots.push_back(arrows_plot(d("arrows_open"), "black"));
    }
    if (!curves.closed.empty()) {
        plots.push_back(d("closed") + " using 1:2 with lines lc 'blue' lw 1.2 title 'closed'");
        plots.push_back(arrows_plot(d("arrows_closed"), "blue"));
    }
    if (!curves.separatrix.empty()) {
        plots.push_back(d("sep") + " using 1:2 with lines lc 'red' " + separatrix_style);
        plots.push_back(arrows_plot(d("arrows_sep"), "red"));
    }
}

}  // namespace secular::figures::detail
