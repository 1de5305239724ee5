// The validated model of a spec file: what `derive` and the later stages read.
//
// A spec is loaded once (symbolic/spec/spec_loader.cpp) and is immutable afterwards.
// All GiNaC symbols of a spec live in its Symbols table, so that two mentions of
// `u` in different strings are the same GiNaC object.
#pragma once

#include "symbolic/spec/source_location.h"

#include <ginac/ginac.h>

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace secular {

// An error in the user's input: a bad spec, a bad option. The CLI exits with status 2.
class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    [[nodiscard]] const SourceLocation& where() const { return where_; }
    [[nodiscard]] const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

// Owns the GiNaC symbols of one spec, by name. All symbols are real: parameters,
// coordinates, time, epsilon (amplitudes are handled by the engine separately).
class Symbols {
public:
    // Returns the symbol of that name, creating it on first use.
    const GiNaC::realsymbol& get(const std::string& name, const std::string& tex_name = "");
    [[nodiscard]] bool contains(const std::string& name) const;
    [[nodiscard]] const GiNaC::realsymbol& at(const std::string& name) const;  // throws std::out_of_range
    // A GiNaC parser symbol table holding exactly the given names.
    [[nodiscard]] GiNaC::symtab table(const std::vector<std::string>& names) const;

private:
    std::map<std::string, GiNaC::realsymbol> by_name_;
};

enum class ModeKind { oscillator, rotor };

// {rotor: A0, initial: {value: 0, rate: 1}}: the physical initial position and velocity
// of the rotor coordinate, which fix the epsilon expansion of its rate A0.
struct RotorInitial {
    GiNaC::ex value;  // a real number
    GiNaC::ex rate;   // a nonzero rational number
};

// One entry of `leading:`.
struct LeadingMode {
    std::string unknown;     // u0
    std::string coordinate;  // u (the coordinate whose expansion starts with `unknown`)
    ModeKind kind = ModeKind::oscillator;
    // oscillator: positive for every positive value of the parameters in it, a number (1, 3/2,
    // sqrt(2)) or an expression of the parameters (w0, sqrt(k/m)); rotor: 0. Its generators:
    // symbolic/algebra/frequencies.h.
    GiNaC::ex frequency;
    std::string amplitude;     // A (complex, oscillator) or A0 (real rate, rotor)
    std::optional<RotorInitial> initial;  // rotor only
    // Rotor only, optional: the name of a slow phase, X0 = r0*T0 + value + phase(T1, T2, ...)
    // with the rate r0 of `initial`, instead of X0 = A0*T0. The phase's rates dphase/dTk are
    // slow unknowns with second-order equations from the mean of the rotor's equation, so
    // that the rate may change on the slow scales (energy exchange with the oscillators).
    std::string phase;
    SourceLocation where;
};

// eps^power * unknown, one term of a coordinate's expansion.
struct ExpansionTerm {
    std::string unknown;
    GiNaC::numeric power;  // rational, e.g. 1/2 for sqrt(eps)*u0
};

// One equation of motion, q'' = rhs, with its expansion.
struct Coordinate {
    std::string name;              // u
    std::string derivative_name;   // the symbol standing for diff(u,t) inside rhs
    std::string rhs_text;          // as written in the spec
    GiNaC::ex rhs;                 // in the coordinates, their derivatives, time, eps, parameters
    SourceLocation rhs_where;
    std::string expansion_text;
    std::vector<ExpansionTerm> expansion;  // sorted by increasing power; front() is the leading unknown
    SourceLocation expansion_where;
};

// analysis.tongue: {parameter: delta1} or {parameter: Kt, about: {B: 0}}
struct TongueRequest {
    std::string parameter;
    std::map<std::string, GiNaC::ex> about;  // amplitude name -> value it is linearised about
    SourceLocation where;
};

// certify.initial.<coordinate>: physical initial position and velocity (expressions in eps).
struct InitialCondition {
    GiNaC::ex value;
    GiNaC::ex rate;
};

// The optional `certify:` section.
struct CertifyRequest {
    std::map<std::string, GiNaC::ex> parameters;  // parameter -> value (may contain eps)
    std::map<std::string, InitialCondition> initial;  // coordinate -> initial condition
    std::vector<double> eps;                      // the sequence of epsilon
    double horizon = 0;                           // in the slowest time scale of the spec
    SourceLocation where;
    SourceLocation horizon_where;                 // of the horizon's value, for the limits' messages
    SourceLocation eps_where;                     // of the eps list
    // The largest error with the phase a certified run may have, relative to the slow amplitude
    // (none: the default, numeric::certify_default_max_error; docs/numerics.md, The verdict).
    std::optional<double> tolerance;
    SourceLocation tolerance_where;
};

// `leading: {modes: [A, B, ...]}` (symbolic/spec/normal_modes.h): the spec's coordinates are then
// the modal ones (etaA, ...), which the engine derives from, and this records the physical
// system they come from, which the numerics integrate (Spec::physical_coordinates).
struct NormalMode {
    std::string amplitude;          // A
    std::string coordinate;         // etaA, its modal coordinate
    GiNaC::ex frequency;            // exact
    std::vector<GiNaC::ex> shape;   // one component per physical coordinate; the first non-zero is 1
};

struct NormalModes {
    std::vector<Coordinate> physical;  // the equations and expansions as written
    std::vector<NormalMode> modes;     // by increasing frequency, with the listed amplitudes
    std::vector<std::vector<GiNaC::ex>> inverse;  // Phi^-1: inverse[j][i], mode j, coordinate i
    SourceLocation where;              // the modes list

    // The one map between the two: q_i = sum_j Phi_ij eta_j (coordinates or velocities alike),
    // and its inverse eta_j = sum_i (Phi^-1)_ji q_i.
    [[nodiscard]] std::vector<GiNaC::ex> to_physical(const std::vector<GiNaC::ex>& eta) const;
    [[nodiscard]] std::vector<GiNaC::ex> to_modal(const std::vector<GiNaC::ex>& q) const;
};

struct Spec {
    std::string file;  // path as given, for messages
    std::string text;  // the YAML as read: its hash (codegen::hash_text) stamps the generated code
    std::string name;
    std::string title;
    std::string source;

    Symbols symbols;
    std::string time_name = "t";
    std::string small_name = "eps";
    std::vector<std::string> parameters;

    std::vector<Coordinate> coordinates;  // in the order of the spec (the modal ones with normal modes)
    std::vector<int> timescales;          // k of each Tk, increasing, front() == 0
    std::vector<LeadingMode> leading;     // in the order of the spec

    std::vector<TongueRequest> tongues;
    std::optional<CertifyRequest> certify;
    std::optional<NormalModes> normal_modes;  // leading: {modes: [...]}
    // `tex:`: how names print in LaTeX (a parameter Kt as \widetilde{K}), by name.
    std::map<std::string, std::string> tex;

    [[nodiscard]] GiNaC::realsymbol time() const { return symbols.at(time_name); }
    [[nodiscard]] GiNaC::realsymbol small() const { return symbols.at(small_name); }
    [[nodiscard]] const Coordinate& coordinate(const std::string& name) const;  // throws std::out_of_range
    [[nodiscard]] const LeadingMode* leading_of(const std::string& unknown) const;  // nullptr if none
    // The equations the numerics integrate (codegen's full flow, simulate, certify, figures,
    // floquet): the coordinates as written, also for a spec with normal modes, whose
    // `coordinates` are the modal ones the engine derives from.
    [[nodiscard]] const std::vector<Coordinate>& physical_coordinates() const {
        return normal_modes ? normal_modes->physical : coordinates;
    }
};

// Load and validate a spec; throws InputError naming file, line and problem.
Spec load_spec(const std::filesystem::path& path);
// Same, from text already in memory; `file` is used in messages.
Spec parse_spec(const std::string& yaml_text, const std::string& file);

}  // namespace secular
