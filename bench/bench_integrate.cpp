// The full dimer eq:FuscoExact of the paper,
//   x'' = -sin x cos y,  y'' = -2 K y - cos x sin y,  K = 0.158 eps^2, eps = 0.224,
// from x = y = 0, x' = 2 eps sqrt(1 - chi0), y' = 2 eps sqrt(chi0), chi0 = 0.48 (App. B,
// eq:condinitadim, with x = 2 eps a sin(t), phases zero: x' > 0, y' > 0), t in [0, 20000]
// (about 3200 fast periods), to an end-state accuracy of 1e-8.
//
// 1. A reference in long double (odeint rkf78 at rtol = atol = 1e-17), checked against 1e-18.
// 2. For each method of integrate() (OdeSystem, std::function), the loosest tolerance
//    (rtol = atol, half decades) whose end state is within 1e-8 of the reference (max norm).
// 3. Timings (CPU time of the thread, best of several runs) of each method at its tolerance,
//    and of one evaluation of the right-hand side (hand-written inlined, through OdeSystem's
//    std::function, GiNaC-excompiled from derivations/dimer_well.yaml).
// 4. The table: method, tolerance, error, time, rhs evaluations, ratio to the floor (the
//    fewest evaluations of an adequate method times the cost of one inlined evaluation).
// 5. Side by side, in interleaved rounds (so that a change of load on a shared machine hits
//    all alike), with the floor's evaluation cost measured in the same rounds: the tool's
//    default path for generated systems (numeric/generated_integrate.h: the build-time
//    generated dimer_well full flow's compiled-in DOP853, GeneratedFlow::integrate_dop853,
//    whose rhs is inlined in the generated source), the templated integrate_dop853 of
//    numeric/dop853.h on an inlined hand-written rhs and on the registry's function pointer,
//    dop853 through integrate(), Odeint's rkf78 through integrate() and called directly
//    (std::array state, inlined rhs, integrate_adaptive), bulirsch-stoer, and the default
//    path with output times (through a Sampler, as certify samples).
//
// Run: build/bench/bench_integrate [--rounds=N] [--benchmark_filter=...]; docs/numerics.md
// quotes it.
#include "numeric/dop853.h"
#include "numeric/generated_integrate.h"
#include "numeric/generated_registry.h"
#include "numeric/integrator.h"
#include "numeric/jit/compiled_system.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "numeric/runtime_rhs.h"
#include "symbolic/spec/spec.h"

#include <benchmark/benchmark.h>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <utility>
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

// Odeint's rkf78 at its best: std::array state, the rhs inlined, integrate_adaptive (no
// per-step driver of ours, no std::function, no std::vector).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
IntegrationStats odeint_rkf78_direct(double tol, std::vector<double>& y) {
    namespace odeint = boost::numeric::odeint;
    using State = std::array<double, 4>;
    State x{y[0], y[1], y[2], y[3]};
    long evals = 0;
    auto sys = [&evals](const State& s, State& f, double) {
        ++evals;
        dimer(s.data(), f.data(), K);
    };
    odeint::runge_kutta_fehlberg78<State> stepper;
    // The first step as our drivers choose it (0.01 * max|y| / max|f| = 0.01 here).
    const std::size_t steps = odeint::integrate_adaptive(odeint::make_controlled(tol, tol, stepper), sys, x, 0.0, t_end, 0.01);
    std::copy(x.begin(), x.end(), y.begin());
    IntegrationStats st;
    st.method = "rkf78-direct";
    st.rhs_evals = evals;
    st.steps = static_cast<long>(steps);
    return st;
}
#pragma GCC diagnostic pop

// One configuration of the side-by-side comparison.
struct Path {
    Path(std::string n, double t, std::function<IntegrationStats(std::vector<double>&)> f)
        : name(std::move(n)), tol(t), integrate(std::move(f)) {}
    std::string name;
    double tol = 0;
    std::function<IntegrationStats(std::vector<double>&)> integrate;
    double best_s = 1e300;
    IntegrationStats stats;
    double error = 0;
};

void run_once(Path& p) {
    std::vector<double> y = initial_state();
    const double start = cpu_seconds();
    p.stats = p.integrate(y);
    p.best_s = std::min(p.best_s, cpu_seconds() - start);
    p.error = end_error(y);
}

// The cost of one evaluation, f(y, out), in a loop the compiler cannot fold.
template <class F>
double ns_per_eval(F&& f, long n = 20'000'000) {
    double y[4] = {0.1, 0.2, 0.3, 0.4}, out[4];
    const double start = cpu_seconds();
    for (long i = 0; i < n; ++i) {
        y[0] += 1e-9;
        y[2] -= 1e-9;
        f(y, out);
        y[1] = out[1] * 1e-30 + 0.2;  // a dependency, so that the loop is not folded
    }
    benchmark::DoNotOptimize(out);
    return (cpu_seconds() - start) * 1e9 / static_cast<double>(n);
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    int rounds = 10;
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--rounds=", 9) == 0) rounds = std::max(1, std::atoi(argv[i] + 9));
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

    // Side by side, interleaved rounds. The default path for generated systems: the templated
    // stepper on the generated full_rhs (typed parameters), at dop853's tolerance.
    const Row* dop = nullptr;
    const Row* rkf = nullptr;
    const Row* bs = nullptr;
    for (const auto& r : rows) {
        if (r.method == "dop853") dop = &r;
        if (r.method == "rkf78") rkf = &r;
        if (r.method == "bulirsch-stoer") bs = &r;
    }
    static const double gen_array[2] = {eps, 0.158};
    const secular::generated::GeneratedSystem* gen_sys = secular::generated::find_generated_system("dimer_well");
    const std::vector<double> few_times = uniform_times(0, t_end, 1001);
    const std::vector<double> many_times = uniform_times(0, t_end, 64001);  // simulate's ~20 per fast period
    auto options_at = [](double tol) {
        IntegratorOptions o;
        o.rtol = tol;
        o.atol = tol;
        return o;
    };
    static const std::vector<double> gen_vector{eps, 0.158};
    const secular::generated::GeneratedFlow& gen_full = gen_sys->full();
    auto default_with_outputs = [&](const std::vector<double>& times) {
        return [&times, &gen_full, o = options_at(dop->tol)](std::vector<double>& y) {
            std::vector<double> samples;
            samples.reserve(times.size() * 4);
            const Sampler keep = [&samples](double, const double* s) { samples.insert(samples.end(), s, s + 4); };
            return integrate_flow(gen_full, gen_vector, 0, t_end, y, o, times, keep);
        };
    };
    // The same spec's code compiled at run time (numeric/jit/: what `secular simulate` and
    // `certify` run for any spec), loaded from the user's cache or compiled now.
    const secular::Spec well_spec = secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/derivations/dimer_well.yaml");
    static const secular::numeric::CompiledSystem jit = secular::numeric::CompiledSystem::load(
        well_spec, [&well_spec] { return secular::codegen::build_model(well_spec, secular::derive(well_spec)); });
    for (const auto& note : jit.notes()) std::fprintf(stderr, "%s\n", note.c_str());
    const secular::generated::GeneratedFlow& jit_full = jit.system().full();
    std::vector<Path> paths;
    paths.emplace_back("run-time compiled (numeric/jit): compiled-in dop853, what simulate runs", dop->tol,
                       [o = options_at(dop->tol), &jit_full](std::vector<double>& y) { return integrate_flow(jit_full, gen_vector, 0, t_end, y, o); });
    // What certify, compare and the figures run for a generated flow with method auto:
    // numeric/generated_integrate.h, the flow's compiled-in DOP853 (GeneratedFlow::integrate_dop853).
    paths.emplace_back("tool default path: generated flow's compiled-in dop853", dop->tol, [o = options_at(dop->tol), &gen_full](std::vector<double>& y) {
                         return integrate_flow(gen_full, gen_vector, 0, t_end, y, o);
                     });
    paths.emplace_back("dop853 templated, hand-written rhs inlined", dop->tol, [o = options_at(dop->tol)](std::vector<double>& y) {
                         return integrate_dop853([](double, const double* x, double* f) { dimer(x, f, K); }, 4, 0, t_end, y, o);
                     });
    paths.emplace_back("dop853 templated, registry function pointer", dop->tol, [o = options_at(dop->tol), gen_sys](std::vector<double>& y) {
                         return integrate_dop853(GeneratedRhs{gen_sys->full().rhs, gen_array}, 4, 0, t_end, y, o);
                     });
    paths.emplace_back("dop853 via integrate() (OdeSystem std::function)", dop->tol, [o = options_at(dop->tol), &hand](std::vector<double>& y) {
                         IntegratorOptions oo = o;
                         oo.method = "dop853";
                         return integrate(hand, 0, t_end, y, oo);
                     });
    paths.emplace_back("rkf78 via integrate() (Odeint, our driver)", rkf->tol, [o = options_at(rkf->tol), &hand](std::vector<double>& y) {
                         IntegratorOptions oo = o;
                         oo.method = "rkf78";
                         return integrate(hand, 0, t_end, y, oo);
                     });
    paths.emplace_back("rkf78 Odeint direct (std::array, inlined rhs)", rkf->tol, [tol = rkf->tol](std::vector<double>& y) { return odeint_rkf78_direct(tol, y); });
    paths.emplace_back("bulirsch-stoer via integrate()", bs->tol, [o = options_at(bs->tol), &hand](std::vector<double>& y) {
                         IntegratorOptions oo = o;
                         oo.method = "bulirsch-stoer";
                         return integrate(hand, 0, t_end, y, oo);
                     });
    paths.emplace_back("tool default path, 1001 output times (Sampler)", dop->tol, default_with_outputs(few_times));
    paths.emplace_back("tool default path, 64001 output times (Sampler)", dop->tol, default_with_outputs(many_times));
    double round_raw_ns = 1e300, round_fn_ns = 1e300;
    for (int round = 0; round < rounds; ++round) {
        for (auto& p : paths) run_once(p);
        round_raw_ns = std::min(round_raw_ns, ns_per_eval([](const double* y, double* f) { dimer(y, f, K); }, 4'000'000));
        round_fn_ns = std::min(round_fn_ns, ns_per_eval([&hand](const double* y, double* f) { hand.rhs(0, y, f); }, 4'000'000));
    }
    const double side_floor_s = static_cast<double>(fewest) * round_raw_ns * 1e-9;
    double rkf_direct = 1e300;
    for (const auto& p : paths)
        if (p.name.rfind("rkf78 Odeint direct", 0) == 0) rkf_direct = p.best_s;
    std::printf("\nSide by side, best of %d interleaved rounds (CPU time):\n", rounds);
    std::printf("one rhs evaluation: %.1f ns inlined, %.1f ns through OdeSystem (std::function)\n", round_raw_ns, round_fn_ns);
    std::printf("floor: %ld evaluations (%s) x %.1f ns = %.1f ms\n\n", fewest, cheapest.c_str(), round_raw_ns, side_floor_s * 1e3);
    std::printf("| configuration | rtol = atol | end-state error | time (ms, CPU) | rhs evals | steps | ratio to floor | ratio to Odeint rkf78 direct |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (const auto& p : paths) {
        std::printf("| %s | %.1e | %.1e%s | %.1f | %ld | %ld | %.2f | %.2f |\n", p.name.c_str(), p.tol, p.error,
                    p.error <= target_error ? "" : " (not reached)", p.best_s * 1e3, p.stats.rhs_evals, p.stats.steps,
                    p.best_s / side_floor_s, p.best_s / rkf_direct);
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
    static Path* default_path = &paths[1];
    benchmark::RegisterBenchmark("dimer/tool-default-path (compiled-in dop853)", [](benchmark::State& state) {
        for (auto _ : state) {
            std::vector<double> y = initial_state();
            benchmark::DoNotOptimize(default_path->integrate(y).rhs_evals);
        }
    })->Unit(benchmark::kMillisecond);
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
