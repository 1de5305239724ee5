// Google Benchmark: the time per right-hand-side evaluation of the generated code
// (build/generated/, from derivations/*.yaml) and of the code typed by hand from the paper
// (paper/handwritten/), side by side in one run, through their typed interfaces (no
// function pointers, parameters prepared once). Each iteration evaluates one of 1024 random
// states, in turn.
//
//   build/bench/bench_rhs [--benchmark_filter=well]
#include "generated_dimer_sliding.h"
#include "generated_dimer_well.h"
#include "generated_parametric_duffing.h"
#include "paper/handwritten/paper_equations.h"

#include <benchmark/benchmark.h>

#include <array>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

namespace {

namespace gen = secular::generated;
namespace hand = secular::handwritten;

constexpr std::size_t batch = 1024;

// batch states of dimension n, components in [lo, hi] (angles where `angle` says so).
std::vector<double> states(std::size_t n, std::vector<bool> angle = {}) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> phase(-std::numbers::pi, std::numbers::pi), radius(0.05, 1);
    std::vector<double> x(batch * n);
    for (std::size_t i = 0; i < batch; ++i) {
        for (std::size_t j = 0; j < n; ++j) x[i * n + j] = j < angle.size() && angle[j] ? phase(rng) : radius(rng);
    }
    return x;
}

template <std::size_t N, typename F>
void run(benchmark::State& state, const std::vector<double>& x, F&& f) {
    std::array<double, N> out{};
    std::size_t i = 0;
    double t = 0.3;
    for (auto _ : state) {
        f(t, x.data() + i * N, out.data());
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
        i = (i + 1) % batch;
        t += 0.01;
    }
    state.SetItemsProcessed(state.iterations());
}

// ---- parametric Duffing: eq:pendulum, eq:equaparametric
const gen::parametric_duffing::Parameters duffing{.eps = 0.04, .delta1 = 0.25};
const hand::PendulumParameters pendulum{.eps = 0.04, .delta = 0.04 * 0.25};

void duffing_full_generated(benchmark::State& s) {
    run<2>(s, states(2), [](double t, const double* y, double* d) { gen::parametric_duffing::full_rhs(t, y, d, duffing); });
}
void duffing_full_handwritten(benchmark::State& s) {
    run<2>(s, states(2), [](double t, const double* y, double* d) { hand::pendulum(t, y, d, pendulum); });
}
void duffing_polar_generated(benchmark::State& s) {
    run<2>(s, states(2, {false, true}), [](double t, const double* x, double* d) { gen::parametric_duffing::slow_polar_rhs(t, x, d, duffing); });
}
void duffing_polar_handwritten(benchmark::State& s) {
    run<2>(s, states(2, {false, true}), [](double, const double* x, double* d) { hand::equaparametric(x, d, 0.25); });
}
void duffing_amplitude_generated(benchmark::State& s) {
    run<2>(s, states(2), [](double t, const double* x, double* d) { gen::parametric_duffing::slow_autonomous_rhs(t, x, d, duffing); });
}
void duffing_amplitude_handwritten(benchmark::State& s) {
    run<2>(s, states(2), [](double, const double* x, double* d) {
        const auto dA = hand::amplitudeparametric({x[0], x[1]}, 0.25);
        d[0] = dA.real();
        d[1] = dA.imag();
    });
}

// ---- dimer in a well: eq:FuscoExact, eq:Amplitude, eq:equaampldim3, eq:equaamplchi
const gen::dimer_well::Parameters well{.eps = 0.224, .Kt = 0.158};
const double well_K = 0.224 * 0.224 * 0.158;

void well_full_generated(benchmark::State& s) {
    run<4>(s, states(4), [](double t, const double* y, double* d) { gen::dimer_well::full_rhs(t, y, d, well); });
}
void well_full_handwritten(benchmark::State& s) {
    run<4>(s, states(4), [](double, const double* y, double* d) { hand::FuscoExact(y, d, well_K); });
}
void well_amplitude_generated(benchmark::State& s) {
    run<4>(s, states(4), [](double t, const double* x, double* d) { gen::dimer_well::slow_autonomous_rhs(t, x, d, well); });
}
void well_amplitude_handwritten(benchmark::State& s) {
    run<4>(s, states(4), [](double, const double* x, double* d) {
        std::complex<double> dA, dB;
        hand::Amplitude({x[0], x[1]}, {x[2], x[3]}, 0.158, dA, dB);
        d[0] = dA.real();
        d[1] = dA.imag();
        d[2] = dB.real();
        d[3] = dB.imag();
    });
}
void well_reduced_generated(benchmark::State& s) {
    run<3>(s, states(3, {false, false, true}), [](double t, const double* x, double* d) { gen::dimer_well::slow_reduced_rhs(t, x, d, well); });
}
void well_reduced_handwritten(benchmark::State& s) {
    run<3>(s, states(3, {false, false, true}), [](double, const double* x, double* d) { hand::equaampldim3(x, d, 0.158); });
}
void well_chi_generated(benchmark::State& s) {
    // (chi, theta, N): N = 1 for both
    std::vector<double> x = states(3, {false, true, false});
    for (std::size_t i = 0; i < batch; ++i) x[i * 3 + 2] = 1;
    run<3>(s, x, [](double t, const double* v, double* d) { gen::dimer_well::slow_chi_rhs(t, v, d, well); });
}
void well_chi_handwritten(benchmark::State& s) {
    std::vector<double> x = states(3, {false, true, false});
    for (std::size_t i = 0; i < batch; ++i) x[i * 3 + 2] = 1;
    run<3>(s, x, [](double, const double* v, double* d) { hand::equaamplchi(v, d, 0.158); });
}

// ---- sliding dimer: eq:eqmvyanhaadim, eq:formenormaleB, eq:formenormaleD
const gen::dimer_sliding::Parameters sliding{.eps = 0.1, .eta = 0.5, .kappa3 = 0.2, .kappa4 = 1.0 / 3.0};
const hand::SlidingParameters sliding_paper = hand::devpara(0.1, 0.5, 0.2, 1.0 / 3.0);
const double sliding_kappa = hand::kappa_formenormaleB(0.2, 1.0 / 3.0);

void sliding_full_generated(benchmark::State& s) {
    run<4>(s, states(4), [](double t, const double* y, double* d) { gen::dimer_sliding::full_rhs(t, y, d, sliding); });
}
void sliding_full_handwritten(benchmark::State& s) {
    run<4>(s, states(4), [](double, const double* y, double* d) { hand::eqmvyanhaadim(y, d, sliding_paper); });
}
void sliding_slow_generated(benchmark::State& s) {
    run<2>(s, states(2), [](double t, const double* x, double* d) { gen::dimer_sliding::slow_rhs(t, x, d, sliding); });
}
void sliding_slow_handwritten(benchmark::State& s) {
    run<2>(s, states(2), [](double t, const double* x, double* d) {
        const double eps2 = 0.01;
        const auto dB = eps2 * hand::formenormaleB(eps2 * t, {x[0], x[1]}, 0.5, sliding_kappa);
        d[0] = dB.real();
        d[1] = dB.imag();
    });
}
void sliding_D_generated(benchmark::State& s) {
    run<2>(s, states(2), [](double t, const double* x, double* d) { gen::dimer_sliding::slow_autonomous_rhs(t, x, d, sliding); });
}
void sliding_D_handwritten(benchmark::State& s) {
    run<2>(s, states(2), [](double, const double* x, double* d) {
        const auto dD = hand::formenormaleD({x[0], x[1]}, 0.5, sliding_kappa);
        d[0] = dD.real();
        d[1] = dD.imag();
    });
}

}  // namespace

BENCHMARK(duffing_full_generated);
BENCHMARK(duffing_full_handwritten);
BENCHMARK(duffing_amplitude_generated);
BENCHMARK(duffing_amplitude_handwritten);
BENCHMARK(duffing_polar_generated);
BENCHMARK(duffing_polar_handwritten);
BENCHMARK(well_full_generated);
BENCHMARK(well_full_handwritten);
BENCHMARK(well_amplitude_generated);
BENCHMARK(well_amplitude_handwritten);
BENCHMARK(well_reduced_generated);
BENCHMARK(well_reduced_handwritten);
BENCHMARK(well_chi_generated);
BENCHMARK(well_chi_handwritten);
BENCHMARK(sliding_full_generated);
BENCHMARK(sliding_full_handwritten);
BENCHMARK(sliding_slow_generated);
BENCHMARK(sliding_slow_handwritten);
BENCHMARK(sliding_D_generated);
BENCHMARK(sliding_D_handwritten);

BENCHMARK_MAIN();
