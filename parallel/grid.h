// The grid runner: one way for every map (Floquet charts, atlases, basins, sweeps over a
// second parameter, certification over many eps) to compute its points in parallel.
//
// A map is a number of points, each computed by a function of its index alone. The points'
// costs differ by orders of magnitude (a point inside a tongue integrates far longer than one
// outside), so they are handed out one at a time to whichever worker is free, and the results
// are put back in grid order. A point's result is a flat vector of numbers: that is what can be
// sent between processes, and it keeps the runner ignorant of what a map computes.
//
// The output is the same whatever the number of workers, provided the point function is
// deterministic (the same index gives the same numbers, whoever computes it and in whatever
// order) and thread-safe (it shares nothing mutable between calls).
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace secular::parallel {

using PointResult = std::vector<double>;
using PointFunction = std::function<PointResult(std::size_t index)>;

struct GridOptions {
    int threads = 0;  // workers on this machine; 0: std::thread::hardware_concurrency()
};

struct GridRun {
    std::vector<PointResult> results;  // results[i] is point i's
    int workers = 1;                   // how many computed them
    double wall_s = 0;
};

// A point that failed: which one, and why. The run stops handing out points at the first
// failure, and reports the failure of the lowest index: points are handed out in increasing
// order and every point already taken is finished, so that is always the first failing point
// of the grid, whatever the scheduling.
class PointFailed : public std::runtime_error {
public:
    PointFailed(std::size_t index, const std::string& what);
    [[nodiscard]] std::size_t index() const noexcept { return index_; }

private:
    std::size_t index_;
};

// Computes points 0 .. count-1. Throws PointFailed for a point's exception, and
// io::Interrupted after SIGINT/SIGTERM once the workers have stopped (no partial result is
// returned, so no complete-looking output can be written from one).
[[nodiscard]] GridRun run_grid(std::size_t count, const PointFunction& point, const GridOptions& options = {});

// The number of workers run_grid uses for `count` points.
[[nodiscard]] int grid_workers(std::size_t count, const GridOptions& options);

}  // namespace secular::parallel
