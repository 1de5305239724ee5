// Google Benchmark: the generated code of each system (bench/systems.h), from its derivation
// (made once, outside the timing): codegen::build_model, which simplifies and Horner-forms the
// right-hand sides, and codegen::emit, which prints them in the canonical order
// (symbolic/algebra/canonical_order.h). The printing of deeply nested Horner forms was exponential in
// their depth before the canonical order kept memos: duffing_fifth_order took two minutes.
//
//   build/bench/bench_codegen [--benchmark_filter=duffing]
#include "bench/systems.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

void generate_code(benchmark::State& state, const std::string& spec_path) {
    const secular::Spec spec = secular::load_spec(spec_path);
    const secular::Derivation d = secular::derive(spec);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const secular::codegen::Model model = secular::codegen::build_model(spec, d);
        const secular::codegen::Files files = secular::codegen::emit(model);
        bytes = files.source.size() + files.header.size();
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["bytes"] = static_cast<double>(bytes);
}

const bool registered = [] {
    for (const auto& system : secular::bench::systems) {
        const std::string path = std::string(SECULAR_SOURCE_DIR) + "/" + std::string(system.spec);
        benchmark::RegisterBenchmark(std::string(system.name).c_str(), generate_code, path)->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
