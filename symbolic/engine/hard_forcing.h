// Hard (order-one) forcing: an explicit forcing term in the order-one equation of an oscillator,
// not resonant there, whose particular solution joins the leading order,
//   u0 = A e^{i w T0} + sum_j Lambda_j e^{i W_j T0} e^{i phi_j(T1, ...)} + c.c.,
// Lambda_j exact and phi_j the slow phase of W_j's detuning (docs/spec-format.md, Hard forcing).
// The engine (symbolic/engine/multiple_scales.cpp) adds it to u0 wherever u0 enters a higher order, so
// that the super-, sub- and combination resonances come out of the ordinary solvability
// conditions.
#pragma once

#include "symbolic/engine/harmonics.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace secular {

// The harmonics of the extra terms of an order-one equation (beyond d^2/dT0^2 + w^2 on the
// leading unknown) when they are an explicit forcing: free of the unknowns (`unknowns`: the
// placeholders in them), of T0 and of rotor drifts, and with no mean (a constant at order one
// shifts the equilibrium: not a forcing). nullopt otherwise: the caller refuses as before.
std::optional<HarmonicSum> order_one_forcing(const GiNaC::ex& rest, bool has_unknowns, const Scales& scales);

// The term of the spec's equation for `coord` that makes an order-one forcing at the frequency
// w (a product of parameters and one sin or cos of the time whose order-one frequency is w), as
// the message of its refusal names it; empty when no single term does.
std::string resonant_forcing_term(const Spec& spec, const Coordinate& coord, const GiNaC::ex& w);

// A coefficient of a forced harmonic (printed form) as sum_j Lambda_j exp(I*phi_j), phi_j the
// slow phase (a combination of the slow time scales `slow`, 0 for none), terms of one phase
// gathered, in the order of the phases.
std::vector<std::pair<GiNaC::ex, GiNaC::ex>> split_slow_phases(const GiNaC::ex& coefficient, const std::vector<GiNaC::ex>& slow);

}  // namespace secular
