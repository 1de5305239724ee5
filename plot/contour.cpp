#include "plot/contour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace secular::figures {

Grid sample_grid(const std::function<double(double, double)>& f, double x0, double x1, int nx, double y0, double y1, int ny) {
    Grid g;
    g.x0 = x0;
    g.x1 = x1;
    g.y0 = y0;
    g.y1 = y1;
    g.nx = std::max(nx, 2);
    g.ny = std::max(ny, 2);
    g.v.resize(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
    for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) g.v[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(i)] = f(g.x(i), g.y(j));
    }
    return g;
}

double Polyline::min_y() const {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& p : points) m = std::min(m, p.y);
    return m;
}
double Polyline::max_y() const {
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& p : points) m = std::max(m, p.y);
    return m;
}
double Polyline::min_x() const {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& p : points) m = std::min(m, p.x);
    return m;
}
double Polyline::max_x() const {
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& p : points) m = std::max(m, p.x);
    return m;
}

namespace {

using Key = long long;

struct Segment {
    Key a, b;
};

}  // namespace

std::vector<Polyline> contour(const Grid& g, double level) {
    const int nx = g.nx, ny = g.ny;
    auto hkey = [&](int i, int j) { return 2 * (static_cast<Key>(j) * nx + i); };
    auto vkey = [&](int i, int j) { return 2 * (static_cast<Key>(j) * nx + i) + 1; };
    auto point_of = [&](Key k) {
        const Key cell = k / 2;
        const int i = static_cast<int>(cell % nx), j = static_cast<int>(cell / nx);
        const double va = g.at(i, j);
        if (k % 2 == 0) {
            const double vb = g.at(i + 1, j);
            const double t = vb == va ? 0.5 : (level - va) / (vb - va);
            return Point{g.x(i) + t * (g.x(i + 1) - g.x(i)), g.y(j)};
        }
        const double vb = g.at(i, j + 1);
        const double t = vb == va ? 0.5 : (level - va) / (vb - va);
        return Point{g.x(i), g.y(j) + t * (g.y(j + 1) - g.y(j))};
    };
    std::vector<Segment> segs;
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            const std::array<double, 4> c{g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
            bool finite = true;
            for (double v : c) finite = finite && std::isfinite(v);
            if (!finite) continue;
            int code = 0;
            for (int k = 0; k < 4; ++k) code |= (c[static_cast<std::size_t>(k)] > level ? 1 : 0) << k;
            if (code == 0 || code == 15) continue;
            const std::array<Key, 4> e{hkey(i, j), vkey(i + 1, j), hkey(i, j + 1), vkey(i, j)};
            auto add = [&](int p, int q) { segs.push_back({e[static_cast<std::size_t>(p)], e[static_cast<std::size_t>(q)]}); };
            const bool centre_above = (c[0] + c[1] + c[2] + c[3]) / 4 > level;
            switch (code) {
                case 1: add(3, 0); break;
                case 2: add(0, 1); break;
                case 3: add(3, 1); break;
                case 4: add(1, 2); break;
                case 5:
                    if (centre_above) {
                        add(0, 1);
                        add(2, 3);
                    } else {
                        add(3, 0);
                        add(1, 2);
                    }
                    break;
                case 6: add(0, 2); break;
                case 7: add(3, 2); break;
                case 8: add(2, 3); break;
                case 9: add(0, 2); break;
                case 10:
                    if (centre_above) {
                        add(3, 0);
                        add(1, 2);
                    } else {
                        add(0, 1);
                        add(2, 3);
                    }
                    break;
                case 11: add(1, 2); break;
                case 12: add(1, 3); break;
                case 13: add(0, 1); break;
                case 14: add(3, 0); break;
                default: break;
            }
        }
    }
    std::unordered_map<Key, std::array<int, 2>> adj;
    adj.reserve(segs.size() * 2);
    for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
        for (Key k : {segs[static_cast<std::size_t>(s)].a, segs[static_cast<std::size_t>(s)].b}) {
            auto it = adj.find(k);
            if (it == adj.end()) {
                adj.emplace(k, std::array<int, 2>{s, -1});
            } else if (it->second[1] < 0) {
                it->second[1] = s;
            }
        }
    }
    auto on_border = [&](Key k, Polyline& line) {
        const Key cell = k / 2;
        const int i = static_cast<int>(cell % nx), j = static_cast<int>(cell / nx);
        if (k % 2 == 0) {
            if (j == 0) line.bottom = true;
            if (j == ny - 1) line.top = true;
        } else {
            if (i == 0) line.left = true;
            if (i == nx - 1) line.right = true;
        }
    };
    std::vector<char> used(segs.size(), 0);
    std::vector<Polyline> out;
    auto walk = [&](int s0, Key start) {
        Polyline line;
        Key k = start;
        int s = s0;
        line.points.push_back(point_of(k));
        while (s >= 0 && !used[static_cast<std::size_t>(s)]) {
            used[static_cast<std::size_t>(s)] = 1;
            const Segment& seg = segs[static_cast<std::size_t>(s)];
            k = seg.a == k ? seg.b : seg.a;
            line.points.push_back(point_of(k));
            const auto& nb = adj[k];
            s = nb[0] == s ? nb[1] : nb[0];
        }
        if (k == start && line.points.size() > 2) {
            line.closed = true;
        } else {
            on_border(start, line);
            on_border(k, line);
        }
        out.push_back(std::move(line));
    };
    // Open chains first (from an end with a single segment), then loops.
    for (const auto& [k, nb] : adj) {
        if (nb[1] < 0 && !used[static_cast<std::size_t>(nb[0])]) walk(nb[0], k);
    }
    for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
        if (!used[static_cast<std::size_t>(s)]) walk(s, segs[static_cast<std::size_t>(s)].a);
    }
    return out;
}

double distance_to(const Polyline& line, Point p, double sx, double sy) {
    double best = std::numeric_limits<double>::infinity();
    const auto& q = line.points;
    for (std::size_t i = 0; i + 1 < q.size(); ++i) {
        const double ax = q[i].x / sx, ay = q[i].y / sy, bx = q[i + 1].x / sx, by = q[i + 1].y / sy;
        const double px = p.x / sx, py = p.y / sy;
        const double dx = bx - ax, dy = by - ay;
        const double l2 = dx * dx + dy * dy;
        double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        best = std::min(best, std::hypot(px - ax - t * dx, py - ay - t * dy));
    }
    if (q.size() == 1) best = std::hypot((p.x - q[0].x) / sx, (p.y - q[0].y) / sy);
    return best;
}

}  // namespace secular::figures
