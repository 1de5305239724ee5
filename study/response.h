// `secular response`: the response of any spec (a forced system's frequency response, or the
// fixed points of any autonomous slow flow) traced over one parameter by pseudo-arclength
// continuation (numeric/continuation.h) of the fixed points of the slow flow in its rotating
// frame (Analysis::autonomous, in Cartesian form D_j = x_j + I y_j), with their stability and
// folds; optionally checked against the full equations (the spec's code compiled at run time)
// in an upward and a downward sweep of the parameter, each run starting from the last state;
// with a second parameter (`over`), those sweeps at each of its values, one grid point each
// (parallel/grid.h), and the map of where they differ against the slow flow's fold curves.
//
// The amplitude is that of design.md's `limit_cycles`: the leading-order amplitude of the
// coordinate in physical units, half the peak-to-peak of its leading-order solution with the
// expansion's eps scaling, taken from the code model's reconstruction (codegen::Model).
#pragma once

#include "parallel/grid.h"
#include "plot/gnuplot.h"
#include "study/study.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace secular {

struct ResponseRequest {
    std::string parameter;
    double lo = 0, hi = 1;
    std::map<std::string, double> set;  // parameter values (default: the spec's certify.parameters)
    std::optional<double> eps;          // default: the first of certify.eps, else 0.1
    std::string coordinate;             // default: the spec's first coordinate
    bool full = false;
    // Slow scales of the flow continued: 0 every one the spec carries (the reconstituted flow,
    // Analysis::reconstituted), 1 the first; no other value.
    int order = 0;
    int points = 40;                    // grid of the sweeps
    // The up sweep's first state: certify.initial, with these (Q=V or diff(Q,t)=V) over it;
    // a value neither gives is 0 (rest).
    std::vector<std::string> initial;
    // The size of the seed perturbation that leaves a state the slow flow calls unstable
    // (Euclidean norm in the full state); none: 1e-4 of the physical amplitude of a unit slow
    // amplitude (|A| = 1); 0: never seed (such states are then only flagged).
    std::optional<double> seed_amplitude;
    std::uint64_t seed = 1;             // of the perturbations' random directions (study/seed.h)
    // The sweeps' integration method, of numeric::method_names(); auto: the compiled-in DOP853.
    std::string method = "auto";
    int samples = 9;                    // parameter values searched for start roots
    std::filesystem::path output;       // empty: no files
    bool render = true;
    figures::FigureSize size = figures::FigureSize::screen;  // of the figure (single, double: a journal's columns)
    std::vector<std::string> formats{"png", "svg"};         // its images, of png, svg, pdf
    // A second x axis (at the top) in the physical forcing frequency, the frequency of the
    // equations' explicit time dependence that moves with the parameter (1 + eps*sigma, ...).
    bool physical_axis = false;
    // The fold curves in the plane (parameter, curve): the two-parameter fold condition
    // F = 0, det dF/dx = 0 continued in `curve` over [curve_lo, curve_hi]; empty: none.
    std::string curve;
    double curve_lo = 0, curve_hi = 1;
    int curve_samples = 7;  // values of `curve` whose one-parameter folds start the fold curves
    // With full: the map of the hysteresis in the plane (parameter, over): the up and down
    // sweeps at each of over_n values of the second parameter `over` in [over_lo, over_hi],
    // each value one point of the grid runner (parallel/grid.h); the fold curves in that plane
    // traced as for `curve`. Empty: the one pair of sweeps.
    std::string over;
    double over_lo = 0, over_hi = 1;
    int over_n = 0;
    parallel::GridOptions grid;  // the map's threads, and under mpirun the ranks
    std::function<void(const std::string&)> message;  // progress; may be empty
};

struct ResponsePoint {
    double parameter = 0;
    double amplitude = 0;
    std::vector<double> state;  // x_1, y_1, ... of the slow flow (none for a sweep)
};

struct ResponseBranch {
    std::optional<bool> stable;  // none: neither (a centre, a marginal point)
    std::vector<ResponsePoint> points;
};

struct SweepPoint {
    double parameter = 0;
    double amplitude = 0;  // half the peak-to-peak of the coordinate over the last periods
    double time = 0;       // integrated at this grid value
    bool settled = false;  // the envelope stopped changing before the time limit
    // The stability the slow flow gives the fixed point nearest to the measured amplitudes
    // (those of every coordinate) at this parameter; none: a centre, or no fixed point.
    std::optional<bool> slow_flow_stable;
    bool seeded = false;    // the state first reached was one the slow flow calls unstable: rerun from a seed perturbation of it
    bool held = false;      // ... and the perturbed rerun came back to it: the full equations hold it (kept)
    bool unstable = false;  // settled on a state the slow flow calls unstable and not left (no seed, or the seeds came back)
    bool at_rest = false;   // every coordinate's amplitude below 1e-6 of that of a unit slow amplitude
};

// The largest change of amplitude between neighbouring grid values of a sweep.
struct Jump {
    double from = 0, to = 0;  // the two grid values
    double before = 0, after = 0;
    std::optional<double> fold;   // the nearest predicted fold
    double grid_steps = 0;        // |midpoint - fold| / grid step
};

// A point of a fold curve: the continued parameter p, the curve's parameter q, the amplitude
// there, and its kind: "fold" (a saddle-node: dF/dx singular, [dF/dx dF/dp] of full rank),
// "branch point" (both singular: a pitchfork or transcritical point, where two branches cross),
// "cusp" (where two folds meet: the fold curve turns in q).
struct FoldCurvePoint {
    double p = 0, q = 0, amplitude = 0;
    std::string kind;
};

// The fixed points at one point of the (p, q) plane: counted, and the stable ones.
struct PlaneCount {
    double p = 0, q = 0;
    int fixed_points = 0, stable = 0;
};

// A change of stability on a branch that is not a fold: "pitchfork (...)" where the state is
// fixed by a sign symmetry of the flow that the branches crossing it break, "branch point" for
// another real eigenvalue through 0, "Hopf" for a complex pair through the imaginary axis.
struct Bifurcation {
    double parameter = 0, amplitude = 0;
    std::string kind;
};

struct FoldCurve {
    std::vector<FoldCurvePoint> points;
    std::optional<FoldCurvePoint> cusp;
    std::optional<PlaneCount> inside;   // between the two folds that meet at the cusp
};

// One value of the second parameter of a hysteresis map (`over`): its two sweeps, the slow
// flow's folds in the parameter there, and per grid value whether the sweeps differ.
struct HysteresisRow {
    double value = 0;                 // of the second parameter
    std::vector<SweepPoint> up, down;  // down in the order swept (from the top of the range)
    std::vector<double> folds;         // of the slow flow at this value, in the parameter
    std::optional<Jump> up_jump, down_jump;
    std::vector<bool> hysteresis;      // at grid value i (increasing): the up and the down sweep differ
    double decay_time = 0;
};

struct ResponseOutcome {
    std::string parameter, coordinate;
    double eps = 0;
    int order = 1;                         // slow scales of the flow continued
    std::map<std::string, double> values;  // the other parameters
    std::vector<ResponseBranch> branches;
    std::vector<ResponsePoint> folds;
    std::vector<Bifurcation> bifurcations;
    std::vector<FoldCurve> fold_curves;  // with a curve parameter
    std::vector<SweepPoint> up, down;  // with full
    std::optional<Jump> up_jump, down_jump;
    double max_distance_to_stable = 0;  // of the sweeps' amplitudes, to the nearest stable branch
    bool compared_to_stable = false;    // some grid value had a stable branch to measure it against
    double seed_amplitude = 0;          // with full: the size of the seed perturbations (0: none)
    std::uint64_t seed = 1;
    std::vector<std::string> warnings;  // with full: sweeps that settled on states the slow flow calls unstable
    std::vector<std::string> notes;
    std::vector<HysteresisRow> rows;  // with over: one per value of the second parameter
    double hysteresis_tolerance = 0;  // with over: the relative difference of the sweeps' amplitudes called hysteresis
    parallel::GridRun grid;           // with over: who computed the rows (its results dropped)
    nlohmann::ordered_json json;     // design.md's keys and a few more
    std::vector<std::string> files;  // written, relative to the output folder
    bool rendered = false;
    std::string render_message;
};

// The backbone of analyze's frequency response in `parameter` and `coordinate` (parameter =
// backbone(a), where d relation/d parameter = 0) at `values` (the parameters and eps), sampled
// at 201 amplitudes from 0 to amplitude_max; and its peak. Empty where analyze found none. The
// response figure draws it; the Python module returns it.
// With order > 1, the backbone of the reconstituted flow (d relation/d parameter = 0 solved by
// Newton at each amplitude, the peak by bisection on it), where it has a frequency response;
// else the first order's (order 1 says which).
struct Backbone {
    std::vector<std::pair<double, double>> points;  // (parameter, amplitude)
    std::optional<std::pair<double, double>> peak;
    int order = 1;
};
Backbone backbone_of(const Analysis& a, const GiNaC::exmap& values, const std::string& parameter, const std::string& coordinate, double amplitude_max,
                     int order = 1);

// Throws InputError for a bad request (an unknown parameter, a missing value, an empty range,
// a slow flow that has no autonomous frame), NumericalFailure when the continuation or a
// sweep fails, numeric::CompileError when the code does not compile.
ResponseOutcome frequency_response(const Study& study, const ResponseRequest& request);

class NumericalFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace secular
