// Printers of a Derivation: plain text (reads like the paper), LaTeX (to paste into a
// paper) and JSON (the keys of design.md that scripts rely on).
//
// They depend on symbolic/engine/derivation.h only, so that they can be tested on a
// Derivation built by hand.
#pragma once

#include "symbolic/engine/derivation.h"
#include "symbolic/algebra/ginac_util.h"  // to_string

#include <nlohmann/json.hpp>

#include <string>

namespace secular {

// The whole derivation: a header line with name and title, the amplitude equations in
// the paper's form `2*I*dA/dT1 = ...`, the rotor rates, the corrections, the leading
// solutions. Top-level terms are separated by spaces and sorted by degree in the
// amplitudes; corrections are grouped by fast harmonic.
std::string format_text(const Derivation& derivation);

// The same as LaTeX: one `equation*`/`aligned` block per section, with GiNaC's LaTeX
// printing of the expressions and `\frac{\partial A}{\partial T_1}` on the left.
std::string format_latex(const Derivation& derivation);

// Only the amplitude equations and rotor rates (for reports quoting the main result).
std::string format_text_amplitude_equations(const Derivation& derivation);
std::string format_latex_amplitude_equations(const Derivation& derivation);

// Keys: name, title, amplitude_equations [{amplitude, timescale, rhs}], corrections,
// rotor_rates, leading, orders [{eps_power, solved, checks, seconds}]. Expressions are
// strings in GiNaC's default print syntax.
nlohmann::json to_json(const Derivation& derivation);

// A complete document around LaTeX output (format_latex of a derivation or an analysis) that
// pdflatex compiles on its own: article, amsmath (equation*, aligned, align*), the title
// with TeX's special characters escaped.
std::string latex_standalone(const std::string& title, const std::string& body);

// An expression in GiNaC's LaTeX syntax, with runs of blanks collapsed.
std::string to_latex(const GiNaC::ex& e);

}  // namespace secular
