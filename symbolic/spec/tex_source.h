// The cross-reference structure of a paper's LaTeX source, for refereeing it: every \label
// with its line and what it labels (an equation, a figure, a section...), every \ref and
// \eqref, and what the source gets wrong as a document (a label defined twice, a reference to
// no label). It reads the source as text; nothing of it is compiled or kept beyond the run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace secular {

enum class TexTarget { equation, figure, table, section, other };
std::string to_string(TexTarget target);

struct TexLabel {
    std::string label;
    int line = 0;
    TexTarget target = TexTarget::other;
    // What it labels, as printed: an equation's display (its \label removed), a figure's or
    // table's caption, a section's title; empty where not found.
    std::string body;
};

struct TexReference {
    std::string label;
    int line = 0;
};

struct TexSource {
    std::string file;
    std::vector<TexLabel> labels;        // in the order of the source; a label defined twice appears twice
    std::vector<TexReference> references;
    std::vector<std::string> problems;   // "file:line: ..." for duplicates and dangling references

    // The first definition of each label, in order.
    [[nodiscard]] std::vector<TexLabel> distinct_labels() const;
};

// Throws InputError (symbolic/spec/spec.h) when the file cannot be read.
TexSource read_tex(const std::filesystem::path& path);
// The same from text in memory; `file` names it in messages.
TexSource parse_tex(const std::string& text, const std::string& file);

}  // namespace secular
