#include "parallel/tasks.h"

#include "io/interrupt.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace secular::parallel {

int task_threads(std::size_t count, int wanted) {
    if (wanted <= 0) wanted = static_cast<int>(std::thread::hardware_concurrency());
    const auto most = static_cast<int>(std::min<std::size_t>(count, static_cast<std::size_t>(std::numeric_limits<int>::max())));
    return std::clamp(wanted, 1, std::max(most, 1));
}

void on_threads(int threads, const std::function<void()>& work) {
    std::vector<std::jthread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
}  // joined here, also when the calling thread's work throws

std::optional<TaskFailure> run_tasks(std::size_t count, int threads, const std::function<void(std::size_t)>& task) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex lock;
    std::optional<TaskFailure> first;
    on_threads(task_threads(count, threads), [&] {
        for (;;) {
            if (stop.load() || io::interrupt_signal() != 0) return;
            const std::size_t i = next++;
            if (i >= count) return;
            try {
                task(i);
            } catch (...) {
                const std::lock_guard<std::mutex> hold(lock);
                if (!first || i < first->index) first = TaskFailure{i, std::current_exception()};
                stop = true;
            }
        }
    });
    io::check_interrupted();
    return first;
}

}  // namespace secular::parallel
