// The Floquet stability charts of numeric/floquet.h: a 200 x 200 chart of the Mathieu
// equation (eq:pendulum linearised about u = 0) and of the sliding dimer's relative motion,
// on one and on two threads (RK4, 512 steps per period, tongue edges by bisection).
// The contract: a 200 x 200 chart in under 10 s on this machine (2 cores).
#include "numeric/floquet.h"
#include "paper/floquet_families.h"

#include <benchmark/benchmark.h>

namespace {

namespace fl = secular::floquet;

void chart(benchmark::State& state, const fl::Family& family, double p_min, double p_max, double eps_max) {
    fl::ChartOptions o;
    o.p_min = p_min;
    o.p_max = p_max;
    o.eps_min = 0;
    o.eps_max = eps_max;
    o.n_p = 200;
    o.n_eps = 200;
    o.steps = 512;
    o.threads = static_cast<int>(state.range(0));
    long monodromies = 0;
    for (auto _ : state) {
        const fl::Chart ch = fl::compute_chart(family, o);
        monodromies = ch.monodromies;
        benchmark::DoNotOptimize(ch.trace.data());
    }
    state.counters["monodromies"] = static_cast<double>(monodromies);
    state.counters["us_per_monodromy"] = benchmark::Counter(static_cast<double>(monodromies) * static_cast<double>(state.iterations()),
                                                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_MathieuChart200(benchmark::State& state) { chart(state, secular::paper::mathieu_family(), -0.8, 0.8, 1.2); }
void BM_SlidingDimerChart200(benchmark::State& state) { chart(state, secular::paper::sliding_dimer_family(), -1.5, 2.5, 0.45); }

void BM_Monodromy(benchmark::State& state) {
    const fl::Column c = secular::paper::mathieu_family().column(0.3, static_cast<int>(state.range(0)));
    double p = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(fl::monodromy(c, p));
        p += 1e-9;
    }
}

}  // namespace

BENCHMARK(BM_MathieuChart200)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_SlidingDimerChart200)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Monodromy)->Arg(256)->Arg(512)->Arg(1024);

BENCHMARK_MAIN();
