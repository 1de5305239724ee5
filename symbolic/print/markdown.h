// Markdown table cells and numbers, for the reports of `secular verify` and `secular paper`.
#pragma once

#include <string>

namespace secular::markdown {

// Text for one cell: '|' escaped, line breaks as spaces.
std::string text_cell(const std::string& text);
// value with `digits` decimals (times, orders in the reports' tables).
std::string fixed(double value, int digits);
// Inline LaTeX for one cell ($...$; '|' as \vert, several lines gathered); "" for "".
std::string math_cell(const std::string& latex);

}  // namespace secular::markdown
