// Analysis of the slow flow: polar form, reduced phase variables, rotating frames,
// constants of motion, fixed points and their stability, instability tongues.
#pragma once

#include "symbolic/engine/derivation.h"
#include "symbolic/analysis/polynomial_system.h"
#include "symbolic/analysis/slow_flow.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <array>
#include <complex>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace secular {

// A real equation d(variable)/dT = rhs.
struct RealEquation {
    std::string variable;
    GiNaC::ex symbol;
    GiNaC::ex rhs;
};

// Polar form A_j = R_j exp(I*phi_j): 2 real equations per amplitude.
struct PolarForm {
    std::vector<RealEquation> equations;     // dR_A, dphi_A, dR_B, dphi_B, ...
    std::vector<GiNaC::realsymbol> radius;   // per amplitude
    std::vector<GiNaC::realsymbol> phase;    // per amplitude
    std::vector<RealEquation> states;        // the flow's real states (SlowFlow::states), in R and phi
};
struct PolarNames {
    std::vector<std::string> radius;  // empty: R (one amplitude) or R_A, R_B...
    std::vector<std::string> phase;   // empty: phi or phi_A, phi_B...
};
PolarForm polar_form(const SlowFlow& flow, const PolarNames& names = {});

// Where only phase differences enter: theta = k . phi (the paper's theta = 2(psi - phi)),
// and with a quadratic invariant N, chi = weight_2 R_2^2 / N.
struct ReducedForm {
    bool found = false;
    std::vector<int> theta_coefficients;   // theta = sum k_j phi_j
    GiNaC::realsymbol theta{"theta", "\\theta"};
    std::vector<RealEquation> equations;   // the radii and theta
    bool has_chi = false;
    GiNaC::realsymbol chi{"chi", "\\chi"};
    GiNaC::realsymbol norm{"N"};
    std::vector<RealEquation> chi_equations;  // chi and theta, N kept symbolic
};
ReducedForm reduce_phases(const SlowFlow& flow, const PolarForm& polar);

struct Invariant {
    std::string name;     // H, N...
    std::string origin;   // "Hamiltonian", "phase symmetry (Noether)"
    GiNaC::ex expression; // in the internal amplitude symbols
    bool conserved = false;  // checked: its derivative along the flow vanishes
};
// Candidates from structure: a Hamiltonian H and Noether charges N of the amplitudes; with
// real states (SlowFlow::states), also the conserved combinations of a linear ansatz
// over H, |A|^2, the states that are not angles (p), p^2/2, p*p', p*|A|^2. Each is
// checked along the full flow (`conserved`); the caller keeps only the checked ones.
std::vector<Invariant> find_invariants(const SlowFlow& flow);
// d e/dT along the flow vanishes identically (exponentials combined, then normal()).
bool is_conserved(const SlowFlow& flow, const GiNaC::ex& e);

// The kind of a planar fixed point, from its eigenvalues; `undetermined` when the signs
// depend on the parameters.
enum class FixedPointType { stable_node, unstable_node, stable_focus, unstable_focus, saddle, centre, degenerate, undetermined };

// A fixed point of a real system, with its linearisation.
struct FixedPoint {
    std::map<std::string, GiNaC::ex> values;   // variable -> value (cos/sin of angles given as c_theta/s_theta)
    std::vector<GiNaC::ex> conditions;         // expressions that must be >= 0 for the point to exist
    GiNaC::matrix jacobian{1, 1};
    GiNaC::ex trace;
    GiNaC::ex determinant;
    std::string classification;                // saddle, centre, node, focus, or "depends: ..."
    FixedPointType type = FixedPointType::undetermined;
    std::optional<bool> stable;                // empty: depends on the parameters (or a centre: neutral)
    std::vector<GiNaC::ex> eigenvalues;        // of the Jacobian
    // A point found numerically: the parameter values it was found at (empty: symbolic).
    std::map<std::string, GiNaC::ex> at;
    // A flow of several amplitudes: "trivial", "semi-trivial (A = 0, only B excited)" or
    // "coupled"; the fixed points it stands for (its symmetric copies: A -> -A, ...) and a note
    // saying which. Empty kind: a flow of one amplitude (nothing of this is printed).
    std::string kind;
    int copies = 1;
    std::string note;
};

// A semi-trivial state of a flow of two amplitudes (one zero: an invariant subspace, the other
// excited alone) and the pitchfork where it loses stability to the coupled states: the
// zeroed amplitude's linearisation there has determinant `condition`, which changes sign at the
// pitchfork; `threshold` the forcing amplitude (`parameter`) where it vanishes. Where the zeroed
// amplitude's equation is linear in it (the quadratic coupling of a 1:2 internal resonance),
// every coupled state has det = 0 too, which fixes the excited amplitude whatever the forcing:
// the saturation, `saturation` the physical amplitude of its coordinate.
struct Pitchfork {
    std::string about;        // "A = 0"
    std::string excited;      // "B"
    std::string coordinate;   // the excited amplitude's coordinate
    GiNaC::ex semi_trivial;   // its physical amplitude on the semi-trivial state
    GiNaC::ex condition;      // det of the zeroed amplitude's linearisation on it
    GiNaC::ex trace;          // of the same
    std::string parameter;    // the forcing amplitude; empty: none identified
    GiNaC::ex threshold = 0;  // parameter = threshold at the pitchfork (0: no closed form)
    std::optional<double> threshold_value;   // at the certify values
    GiNaC::ex saturation = 0;                // 0: no saturation
    std::optional<double> saturation_value;
    std::map<std::string, GiNaC::ex> at;     // the certify values used
    std::string note;
};

// Fixed points of a 2-dimensional real system in (x, angle) or (x, y) variables; angles
// are handled through their cosine and sine.
// What the solver could not solve is appended to `unsolved` (when given).
std::vector<FixedPoint> fixed_points(const std::vector<RealEquation>& system, const std::vector<GiNaC::ex>& angles,
                                     const SolveLimits& limits = {}, std::vector<std::string>* unsolved = nullptr);

// Classification of a planar linearisation from its trace and determinant (symbolic;
// "depends" when the sign is not fixed).
std::string classify(const GiNaC::ex& trace, const GiNaC::ex& determinant);
// The same, as a closed set, with the stability it implies (empty where the signs are not
// fixed, and for a centre, which the linearisation leaves undecided).
// `sign_of_determinant` has the determinant's sign where the point exists (the determinant itself by default).
FixedPointType fixed_point_type(const GiNaC::ex& trace, const GiNaC::ex& determinant, const GiNaC::ex& sign_of_determinant);
inline FixedPointType fixed_point_type(const GiNaC::ex& trace, const GiNaC::ex& determinant) {
    return fixed_point_type(trace, determinant, determinant);
}
std::optional<bool> is_stable(FixedPointType type);
std::string to_string(FixedPointType type);

// The one tolerance of every numeric classification of a fixed point (the slow flows of
// analyze, verify's type claims, the figures' portraits, the continuation's stability): a
// real or imaginary part of an eigenvalue is zero when within fixed_point_tolerance * (1 + the
// largest |eigenvalue|) of zero. Absolute near zero so that rounding about a vanishing
// Jacobian gives "degenerate", relative beyond so that the scale of the flow does not matter.
inline constexpr double fixed_point_tolerance = 1e-9;
// The type of a fixed point of any dimension from the eigenvalues of its Jacobian (numbers):
// saddle (real parts of both signs), node (all real) or focus (a complex pair) of one sign,
// centre (a purely imaginary pair and no real part of either sign), degenerate (a zero
// eigenvalue, none positive; with a positive one it is an unstable node).
FixedPointType fixed_point_type(std::span<const std::complex<double>> eigenvalues);
// The two eigenvalues (tr + sqrt(tr^2 - 4 det))/2, (tr - sqrt(tr^2 - 4 det))/2 of a 2 x 2
// Jacobian from numbers.
std::array<std::complex<double>, 2> planar_eigenvalues(double trace, double determinant);
// The eigenvalues tr/2 -+ sqrt(tr^2/4 - det) of a 2 x 2 linearisation.
std::vector<GiNaC::ex> planar_eigenvalues(const GiNaC::ex& trace, const GiNaC::ex& determinant);
// Fills type, stable and eigenvalues from the trace and determinant (`proxy`: an expression
// with the sign of the determinant wherever the point exists).
void set_stability(FixedPoint& fp, const GiNaC::ex& proxy);

struct Tongue {
    std::string parameter;
    std::string about;            // "trivial state" or "B = 0"
    GiNaC::ex lower;
    GiNaC::ex upper;
    GiNaC::ex determinant;        // of the linearisation; negative inside the tongue
    GiNaC::ex trace = 0;          // of the linearisation: 0 conservative, negative damped
    std::vector<std::string> steps;  // how it was found (frame, partial state), for the report
    // The edges of the reconstituted flow (every slow scale the spec carries, one flow on the
    // first; symbolic/engine/reconstitution.h) as series in eps: lower + c1 eps + ... to eps^(orders-1).
    // orders == 0 when the spec carries one slow scale only, or the series cannot be found
    // (series_note says why).
    int orders = 0;
    GiNaC::ex lower_series, upper_series;
    std::string series_note;
};

// Linearisation about the trivial state or a partial state (`about` amplitudes at zero,
// the others on their nonlinear solution a0*exp(I*Omega*T)). Throws ExpansionError when
// the state is not of that form.
Tongue find_tongue(const SlowFlow& flow, const TongueRequest& request);

// A saddle-node of the frequency response, at given parameter values.
struct Fold {
    double parameter = 0;
    double amplitude = 0;
};

// The frequency response of a forced (or parametrically forced) flow of one amplitude:
// the phase eliminated from the fixed-point equations, relation(a, parameter) = 0 between the
// physical response amplitude a and the detuning.
struct FrequencyResponse {
    std::string parameter;        // the detuning
    std::string amplitude;        // the name of the amplitude symbol (a)
    GiNaC::ex amplitude_symbol;   // a realsymbol
    std::string coordinate;       // whose amplitude a is
    GiNaC::ex amplitude_scale;    // a = amplitude_scale * R (2 for u0 = A e^{iT0} + c.c., times the eps scaling)
    GiNaC::ex relation;           // = 0
    // On the fixed points: cos and sin of phase_multiple * phi as functions of the polar radius
    // and the parameters (the linear solve that eliminates the phase).
    int phase_multiple = 1;
    GiNaC::ex cos_phase, sin_phase;
    GiNaC::ex backbone;           // parameter = backbone(a), where d relation/d parameter = 0; 0 if not found
    GiNaC::ex peak_amplitude;     // on the backbone; 0 if not found
    GiNaC::ex peak_parameter;
    // The folds (d parameter/d a = 0), at the spec's certify values of the other parameters.
    std::map<std::string, GiNaC::ex> at;
    std::vector<Fold> folds;
    std::string note;             // what could not be found, and why
};

// The reconstituted flow: the amplitude equations of every slow scale the spec carries as one
// flow on the first (symbolic/engine/reconstitution.h), in the rotating frame and in polar form.
struct ReconstitutedFlow {
    int orders = 0;        // slow scales summed; 0 when there is no such flow (note says why)
    SlowFlow flow;         // on the first slow scale, the rhs in eps
    RotatingFrame frame;
    SlowFlow autonomous;   // in the rotating frame
    PolarForm polar;
    // One amplitude whose polar flow is free of its phase (every circle R = const invariant
    // where dR/dT = 0, e.g. a conservative oscillator): the angular frequency of the
    // oscillation of physical amplitude `amplitude_symbol`, to the order carried; 0 otherwise.
    GiNaC::ex frequency;
    GiNaC::ex amplitude_symbol;
    std::string coordinate;
    std::string note;
    // Its steady states (a flow of one amplitude, autonomous in its rotating frame), as the
    // first-order ones of Analysis: fixed points (closed form, else from the frequency response
    // at the certify values, eps included) and the frequency response; each to the order carried.
    std::vector<FixedPoint> fixed_points;
    std::vector<FrequencyResponse> frequency_response;
};

// A limit cycle of an autonomous, phase-invariant slow flow of one amplitude: a root R > 0 of
// dR/dT = f(R), stable where f'(R) < 0.
struct LimitCycle {
    std::map<std::string, GiNaC::ex> amplitude;  // coordinate -> leading-order amplitude, physical units
    GiNaC::ex radius;          // R on the first slow scale
    GiNaC::ex radius_series;   // R of the reconstituted flow, a series in eps (== radius with one scale)
    GiNaC::ex exponent;        // f'(R): the cycle's Floquet exponent on the first slow time, first order
    // The exponent of the reconstituted flow's cycle, d(dR/dT)/dR at R(eps), a series in eps to
    // eps^(orders-1) on the same slow time (== exponent with one scale).
    GiNaC::ex exponent_series;
    std::optional<bool> stable;
    GiNaC::ex frequency;       // angular frequency, in eps and the parameters, from every order carried
    int orders = 1;            // slow scales in `frequency`
    std::vector<GiNaC::ex> conditions;  // each >= 0 for the cycle to exist
};

// A tongue the spec asks for (analysis.tongue) that cannot be found: an ExpansionError (the
// spec must change, exit 2) that keeps the place of its request, so that messages and the
// reports of `secular verify` name the spec's line.
class TongueError : public ExpansionError {
public:
    TongueError(SourceLocation where, const std::string& message) : ExpansionError(where, message), where_(std::move(where)) {}
    [[nodiscard]] const SourceLocation& where() const { return where_; }

private:
    SourceLocation where_;
};

// A step of the analysis not done, or not done completely (nothing found is dropped silently):
// its stage ("fixed_points", "limit_cycles") and what was left, with why.
struct Unsolved {
    std::string stage;
    std::string detail;
};

// The guards of an analysis (issue 21), as DeriveLimits for a derivation: a time limit, checked
// between its stages and the solver's steps (with SIGINT and SIGTERM), past which it stops with
// an ExpansionError (exit 2) naming the stage and --max-analysis-seconds; and the solver's bounds
// on degrees (SolveLimits), past which an equation is reported unsolved instead of solved
// (GiNaC cannot be interrupted inside a call: those bounds keep each call short). A stage may
// overrun the limit by one GiNaC call.
// The limit stops a runaway (a factoring that would fill the memory), not a slow machine: the
// textbook analyses take under a second, and over 100 times that in the sanitized build
// (forced Duffing: 0.25 s, 32 s under ASan).
inline constexpr double default_max_analysis_seconds = 300;
struct AnalyzeLimits {
    double max_seconds = default_max_analysis_seconds;  // 0: no limit
    SolveLimits solve;                                  // its `check` is set by analyze()
};

struct Analysis {
    SlowFlow flow;                 // as derived
    RotatingFrame frame;
    SlowFlow autonomous;           // in the rotating frame (== flow when none is needed)
    PolarForm polar;
    ReducedForm reduced;
    std::vector<Invariant> invariants;
    std::vector<FixedPoint> fixed_points;  // of the planar (reduced) system, when there is one
    std::string fixed_points_skipped;      // why none were computed, when skipped on purpose
    std::vector<Tongue> tongues;
    ReconstitutedFlow reconstituted;
    std::vector<LimitCycle> limit_cycles;
    std::vector<FrequencyResponse> frequency_response;
    std::vector<Unsolved> unsolved;        // what the solver left (the fixed points, limit cycles)
    std::vector<Pitchfork> pitchforks;     // a flow of two amplitudes with an invariant subspace
};

// The fixed points of an autonomous flow of several amplitudes at the certify values (Newton
// from scattered starts on its Cartesian form, a polynomial there), symmetric copies listed once;
// `skipped` says why there are none (symbolic/analysis/multi_amplitude.cpp).
std::vector<FixedPoint> multi_amplitude_fixed_points(const Spec& spec, const Derivation& derivation, const SlowFlow& flow, const PolarForm& polar,
                                                     std::string& skipped);
// The sign flips of the amplitudes (A_j -> s_j A_j, s_j = +-1, not all +1) that map the flow onto
// itself: a fixed point's images under them are fixed points of the same stability.
std::vector<std::vector<int>> sign_symmetries(const SlowFlow& flow);
std::vector<Pitchfork> pitchforks(const Spec& spec, const Derivation& derivation, const SlowFlow& flow, const SolveLimits& limits = {});

// The flow with each amplitude's equation summed over every slow scale the derivation carries
// (reconstitute, symbolic/engine/reconstitution.h), on the flow's own scale: what the tongues' series
// and the reconstituted flow both stand on, so analyze() reconstitutes once.
struct WholeFlow {
    SlowFlow flow;
    int orders = 0;    // the most equations summed for one amplitude
    std::string note;  // why there is none (an amplitude moves first on another scale): then `flow` is not set
};
WholeFlow whole_flow(const Derivation& derivation, const SlowFlow& flow);

// The stages of analyze() for damped, forced and self-excited flows (symbolic/analysis/steady_states.cpp);
// `whole` is whole_flow(derivation, flow).
ReconstitutedFlow reconstituted_flow(const Spec& spec, const Derivation& derivation, const SlowFlow& flow, const WholeFlow& whole);
// limit_cycles appends what it could not solve to `unsolved` (when given).
std::vector<LimitCycle> limit_cycles(const Spec& spec, const Derivation& derivation, const Analysis& analysis, const SolveLimits& limits = {},
                                     std::vector<std::string>* unsolved = nullptr);
std::vector<FrequencyResponse> frequency_responses(const Spec& spec, const Derivation& derivation, const Analysis& analysis,
                                                   const SolveLimits& limits = {});
// The peak and the folds of a reconstituted flow's response `r` at the spec's certify values (eps
// included), by Newton from those of the first order's response `first` (the relation with eps in
// it is too large for the resultants: their roots moved from run to run).
void refine_response(const Spec& spec, const FrequencyResponse& first, FrequencyResponse& r);
// The fixed points of a forced flow of one amplitude at the spec's certify parameter values,
// from its frequency-response relation (when they have no closed form).
std::vector<FixedPoint> numeric_fixed_points(const Spec& spec, const Analysis& analysis, const FrequencyResponse& response);

// Throws TongueError for a requested tongue that cannot be found, ExpansionError otherwise.
// Throws ExpansionError past limits.max_seconds, io::Interrupted on SIGINT / SIGTERM.
Analysis analyze(const Spec& spec, const Derivation& derivation, const AnalyzeLimits& limits = {});

}  // namespace secular
