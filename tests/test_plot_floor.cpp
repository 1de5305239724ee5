// The plotting floor on its own (plot/, secular_plot, and numeric/lambdify.h below it): this
// test links secular_plot only (tests/CMakeLists.txt), so that what it uses of plot/ reaching up
// into study/ or paper/ fails to link here. The one postfix evaluator: several outputs at once give the numbers
// of each expression alone, bit for bit, and one object can be evaluated from several threads
// at once (the continuation's former evaluator shared one mutable stack between calls).
#include "numeric/lambdify.h"
#include "plot/contour.h"
#include "plot/gnuplot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using secular::numeric::Lambdified;
using secular::numeric::LambdifiedExpr;

struct Flow {
    GiNaC::realsymbol x{"x"}, y{"y"}, p{"p"};
    std::vector<GiNaC::ex> outputs() const {
        return {GiNaC::pow(x, 4) - 3 * x * GiNaC::pow(y, 5) + p, GiNaC::sin(x) * GiNaC::sqrt(y) - GiNaC::pow(x + y, -3),
                GiNaC::exp(-p * x) + GiNaC::pow(y, GiNaC::numeric(3, 2)) * GiNaC::atan(x)};
    }
    std::vector<GiNaC::ex> inputs() const { return {x, y, p}; }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PlotFloor, SeveralOutputsGiveEachExpressionsNumbersBitForBit) {
    const Flow f;
    const Lambdified all(f.outputs(), f.inputs());
    ASSERT_EQ(all.outputs(), 3u);
    for (const double x : {0.3, 1.7, -2.25}) {
        const double in[3] = {x, 0.8, 0.45};
        double out[3] = {0, 0, 0};
        all(in, out);
        for (std::size_t i = 0; i < 3; ++i) {
            const LambdifiedExpr one(f.outputs()[i], f.inputs());
            EXPECT_TRUE(same_bits(out[i], one(in))) << "output " << i << " at x = " << x;
        }
        // x^4 by squaring, (x + y)^-3 as 1/((x + y)^2 (x + y)): the numbers the figures drew.
        EXPECT_NEAR(out[0], std::pow(x, 4) - 3 * x * std::pow(0.8, 5) + 0.45, 1e-12);
    }
}

TEST(PlotFloor, OneEvaluatorServesSeveralThreadsAtOnce) {
    const Flow f;
    const Lambdified all(f.outputs(), f.inputs());
    constexpr int n = 100000;  // enough for the shared stack of the former evaluator to fail (12 and 2783 of 2.4e6 values, two runs)
    std::vector<double> serial(3 * n);
    const auto point = [](int k) { return std::vector<double>{0.001 * k, 0.5 + 0.0001 * k, 0.3}; };
    for (int k = 0; k < n; ++k) all(point(k).data(), &serial[static_cast<std::size_t>(3 * k)]);
    std::vector<std::vector<double>> by_thread(8, std::vector<double>(3 * n));
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < by_thread.size(); ++t) {
        pool.emplace_back([&, t] {
            for (int k = 0; k < n; ++k) all(point(k).data(), &by_thread[t][static_cast<std::size_t>(3 * k)]);
        });
    }
    for (auto& th : pool) th.join();
    for (const auto& got : by_thread) {
        for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(same_bits(got[i], serial[i])) << "value " << i;
    }
}

TEST(PlotFloor, ContoursAndScriptsWithoutTheUpperFloors) {
    // A circle's level set on a grid, written as a data table and a script (no gnuplot run).
    const auto grid = secular::figures::sample_grid([](double x, double y) { return x * x + y * y; }, -1, 1, 41, -1, 1, 41);
    const auto lines = secular::figures::contour(grid, 0.25);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(lines[0].closed);
    const fs::path dir = fs::temp_directory_path() / "secular_test_plot_floor";
    fs::remove_all(dir);
    fs::create_directories(dir / "data");
    secular::figures::DataTable table({"x", "y"});
    for (const auto& q : lines[0].points) table.row({q.x, q.y});
    table.write(dir / "data" / "circle.dat");
    std::vector<std::string> files;
    const auto r = secular::figures::write_figure(dir, {"circle", 600, 600, "plot 'data/circle.dat' using 1:2 with lines\n"}, false, files);
    EXPECT_TRUE(fs::exists(dir / "circle.gp"));
    EXPECT_TRUE(fs::exists(dir / "data" / "circle.csv"));
    EXPECT_FALSE(files.empty());
    (void)r;
    fs::remove_all(dir);
}

}  // namespace
