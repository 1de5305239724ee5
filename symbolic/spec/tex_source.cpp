#include "symbolic/spec/tex_source.h"

#include "symbolic/spec/spec.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace secular {

std::string to_string(TexTarget target) {
    switch (target) {
        case TexTarget::equation: return "equation";
        case TexTarget::figure: return "figure";
        case TexTarget::table: return "table";
        case TexTarget::section: return "section";
        case TexTarget::other: return "other";
    }
    return "other";
}

std::vector<TexLabel> TexSource::distinct_labels() const {
    std::vector<TexLabel> out;
    std::set<std::string> seen;
    for (const auto& l : labels) {
        if (seen.insert(l.label).second) out.push_back(l);
    }
    return out;
}

namespace {

// The text with comments blanked (kept the same length, so that offsets and lines hold).
std::string without_comments(const std::string& text) {
    std::string out = text;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] == '\\' && i + 1 < out.size()) {
            ++i;  // \% is a percent sign
            continue;
        }
        if (out[i] == '%') {
            while (i < out.size() && out[i] != '\n') out[i++] = ' ';
        }
    }
    return out;
}

int line_at(const std::vector<std::size_t>& line_starts, std::size_t pos) {
    return static_cast<int>(std::upper_bound(line_starts.begin(), line_starts.end(), pos) - line_starts.begin());
}

enum class Mark { equation_open, equation_close, section, caption, figure_open, table_open };

const std::string display_math = "equation|align|eqnarray|gather|multline|displaymath|flalign";

}  // namespace

TexSource parse_tex(const std::string& raw, const std::string& file) {
    TexSource out;
    out.file = file;
    const std::string text = without_comments(raw);
    std::vector<std::size_t> line_starts{0};
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') line_starts.push_back(i + 1);
    }

    // Macros that open or close display math (\newcommand{\beq}{\begin{equation}}), and the
    // extent of every definition (a \ref{#1} inside one is no reference).
    std::vector<std::string> openers{R"(\\begin\{(?:)" + display_math + R"()\*?\})", R"(\\\[)"};
    std::vector<std::string> closers{R"(\\end\{(?:)" + display_math + R"()\*?\})", R"(\\\])"};
    std::vector<std::pair<std::size_t, std::size_t>> definitions;
    const std::regex macro(R"(\\(?:re)?newcommand\*?\{?\\([A-Za-z]+)\}?(?:\[\d\])?\{\\(begin|end)\{(?:)" + display_math + R"()\*?\}\})");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), macro); it != std::sregex_iterator(); ++it) {
        ((*it)[2] == "begin" ? openers : closers).push_back(R"(\\)" + (*it)[1].str() + R"((?![A-Za-z]))");
    }
    const std::regex definition(R"(\\(?:re)?newcommand|\\def)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), definition); it != std::sregex_iterator(); ++it) {
        const std::size_t from = static_cast<std::size_t>(it->position());
        const std::size_t eol = text.find('\n', from);
        definitions.push_back({from, eol == std::string::npos ? text.size() : eol});
    }
    auto in_definition = [&](std::size_t pos) {
        return std::any_of(definitions.begin(), definitions.end(), [pos](const auto& d) { return pos >= d.first && pos < d.second; });
    };

    std::vector<std::pair<std::size_t, Mark>> marks;
    std::map<std::size_t, std::size_t> mark_end;  // position -> end of the matched command
    auto collect = [&](const std::string& pattern, Mark m) {
        const std::regex re(pattern);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
            const auto pos = static_cast<std::size_t>(it->position());
            if (in_definition(pos)) continue;
            marks.push_back({pos, m});
            mark_end[pos] = pos + static_cast<std::size_t>(it->length());
        }
    };
    for (const auto& o : openers) collect(o, Mark::equation_open);
    for (const auto& c : closers) collect(c, Mark::equation_close);
    collect(R"(\$\$)", Mark::equation_open);  // $$ opens and closes: told apart by parity below
    collect(R"(\\(?:part|chapter|section|subsection|subsubsection|paragraph|appendix)\*?(?![A-Za-z]))", Mark::section);
    collect(R"(\\caption(?![A-Za-z]))", Mark::caption);
    collect(R"(\\begin\{figure\*?\})", Mark::figure_open);
    collect(R"(\\begin\{table\*?\})", Mark::table_open);
    std::sort(marks.begin(), marks.end());
    // $$ ... $$: every second one closes.
    {
        bool open = false;
        for (auto& [pos, m] : marks) {
            if (m == Mark::equation_open && text.compare(pos, 2, "$$") == 0) {
                if (open) m = Mark::equation_close;
                open = !open;
            }
        }
    }

    // What a label at `pos` labels: the nearest structural mark before it (and where it is).
    auto target_of = [&](std::size_t pos, std::size_t& at) {
        TexTarget t = TexTarget::other;
        Mark last_float = Mark::figure_open;
        for (const auto& [p, m] : marks) {
            if (p > pos) break;
            if (m == Mark::figure_open || m == Mark::table_open) last_float = m;
            switch (m) {
                case Mark::equation_open: t = TexTarget::equation; at = p; break;
                case Mark::equation_close: t = TexTarget::other; break;
                case Mark::section: t = TexTarget::section; at = p; break;
                case Mark::caption: t = last_float == Mark::table_open ? TexTarget::table : TexTarget::figure; at = p; break;
                default: break;
            }
        }
        return t;
    };
    // The printed text of what a label labels, whitespace folded, its \label removed.
    const std::regex any_label(R"(\\label\{[^}]*\})");
    auto tidy = [&](std::string b) {
        b = std::regex_replace(b, any_label, "");
        b = std::regex_replace(b, std::regex(R"(\\(nonumber|notag)\b)"), "");  // numbering, not mathematics
        b = std::regex_replace(b, std::regex(R"(\s+)"), " ");
        const auto first = b.find_first_not_of(' ');
        return first == std::string::npos ? std::string() : b.substr(first, b.find_last_not_of(' ') - first + 1);
    };
    auto argument = [&](std::size_t from) {  // the {...} argument starting at or after `from`
        const std::size_t open = text.find('{', from);
        if (open == std::string::npos) return std::string();
        int depth = 0;
        for (std::size_t i = open; i < text.size(); ++i) {
            if (text[i] == '\\') {
                ++i;
                continue;
            }
            if (text[i] == '{') ++depth;
            if (text[i] == '}' && --depth == 0) return text.substr(open + 1, i - open - 1);
        }
        return std::string();
    };
    auto body_of = [&](TexTarget t, std::size_t at, std::size_t pos) {
        if (t == TexTarget::equation) {
            const std::size_t from = mark_end.at(at);
            for (const auto& [p, m] : marks) {
                if (p > pos && m == Mark::equation_close) return tidy(text.substr(from, p - from));
            }
            return std::string();
        }
        if (t == TexTarget::section || t == TexTarget::figure || t == TexTarget::table) return tidy(argument(mark_end.at(at)));
        return std::string();
    };

    const std::regex label(R"(\\label\{([^}]*)\})");
    std::map<std::string, int> first_line;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), label); it != std::sregex_iterator(); ++it) {
        const auto pos = static_cast<std::size_t>(it->position());
        if (in_definition(pos)) continue;
        std::size_t opened = 0;
        const TexTarget target = target_of(pos, opened);
        TexLabel l{(*it)[1].str(), line_at(line_starts, pos), target, body_of(target, opened, pos)};
        const auto [at, fresh] = first_line.emplace(l.label, l.line);
        if (!fresh) {
            out.problems.push_back(file + ":" + std::to_string(l.line) + ": \\label{" + l.label + "} defined again (first at line " +
                                   std::to_string(at->second) + "); a \\ref to it is ambiguous");
        }
        out.labels.push_back(std::move(l));
    }
    const std::regex reference(R"(\\(?:eq|auto|c|page)?ref\*?\{([^}]*)\})");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), reference); it != std::sregex_iterator(); ++it) {
        const auto pos = static_cast<std::size_t>(it->position());
        if (in_definition(pos)) continue;
        std::stringstream names((*it)[1].str());
        std::string name;
        while (std::getline(names, name, ',')) {  // \cref{a,b}
            name.erase(0, name.find_first_not_of(' '));
            name.erase(name.find_last_not_of(' ') + 1);
            const int line = line_at(line_starts, pos);
            out.references.push_back({name, line});
            if (first_line.count(name) == 0) out.problems.push_back(file + ":" + std::to_string(line) + ": \\ref{" + name + "} to no label");
        }
    }
    return out;
}

TexSource read_tex(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError({path.string(), 0, 0}, "not a readable LaTeX file");
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) throw InputError({path.string(), 0, 0}, "cannot read the LaTeX source");
    return parse_tex(text.str(), path.string());
}

}  // namespace secular
