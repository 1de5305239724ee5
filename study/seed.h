// Seed perturbations of the full state, reproducible: `simulate --seed-amplitude A --seed N`
// and the sweeps of `response --full`, which leave an unstable invariant state (the trivial
// state inside a Mathieu tongue) with one. The directions come from std::mt19937_64, whose
// sequence the standard fixes, turned into normal deviates by Box-Muller here (not by
// std::normal_distribution, whose algorithm is the library's): the same seed gives the same
// perturbation, hence byte-identical output.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace secular {

class SeedStream {
public:
    explicit SeedStream(std::uint64_t seed) : engine_(seed), seed_(seed) {}

    // The next perturbation: a direction uniform on the unit sphere of R^n, times amplitude
    // (its Euclidean norm).
    std::vector<double> next(std::size_t n, double amplitude);

    std::uint64_t seed() const { return seed_; }

private:
    double uniform();  // in (0, 1)

    std::mt19937_64 engine_;
    std::uint64_t seed_;
};

// The first perturbation of SeedStream(seed).
std::vector<double> seed_perturbation(std::size_t n, std::uint64_t seed, double amplitude);

}  // namespace secular
