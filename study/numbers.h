// The numbers of a study at one value of its small parameter (Study::at(eps)): the certify
// section's parameter values and initial state evaluated there, the frequencies of the
// amplitudes, the base period and the amplitudes' slots in the slow state of the code.
//
// certify, simulate, response, floquet, basins, compare --handwritten and the slow portrait
// each evaluated these with a helper of their own, with as many rules for a value that is no
// number; here there is one: a value is a finite real number or an InputError at the certify
// section naming it.
#pragma once

#include "numeric/certify.h"
#include "study/study.h"

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace secular {

class StudyNumbers {
public:
    StudyNumbers(Study study, double eps) : study_(std::move(study)), eps_(eps) {}

    [[nodiscard]] double eps() const { return eps_; }

    // An expression of the spec in eps alone (a certify entry) at eps. Throws InputError at
    // the certify section (the spec's file without one), naming `what`, when it is no real
    // number or beyond the range of a double.
    [[nodiscard]] double value(const GiNaC::ex& e, const std::string& what) const;
    // A value given as text (an option's: --set, --initial), a number or an expression in eps
    // (2*eps*sqrt(0.52), Pi/4), at eps. Throws InputError at the spec's file naming `what`.
    [[nodiscard]] double option_value(const std::string& text, const std::string& what) const;

    // eps by its name and every certify parameter that is a real number at eps, with `over` over
    // them: what a frequency or a small divisor is evaluated with (frequency_value), a name
    // without a value left to the caller to report.
    [[nodiscard]] std::map<std::string, double> known_values(const std::map<std::string, double>& over = {}) const;

    // The parameter array of the generated code (codegen::Model::parameters): eps, then the
    // spec's parameters in its order, each from `over` or from the certify section. Throws
    // InputError without a certify section or for a parameter it has no value of.
    [[nodiscard]] std::vector<double> parameters(const std::map<std::string, double>& over = {}) const;

    // The full state at t = 0 (q, diff(q,t) for each physical coordinate, in order): certify.initial,
    // with `initial` (Q=V or diff(Q,t)=V, V a number or an expression in eps; `secular simulate
    // --initial`) over it. A value neither gives is `missing` when that is set; else InputError
    // names it (certify.initial's, or --initial's when `initial` is given).
    [[nodiscard]] std::vector<double> initial_state(const std::vector<std::string>& initial = {},
                                                    std::optional<double> missing = std::nullopt) const;

    // With normal modes, the projection eta = Phi^-1 q onto the modes, row by row, its parameters
    // from the certify section with `over` over them (the amplitudes are measured on the modes);
    // empty without.
    [[nodiscard]] std::vector<double> projection(const std::map<std::string, double>& over = {}) const;

    // Per amplitude of the derivation, in its order: the frequency (a rotor: its initial rate,
    // 0 without one) with known_values(over). Throws InputError at the certify section when
    // one is no number >= 0.
    [[nodiscard]] std::vector<double> frequencies(const std::map<std::string, double>& over = {}) const;
    // The frequency of each hard forcing (Derivation::forced); InputError when one is not positive.
    [[nodiscard]] std::vector<double> forcing_frequencies(const std::map<std::string, double>& over = {}) const;
    // The base period, the averaging window of the certification: 2 pi over the greatest common
    // divisor of the frequencies and the forcing frequencies when all are rational numbers; else
    // (irrational or symbolic ones: no common period) that of the slowest.
    [[nodiscard]] double period(const std::map<std::string, double>& over = {}) const;

    // The oscillator amplitudes of the derivation, each with its coordinate, leading power of
    // eps, frequency (`frequencies`, as computed by the caller) and the slots of its real and
    // imaginary parts in the slow state of `system` (the study's code, or a variant of it).
    [[nodiscard]] std::vector<numeric::CertifiedAmplitude> amplitudes(const generated::GeneratedSystem& system,
                                                                      const std::vector<double>& frequencies) const;

private:
    Study study_;  // shares the study's state
    double eps_;
};

// The frequency of amplitude `info` as the spec gives it (a rotor's: its initial rate, 0 without one).
GiNaC::ex amplitude_frequency(const Spec& spec, const AmplitudeInfo& info);

// NAME=VALUE (an item of `option`, e.g. --initial), both trimmed. Throws InputError at the
// spec's file when it is not of that form.
std::pair<std::string, std::string> split_assignment(const std::string& text, const std::string& option, const Spec& spec);
// --set P=V, an option several commands share (simulate, atlas, `compare --handwritten`): (P, V)
// with P checked against the spec's parameters (V is read by StudyNumbers::option_value). Throws InputError.
std::pair<std::string, std::string> parameter_assignment(const std::string& text, const Spec& spec);

}  // namespace secular
