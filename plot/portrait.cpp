// Phase portraits as level curves of a derived invariant (plot/toolkit.h).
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

}  // namespace secular::figures::detail
