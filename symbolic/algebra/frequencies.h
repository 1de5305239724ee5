// Frequencies beyond the rationals (docs/spec.md, Frequencies).
//
// A frequency is a real expression in numbers and parameters, the parameters taken positive:
// 3/2, sqrt(2), 3*sqrt(5)/2, w0, sqrt(k/m), sqrt(1 + 2*k), 1 + sqrt(2). The engine carries
// fast harmonics as monomials prod_j z_j^n_j with z_j = exp(I*g_j*T0), one z_j per generator g_j,
// the generators independent over the integers; a harmonic is resonant with a mode only when
// its exponents are the mode's, i.e. its frequency equals the mode's identically. With
// rational frequencies alone there is one generator, their gcd (as before).
//
// frequency_basis() finds the generators: each frequency, expanded, is a sum of rational
// multiples of "atoms" (a radical of rationals, such as sqrt(2) or 3^(1/3), times a function of
// the parameters, such as w0 or sqrt(k/m); 1 is the rational atom), and each atom's base
// frequency is the gcd of its coefficients times the atom. The atoms are independent over the
// rationals when the distinct functions of the parameters are linearly independent over the
// reals (checked on random positive values of the parameters: a full-rank matrix of values
// proves it) and, beside each function, the radicals are distinct in canonical form (real
// radicals of rationals are independent over Q when no ratio of two is rational: Besicovitch,
// Mordell). Anything else (sqrt(5 + 2*sqrt(6)) beside sqrt(2) and sqrt(3), two functions with
// a linear relation) is refused with the reason: independence is decided, never guessed.
//
// Normal modes (frequencies sqrt(1 + 2*k)) and every other place that needs the generators of a
// set of frequencies call frequency_basis(); positive_frequency() is the loader's check.
#pragma once


#include <ginac/ginac.h>

#include <map>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace secular {

// gcd of positive rationals: the largest w such that every input is an integer multiple.
GiNaC::numeric rational_gcd(const std::vector<GiNaC::numeric>& values);

// A set of frequencies that frequency_basis() cannot write over independent generators;
// `index` is the frequency (in the order given) the reason concerns, for its place in the spec.
class FrequencyError : public std::runtime_error {
public:
    FrequencyError(std::size_t index, const std::string& message) : std::runtime_error(message), index_(index) {}
    [[nodiscard]] std::size_t index() const { return index_; }

private:
    std::size_t index_;
};

struct FrequencyBasis {
    // The base frequency of each generator, positive, in the callers' (real) parameter symbols:
    // 1/2, sqrt(2), w0/3. Never empty: {1} when every frequency is zero. With rational
    // frequencies alone, exactly {rational_gcd(frequencies)}.
    std::vector<GiNaC::ex> generators;
    // Per input frequency, its integer coefficient on each generator: frequency =
    // sum_j exponents[i][j] * generators[j]. Integers as GiNaC numerics (the caller bounds them).
    std::vector<std::vector<GiNaC::numeric>> exponents;
};

// The generators of `frequencies` (expressions in numbers and `parameters`, any sign, zero
// allowed). Throws FrequencyError when independence cannot be decided or a frequency is not an
// exact real expression of the parameters.
FrequencyBasis frequency_basis(const std::vector<GiNaC::ex>& frequencies, const std::vector<GiNaC::ex>& parameters);

// sum_j n[j] * generators[j].
GiNaC::ex frequency_of(const std::vector<int>& n, const std::vector<GiNaC::ex>& generators);

// Checks an oscillator frequency: nothing when it is positive for every positive value of the
// parameters (proved by GiNaC with the parameters positive, or a positive number); otherwise
// the reason, in words ("is negative for w0 = 1/2"). `frequency` may come back simplified with
// the parameters positive (sqrt(w0^2) -> w0).
std::optional<std::string> positive_frequency(GiNaC::ex& frequency, const std::vector<GiNaC::ex>& parameters);

// The value of a frequency with its parameters given by name (eps, or any other name, may be
// among them); nothing when one has no value or the value is no finite real number.
std::optional<double> frequency_value(const GiNaC::ex& frequency, const std::map<std::string, double>& values);


}  // namespace secular
