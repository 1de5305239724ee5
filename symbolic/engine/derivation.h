// The result of the multiple-scales engine: amplitude equations and corrections.
//
// Plain data, so that printers, analysis and code generation depend on this header
// only, not on how the engine works (symbolic/engine/multiple_scales.h).
#pragma once

#include "symbolic/algebra/positive_parameters.h"
#include "symbolic/spec/source_location.h"

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace secular {

// An internal failure of the engine, or a self-check that did not pass, with context
// (which order, which coordinate, which harmonic). The CLI exits with status 3.
class EngineError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The spec asks for something the engine cannot do consistently (a secular term with
// no time scale to absorb it, a rotor appearing non-periodically...). Exit status 2:
// the input must change. `where` is the spec entry it comes from (the equation, the leading
// mode), when the spec came from a file; messages then name its line.
class ExpansionError : public std::runtime_error {
public:
    explicit ExpansionError(const std::string& message) : std::runtime_error(message) {}
    ExpansionError(SourceLocation where, const std::string& message) : std::runtime_error(message), where_(std::move(where)) {}
    [[nodiscard]] const SourceLocation& where() const { return where_; }

private:
    SourceLocation where_;
};

// dA/dT_k = rhs. Expressions use the printing symbols of Derivation::amplitudes:
// a complex symbol A and conjugate(A); a rotor rate A0 is a real symbol.
struct AmplitudeEquation {
    std::string amplitude;  // A
    int timescale = 1;      // k of T_k
    GiNaC::ex rhs;          // dA/dT_k = rhs
    // The paper's way of writing it: natural_factor * dA/dT_k = natural_factor * rhs,
    // with natural_factor = 2 i w for an oscillator of frequency w, 1 for a rotor rate.
    GiNaC::ex natural_factor;
};

// A correction to the expansion (u1, Y2...): fast harmonics written exp(I*k*T0).
struct Correction {
    std::string unknown;
    GiNaC::ex value;
};

// The epsilon expansion of a rotor rate fixed by its initial condition: A0 = 1 - eps^2 + ...
struct RotorRate {
    std::string amplitude;  // A0
    GiNaC::ex expansion;    // in eps
};

// One order of the expansion, as processed (for reports and benchmarks).
struct OrderReport {
    GiNaC::numeric eps_power;          // the order, as a power of epsilon
    std::vector<std::string> solved;   // unknowns whose equation is at this order
    std::vector<std::string> checks;   // self-checks passed, in words
    double seconds = 0;                // time spent on this order
};

struct AmplitudeInfo {
    std::string name;        // A
    std::string unknown;     // u0
    std::string coordinate;  // u
    bool rotor = false;      // a real rate A0 rather than a complex amplitude
    GiNaC::ex frequency = 0;   // oscillator frequency, exact (w0, sqrt(2)); 0 for a rotor
    GiNaC::ex symbol;        // the printing symbol (complex symbol, or realsymbol for a rotor)
};

// A normal mode of a spec with `leading: {modes: [...]}`: q = sum_j shape_j eta_j.
struct ModeSummary {
    std::string amplitude;  // A
    GiNaC::ex frequency;
    std::vector<std::pair<std::string, GiNaC::ex>> shape;  // physical coordinate -> component
};

// One forced part of a leading-order solution (hard forcing, symbolic/engine/hard_forcing.h):
// coefficient * exp(I*(frequency*T0 + slow_phase)) + c.c. joins the leading unknown.
struct ForcedResponse {
    std::string unknown;       // u0
    std::string coordinate;    // u
    GiNaC::ex frequency;       // W > 0, the order-one frequency of the forcing
    GiNaC::ex coefficient;     // Lambda, exact (printing symbols)
    GiNaC::ex slow_phase;      // sigma*T1 for a forcing detuned by eps*sigma; 0 for none
};

// A divisor w^2 - omega^2 of a correction that depends on the parameters (a harmonic of
// frequency omega solved against a mode of frequency w): exact and non-zero, but small near a
// resonance of the values the numerical commands give (near_resonances, symbolic/engine/multiple_scales.h).
struct SmallDivisor {
    std::string where;     // "file:line:col: in the equation for u at order eps"
    std::string harmonic;  // the harmonic, printed
    GiNaC::ex w;           // the mode's frequency
    GiNaC::ex omega;       // the harmonic's frequency
};

struct Derivation {
    std::string name;  // the spec's name
    std::string title;
    GiNaC::ex small;   // epsilon (printing symbol)
    std::vector<GiNaC::ex> timescales;      // T0, T1, ... as symbols
    std::vector<AmplitudeInfo> amplitudes;  // in the order of the spec's `leading`
    std::vector<AmplitudeEquation> equations;  // per amplitude, per slow time scale, in order
    std::vector<Correction> corrections;       // in order of the expansion
    std::vector<RotorRate> rotor_rates;
    std::map<std::string, GiNaC::ex> leading_solutions;  // u0 -> A*exp(I*T0)+conjugate(A)*exp(-I*T0) (+ forced parts)
    std::vector<ForcedResponse> forced;  // the forced parts within leading_solutions, by unknown then frequency
    std::vector<OrderReport> orders;
    // Normal modes only (empty otherwise): the modes, and the physical unknowns u0, u1, ... of
    // the expansion rebuilt from the modal ones (u_k = sum_j shape_j(u) eta_j,k), in the order
    // of the expansion.
    std::vector<ModeSummary> modes;
    std::vector<Correction> physical;
    // What the user should know although the derivation holds: a near-resonant harmonic whose
    // small divisor magnifies a correction ("file:line:col: ..."), in the order found.
    std::vector<std::string> warnings;
    std::vector<SmallDivisor> divisors;  // those that depend on the parameters, in the order found
    // The parameters under a radical of a frequency, taken positive (symbolic/algebra/positive_parameters.h).
    PositiveParameters positive;

    [[nodiscard]] const AmplitudeEquation* equation(const std::string& amplitude, int timescale) const;
};

struct Spec;  // symbolic/spec/spec.h

// The physical amplitude of an oscillator amplitude: the coordinate whose expansion leads with
// its unknown, u = eps^p (u0 + ...), u0 = A e^{i w T0} + c.c., so half the peak-to-peak of the
// leading-order solution is a = scale |A|, scale = 2 eps^p. The one place that says so for the
// limit cycles, the reconstituted flow, the frequency response and the multi-amplitude fixed points.
struct PhysicalScale {
    std::string coordinate;
    GiNaC::ex scale;  // a = scale * |A|
    GiNaC::ex frequency;
};
// None for a rotor, or an amplitude whose unknown no coordinate's expansion leads with.
std::optional<PhysicalScale> physical_scale(const Spec& spec, const Derivation& d, const std::string& amplitude);

}  // namespace secular
