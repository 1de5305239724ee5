// Markdown table cells, for the reports of `secular verify` and `secular paper`.
#pragma once

#include <string>

namespace secular::markdown {

// Text for one cell: '|' escaped, line breaks as spaces.
std::string text_cell(const std::string& text);
// Inline LaTeX for one cell ($...$; '|' as \vert, several lines gathered); "" for "".
std::string math_cell(const std::string& latex);

}  // namespace secular::markdown
