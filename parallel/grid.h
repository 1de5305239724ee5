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
// order) and thread-safe (it shares nothing mutable between calls; nothing GiNaC in it).
//
// Under mpirun (GridOptions::cluster) every rank runs the same command up to its grid; the
// grid's points are spread over the ranks and gathered on rank 0, and the other ranks leave the
// command there (FollowRoot): one grid per command. docs/scaling.md says how to write one.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace secular::parallel {

using PointResult = std::vector<double>;
using PointFunction = std::function<PointResult(std::size_t index)>;

class Cluster;  // parallel/cluster.h

struct GridOptions {
    // Workers on this machine (of this rank under MPI); 0: std::thread::hardware_concurrency(),
    // under MPI shared among the ranks on the machine.
    int threads = 0;
    // Under mpirun: the points are spread over the ranks (rank 0 computes too) and gathered on
    // rank 0; run_grid then returns on rank 0 only (FollowRoot elsewhere). Null: this process.
    const Cluster* cluster = nullptr;
    // The points done so far, for a long grid's progress line: called at most once every
    // progress_interval_s seconds and never before the first has passed (a short grid says
    // nothing), one call at a time, from whichever thread finished a point (on rank 0 only
    // under MPI, counting every rank's points). Empty: silent. It does not change the results.
    std::function<void(std::size_t done, std::size_t count, double elapsed_s)> progress{};
    double progress_interval_s = 5;
};

// "1200 of 40000 points (3%), 6 s, about 194 s to go": the line a command prints with progress.
[[nodiscard]] std::string progress_text(std::size_t done, std::size_t count, double elapsed_s, const std::string& points = "points");

// A GridOptions::progress that says "MAP: <progress_text>" to `message` (which must outlive the grid).
[[nodiscard]] std::function<void(std::size_t, std::size_t, double)> progress_lines(const std::function<void(const std::string&)>& message,
                                                                                   const std::string& map, const std::string& points = "points");

struct GridRun {
    std::vector<PointResult> results;  // results[i] is point i's
    int workers = 1;                   // how many computed them: threads, or under MPI ranks
    int threads = 1;                   // threads per rank
    std::string kind = "serial";       // serial | threads | mpi (design.md's `workers`)
    double wall_s = 0;
};

// A point that failed: which one, and why. The run stops handing out points at the first
// failure, and reports the failure of the lowest index: points are handed out in increasing
// order and every point already taken is finished, so that is always the first failing point
// of the grid, whatever the scheduling.
//
// Under MPI the failure names the rank that computed the point ("grid point 17 (rank 1 of 2):
// ..."), on every rank. cause() is the point's own exception when this process computed it
// and no MPI was involved, for a caller that reports it as it did before grids (its type,
// IntegrationError say, decides the message and the exit status).
class PointFailed : public std::runtime_error {
public:
    PointFailed(std::size_t index, const std::string& what, std::exception_ptr cause = nullptr);
    PointFailed(std::size_t index, int rank, int ranks, const std::string& what);
    [[nodiscard]] std::size_t index() const noexcept { return index_; }
    [[nodiscard]] int rank() const noexcept { return rank_; }  // -1: no MPI
    [[nodiscard]] int ranks() const noexcept { return ranks_; }  // 0: no MPI
    [[nodiscard]] const std::exception_ptr& cause() const noexcept { return cause_; }
    [[nodiscard]] const std::string& reason() const noexcept { return reason_; }
    // The same failure with the point's place said first ("at sigma = 1, eps = 0.05: <reason>"),
    // its index, rank and cause kept: what a map knows of its points that the runner does not.
    [[nodiscard]] PointFailed at(const std::string& place) const;

private:
    std::size_t index_;
    int rank_ = -1;
    int ranks_ = 0;
    std::string reason_;
    std::exception_ptr cause_;
};

// A rank that stopped outside any point (it could not load the compiled code, say): under MPI
// the run stops with it named.
class RankFailed : public std::runtime_error {
public:
    RankFailed(int rank, int status, const std::string& what);
    [[nodiscard]] int rank() const noexcept { return rank_; }
    [[nodiscard]] int status() const noexcept { return status_; }

private:
    int rank_;
    int status_;
};

// Computes points 0 .. count-1. Throws PointFailed for a point's exception, and
// io::Interrupted after SIGINT/SIGTERM once the workers have stopped (no partial result is
// returned, so no complete-looking output can be written from one). With a cluster: on rank 0
// the whole grid's results, on the other ranks FollowRoot once their points are sent.
[[nodiscard]] GridRun run_grid(std::size_t count, const PointFunction& point, const GridOptions& options = {});

// The number of workers run_grid uses for `count` points (threads of this process).
[[nodiscard]] int grid_workers(std::size_t count, const GridOptions& options);

// What design.md's `workers` says of a run: kind and count, e.g. {"mpi", 2}.
struct WorkersInfo {
    std::string kind;
    int count = 1;
};
[[nodiscard]] inline WorkersInfo workers_of(const GridRun& run) { return {run.kind, run.workers}; }

}  // namespace secular::parallel
