#include "parallel/grid.h"

#include "io/interrupt.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

namespace secular::parallel {

PointFailed::PointFailed(std::size_t index, const std::string& what)
    : std::runtime_error("grid point " + std::to_string(index) + ": " + what), index_(index) {}

int grid_workers(std::size_t count, const GridOptions& options) {
    const int wanted = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    const auto most = static_cast<int>(std::min<std::size_t>(count, static_cast<std::size_t>(std::numeric_limits<int>::max())));
    return std::clamp(wanted, 1, std::max(most, 1));
}

GridRun run_grid(std::size_t count, const PointFunction& point, const GridOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    GridRun run;
    run.results.resize(count);
    run.workers = grid_workers(count, options);

    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex failure_lock;
    std::optional<std::size_t> failed_index;
    std::string failure;

    auto work = [&] {
        for (std::size_t i = next++; i < count; i = next++) {
            // A worker thread cannot throw: after a signal or a failure it stops taking points,
            // and the calling thread reports either once every worker has joined.
            if (failed.load() || io::interrupt_signal() != 0) return;
            try {
                run.results[i] = point(i);
            } catch (const std::exception& e) {
                const std::lock_guard<std::mutex> hold(failure_lock);
                if (!failed_index || i < *failed_index) {
                    failed_index = i;
                    failure = e.what();
                }
                failed = true;
            } catch (...) {
                const std::lock_guard<std::mutex> hold(failure_lock);
                if (!failed_index || i < *failed_index) {
                    failed_index = i;
                    failure = "unknown exception";
                }
                failed = true;
            }
        }
    };
    {
        std::vector<std::jthread> pool;
        for (int t = 1; t < run.workers; ++t) pool.emplace_back(work);
        work();
    }  // joined here
    io::check_interrupted();
    if (failed_index) throw PointFailed(*failed_index, failure);
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

}  // namespace secular::parallel
