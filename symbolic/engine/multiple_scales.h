// The multiple-scales engine: spec -> amplitude equations and corrections.
//
// Order by order in epsilon it substitutes the expansion, splits the forcing into fast
// harmonics, removes the secular (resonant and near-resonant) ones by solvability
// conditions, and solves for the corrections that feed the next order. Self-checks
// after each order (conjugate symmetry, vanishing secular terms) throw EngineError.
#pragma once

#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"

#include <functional>
#include <string>

namespace secular {

// How mixed slow derivatives are reduced (symbolic/engine/jets.h, docs/higher-orders.md).
enum class MixedDerivatives {
    ordered,             // each order of the derivations as the chain rule composes them (consistent)
    lowest_scale_first,  // D_j D_k A as D_k g_j for j < k, the classical reduction: wrong at
                         // order three and beyond where the flows do not commute; kept to show
                         // that the engine's reconstitution check catches it
};

// The time guard of a derivation (issue 13): the cost of an order grows with the order (the
// free Duffing oscillator to eps^25 took a minute and eps^30 did not end while the orders'
// equations came from GiNaC's series(); 3 s and 6 s now), and GiNaC cannot be interrupted
// inside a call. So the time of each order is
// checked between its coordinates and at its end; past max_order_seconds the derivation stops
// with an ExpansionError at the coordinate's expansion (exit 2: the spec asks for more than the
// limit allows; raise it with --max-order-seconds, or carry fewer orders). An order may overrun
// the limit by one coordinate's step.
inline constexpr double default_max_order_seconds = 60;

struct DeriveLimits {
    double max_order_seconds = default_max_order_seconds;  // 0: no limit
    // A line after each order once the derivation has run for more than a second ("NAME: order
    // eps^12 done in 1.3 s (20.5 s in all; ...)"), so that a long one is seen to progress; may be empty.
    std::function<void(const std::string&)> progress;
};

struct DeriveOptions {
    bool self_checks = true;  // conjugate symmetry, secular-term removal and the reconstituted
                              // equation of motion after each order
    // The reconstitution check alone (a part of self_checks): off only to time or show the
    // classical reduction, which fails it.
    bool reconstitution_check = true;
    MixedDerivatives mixed = MixedDerivatives::ordered;
    // The CLI fills it from --max-order-seconds (and its progress line on stderr); a Study
    // carries it to every derivation it makes (StudyOptions::derive).
    DeriveLimits limits;
};

// Throws InputError/ExpansionError for specs the method cannot handle, EngineError on
// an internal inconsistency.
Derivation derive(const Spec& spec, const DeriveOptions& options = {});

// The parameters under a radical of an oscillator's frequency (sqrt(1 + 2*k)), each mapped to a
// positive symbol of its name: the engine derives with them positive (a frequency's parameters
// are, docs/spec-format.md), and codegen splits real and imaginary parts with them so. Empty
// for rational and polynomial frequencies.
GiNaC::exmap positive_parameters(const Spec& spec);

}  // namespace secular
