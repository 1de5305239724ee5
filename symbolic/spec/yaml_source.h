// Reading YAML with the place of every value in the errors: the helpers the spec loader
// (spec_loader.cpp) and the claims loader (claims.cpp) share. Every failure is an
// InputError at the file, line and column of the offending node.
#pragma once

#include "io/text.h"
#include "symbolic/spec/spec.h"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace secular::yaml {

using Entry = std::pair<YAML::Node, YAML::Node>;  // key, value

// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b);

using text::join;  // io/text.h

// " (did you mean 'x'?)" when a candidate is within `within` edits of word (the first
// nearest), " (<label>: a, b, c)" otherwise.
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates, std::size_t within,
                       const std::string& label);

// The 1-based line of a byte offset of text.
int line_of(const std::string& text, std::size_t offset);

// What a node is, for messages: "a list", "a map", "'value'" or "nothing".
std::string kind(const YAML::Node& node);

// The place of a mark ({file, 0, 0} for a null mark), 1-based.
SourceLocation location(const std::string& file, const YAML::Mark& mark);

// The entry of a map with that key, if any.
std::optional<Entry> find(const YAML::Node& map, const std::string& key);

// The node an error about an entry's value points at: the key when the value is empty.
YAML::Node value_or_key(const Entry& entry);

// Throws unless text holds at most one YAML document of valid UTF-8 strings with at most a
// million nodes once its aliases are expanded, and no alias inside the node its own anchor
// names (a node that would contain itself): InputError at the second document
// with "<more>" as the message, or "YAML syntax error: ..." where the parser stops. Use this
// and YAML::Load, never YAML::LoadAll: in yaml-cpp 0.7 LoadAll loops forever, allocating, on
// input such as "," (jbeder/yaml-cpp#1040), where the parser keeps returning empty
// documents at the same place.
void check_single_document(const std::string& text, const std::string& file, const std::string& more);

// The text of an input file (a spec, a claims file), refused before it is read when it is not
// a regular file (a directory, /dev/zero, a named pipe that would block) or larger than the
// limit: an InputError, never an exhausted memory or a hang. `what` names it in messages
// ("a spec file"). Specs and claims files are a few kB; 4 MiB leaves a thousandfold margin.
inline constexpr std::size_t input_limit = 4u << 20;
std::string read_input(const std::filesystem::path& path, const std::string& what);
// The message for an input over the limit.
inline std::string too_large(const std::string& what) { return what + " is larger than 4 MiB: not read"; }

// The reading of one file: places and the structural checks, with the messages of both
// loaders. `Found::named` appends ", got <kind>" to the structural messages (the spec
// loader), `Found::unnamed` does not (the claims loader).
class Reader {
public:
    enum class Found { named, unnamed };

    Reader(std::string file, Found found) : file_(std::move(file)), found_(found) {}

    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] SourceLocation at(const YAML::Mark& mark) const { return location(file_, mark); }
    [[nodiscard]] SourceLocation at(const YAML::Node& node) const { return at(node.Mark()); }
    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

    // text as one YAML document: refused when it holds a control character other than a line
    // end or a tab ("not a text file"), a second document (check_single_document, with `more`)
    // or a syntax error, each at its place. The caller checks what the root must be.
    [[nodiscard]] YAML::Node load(const std::string& text, const std::string& more) const;

    // yaml-cpp keeps both entries of a duplicated key; neither file may have one.
    void check_duplicates(const YAML::Node& node) const;
    // Every key of map is one of allowed; what names the map in the message.
    void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) const;

    static std::optional<Entry> find(const YAML::Node& map, const std::string& key) { return yaml::find(map, key); }
    [[nodiscard]] Entry require(const YAML::Node& map, const std::string& key, const std::string& what) const;
    void expect_map(const Entry& entry, const std::string& what) const;
    void expect_list(const Entry& entry, const std::string& what) const;
    [[nodiscard]] std::string scalar(const Entry& entry, const std::string& what) const;

private:
    [[nodiscard]] std::string got(const YAML::Node& node) const { return found_ == Found::named ? ", got " + kind(node) : ""; }

    std::string file_;
    Found found_;
};

}  // namespace secular::yaml
