// `secular compare SPEC --handwritten FILE.cpp`: a user's own right-hand sides against the code
// generated from the spec.
//
// The file defines, with C linkage, secular_full_rhs and/or secular_slow_rhs (design.md; the
// layouts below). It is compiled and loaded as the generated code is (numeric/jit/:
// CompiledHandwritten), adapted to the generated layout, and compared by numeric/compare.h's
// compare(): the same difference, tolerance, random points and timing as the paper's
// hand-written functions, plus points along a trajectory of the generated flow (the states the
// system visits, where random points in [-1, 1] may be far from them) and the side-by-side
// integration.
//
// Layouts (design.md): secular_full_rhs(t, y, dydt, p): y the coordinates in the order of
// `equations:`, then their first derivatives in the same order; secular_slow_rhs(T, z, dz, p):
// z the real and imaginary parts of each amplitude (the generated slow state), T the slow time
// of the first slow scale, dz = dz/dT; p = (eps, then the parameters in the order of
// `parameters:`).
#pragma once

#include "numeric/compare.h"
#include "study/study.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace secular {

struct HandwrittenRequest {
    std::filesystem::path file;     // the user's C++ file
    std::vector<std::string> set;   // P=V: held at V in every point (V may be an expression in eps)
    std::optional<double> eps;      // held; none: over the range of certify.eps (0.01 to 0.1 without one)
    std::size_t points = 10000;     // random points per function
    std::uint64_t seed = 20240611;  // numeric::CompareOptions' seed: the same points on every run
    std::size_t trajectory_points = 400;
};

struct HandwrittenOutcome {
    numeric::Comparison comparison;
    nlohmann::ordered_json json;  // what `--format json` prints
    std::string text;             // what the text format prints
    std::vector<std::string> notes;  // where the two libraries came from
    [[nodiscard]] bool agree() const { return comparison.all_agree() && !comparison.functions.empty(); }
};

// Throws InputError (the file cannot be read or compiled, defines neither function, bad --set),
// numeric::CompileError (no compiler, an unusable cache).
HandwrittenOutcome compare_handwritten(const Study& study, const HandwrittenRequest& request);

}  // namespace secular
