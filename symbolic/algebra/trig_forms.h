// Exponential and trigonometric forms of an expression: merging exponentials, exp(I*x) as
// cos and sin and back, and a canonical sign. The engine (fast harmonics), the analysis
// (polar forms) and code generation all rewrite between these forms.
#pragma once

#include <ginac/ginac.h>

namespace secular {

// Multiplies the exponentials of each term into one, exp(a)*exp(b) -> exp(a+b), exp(0) -> 1.
GiNaC::ex combine_exponentials(const GiNaC::ex& e);
// exp(I*x) -> cos(x) + I*sin(x) for real x, then expand.
GiNaC::ex exponentials_to_trig(const GiNaC::ex& e);
// The inverse: sin(x) and cos(x), everywhere in e, written with exp(I*x) and exp(-I*x).
GiNaC::ex trig_to_exponentials(const GiNaC::ex& e);
// cos(m x) and sin(m x), integer m, everywhere in e, as polynomials in c = cos x, s = sin x.
GiNaC::ex trig_to_polynomial(const GiNaC::ex& e, const GiNaC::ex& x, const GiNaC::realsymbol& c, const GiNaC::realsymbol& s);
// A canonical sign choice between x and -x (used to write sin(-x) as -sin(x)).
bool looks_negative(const GiNaC::ex& e);

}  // namespace secular
