// Per-order timings of the engine: for each system (bench/systems.h), load_spec + derive run
// R times (default 7, `derive_orders R`); prints the median seconds of loading, of each order
// of Derivation::orders and of the whole derivation, with what each order solved, beside the
// same with the classical mixed-derivative reduction (the engine before it composed them in
// order) and their ratio.
//
//   build/bench/derive_orders [R]
#include "bench/systems.h"
#include "symbolic/engine/multiple_scales.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string text(const GiNaC::numeric& n) {
    std::ostringstream os;
    os << n;
    return os.str();
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
    return out.empty() ? "-" : out;
}

// One derivation per mode per round, the two modes interleaved so that both see the same
// machine state: `ordered` is the engine's reduction, `classical` the lowest-scale-first one
// it replaced (MixedDerivatives::lowest_scale_first) with the self-checks it had (without the
// reconstitution check, which it fails), the "before" of the per-order times.
struct Timings {
    std::vector<double> load_s, derive_s;
    std::vector<std::vector<double>> order_s;
    secular::Derivation last;
};

void run_once(const std::string& path, secular::MixedDerivatives mixed, Timings& t) {
    const auto t0 = std::chrono::steady_clock::now();
    const secular::Spec spec = secular::load_spec(path);
    const auto t1 = std::chrono::steady_clock::now();
    secular::DeriveOptions options;
    options.mixed = mixed;
    // The classical reduction fails the reconstitution check; timed without it, as it ran.
    options.reconstitution_check = mixed == secular::MixedDerivatives::ordered;
    t.last = secular::derive(spec, options);
    const auto t2 = std::chrono::steady_clock::now();
    t.load_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    t.derive_s.push_back(std::chrono::duration<double>(t2 - t1).count());
    t.order_s.resize(t.last.orders.size());
    for (std::size_t i = 0; i < t.last.orders.size(); ++i) t.order_s[i].push_back(t.last.orders[i].seconds);
}

void time_system(const secular::bench::System& system, int runs) {
    const std::string path = std::string(SECULAR_SOURCE_DIR) + "/" + std::string(system.spec);
    Timings ordered, classical;
    for (int r = 0; r < runs; ++r) {
        run_once(path, secular::MixedDerivatives::ordered, ordered);
        run_once(path, secular::MixedDerivatives::lowest_scale_first, classical);
    }
    std::printf("%s (%.*s), median of %d runs\n", system.name.data(), static_cast<int>(system.spec.size()),
                system.spec.data(), runs);
    std::printf("  %-10s %12s %12s %7s  %s\n", "order", "seconds", "classical", "ratio", "solved");
    auto row = [](const char* what, double a, double b, const std::string& tail) {
        std::printf("  %-10s %12.6f %12.6f %7.2f  %s\n", what, a, b, b > 0 ? a / b : 0.0, tail.c_str());
    };
    row("load_spec", median(ordered.load_s), median(classical.load_s), "");
    double in_orders = 0;
    double in_orders_classical = 0;
    const auto& last = ordered.last;
    for (std::size_t i = 0; i < last.orders.size(); ++i) {
        const double a = median(ordered.order_s[i]);
        const double b = i < classical.order_s.size() ? median(classical.order_s[i]) : 0.0;
        in_orders += a;
        in_orders_classical += b;
        row(("eps^" + text(last.orders[i].eps_power)).c_str(), a, b, joined(last.orders[i].solved));
    }
    // What Derivation::orders does not time: substituting the expansion, collecting orders,
    // publishing the result.
    row("other", median(ordered.derive_s) - in_orders, median(classical.derive_s) - in_orders_classical,
        "(expansion and publishing, outside the orders)");
    row("derive", median(ordered.derive_s), median(classical.derive_s),
        "(" + std::to_string(last.equations.size()) + " amplitude equations, " + std::to_string(last.corrections.size()) +
            " corrections)");
    if (!system.reference.empty()) {
        std::printf("  other tool, in one Python process with secular.derive (bench/oscilate_inprocess.txt): %.*s\n", static_cast<int>(system.reference.size()),
                    system.reference.data());
    }
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
    try {
        for (const auto& system : secular::bench::systems) time_system(system, runs);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "derive_orders: %s\n", e.what());
        return 3;
    }
    return 0;
}
