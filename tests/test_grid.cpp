// parallel/grid.h: the grid runner every map computes its points through.
#include "parallel/grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>
#include <atomic>
#include <chrono>
#include <vector>

namespace {

using secular::parallel::GridOptions;
using secular::parallel::PointFailed;
using secular::parallel::PointResult;
using secular::parallel::run_grid;

// Costs that differ by orders of magnitude, as inside and outside a tongue: the results must
// still come back in grid order, the same for one worker and for several.
PointResult uneven(std::size_t i) {
    const long n = (i % 7 == 0) ? 200000 : 10;
    double s = 0;
    for (long k = 1; k <= n; ++k) s += std::sin(static_cast<double>(i) + 1.0 / static_cast<double>(k));
    return {static_cast<double>(i), s};
}

TEST(Grid, ResultsComeBackInGridOrder) {
    const auto run = run_grid(50, uneven, GridOptions{.threads = 3});
    ASSERT_EQ(run.results.size(), 50U);
    EXPECT_EQ(run.workers, 3);
    for (std::size_t i = 0; i < 50; ++i) EXPECT_EQ(run.results[i].at(0), static_cast<double>(i));
}

TEST(Grid, OneWorkerAndSeveralGiveTheSameNumbers) {
    const auto one = run_grid(40, uneven, GridOptions{.threads = 1});
    const auto three = run_grid(40, uneven, GridOptions{.threads = 3});
    EXPECT_EQ(one.workers, 1);
    EXPECT_EQ(one.results, three.results);
}

TEST(Grid, NeverMoreWorkersThanPoints) {
    EXPECT_EQ(run_grid(2, uneven, GridOptions{.threads = 8}).workers, 2);
    EXPECT_EQ(run_grid(0, uneven, GridOptions{.threads = 8}).results.size(), 0U);
}

// Two points fail; the first of the grid is named whatever the scheduling (point 5 is cheap
// and point 3 dear, so with several workers 5 usually fails first in time).
TEST(Grid, TheFirstFailingPointOfTheGridIsNamed) {
    auto point = [](std::size_t i) -> PointResult {
        if (i == 3) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            throw std::runtime_error("no convergence");
        }
        if (i == 5) throw std::runtime_error("step size underflow");
        return {1.0};
    };
    for (const int threads : {1, 2, 4}) {
        try {
            (void)run_grid(20, point, GridOptions{.threads = threads});
            FAIL() << "no failure reported with " << threads << " workers";
        } catch (const PointFailed& e) {
            EXPECT_EQ(e.index(), 3U) << threads << " workers";
            EXPECT_STREQ(e.what(), "grid point 3: no convergence");
        }
    }
}

}  // namespace

namespace {

// design.md's `workers`: serial for one thread, threads for several (mpi: tests/grid_workers.py).
TEST(Grid, SaysWhoComputed) {
    const auto one = run_grid(10, uneven, GridOptions{.threads = 1});
    EXPECT_EQ(one.kind, "serial");
    EXPECT_EQ(secular::parallel::workers_of(one).count, 1);
    const auto two = run_grid(10, uneven, GridOptions{.threads = 2});
    EXPECT_EQ(two.kind, "threads");
    EXPECT_EQ(secular::parallel::workers_of(two).count, 2);
}

// A caller that reported a point's own exception before it was a grid (certify: an
// IntegrationError names the eps) still can: the failure keeps it, with no rank outside MPI.
TEST(Grid, AFailureKeepsThePointsOwnException) {
    struct Mine : std::runtime_error {
        using std::runtime_error::runtime_error;
    };
    try {
        (void)run_grid(6, [](std::size_t i) -> PointResult {
            if (i == 4) throw Mine("four");
            return {0.0};
        }, GridOptions{.threads = 2});
        FAIL() << "no failure";
    } catch (const PointFailed& e) {
        EXPECT_EQ(e.rank(), -1);
        EXPECT_EQ(e.reason(), "four");
        ASSERT_TRUE(e.cause());
        EXPECT_THROW(std::rethrow_exception(e.cause()), Mine);
    }
}

}  // namespace

namespace {

// A long grid reports its progress now and then, one call at a time, the counts growing; a
// short one says nothing; the results are the same with and without it.
TEST(Grid, ALongGridReportsItsProgressAndAShortOneDoesNot) {
    auto slow = [](std::size_t i) -> PointResult {
        std::this_thread::sleep_for(std::chrono::milliseconds(3));
        return {static_cast<double>(i) * 0.5};
    };
    for (const int threads : {1, 3}) {
        std::vector<std::size_t> seen;
        std::atomic<int> inside{0};
        bool overlapped = false;
        GridOptions o{.threads = threads};
        o.progress_interval_s = 0.02;
        o.progress = [&](std::size_t done, std::size_t count, double elapsed) {
            overlapped = overlapped || ++inside > 1;
            EXPECT_EQ(count, 60U);
            EXPECT_GE(elapsed, 0.02);
            seen.push_back(done);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            --inside;
        };
        const auto run = run_grid(60, slow, o);
        EXPECT_FALSE(overlapped) << threads << " threads";
        ASSERT_GE(seen.size(), 2U) << threads << " threads";
        for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_GT(seen[k], seen[k - 1]);
        EXPECT_LT(seen.back(), 60U);
        EXPECT_EQ(run.results, run_grid(60, slow, GridOptions{.threads = threads}).results);
    }
    int calls = 0;
    GridOptions quiet{.threads = 2};
    quiet.progress = [&](std::size_t, std::size_t, double) { ++calls; };
    (void)run_grid(40, uneven, quiet);
    EXPECT_EQ(calls, 0) << "a grid shorter than the interval reported";
}

TEST(Grid, TheProgressLineSaysHowFarAndAGuessOfTheRest) {
    EXPECT_EQ(secular::parallel::progress_text(1200, 40000, 6.2, "cells"), "1200 of 40000 cells (3%), 6 s, about 200 s to go");
    EXPECT_EQ(secular::parallel::progress_text(0, 10, 5), "0 of 10 points (0%), 5 s");
}

}  // namespace

namespace {

// PointFailed::at: the place said first, the index, the rank and the point's own exception kept.
TEST(Grid, AFailureAtItsPlaceKeepsItsIndexRankAndCause) {
    const secular::parallel::PointFailed local(7, "no convergence", std::make_exception_ptr(std::invalid_argument("why")));
    const auto placed = local.at("at sigma = 1");
    EXPECT_EQ(placed.index(), 7U);
    EXPECT_EQ(placed.reason(), "at sigma = 1: no convergence");
    EXPECT_EQ(std::string(placed.what()), "grid point 7: at sigma = 1: no convergence");
    EXPECT_EQ(placed.rank(), -1);
    EXPECT_THROW(std::rethrow_exception(placed.cause()), std::invalid_argument);
    const secular::parallel::PointFailed remote(3, 1, 2, "step size underflow");
    const auto there = remote.at("at k = 0.5");
    EXPECT_EQ(std::string(there.what()), "grid point 3 (rank 1 of 2): at k = 0.5: step size underflow");
    EXPECT_EQ(there.ranks(), 2);
    EXPECT_FALSE(there.cause());
}

}  // namespace
