// Per-order timings of the engine: for each system (bench/systems.h), load_spec + derive run
// R times (default 7, `derive_orders R`); prints the median seconds of loading, of each order
// of Derivation::orders and of the whole derivation, with what each order solved.
//
//   build/bench/derive_orders [R]
#include "bench/systems.h"
#include "symbolic/multiple_scales.h"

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

void time_system(const secular::bench::System& system, int runs) {
    const std::string path = std::string(SECULAR_SOURCE_DIR) + "/" + std::string(system.spec);
    std::vector<double> load_s;
    std::vector<double> derive_s;
    std::vector<std::vector<double>> order_s;
    secular::Derivation last;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const secular::Spec spec = secular::load_spec(path);
        const auto t1 = std::chrono::steady_clock::now();
        last = secular::derive(spec);
        const auto t2 = std::chrono::steady_clock::now();
        load_s.push_back(std::chrono::duration<double>(t1 - t0).count());
        derive_s.push_back(std::chrono::duration<double>(t2 - t1).count());
        order_s.resize(last.orders.size());
        for (std::size_t i = 0; i < last.orders.size(); ++i) order_s[i].push_back(last.orders[i].seconds);
    }
    std::printf("%s (%.*s), median of %d runs\n", system.name.data(), static_cast<int>(system.spec.size()),
                system.spec.data(), runs);
    std::printf("  %-10s %12s  %s\n", "order", "seconds", "solved");
    std::printf("  %-10s %12.6f\n", "load_spec", median(load_s));
    double in_orders = 0;
    for (std::size_t i = 0; i < last.orders.size(); ++i) {
        in_orders += median(order_s[i]);
        std::printf("  %-10s %12.6f  %s\n", ("eps^" + text(last.orders[i].eps_power)).c_str(), median(order_s[i]),
                    joined(last.orders[i].solved).c_str());
    }
    // What Derivation::orders does not time: substituting the expansion, collecting orders,
    // publishing the result.
    std::printf("  %-10s %12.6f  (expansion and publishing, outside the orders)\n", "other",
                median(derive_s) - in_orders);
    std::printf("  %-10s %12.6f  (%zu amplitude equations, %zu corrections)\n", "derive", median(derive_s),
                last.equations.size(), last.corrections.size());
    if (!system.reference.empty()) {
        std::printf("  reference, not measured here: %.*s\n", static_cast<int>(system.reference.size()),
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
