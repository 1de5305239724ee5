// Amplitude equations stated by a user (`secular certify SPEC --amplitude-equations FILE`),
// read against a spec and its derivation so that they stand in for the derived ones: the
// result is the derivation with its equations replaced, which the code generator
// (codegen::build_model) turns into the slow flow and the reconstruction as it does the
// derived equations, so that certify judges the stated slow flow against the full equations.
//
// The file (docs/numerics.md, Stated amplitude equations):
//
//     amplitude_equations:
//       - "diff(A,T1) = 3/2*I*A^2*conjugate(A)"
//       - "2*I*diff(A,T2) = -15/8*A^3*conjugate(A)^2"
//     note: "free text"              # optional
//
// Each statement is written as an amplitude_equation claim is (docs/claims.md): one first
// derivative diff(X,Tk) of an amplitude X of the spec's leading order on one of its slow time
// scales, linear in it with a factor free of the amplitudes (2*I*w in the natural form), the
// rest in the amplitudes, conjugate(X), the parameters, eps and the slow times. Every
// oscillator amplitude must be given; an equation not stated for a slow time scale is
// dX/dTk = 0. Rotor rates not named keep their derived equations.
#pragma once

#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"

#include <filesystem>
#include <string>
#include <vector>

namespace secular {

struct StatedEquations {
    std::string file;        // as given, for messages
    Derivation derivation;   // the derived one with the stated equations in place of its own
    std::vector<AmplitudeEquation> stated;  // as stated, dX/dTk = rhs, in the file's order
    SourceLocation where;    // of the amplitude_equations key
    // A canonical text of the stated equations (amplitude, time scale, rhs printed): what the
    // cache key of their compiled code adds to the spec's text.
    [[nodiscard]] std::string key_text() const;
};

// Throws InputError naming the file, the line and what is wrong.
StatedEquations load_stated_equations(const std::filesystem::path& path, const Spec& spec, const Derivation& derived);
StatedEquations parse_stated_equations(const std::string& text, const std::string& file, const Spec& spec, const Derivation& derived);

}  // namespace secular
