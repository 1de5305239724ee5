// Phase portraits as level curves of an invariant (a derived Hamiltonian, a first integral):
// contours traced on a grid (plot/contour.h), classified as closed, open, separatrix and
// highlighted curves, written as data files with arrows in the flow's direction, and their
// gnuplot plots. Used by the generic portrait (plot/generic_portrait.h) and the paper's drivers.
#pragma once

#include "plot/contour.h"
#include "plot/gnuplot.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace secular::figures::detail {

namespace fs = std::filesystem;

struct PortraitInput {
    std::function<double(double, double)> invariant;                     // f(x, y)
    std::function<std::pair<double, double>(double, double)> flow;       // (dx/dT, dy/dT)
    double x0 = -3.141592653589793, x1 = 3.141592653589793, y0 = 0, y1 = 1;
    int nx = 481, ny = 321;
    std::vector<double> levels;             // ordinary trajectories
    std::vector<double> separatrix_levels;  // drawn in red
    std::vector<double> highlight_levels;   // drawn apart (e.g. the green trajectory)
    double aspect = 0.62;                   // plot height / width, for the arrows
};

struct LevelCurve {
    double level = 0;
    Polyline line;
};

struct PortraitCurves {
    std::vector<LevelCurve> closed, open, separatrix, highlight;
    Grid grid;
};

// Contours of the invariant at the levels, classified by shape: closed loops and open
// curves (ending on the border); separatrix and highlighted levels kept apart.
PortraitCurves trace_portrait(const PortraitInput& in);

// Writes STEM_{closed,open,sep,hl}.dat and STEM_arrows_{...}.dat (arrows at 30% and 70% of
// each curve's length, direction from the flow); returns the files written (names only).
std::vector<std::string> write_portrait(const fs::path& data_dir, const std::string& stem, const PortraitInput& in,
                                        const PortraitCurves& curves);

// The lowest and highest level of the curves (1e300, -1e300 when there are none).
std::pair<double, double> level_range(const std::vector<LevelCurve>& curves);
// The same for a sidecar: [lowest, highest], null when there are no curves.
nlohmann::json level_range_json(const std::vector<LevelCurve>& curves);
// "no closed curve", or "3 closed curves, H in [lo, hi]" (kind "closed", invariant "H").
std::string level_curves_text(const std::vector<LevelCurve>& curves, const std::string& kind, const std::string& invariant);
// Appends `level` unless it is within 1e-12 of one already there (saddles on one separatrix).
void add_distinct_level(std::vector<double>& levels, double level);
// The plots of write_portrait's curves and their arrows: open (black) and closed (blue),
// line width 1.2, and the separatrix (red) with `separatrix_style` (its width and title).
void add_portrait_curve_plots(std::vector<std::string>& plots, const std::string& name, const PortraitCurves& curves,
                              const std::string& separatrix_style);

// Levels from seed points: the invariant at each seed, sorted, with levels closer than
// `min_gap` (relative to their range) to each other or to an `avoid` level dropped.
std::vector<double> seed_levels(const std::function<double(double, double)>& f, const std::vector<Point>& seeds,
                                const std::vector<double>& avoid, double min_gap);

}  // namespace secular::figures::detail
