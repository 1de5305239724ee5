#include "study/seed.h"

#include <cmath>
#include <numbers>

namespace secular {

double SeedStream::uniform() {
    // 53 random bits, offset by half a unit: never 0, never 1 (log(0) in Box-Muller).
    return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53;
}

std::vector<double> SeedStream::next(std::size_t n, double amplitude) {
    std::vector<double> v(n, 0.0);
    if (n == 0) return v;
    double norm = 0;
    while (norm == 0) {
        for (std::size_t i = 0; i < n; i += 2) {
            const double r = std::sqrt(-2 * std::log(uniform())), phi = 2 * std::numbers::pi * uniform();
            v[i] = r * std::cos(phi);
            if (i + 1 < n) v[i + 1] = r * std::sin(phi);
        }
        norm = 0;
        for (const double x : v) norm += x * x;
        norm = std::sqrt(norm);
    }
    for (double& x : v) x *= amplitude / norm;
    return v;
}

std::vector<double> seed_perturbation(std::size_t n, std::uint64_t seed, double amplitude) {
    SeedStream s(seed);
    return s.next(n, amplitude);
}

}  // namespace secular
