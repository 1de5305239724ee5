// Hand-written functions, each adapted to the variables of one generated function, for
// `secular compare` (numeric/compare.h): the interface. A case study supplies its table (the
// paper's: paper/handwritten/paper_adapters.h).
//
// An adapter takes what the generated function takes (its time, its inputs in the engine's
// order, the engine's parameters in the order of GeneratedSystem::parameters), maps them to
// the paper's variables, calls the paper's function and maps the result back. The mapping is
// spelled out in `mapping`; `parameters` and `inputs` name what the adapter expects, and
// compare checks them against the generated descriptor, so that a spec that changes its
// variables is reported instead of compared wrongly.
#pragma once

#include <span>
#include <string_view>

namespace secular::handwritten {

// out = f(time, in; p) in the engine's variables.
using Evaluate = void (*)(double time, const double* in, double* out, const double* p);

// An input held at a value (the paper's normalisation N = 1, a zero initial velocity).
struct FixedInput {
    std::string_view input;
    double value = 0;
};

struct HandwrittenFunction {
    std::string_view system;    // the spec's name
    // The generated function it stands for: <flow>_rhs (full_rhs, slow_rhs, slow_polar_rhs, ...),
    // initial_amplitudes, rotor_rates or energy.
    std::string_view function;
    std::string_view label;     // where it is printed (a paper's label; text: nearest label + #name)
    std::string_view printed;   // the equation as printed, in words
    std::string_view mapping;   // engine variables -> the paper's
    std::span<const std::string_view> parameters;  // the engine's parameters it expects, in order
    std::span<const std::string_view> inputs;      // the engine's input names it expects, in order
    std::span<const FixedInput> fixed;             // inputs held fixed when sampling
    Evaluate evaluate = nullptr;
    // 0: the comparison's tolerance. Larger only where the printed closed form itself loses
    // digits in floating point, with the reason (stated in the output).
    double tolerance = 0;
    std::string_view tolerance_reason = {};
};

}  // namespace secular::handwritten
