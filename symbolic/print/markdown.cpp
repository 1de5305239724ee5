#include "symbolic/print/markdown.h"

#include <iomanip>
#include <sstream>

namespace secular::markdown {

namespace {

// Each character of text, '|' and '\n' replaced.
std::string replaced(const std::string& text, const char* bar) {
    std::string s;
    for (char c : text) {
        if (c == '|') {
            s += bar;
        } else if (c == '\n') {
            s += ' ';
        } else {
            s += c;
        }
    }
    return s;
}

}  // namespace

std::string fixed(double value, int digits) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits) << value;
    return os.str();
}

std::string text_cell(const std::string& text) { return replaced(text, "\\|"); }

std::string math_cell(const std::string& latex) {
    if (latex.empty()) return "";
    std::string s = replaced(latex, "\\vert ");
    // Rows of a display; aligned where the source aligns them (eqnarray's &=&), else gathered.
    if (s.find("\\\\") != std::string::npos) {
        const bool columns = s.find('&') != std::string::npos && s.find("\\begin{cases}") == std::string::npos;
        s = columns ? "\\begin{aligned}" + s + "\\end{aligned}" : "\\begin{gathered}" + s + "\\end{gathered}";
    }
    return "$" + s + "$";
}

}  // namespace secular::markdown
