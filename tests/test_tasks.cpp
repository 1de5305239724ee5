// parallel/tasks.h: the thread pool every map, the figure pool and the renderer run on.
#include "parallel/tasks.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "io/interrupt.h"

namespace {

using secular::parallel::run_tasks;
using secular::parallel::task_threads;

TEST(Tasks, EveryTaskRunsOnceOnAsManyThreadsAsAsked) {
    std::vector<std::atomic<int>> runs(200);
    std::mutex lock;
    std::set<std::thread::id> ids;
    const auto failure = run_tasks(runs.size(), 3, [&](std::size_t i) {
        ++runs[i];
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        const std::lock_guard<std::mutex> hold(lock);
        ids.insert(std::this_thread::get_id());
    });
    EXPECT_FALSE(failure.has_value());
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
    EXPECT_EQ(ids.size(), 3U);
    EXPECT_TRUE(ids.count(std::this_thread::get_id()) == 1) << "the calling thread is one of the workers";
}

TEST(Tasks, ThreadsAreClampedToTheTasks) {
    EXPECT_EQ(task_threads(2, 8), 2);
    EXPECT_EQ(task_threads(0, 8), 1);
    EXPECT_EQ(task_threads(100, 1), 1);
    EXPECT_GE(task_threads(100, 0), 1);
    EXPECT_FALSE(run_tasks(0, 4, [](std::size_t) { throw std::runtime_error("never called"); }).has_value());
}

// Task 3 fails late and task 9 early: the failure reported is task 3's, the first of the list,
// on one thread and on several; and no task after a failure is started on one thread.
TEST(Tasks, TheLowestFailingTaskIsReportedWithItsException) {
    for (const int threads : {1, 2, 4}) {
        std::atomic<int> started{0};
        const auto failure = run_tasks(30, threads, [&](std::size_t i) {
            ++started;
            if (i == 3) {
                std::this_thread::sleep_for(std::chrono::milliseconds(40));
                throw std::invalid_argument("task three");
            }
            if (i == 9) throw std::runtime_error("task nine");
        });
        ASSERT_TRUE(failure.has_value()) << threads << " threads";
        EXPECT_EQ(failure->index, 3U) << threads << " threads";
        try {
            std::rethrow_exception(failure->error);
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()), "task three");
        } catch (...) {
            ADD_FAILURE() << "the exception lost its type";
        }
        if (threads == 1) {
            EXPECT_EQ(started.load(), 4) << "tasks after the failure were started";
        }
        EXPECT_LT(started.load(), 30) << threads << " threads: the run did not stop after the failure";
    }
}

// After SIGINT no further task starts, and the run ends in io::Interrupted (not a failure).
TEST(Tasks, AnInterruptStopsHandingOutTasks) {
    secular::io::install_interrupt_handlers();
    std::atomic<int> started{0};
    try {
        (void)run_tasks(100, 2, [&](std::size_t i) {
            ++started;
            if (i == 5) std::raise(SIGINT);
        });
        FAIL() << "no io::Interrupted";
    } catch (const secular::io::Interrupted& e) {
        EXPECT_EQ(e.signal(), SIGINT);
    }
    secular::io::clear_interrupt();
    EXPECT_LE(started.load(), 8);
}

}  // namespace
