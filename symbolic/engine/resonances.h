// Small divisors near resonance at given parameter values: the engine records, for frequencies
// with parameters, each harmonic whose divisor w^2 - omega^2 vanishes for no value it can
// decide (Derivation::divisors); the numerical commands, which have the values, ask here.
#pragma once

#include "symbolic/engine/derivation.h"

#include <map>
#include <string>
#include <vector>

namespace secular {

// The near-resonances of the values (docs/spec.md, Frequencies): one warning per divisor
// w^2 - omega^2 of the derivation (Derivation::divisors) that is below a hundredth of w^2 at
// these values, in the words of the engine's own warning for numeric frequencies. A divisor
// with a parameter that has no value is skipped.
std::vector<std::string> near_resonances(const std::vector<SmallDivisor>& divisors, const std::map<std::string, double>& values);

}  // namespace secular
