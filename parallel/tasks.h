// Tasks on the local cores: every pool of worker threads in the tool starts here. The grid runner
// (parallel/grid.h) computes its points on them, the figure pool its panels, the renderer its
// gnuplot processes.
//
// A task is a function of its index alone. Indices are handed out one at a time, in increasing
// order, to whichever thread is free (costs differ by orders of magnitude: a Floquet cell inside a
// tongue, a figure of many integrations). After a failure, or after SIGINT/SIGTERM, no further
// index is handed out, and every task already taken finishes: so the failure reported, that of
// the lowest index, is the first failing task of the whole list, whatever the scheduling and the
// number of threads.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <optional>

namespace secular::parallel {

// The threads for `count` tasks: `wanted`, or every core when it is 0 or less, at least 1 and
// at most count (and 1 for no task).
[[nodiscard]] int task_threads(std::size_t count, int wanted);

// Runs `work` on `threads` threads, the calling one among them, and joins them (also when the
// calling thread's `work` throws, which is then rethrown). `work` must not throw on the others:
// it is the caller's loop, which catches its own failures (run_tasks' does).
void on_threads(int threads, const std::function<void()>& work);

// The lowest failing task: its index and its exception.
struct TaskFailure {
    std::size_t index = 0;
    std::exception_ptr error;
};

// Runs task(0) .. task(count-1) on `threads` threads (task_threads decides; the calling thread
// is one of them). Returns the failure of the lowest index, if any, for the caller to report
// as it sees fit (std::rethrow_exception(f->error) keeps its type). After SIGINT/SIGTERM it
// throws io::Interrupted once every thread has joined, before any failure.
[[nodiscard]] std::optional<TaskFailure> run_tasks(std::size_t count, int threads, const std::function<void(std::size_t)>& task);

}  // namespace secular::parallel
