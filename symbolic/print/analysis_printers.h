// Printers of an Analysis: text, LaTeX and the JSON of design.md (`tongues`,
// `invariants`, `fixed_points`, plus the forms the analysis went through).
#pragma once

#include "symbolic/analysis/analysis.h"
#include "symbolic/print/export_printers.h"

#include <nlohmann/json.hpp>

#include <string>

namespace secular {

std::string format_text(const Analysis& analysis, const std::string& title);
std::string format_latex(const Analysis& analysis, const std::string& title);
nlohmann::json to_json(const Analysis& analysis);

// For SymPy, Mathematica and Maple (symbolic/print/export_printers.h), sections named as the JSON's
// keys: flow, real_states, autonomous, polar, reduced, invariants, fixed_points,
// frequency_response, limit_cycles, tongues.
ExportDocument export_document(const Analysis& analysis, const std::string& title);

}  // namespace secular
