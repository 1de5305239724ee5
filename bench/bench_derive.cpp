// Google Benchmark: load_spec + derive, per system (bench/systems.h). The per-order times of
// Derivation::orders are reported as counters "s@eps^k" in seconds, the mean over the
// iterations (printed with SI prefixes: 415.5u is 415.5 microseconds).
//
//   build/bench/bench_derive [--benchmark_filter=dimer]
#include "bench/systems.h"
#include "symbolic/engine/multiple_scales.h"

#include <benchmark/benchmark.h>

#include <map>
#include <sstream>
#include <string>

namespace {

std::string counter_name(const GiNaC::numeric& eps_power) {
    std::ostringstream os;
    os << "s@eps^" << eps_power;
    return os.str();
}

void derive_system(benchmark::State& state, const std::string& spec_path) {
    std::map<std::string, double> order_seconds;  // summed over iterations
    std::size_t equations = 0;
    for (auto _ : state) {
        const secular::Spec spec = secular::load_spec(spec_path);
        const secular::Derivation d = secular::derive(spec);
        benchmark::DoNotOptimize(d.equations.data());
        equations = d.equations.size();
        for (const auto& order : d.orders) order_seconds[counter_name(order.eps_power)] += order.seconds;
    }
    for (const auto& [name, seconds] : order_seconds) {
        state.counters[name] = benchmark::Counter(seconds, benchmark::Counter::kAvgIterations);
    }
    state.counters["equations"] = static_cast<double>(equations);
}

const bool registered = [] {
    for (const auto& system : secular::bench::systems) {
        const std::string path = std::string(SECULAR_SOURCE_DIR) + "/" + std::string(system.spec);
        benchmark::RegisterBenchmark(std::string(system.name).c_str(), derive_system, path)
            ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
