// Zero tests of expressions with radicals of the parameters (sqrt(1 + 2*k), (k/m)^(1/2)).
// GiNaC's normal() takes each radical for an independent symbol, so 1/sqrt(1+2k) - sqrt(1+2k)/(1+2k)
// comes out as (1 + 2k - s^2)/(s (1 + 2k)), not 0: a self-check of a derivation with a symbolic
// radical frequency would refuse a right answer.
#pragma once

#include <ginac/ginac.h>

namespace secular {

// Whether e is identically zero, e rational in its symbols and in radicals b^(p/q) of them:
// normal() first (the common path, no radicals: that alone); then each base's radical is a
// symbol s with s^q = b, the numerator is reduced modulo s^q - b, and zero means every
// coefficient of 1, s, ..., s^(q-1) is. Sound: a true answer is always right; a false one can
// be wrong only where b is itself a perfect power (sqrt(4*k^2)), which the caller reports.
// Roots of a degree beyond 1000 (the lcm of one base's exponents' denominators) are not
// reduced: false.
bool vanishes(const GiNaC::ex& e);

// e with the squares taken out of its square roots, for printing closed forms a reader can
// check by eye: each sqrt(b), b rational in real symbols, becomes sqrt of b's factors (GiNaC's
// factor(), numerator and denominator apart) with the square ones outside, sqrt(f^2) = abs(f)
// and sqrt(c^2 r) = c sqrt(r) for an integer content; then a^(2k) beside abs(a) is abs(a)^(2k),
// so that they combine:
//   1/2*a1^(-2)*sqrt(1024*a1^2*mu1^2*mu2^2+...+256*a1^2*sigma^4)
//     -> 8*abs(a1)^(-1)*sqrt((4*mu1^2+sigma^2)*(mu2^2+sigma^2)).
// Equal to e for every real value of its symbols (tested at random points of either sign).
GiNaC::ex take_squares_out_of_roots(const GiNaC::ex& e);

}  // namespace secular
