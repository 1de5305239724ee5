// What the fuzz targets share: the size bound, and the rule that an input error is the
// expected outcome while any other exception is a finding.
#pragma once

#include "symbolic/spec/spec.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace secular::fuzz {

// Specs and claims files are a few kB; larger inputs only make each run slower (the loaders'
// own 4 MiB limit is in read_input, which the targets bypass).
inline constexpr std::size_t max_input = 64u << 10;

// Runs load(text) and returns 0. An InputError is the loader doing its job; anything else
// (an internal error, std::bad_alloc, GiNaC's or yaml-cpp's own exceptions) is printed and
// aborts, so that libFuzzer records the input as a crash.
template <class Load>
int run(const std::uint8_t* data, std::size_t size, Load&& load) {
    if (size > max_input) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        load(text);
    } catch (const InputError&) {
        // expected: a located message for the user, exit 2 in the CLI
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: not an InputError: %s\n", e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "fuzz: not an InputError: an exception of unknown type\n");
        std::abort();
    }
    return 0;
}

}  // namespace secular::fuzz
