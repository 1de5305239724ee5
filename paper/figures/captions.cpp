// The paper's figure captions read from its LaTeX source, and the paper's figure driver.
#include "paper/figures/paper_figures.h"

#include "symbolic/spec/spec.h"

#include <fstream>
#include <sstream>

namespace secular::paper {

namespace {

int line_of(const std::string& text, std::size_t pos) {
    int line = 1;
    for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
    return line;
}

// The argument of the command at `open` (the position of its '{'), braces balanced and
// escaped braces (\{ \}) skipped; npos when unbalanced.
std::size_t matching_brace(const std::string& text, std::size_t open) {
    int depth = 0;
    for (std::size_t i = open; i < text.size(); ++i) {
        if (text[i] == '\\') {
            ++i;  // \{, \}, \\ are not braces
            continue;
        }
        if (text[i] == '%') {  // a comment runs to the end of the line
            const std::size_t eol = text.find('\n', i);
            if (eol == std::string::npos) return std::string::npos;
            i = eol;
            continue;
        }
        if (text[i] == '{') ++depth;
        if (text[i] == '}' && --depth == 0) return i;
    }
    return std::string::npos;
}

}  // namespace

std::map<std::string, std::string> parse_captions(const std::string& tex, const std::string& file) {
    std::map<std::string, std::string> out;
    for (const std::string environment : {"figure*", "figure"}) {
        const std::string begin = "\\begin{" + environment + "}", end = "\\end{" + environment + "}";
        for (std::size_t at = tex.find(begin); at != std::string::npos; at = tex.find(begin, at + 1)) {
            const std::size_t stop = tex.find(end, at);
            if (stop == std::string::npos) throw InputError({file, line_of(tex, at), 0}, begin + " without " + end);
            const std::string body = tex.substr(at, stop - at);
            const std::size_t cap = body.find("\\caption");
            const std::size_t lab = body.find("\\label{");
            if (cap == std::string::npos || lab == std::string::npos) continue;
            std::size_t open = body.find('{', cap);
            if (open != std::string::npos && body.find('[', cap) < open) open = body.find('{', body.find(']', cap));  // \caption[short]{...}
            const std::size_t close = open == std::string::npos ? open : matching_brace(body, open);
            if (close == std::string::npos) throw InputError({file, line_of(tex, at + cap), 0}, "a \\caption whose braces do not balance");
            const std::size_t lab_end = body.find('}', lab);
            const std::string label = body.substr(lab + 7, lab_end - lab - 7);
            out.emplace(label, body.substr(open + 1, close - open - 1));
        }
    }
    return out;
}

std::map<std::string, std::string> read_captions(const std::filesystem::path& tex) {
    std::ifstream in(tex, std::ios::binary);
    if (!in) throw InputError({tex.string(), 0, 0}, "cannot read the LaTeX source");
    std::ostringstream os;
    os << in.rdbuf();
    return parse_captions(os.str(), tex.string());
}

figures::FigureDriver figure_driver() {
    return [](const figures::detail::SystemModel& m, std::vector<figures::detail::Task>& tasks, const figures::FiguresOptions& o) {
        const std::string& name = m.spec.name;
        if (name == "parametric_duffing") {
            figures::detail::duffing_tasks(m, tasks, o.floquet, o.floquet_grid);
        } else if (name == "dimer_well") {
            figures::detail::well_tasks(m, tasks);
        } else if (name == "dimer_sliding") {
            figures::detail::sliding_tasks(m, tasks, o.floquet, o.floquet_grid);
        } else {
            return false;
        }
        return true;
    };
}

}  // namespace secular::paper
