// The full dimer eq:FuscoExact of the paper,
//   x'' = -sin x cos y,  y'' = -2 K y - cos x sin y,  K = 0.158 eps^2, eps = 0.224,
// from x = y = 0, x' = 2 eps sqrt(1 - chi0), y' = 2 eps sqrt(chi0), chi0 = 0.48 (App. B,
// eq:condinitadim, with x = 2 eps a sin(t), phases zero: x' > 0, y' > 0), t in [0, 20000]
// (about 3200 fast periods), to an end-state accuracy of 1e-8.
//
// 1. A reference in long double (odeint rkf78 at rtol = atol = 1e-17), checked against 1e-18.
// 2. For each method, the loosest tolerance (rtol = atol, half decades) whose end state is
//    within 1e-8 of the reference (max norm).
// 3. Google Benchmark timings of each method at its tolerance, and of one evaluation of the
//    right-hand side (hand-written, and GiNaC-excompiled from derivations/dimer_well.yaml).
// 4. The table: method, tolerance, error, wall time, rhs evaluations, ratio to the floor
//    (the fewest evaluations of an adequate method times the cost of one evaluation).
//
// Run: build/bench/bench_integrate [--benchmark_min_time=...]; docs/numerics.md quotes it.
#include "numeric/integrator.h"
#include "numeric/runtime_rhs.h"
#include "symbolic/spec.h"

#include <benchmark/benchmark.h>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <time.h>

namespace {

// CPU time of this thread: the machine is shared, wall time is noisy.
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

using namespace secular::numeric;

constexpr double eps = 0.224;
constexpr double chi0 = 0.48;
constexpr double t_end = 20000;
constexpr double target_error = 1e-8;
const double K = 0.158 * eps * eps;

template <class Real>
inline void dimer(const Real* y, Real* f, Real k) {
    using std::cos;
    using std::sin;
    const Real sx = sin(y[0]), cx = cos(y[0]), sy = sin(y[2]), cy = cos(y[2]);
    f[0] = y[1];
    f[1] = -sx * cy;
    f[2] = y[3];
    f[3] = -2 * k * y[2] - cx * sy;
}

std::vector<double> initial_state() {
    return {0.0, 2 * eps * std::sqrt(1 - chi0), 0.0, 2 * eps * std::sqrt(chi0)};
}

OdeSystem dimer_system() {
    OdeSystem s;
    s.dim = 4;
    s.rhs = [](double, const double* y, double* f) { dimer(y, f, K); };
    s.jacobian = [](double, const double* y, double* j) {
        const double sx = std::sin(y[0]), cx = std::cos(y[0]), sy = std::sin(y[2]), cy = std::cos(y[2]);
        std::fill(j, j + 16, 0.0);
        j[0 * 4 + 1] = 1;
        j[1 * 4 + 0] = -cx * cy;
        j[1 * 4 + 2] = sx * sy;
        j[2 * 4 + 3] = 1;
        j[3 * 4 + 0] = sx * sy;
        j[3 * 4 + 2] = -2 * K - cx * cy;
    };
    return s;
}

// Boost.Odeint's long double rkf78 trips GCC's -Wuninitialized inside Boost (a copied stepper).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::array<long double, 4> reference(long double tol) {
    namespace odeint = boost::numeric::odeint;
    using State = std::array<long double, 4>;
    State x{};
    // The initial velocities in long double from the same formulas.
    const long double e = 0.224L, c = 0.48L;
    x = {0.0L, 2 * e * std::sqrt(1 - c), 0.0L, 2 * e * std::sqrt(c)};
    const long double k = 0.158L * e * e;
    auto sys = [k](const State& y, State& f, long double) { dimer(y.data(), f.data(), k); };
    odeint::runge_kutta_fehlberg78<State, long double, State, long double> stepper;
    odeint::integrate_adaptive(odeint::make_controlled(tol, tol, stepper), sys, x, 0.0L, static_cast<long double>(t_end), 0.01L);
    return x;
}
#pragma GCC diagnostic pop

std::array<long double, 4> ref;

struct Row {
    std::string method;
    double tol = 0;
    double error = 0;
    long rhs_evals = 0;
    long steps = 0;
    double wall_s = 0;  // CPU time of the integration
    bool adequate = false;
};

double end_error(const std::vector<double>& y) {
    double e = 0;
    for (int i = 0; i < 4; ++i) e = std::max(e, std::abs(static_cast<double>(static_cast<long double>(y[static_cast<std::size_t>(i)]) - ref[static_cast<std::size_t>(i)])));
    return e;
}

Row run(const std::string& method, double tol, const OdeSystem& system) {
    IntegratorOptions o;
    o.method = method;
    o.rtol = tol;
    o.atol = tol;
    std::vector<double> y = initial_state();
    const double start = cpu_seconds();
    const IntegrationStats s = integrate(system, 0, t_end, y, o);
    const double cpu = cpu_seconds() - start;
    Row r;
    r.method = method;
    r.tol = tol;
    r.error = end_error(y);
    r.rhs_evals = s.rhs_evals;
    r.steps = s.steps;
    r.wall_s = cpu;
    r.adequate = r.error <= target_error;
    return r;
}

// The loosest tolerance on a half-decade grid reaching the target (errors do not always fall
// monotonically with the tolerance: take the loosest from which all tighter ones qualify).
Row scan(const std::string& method, const OdeSystem& system, double loosest, double tightest) {
    std::vector<Row> rows;
    for (double tol = loosest; tol >= tightest * 0.99; tol /= std::sqrt(10.0)) {
        rows.push_back(run(method, tol, system));
        std::fprintf(stderr, "  scan %-16s tol %.1e  error %.2e  evals %ld  %.3f s\n", method.c_str(), tol,
                     rows.back().error, rows.back().rhs_evals, rows.back().wall_s);
        if (rows.size() >= 2 && rows.back().adequate && rows[rows.size() - 2].adequate && rows.back().error < 0.1 * target_error)
            break;
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        bool all = true;
        for (std::size_t j = i; j < rows.size(); ++j) all = all && rows[j].adequate;
        if (all) return rows[i];
    }
    Row none = rows.back();
    none.adequate = false;
    return none;
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const auto t0 = std::chrono::steady_clock::now();
    ref = reference(1e-17L);
    const double ref_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::array<long double, 4> ref2 = reference(1e-18L);
    long double ref_diff = 0;
    for (int i = 0; i < 4; ++i) ref_diff = std::max(ref_diff, std::abs(ref[static_cast<std::size_t>(i)] - ref2[static_cast<std::size_t>(i)]));
    std::fprintf(stderr, "reference (long double rkf78, tol 1e-17, %.1f s): x = %.15Lg x' = %.15Lg y = %.15Lg y' = %.15Lg\n",
                 ref_s, ref[0], ref[1], ref[2], ref[3]);
    std::fprintf(stderr, "reference against tol 1e-18: max difference %.2Le\n", ref_diff);

    const OdeSystem hand = dimer_system();
    // The same system from the spec, compiled at run time (what `secular simulate` uses).
    const secular::Spec spec = secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/derivations/dimer_well.yaml");
    const RuntimeRhs runtime(spec, eps, {{"Kt", 0.158}});
    const OdeSystem compiled = runtime.system();

    const std::vector<std::string> methods{"dop853", "rkf78", "dopri5", "bulirsch-stoer", "cvode-adams", "arkode-rkf78", "arkode-dp5", "cvode-bdf"};
    std::vector<Row> rows;
    for (const auto& m : methods) {
        const double tightest = m == "rkf78" || m == "arkode-rkf78" ? 1e-14 : 1e-15;
        rows.push_back(scan(m, hand, 1e-7, tightest));
    }

    // Timings: the best of a few runs (at least 3, at least 1 s in all).
    auto best_time = [](const std::string& method, double tol, const OdeSystem& system) {
        double best = 1e300, total = 0;
        for (int k = 0; k < 3 || (total < 1.0 && k < 50); ++k) {
            const Row r = run(method, tol, system);
            best = std::min(best, r.wall_s);
            total += r.wall_s;
        }
        return best;
    };
    for (auto& r : rows) r.wall_s = best_time(r.method, r.tol, hand);

    // The cost of one evaluation: raw (inlined) and through OdeSystem's std::function.
    auto ns_per_eval = [](auto&& f) {
        double y[4] = {0.1, 0.2, 0.3, 0.4}, out[4];
        const long n = 20'000'000;
        const double start = cpu_seconds();
        for (long i = 0; i < n; ++i) {
            y[0] += 1e-9;
            y[2] -= 1e-9;
            f(y, out);
            y[1] = out[1] * 1e-30 + 0.2;  // a dependency, so that the loop is not folded
        }
        benchmark::DoNotOptimize(out);
        return (cpu_seconds() - start) * 1e9 / static_cast<double>(n);
    };
    const double raw_ns = ns_per_eval([](const double* y, double* f) { dimer(y, f, K); });
    const double fn_ns = ns_per_eval([&hand](const double* y, double* f) { hand.rhs(0, y, f); });
    const double compiled_ns = ns_per_eval([&compiled](const double* y, double* f) { compiled.rhs(0, y, f); });

    long fewest = 0;
    std::string cheapest;
    for (const auto& r : rows)
        if (r.adequate && (fewest == 0 || r.rhs_evals < fewest)) {
            fewest = r.rhs_evals;
            cheapest = r.method;
        }
    const double floor_s = static_cast<double>(fewest) * raw_ns * 1e-9;

    std::printf("\nDimer eq:FuscoExact, eps = %.3f, K = 0.158 eps^2, chi0 = %.2f, t in [0, %.0f], target end-state error %.0e\n",
                eps, chi0, t_end, target_error);
    std::printf("reference: long double rkf78 at tol 1e-17 (%.1f s), differs from tol 1e-18 by %.1Le\n", ref_s, ref_diff);
    std::printf("one rhs evaluation: %.1f ns inlined, %.1f ns through OdeSystem (std::function), %.1f ns GiNaC-excompiled (%s)\n",
                raw_ns, fn_ns, compiled_ns, runtime.backend_name().c_str());
    std::printf("floor: %ld evaluations (%s) x %.1f ns = %.1f ms\n\n", fewest, cheapest.c_str(), raw_ns, floor_s * 1e3);
    std::printf("| method | rtol = atol | end-state error | time (ms, CPU) | rhs evals | steps | ratio to floor |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const auto& r : rows) {
        std::printf("| %s | %.1e | %.1e%s | %.1f | %ld | %ld | %.2f |\n", r.method.c_str(), r.tol, r.error,
                    r.adequate ? "" : " (not reached)", r.wall_s * 1e3, r.rhs_evals, r.steps, r.wall_s / floor_s);
    }
    // The default path as `secular simulate` runs it: the default method on the excompiled rhs.
    for (const auto& r : rows) {
        if (r.method != default_method(hand)) continue;
        const Row c = run(r.method, r.tol, compiled);
        const double w = best_time(r.method, r.tol, compiled);
        std::printf("| %s, excompiled rhs (simulate) | %.1e | %.1e | %.1f | %ld | %ld | %.2f |\n", r.method.c_str(), r.tol, c.error, w * 1e3,
                    c.rhs_evals, c.steps, w / floor_s);
    }
    std::fflush(stdout);

    // Google Benchmark registrations, for --benchmark_filter and its usual reports.
    static const OdeSystem* hand_ptr = &hand;
    static const OdeSystem* compiled_ptr = &compiled;
    for (const auto& r : rows) {
        const std::string method = r.method;
        const double tol = r.tol;
        benchmark::RegisterBenchmark(("dimer/" + method).c_str(), [method, tol](benchmark::State& state) {
            for (auto _ : state) benchmark::DoNotOptimize(run(method, tol, *hand_ptr).error);
        })->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark("rhs/handwritten", [](benchmark::State& state) {
        double y[4] = {0.1, 0.2, 0.3, 0.4}, out[4];
        for (auto _ : state) {
            y[0] += 1e-9;
            hand_ptr->rhs(0, y, out);
            benchmark::DoNotOptimize(out);
        }
    });
    benchmark::RegisterBenchmark("rhs/excompiled", [](benchmark::State& state) {
        double y[4] = {0.1, 0.2, 0.3, 0.4}, out[4];
        for (auto _ : state) {
            y[0] += 1e-9;
            compiled_ptr->rhs(0, y, out);
            benchmark::DoNotOptimize(out);
        }
    });
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
