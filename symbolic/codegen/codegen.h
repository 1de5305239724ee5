// Code generation: C++ from a spec and its derivation (GiNaC's print_csrc_double).
//
// Two stages, kept apart: build_model() collects the real functions to emit as symbolic
// expressions (the full equations in first-order form, the amplitude equations in real
// Cartesian form reconstituted in the physical time, the analysis' autonomous, polar and
// reduced forms in the slow time, the maps between physical initial conditions and
// amplitudes, the energy of a conservative system); emit() prints them as one header and
// one source file implementing numeric/generated_registry.h. Tests evaluate the model
// with GiNaC and compare with the compiled code.
#pragma once

#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace secular::codegen {

// What a state component is; numeric code uses it to choose sampling ranges and plots.
// The spelling is that of secular::generated::StateKind.
enum class Kind { coordinate, velocity, amplitude_re, amplitude_im, rate, radius, angle, fraction, norm };
const char* kind_name(Kind k);  // "coordinate", ..., the enumerator's C++ name

// A real system d(state)/d(time) = rhs(time, state, parameters).
struct Flow {
    std::string name;         // full, slow, slow_autonomous, slow_polar, slow_reduced, slow_chi
    std::string time_name;    // t (physical) or T2 (slow)
    std::string description;  // one line, for the banner and the descriptor
    GiNaC::realsymbol time;
    std::vector<std::string> state_names;
    std::vector<Kind> kinds;
    std::vector<GiNaC::realsymbol> state;
    std::vector<GiNaC::ex> rhs;  // real expressions in time, state, parameters
};

struct Model {
    std::string name;   // the spec's name (a C++ identifier)
    std::string title;
    std::string spec_file;
    std::string spec_hash;  // SHA-256 of the spec file's text, hex; empty if unknown
    int slow_timescale = 1;  // k of the analysed flow's T_k

    std::vector<std::string> parameter_names;        // the small parameter first, then the spec's
    std::vector<GiNaC::realsymbol> parameters;       // same order
    std::vector<Flow> flows;                         // full, slow, then the analysis' forms

    // Constant rotor rates, evaluated from their epsilon expansion (A0 = 1 - eps^2).
    std::vector<std::string> rate_names;
    std::vector<GiNaC::ex> rates;  // in the parameters

    // initial_amplitudes: slow state at t = 0 from the full state (symbols of flows[0].state),
    // from the leading order (the paper's App. B).
    std::vector<GiNaC::ex> initial_amplitudes;
    // reconstruct: full state from the time (flows[1].time) and the slow state (flows[1].state),
    // leading order plus corrections, velocities by d/dt = sum_k eps^k d/dT_k (the slow
    // derivatives by the amplitude equations), kept to the last order of the expansion.
    std::vector<GiNaC::ex> reconstruct;

    // Conservative systems (no explicit time, no velocities, symmetric force Jacobian):
    // the force f(q) in the coordinate symbols (flows[0].state at even indices).
    std::optional<std::vector<GiNaC::ex>> force;
    // V(q) in closed form when symbolic/analysis/potential.h finds it (checked: -dV/dq = force);
    // otherwise the generated energy integrates the force numerically.
    std::optional<GiNaC::ex> potential;
    // Gauss-Legendre nodes per panel for V(q) = -int_0^1 f(s q).q ds; the generated code uses
    // 1 + max_i |q_i|/2 panels, so that a coordinate that slides far (a rotor) stays accurate.
    int quadrature_points = 20;

    std::vector<std::string> notes;  // what was left out and why

    [[nodiscard]] const Flow* flow(const std::string& name) const;  // nullptr if absent
};

struct Options {
    int quadrature_points = 20;
};

// Throws EngineError when an expression cannot be printed as real C code.
Model build_model(const Spec& spec, const Derivation& derivation, const Options& options = {});

struct Files {
    std::string header_name;  // generated_<name>.h
    std::string header;
    std::string source_name;  // generated_<name>.cpp
    std::string source;
};
// Files are named generated_<basename>.h/.cpp, basename defaulting to the spec's name (the
// build uses the spec file's stem, which CMake knows before any spec is read).
Files emit(const Model& model, const std::string& basename = "");

// The table of all systems (numeric/generated_registry.h): for each system, the basename of
// its files and its spec name.
struct RegistryEntry {
    std::string basename;
    std::string name;
};
std::string emit_registry(const std::vector<RegistryEntry>& systems);

// Writes files into dir (created if needed) only when their content changed, so that
// a regenerated but identical file does not trigger a rebuild.
void write_if_changed(const std::filesystem::path& path, const std::string& content);

// A C++ identifier from a name: invalid characters become '_', keywords (and the names the
// generated code uses itself) get a trailing '_'. The generated namespace of a spec is
// secular::generated::identifier(spec.name).
std::string identifier(const std::string& name);

// SHA-256, 64 hex digits (io/digest.h).
std::string hash_text(const std::string& text);

// Gauss-Legendre nodes and weights on [0, 1].
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace secular::codegen
