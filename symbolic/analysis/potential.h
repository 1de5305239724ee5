// The potential of a conservative force in closed form: V(q) with -dV/dq_i = f_i(q) and
// V(0) = 0, for forces that are sums of polynomial times trigonometric or exponential terms
// of linear arguments (the paper's systems, and most textbook oscillators). The generated
// energy uses it instead of a quadrature of -int_0^1 f(s q).q ds when it exists.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace secular {

// An antiderivative in q (constant of integration zero) of e, a sum of terms
// c * q^n * exp(k q + b) (sin, cos, sinh, cosh of linear arguments are rewritten as
// exponentials), with c, k, b free of q; nullopt for anything else (sqrt(q), 1/(1+q^2), ...).
// The result is in exponential form.
std::optional<GiNaC::ex> antiderivative(const GiNaC::ex& e, const GiNaC::symbol& q);

// V with -dV/dq_i = force[i] for every i (checked exactly, in exponential form) and V = 0
// at q = 0, written with sin and cos again; nullopt when the force is not a gradient or a
// term cannot be integrated in closed form.
// q holds the coordinate symbols as expressions (a realsymbol copied into a GiNaC::symbol
// would be a different symbol).
std::optional<GiNaC::ex> closed_form_potential(const std::vector<GiNaC::ex>& force, const std::vector<GiNaC::ex>& q);

}  // namespace secular
