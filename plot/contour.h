// Level curves of a function sampled on a rectangular grid (marching squares), joined into
// polylines and classified: a closed curve returns to its start inside the domain (a closed
// trajectory of a phase portrait), an open one ends on the domain's border (for a phase
// variable on [-pi, pi], a curve running from one side to the other).
#pragma once

#include <functional>
#include <utility>
#include <vector>

namespace secular::figures {

struct Grid {
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    int nx = 2, ny = 2;        // samples along x and y (>= 2)
    std::vector<double> v;     // v[j * nx + i] = f(x(i), y(j))
    [[nodiscard]] double x(int i) const { return x0 + (x1 - x0) * i / (nx - 1); }
    [[nodiscard]] double y(int j) const { return y0 + (y1 - y0) * j / (ny - 1); }
    [[nodiscard]] double at(int i, int j) const { return v[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]; }
};

Grid sample_grid(const std::function<double(double, double)>& f, double x0, double x1, int nx, double y0, double y1, int ny);

struct Point {
    double x = 0, y = 0;
};

struct Polyline {
    std::vector<Point> points;
    bool closed = false;   // a loop inside the domain
    bool left = false, right = false, bottom = false, top = false;  // ends on these sides
    [[nodiscard]] double min_y() const;
    [[nodiscard]] double max_y() const;
    [[nodiscard]] double min_x() const;
    [[nodiscard]] double max_x() const;
};

// The level set f = level. Ambiguous (saddle) cells are resolved by the cell's mean.
std::vector<Polyline> contour(const Grid& grid, double level);

// Smallest distance from p to the polyline (segments), in units where x and y are scaled
// by sx and sy (so that a tolerance can be given as a fraction of the axis ranges).
double distance_to(const Polyline& line, Point p, double sx = 1, double sy = 1);

}  // namespace secular::figures
