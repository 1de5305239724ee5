#include "parallel/grid.h"

#include "io/interrupt.h"
#include "parallel/cluster.h"
#include "parallel/tasks.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>

namespace secular::parallel {

PointFailed::PointFailed(std::size_t index, const std::string& what, std::exception_ptr cause)
    : std::runtime_error("grid point " + std::to_string(index) + ": " + what), index_(index), reason_(what), cause_(std::move(cause)) {}

PointFailed::PointFailed(std::size_t index, int rank, int ranks, const std::string& what)
    : std::runtime_error("grid point " + std::to_string(index) + " (rank " + std::to_string(rank) + " of " + std::to_string(ranks) + "): " + what),
      index_(index),
      rank_(rank),
      ranks_(ranks),
      reason_(what) {}

PointFailed PointFailed::at(const std::string& place) const {
    const std::string why = place + ": " + reason_;
    return rank_ >= 0 ? PointFailed(index_, rank_, ranks_, why) : PointFailed(index_, why, cause_);
}

RankFailed::RankFailed(int rank, int status, const std::string& what)
    : std::runtime_error("rank " + std::to_string(rank) + " stopped (exit status " + std::to_string(status) + "): " + what), rank_(rank), status_(status) {}

std::string progress_text(std::size_t done, std::size_t count, double elapsed_s, const std::string& points) {
    const auto whole = [](double x) { return std::to_string(static_cast<long long>(std::llround(x))); };
    std::string text = std::to_string(done) + " of " + std::to_string(count) + " " + points;
    if (count > 0) text += " (" + whole(100.0 * static_cast<double>(done) / static_cast<double>(count)) + "%)";
    text += ", " + whole(elapsed_s) + " s";
    // The points so far at their mean cost: a guess (costs differ along a map), said as one.
    if (done > 0 && done < count) text += ", about " + whole(elapsed_s * static_cast<double>(count - done) / static_cast<double>(done)) + " s to go";
    return text;
}

std::function<void(std::size_t, std::size_t, double)> progress_lines(const std::function<void(const std::string&)>& message, const std::string& map,
                                                                     const std::string& points) {
    return [&message, map, points](std::size_t done, std::size_t count, double elapsed) { message(map + ": " + progress_text(done, count, elapsed, points)); };
}

int grid_workers(std::size_t count, const GridOptions& options) {
    int wanted = options.threads;
    // The ranks on one machine share its cores.
    if (wanted <= 0 && options.cluster != nullptr)
        wanted = std::max(static_cast<int>(std::thread::hardware_concurrency()) / std::max(options.cluster->local_size(), 1), 1);
    return task_threads(count, wanted);
}

namespace {

using clock = std::chrono::steady_clock;

// GridOptions::progress: counts the points done and calls it now and then.
class Progress {
public:
    Progress(const GridOptions& options, std::size_t count)
        : report_(options.progress), interval_(options.progress_interval_s), count_(count), start_(clock::now()), next_(interval_) {}

    // Thread-safe; cheap when there is nothing to report (an atomic increment and a clock read).
    void add(std::size_t points = 1) {
        if (!report_) return;
        const std::size_t done = done_ += points;
        const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
        if (elapsed < next_.load() || done >= count_) return;
        const std::unique_lock<std::mutex> hold(lock_, std::try_to_lock);
        if (!hold.owns_lock() || elapsed < next_.load()) return;  // another thread is reporting
        next_ = elapsed + interval_;
        report_(done, count_, elapsed);
    }

private:
    const std::function<void(std::size_t, std::size_t, double)>& report_;
    double interval_;
    std::size_t count_;
    clock::time_point start_;
    std::atomic<std::size_t> done_{0};
    std::atomic<double> next_;
    std::mutex lock_;
};

// How often an idle rank looks at its messages: rank 0 from every 50 us while messages come to
// every millisecond when none does, another rank every millisecond (it keeps look_ahead_s of
// work at hand, so it never waits that long). Each look wakes a thread and asks MPI: at 10
// kHz on two ranks that took a tenth of the cores of a loaded machine.
constexpr std::chrono::microseconds busy_sleep{50};
constexpr std::chrono::microseconds idle_sleep{1000};

// The failure of the lowest index seen so far, whichever worker or rank it came from.
struct FirstFailure {
    std::mutex lock;
    std::optional<std::size_t> index;
    int rank = -1;
    std::string what;
    std::exception_ptr cause;

    void note(std::size_t i, int r, std::string w, std::exception_ptr c) {
        const std::lock_guard<std::mutex> hold(lock);
        if (index && *index <= i) return;
        index = i;
        rank = r;
        what = std::move(w);
        cause = std::move(c);
    }
};

// Runs point(i), or says why it failed (the message, and the exception itself).
std::variant<PointResult, std::pair<std::string, std::exception_ptr>> attempt(const PointFunction& point, std::size_t i) {
    try {
        return point(i);
    } catch (const std::exception& e) {
        return std::pair<std::string, std::exception_ptr>(e.what(), std::current_exception());
    } catch (...) {
        return std::pair<std::string, std::exception_ptr>("unknown exception", std::current_exception());
    }
}

// Computes the points `take` hands out until it has none, on `threads` threads (the calling
// one among them).
template <typename Take, typename Store, typename Fail>
void local_pool(int threads, const PointFunction& point, Take take, Store store, Fail fail) {
    on_threads(threads, [&] {
        for (std::optional<std::size_t> i = take(); i; i = take()) {
            // A worker thread cannot throw: after a signal or a failure it stops taking points,
            // and the calling thread reports either once every worker has joined.
            if (io::interrupt_signal() != 0) return;
            auto r = attempt(point, *i);
            if (auto* ok = std::get_if<PointResult>(&r)) store(*i, std::move(*ok));
            else fail(*i, std::get<1>(r));
        }
    });
}

// What an exception says.
std::string message_of(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const std::exception& x) {
        return x.what();
    } catch (...) {
        return "unknown exception";
    }
}

GridRun local_run(std::size_t count, const PointFunction& point, const GridOptions& options) {
    const auto start = clock::now();
    Progress progress(options, count);
    GridRun run;
    run.results.resize(count);
    run.workers = grid_workers(count, options);
    run.threads = run.workers;
    run.kind = run.workers > 1 ? "threads" : "serial";
    const auto failure = run_tasks(count, run.workers, [&](std::size_t i) {
        run.results[i] = point(i);
        progress.add();
    });
    if (failure) throw PointFailed(failure->index, message_of(failure->error), failure->error);
    run.wall_s = std::chrono::duration<double>(clock::now() - start).count();
    return run;
}

// The kinds of end a grid's `done` message tells the other ranks.
enum class End : char { complete, failed, interrupted };

// Rank 0: its own workers take points as on one machine; the calling thread hands points to
// the other ranks as they ask (a result is the request for the next point) and stores their
// results, until every point handed out has come back.
GridRun root_run(std::size_t count, const PointFunction& point, const GridOptions& options, const Cluster& cluster) {
    const auto start = clock::now();
    const std::uint64_t grid = cluster.next_grid();
    Progress progress(options, count);
    GridRun run;
    run.results.resize(count);
    run.threads = grid_workers(count, options);
    run.workers = cluster.size();
    run.kind = "mpi";
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    FirstFailure failure;
    std::optional<RankFailed> rank_failure;
    auto take = [&]() -> std::optional<std::size_t> {
        if (stop.load()) return std::nullopt;
        const std::size_t i = next++;
        return i < count ? std::optional(i) : std::nullopt;
    };
    std::vector<long> outstanding(static_cast<std::size_t>(cluster.size()), 0);
    auto hand_out = [&](int rank, std::uint64_t wanted) {
        Packer p;
        p.put(grid);
        std::vector<std::uint64_t> indices;
        while (indices.size() < wanted) {
            const auto i = take();
            if (!i) break;
            indices.push_back(*i);
        }
        if (indices.empty()) return;
        p.put(static_cast<std::uint64_t>(indices.size()));
        for (const auto i : indices) p.put(i);
        cluster.send(rank, Cluster::assign, p.bytes());
        outstanding[static_cast<std::size_t>(rank)] += static_cast<long>(indices.size());
    };
    auto handle = [&](const Message& m) {
        Unpacker u(m.bytes);
        auto& mine = outstanding[static_cast<std::size_t>(m.source)];
        if (m.tag == Cluster::abort_run) {
            const int status = u.get<int>();
            rank_failure.emplace(m.source, status, u.get_string());
            mine = 0;
            stop = true;
            return;
        }
        if (u.get<std::uint64_t>() != grid) return;  // left over from an earlier grid
        if (m.tag == Cluster::request) {
            hand_out(m.source, u.get<std::uint64_t>());
        } else if (m.tag == Cluster::result) {
            // Several results at once, and how many more points the rank wants.
            const auto wanted = u.get<std::uint64_t>();
            const auto n = u.get<std::uint64_t>();
            for (std::uint64_t k = 0; k < n; ++k) {
                const auto i = static_cast<std::size_t>(u.get<std::uint64_t>());
                run.results.at(i) = u.get_doubles();
                --mine;
            }
            progress.add(static_cast<std::size_t>(n));
            hand_out(m.source, wanted);
        } else if (m.tag == Cluster::failed) {
            const auto i = static_cast<std::size_t>(u.get<std::uint64_t>());
            failure.note(i, m.source, u.get_string(), nullptr);
            stop = true;
            --mine;
        }
    };
    std::atomic<int> active{0};
    {
        run.threads = std::max(run.threads, 1);
        active = run.threads;
        std::jthread workers([&] {
            local_pool(
                run.threads, point, take,
                [&](std::size_t i, PointResult r) {
                    run.results[i] = std::move(r);
                    progress.add();
                },
                [&](std::size_t i, const std::pair<std::string, std::exception_ptr>& why) {
                    failure.note(i, 0, why.first, nullptr);
                    stop = true;
                });
            active = 0;
        });
        auto sleep = busy_sleep;
        for (;;) {
            bool busy = false;
            while (auto m = cluster.poll(-1)) {
                busy = true;
                handle(*m);
            }
            sleep = busy ? busy_sleep : std::min(2 * sleep, std::chrono::microseconds(idle_sleep));
            if (io::interrupt_signal() != 0) {
                stop = true;
                break;
            }
            const bool handed_all = stop.load() || next.load() >= count;
            const bool back = std::all_of(outstanding.begin(), outstanding.end(), [](long n) { return n == 0; });
            if (handed_all && back && active.load() == 0) break;
            if (!busy) std::this_thread::sleep_for(sleep);
        }
    }  // rank 0's workers joined
    const End end = io::interrupt_signal() != 0 ? End::interrupted : (failure.index || rank_failure) ? End::failed : End::complete;
    Packer p;
    p.put(grid).put(static_cast<char>(end));
    for (int r = 1; r < cluster.size(); ++r) cluster.send(r, Cluster::done, p.bytes());
    io::check_interrupted();
    if (rank_failure) throw *rank_failure;
    if (failure.index) throw PointFailed(*failure.index, failure.rank, cluster.size(), failure.what);
    run.wall_s = std::chrono::duration<double>(clock::now() - start).count();
    return run;
}

// Another rank: asks rank 0 for points, computes them on its threads and sends the results
// back, until rank 0 says the grid is over; then leaves the command (FollowRoot), rank 0
// writing the outputs. It keeps enough points at hand that its threads never wait for rank 0's
// answer: two a thread, and once the points' cost is known, look_ahead of work a thread (a
// Floquet cell takes a tenth of a millisecond, less than a loaded machine takes to wake a
// sleeping thread). Results finished together go in one message.
constexpr double look_ahead_s = 0.02;

[[noreturn]] void worker_run(std::size_t count, const PointFunction& point, const GridOptions& options, const Cluster& cluster) {
    const std::uint64_t grid = cluster.next_grid();
    const int threads = std::max(grid_workers(count, options), 1);
    std::mutex queue_lock;
    std::condition_variable queue_ready;
    std::deque<std::size_t> queue;
    bool no_more = false;
    struct Done {
        std::size_t index;
        PointResult result;
        std::optional<std::string> failure;
    };
    std::mutex outbox_lock;
    std::condition_variable outbox_ready;
    std::vector<Done> outbox;
    std::atomic<long long> busy_ns{0};
    std::atomic<long> computed{0};
    auto take = [&]() -> std::optional<std::size_t> {
        std::unique_lock<std::mutex> hold(queue_lock);
        queue_ready.wait(hold, [&] { return !queue.empty() || no_more; });
        if (queue.empty()) return std::nullopt;
        const std::size_t i = queue.front();
        queue.pop_front();
        // The last point at hand: the rank must ask for more now, not at its next look.
        if (queue.empty()) outbox_ready.notify_one();
        return i;
    };
    auto post = [&](Done d) {
        const std::lock_guard<std::mutex> hold(outbox_lock);
        outbox.push_back(std::move(d));
    };
    auto stop_workers = [&] {
        {
            const std::lock_guard<std::mutex> hold(queue_lock);
            no_more = true;
            queue.clear();
        }
        queue_ready.notify_all();
    };
    // The point function timed: the cost a point sets how far ahead the rank asks.
    const PointFunction timed = [&](std::size_t i) {
        const auto start = clock::now();
        PointResult r = point(i);
        busy_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - start).count();
        ++computed;
        return r;
    };
    long in_hand = 0;  // handed to this rank and not yet sent back
    const auto wanted = [&]() -> std::uint64_t {
        long target = 2L * threads;
        if (const long n = computed.load(); n > 0) {
            const double cost = 1e-9 * static_cast<double>(busy_ns.load()) / static_cast<double>(n);
            target = std::max(target, static_cast<long>(look_ahead_s / std::max(cost, 1e-9)) * threads);
        }
        return static_cast<std::uint64_t>(std::max(target - in_hand, 0L));
    };
    {
        std::jthread workers([&] {
            local_pool(
                threads, timed, take, [&](std::size_t i, PointResult r) { post({i, std::move(r), std::nullopt}); },
                [&](std::size_t i, const std::pair<std::string, std::exception_ptr>& why) { post({i, {}, why.first}); });
        });
        // Destroyed before `workers` joins them, also when a send throws: no worker waits on.
        struct Release {
            decltype(stop_workers)& release;
            ~Release() { release(); }
        } const release{stop_workers};
        Packer ask;
        ask.put(grid).put(wanted());
        cluster.send(0, Cluster::request, ask.bytes());
        bool over = false;
        while (!over) {
            std::vector<Done> sending;
            {
                std::unique_lock<std::mutex> hold(outbox_lock);
                outbox_ready.wait_for(hold, idle_sleep);
                sending.swap(outbox);
            }
            std::uint64_t results = 0;
            for (const auto& d : sending) {
                --in_hand;
                if (!d.failure) {
                    ++results;
                    continue;
                }
                Packer p;
                p.put(grid).put(static_cast<std::uint64_t>(d.index)).put_string(*d.failure);
                cluster.send(0, Cluster::failed, p.bytes());
            }
            if (results > 0) {
                Packer p;
                p.put(grid).put(wanted()).put(results);
                for (const auto& d : sending) {
                    if (!d.failure) p.put(static_cast<std::uint64_t>(d.index)).put_doubles(d.result);
                }
                cluster.send(0, Cluster::result, p.bytes());
            }
            while (auto m = cluster.poll(0)) {
                Unpacker u(m->bytes);
                if (m->tag == Cluster::final_word) {
                    cluster.set_final_status(u.get<int>());
                    cluster.set_told_by_root();
                    over = true;
                    break;
                }
                if (u.get<std::uint64_t>() != grid) continue;
                if (m->tag == Cluster::assign) {
                    const auto n = u.get<std::uint64_t>();
                    {
                        const std::lock_guard<std::mutex> hold(queue_lock);
                        for (std::uint64_t k = 0; k < n; ++k) queue.push_back(static_cast<std::size_t>(u.get<std::uint64_t>()));
                    }
                    in_hand += static_cast<long>(n);
                    queue_ready.notify_all();
                } else if (m->tag == Cluster::done) {
                    cluster.set_told_by_root();
                    over = true;
                    break;
                }
            }
            if (io::interrupt_signal() != 0) over = true;
        }
    }  // the workers joined
    io::check_interrupted();
    throw FollowRoot{};
}

}  // namespace

GridRun run_grid(std::size_t count, const PointFunction& point, const GridOptions& options) {
    const Cluster* cluster = options.cluster;
    if (cluster == nullptr || cluster->size() <= 1) return local_run(count, point, options);
    if (cluster->root()) return root_run(count, point, options, *cluster);
    worker_run(count, point, options, *cluster);
}

}  // namespace secular::parallel
