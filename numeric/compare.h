// `secular compare`: the generated code (numeric/generated_registry.h) against the functions
// typed by hand from a paper's printed equations (numeric/handwritten.h; the paper's: paper/handwritten/).
//
// Each hand-written function is evaluated beside the generated function it stands for at many
// random points (fixed seed), in the engine's variables; the difference at a point is
//   max_i |g_i - h_i| / max(max_i |g_i|, max_i |h_i|)      (0 where both vanish),
// and the function agrees when the largest difference is below the tolerance. Both are timed
// side by side in one run. The full equations (and the amplitude equations, where the paper
// prints them) are also integrated side by side with Boost.Odeint's runge_kutta_fehlberg78.
// A disagreement is a finding about the printed equation, not an error of the run.
#pragma once

#include "numeric/generated_registry.h"
#include "numeric/handwritten.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace secular::numeric {

struct Range {
    double lo = 0;
    double hi = 0;
};

// Points given by the caller (a trajectory's states, say), compared beside the random ones:
// point i is (times[i], inputs[i*n_in ...], parameters[i*n_p ...]) in the generated layout.
struct PointSet {
    std::vector<double> times, inputs, parameters;
};

struct CompareOptions {
    std::size_t points = 10000;
    std::uint64_t seed = 20240611;
    double tolerance = 1e-12;
    int timing_rounds = 5;  // the time per evaluation is the best of these rounds
    // Sampling ranges of the parameters, in the order of GeneratedSystem::parameters
    // (empty: eps in [0.01, 0.2], the others in [-1, 1]).
    std::vector<Range> parameter_ranges;
    Range time{0, 1000};

    // The side-by-side integration (skipped when initial is empty).
    std::vector<double> parameters;  // in the order of GeneratedSystem::parameters
    std::vector<double> initial;     // the full state at t = 0
    double t_end = 0;
    double rtol = 1e-12;
    double atol = 1e-12;

    // > 0: the difference's denominator is at least this fraction of the median of
    // max_i |g_i| over the random points, so that a point where the generated value nearly
    // cancels (dA/dT1 = A/2 - |A|^2 A/2 near |A| = 1) does not turn the rounding of a correct
    // function written in another order into a disagreement. 0 (the paper's comparison): none.
    double relative_floor = 0;
    // Parameters held at a value in the random points (index into GeneratedSystem::parameters).
    std::map<std::size_t, double> held_parameters;
    // Further points per generated function name (full_rhs, slow_rhs): compared after the
    // random ones, counted apart (FunctionComparison::trajectory_*), never timed.
    std::map<std::string, PointSet> trajectory_points;
};

struct FunctionComparison {
    std::string name;     // the generated function: full_rhs, slow_polar_rhs, initial_amplitudes...
    std::string label;    // the paper's label
    std::string printed;  // the equation as printed
    std::string mapping;  // variables
    std::string problem;  // non-empty: not compared (names do not match); agree is false
    std::vector<std::string> inputs, outputs, fixed;
    bool agree = false;
    double max_rel_diff = 0;
    double tolerance = 0;          // the one applied (see tolerance_reason when it is not the default)
    std::string tolerance_reason;
    std::size_t points = 0;
    double ns_generated = 0;  // per evaluation
    double ns_handwritten = 0;
    double difference_floor = 0;  // CompareOptions::relative_floor times the median size
    // Of CompareOptions::trajectory_points (0: none given).
    std::size_t trajectory_points = 0;
    double trajectory_max_rel_diff = 0;
    // The point of the largest difference (random and trajectory points alike).
    double worst_time = 0;
    std::vector<double> worst_input, worst_parameters, worst_generated, worst_handwritten;
};

struct IntegrationComparison {
    std::string name;   // full_rhs or slow_rhs
    std::string label;  // of the hand-written side
    std::vector<std::string> state;
    double t_end = 0;
    std::vector<double> initial, final_generated, final_handwritten;
    double max_abs_diff = 0;
    double max_rel_diff = 0;  // max_i |g_i - h_i| / max_i |g_i|
    long steps_generated = 0, steps_handwritten = 0;
    double wall_generated_s = 0, wall_handwritten_s = 0;
    std::string problem;  // non-empty: the integration failed
};

struct Comparison {
    std::string system;
    std::vector<std::string> parameter_names;
    std::vector<Range> parameter_ranges;
    std::size_t points = 0;
    std::uint64_t seed = 0;
    double tolerance = 0;
    std::vector<FunctionComparison> functions;
    std::vector<IntegrationComparison> integrations;
    std::vector<double> integration_parameters;
    std::vector<std::string> notes;
    [[nodiscard]] bool all_agree() const;
};

// A hand-written function known at run time (a user's file compiled and loaded, with an adapter
// to the generated layout): the fields of HandwrittenFunction, owned, and any callable.
struct HandSide {
    std::string system;
    std::string function;
    std::string label, printed, mapping;
    std::vector<std::string> parameters, inputs;
    std::vector<handwritten::FixedInput> fixed;
    std::function<void(double time, const double* in, double* out, const double* p)> evaluate;
    double tolerance = 0;
    std::string tolerance_reason;
};
HandSide hand_side(const handwritten::HandwrittenFunction& hand);

// One hand-written function against its generated counterpart.
FunctionComparison compare_function(const generated::GeneratedSystem& system, const HandSide& hand, const CompareOptions& options);
FunctionComparison compare_function(const generated::GeneratedSystem& system, const handwritten::HandwrittenFunction& hand,
                                    const CompareOptions& options);

// Every function of `hands` that belongs to `system`, then the integrations.
Comparison compare(const generated::GeneratedSystem& system, std::span<const handwritten::HandwrittenFunction> hands,
                   const CompareOptions& options);
Comparison compare(const generated::GeneratedSystem& system, std::span<const HandSide> hands, const CompareOptions& options);

// Keys: system, points, seed, tolerance, relative_difference, parameters (name, lo, hi),
// functions [{name, agree, max_rel_diff, points, ns_generated, ns_handwritten, label, printed,
// mapping, ...}], integrations [...], findings (the disagreements), notes.
nlohmann::json to_json(const Comparison& comparison);
std::string format_text(const Comparison& comparison);

}  // namespace secular::numeric
