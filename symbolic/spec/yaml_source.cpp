// Reading YAML with the place of every value in the errors (see yaml_source.h).
#include "symbolic/spec/yaml_source.h"

#include <fstream>
#include <optional>
#include <map>
#include <cstdint>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <sstream>
#include <utility>

namespace secular::yaml {

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates, std::size_t within,
                       const std::string& label) {
    auto nearest = std::min_element(candidates.begin(), candidates.end(), [&](const std::string& a, const std::string& b) {
        return edit_distance(word, a) < edit_distance(word, b);
    });
    if (nearest != candidates.end() && edit_distance(word, *nearest) <= within) return " (did you mean '" + *nearest + "'?)";
    return " (" + label + ": " + join(candidates) + ")";
}

int line_of(const std::string& text, std::size_t offset) {
    return 1 + static_cast<int>(std::count(text.begin(), std::next(text.begin(), static_cast<std::ptrdiff_t>(offset)), '\n'));
}

std::string kind(const YAML::Node& node) {
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a map";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    return "nothing";
}

SourceLocation location(const std::string& file, const YAML::Mark& mark) {
    if (mark.is_null()) return {file, 0, 0};
    return {file, mark.line + 1, mark.column + 1};
}

std::optional<Entry> find(const YAML::Node& map, const std::string& key) {
    for (const auto& entry : map)
        if (entry.first.Scalar() == key) return Entry{entry.first, entry.second};
    return std::nullopt;
}

YAML::Node value_or_key(const Entry& entry) { return entry.second.IsNull() ? entry.first : entry.second; }

void Reader::fail(const YAML::Node& node, const std::string& message) const { throw InputError(at(node), message); }

YAML::Node Reader::load(const std::string& text, const std::string& more) const {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t')) {
            throw InputError({file_, line_of(text, i), 0}, "not a text file (control character)");
        }
    }
    check_single_document(text, file_, more);
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError(at(e.mark), "YAML syntax error: " + e.msg);
    }
}

void Reader::check_duplicates(const YAML::Node& root) const {
    // Each list and map is checked once, however many aliases name it: the walk stays linear
    // in the text, where the aliases expanded may stand for a million nodes (scripts/fuzz
    // found such a file that took seconds). An alias is the very node of its anchor, at the
    // anchor's place; no two lists, nor two maps, start at the same place.
    std::set<std::pair<int, bool>> visited;  // (position, is a map) of the collections seen
    const auto walk = [&](const auto& self, const YAML::Node& node) -> void {
        if (!node.IsSequence() && !node.IsMap()) return;
        if (const YAML::Mark mark = node.Mark(); !mark.is_null() && !visited.emplace(mark.pos, node.IsMap()).second) return;
        if (node.IsSequence()) {
            for (const auto& item : node) self(self, item);
            return;
        }
        std::set<std::string> seen;
        for (const auto& entry : node) {
            if (!entry.first.IsScalar()) fail(entry.first, "a key must be a name" + got(entry.first));
            if (!seen.insert(entry.first.Scalar()).second) fail(entry.first, "duplicate key '" + entry.first.Scalar() + "'");
            self(self, entry.second);
        }
    };
    walk(walk, root);
}

void Reader::check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) const {
    for (const auto& entry : map) {
        const std::string& key = entry.first.Scalar();
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        fail(entry.first, "unknown key '" + key + "' in " + what + suggestion(key, allowed, 2, "allowed"));
    }
}

Entry Reader::require(const YAML::Node& map, const std::string& key, const std::string& what) const {
    auto entry = find(map, key);
    if (!entry) fail(map, "missing key '" + key + "' in " + what);
    return *entry;
}

void Reader::expect_map(const Entry& entry, const std::string& what) const {
    if (!entry.second.IsMap()) fail(value_or_key(entry), what + " must be a map" + got(entry.second));
}

void Reader::expect_list(const Entry& entry, const std::string& what) const {
    if (!entry.second.IsSequence()) fail(value_or_key(entry), what + " must be a list" + got(entry.second));
}

std::string Reader::scalar(const Entry& entry, const std::string& what) const {
    if (!entry.second.IsScalar()) fail(value_or_key(entry), what + " must be a single value" + got(entry.second));
    return entry.second.Scalar();
}

namespace {

// The length of the UTF-8 sequence that starts at text[i], 0 if it is not valid there
// (overlong forms, surrogates and code points beyond U+10FFFF included, as nlohmann::json
// refuses them when it writes a title into JSON).
std::size_t utf8_length(const std::string& text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
    const unsigned lead = byte(i);
    if (lead < 0x80) return 1;
    const auto continuation = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
        return byte(k) >= lo && byte(k) <= hi;
    };
    if (lead >= 0xC2 && lead <= 0xDF) return continuation(i + 1) ? 2 : 0;
    if (lead >= 0xE0 && lead <= 0xEF) {
        const unsigned lo = lead == 0xE0 ? 0xA0 : 0x80, hi = lead == 0xED ? 0x9F : 0xBF;
        return continuation(i + 1, lo, hi) && continuation(i + 2) ? 3 : 0;
    }
    if (lead >= 0xF0 && lead <= 0xF4) {
        const unsigned lo = lead == 0xF0 ? 0x90 : 0x80, hi = lead == 0xF4 ? 0x8F : 0xBF;
        return continuation(i + 1, lo, hi) && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
    }
    return 0;
}

// The offset of the first byte of text that is not UTF-8, npos if none.
std::size_t first_invalid_utf8(const std::string& text) {
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = utf8_length(text, i);
        if (n == 0) return i;
        i += n;
    }
    return std::string::npos;
}

// Records where each document starts, and the size of the document with its aliases
// expanded: a few lines of anchors and aliases can stand for 10^10 nodes (a "billion laughs"),
// which any walk over the tree would visit. The events themselves are linear in the text.
class DocumentStarts final : public YAML::EventHandler {
public:
    static constexpr std::uint64_t limit = 1'000'000;  // nodes, aliases expanded

    void OnDocumentStart(const YAML::Mark& mark) override {
        marks.push_back(mark);
        open_.assign(1, {0, 0});
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        // An alias inside the node its anchor names (`&a [*a]`): yaml-cpp builds a node that
        // contains itself, and every walk over it recurses until the stack overflows.
        if (!cycle && std::any_of(open_.begin(), open_.end(), [&](const Open& o) { return o.anchor == anchor && anchor != YAML::NullAnchor; }))
            cycle = mark;
        const auto it = sizes_.find(anchor);
        add(mark, it == sizes_.end() ? 1 : it->second);
    }
    void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor, const std::string& value) override {
        // Checked on the value, escapes decoded ("\xED" too): every string may reach a JSON
        // report, and nlohmann::json throws on invalid UTF-8 when it writes one.
        if (!invalid_utf8 && first_invalid_utf8(value) != std::string::npos)
            invalid_utf8 = std::make_pair(mark, static_cast<unsigned char>(value[first_invalid_utf8(value)]));
        leaf(mark, anchor);
    }
    void OnSequenceStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value /*style*/) override {
        open_.push_back({anchor, 1});
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value /*style*/) override {
        open_.push_back({anchor, 1});
    }
    void OnMapEnd() override { close(); }

    std::vector<YAML::Mark> marks;
    std::optional<YAML::Mark> too_large;  // where the expanded size passed the limit
    std::optional<YAML::Mark> cycle;      // the first alias inside its own anchor's node
    std::optional<std::pair<YAML::Mark, unsigned char>> invalid_utf8;  // the first such scalar, its bad byte

private:
    struct Open {
        YAML::anchor_t anchor;
        std::uint64_t size;
    };
    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
        if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
        add(mark, 1);
    }
    void add(const YAML::Mark& mark, std::uint64_t n) {
        if (open_.empty()) open_.push_back({0, 0});
        auto& top = open_.back().size;
        top = std::min<std::uint64_t>(top + n, limit + 1);
        if (top > limit && !too_large) too_large = mark;
    }
    void close() {
        if (open_.size() < 2) return;
        const Open done = open_.back();
        open_.pop_back();
        if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.size;
        open_.back().size = std::min<std::uint64_t>(open_.back().size + done.size, limit + 1);
    }
    std::vector<Open> open_{{0, 0}};
    std::map<YAML::anchor_t, std::uint64_t> sizes_;
};

}  // namespace

void check_single_document(const std::string& text, const std::string& file, const std::string& more) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    try {
        if (parser.HandleNextDocument(starts)) parser.HandleNextDocument(starts);
    } catch (const YAML::Exception& e) {
        throw InputError(location(file, e.mark), "YAML syntax error: " + e.msg);
    }
    if (starts.cycle) {
        throw InputError(location(file, *starts.cycle),
                         "a YAML alias inside the node its anchor names (a node that contains itself): not read");
    }
    if (starts.too_large) {
        throw InputError(location(file, *starts.too_large),
                         "the YAML, its aliases expanded, has more than a million nodes (an alias bomb?): not read");
    }
    if (starts.invalid_utf8) {
        std::ostringstream byte;
        byte << std::hex << std::uppercase << static_cast<unsigned>(starts.invalid_utf8->second);
        throw InputError(location(file, starts.invalid_utf8->first), "not valid UTF-8 (byte 0x" + byte.str() + ")");
    }
    if (starts.marks.size() < 2) return;
    const YAML::Mark second = starts.marks[1];
    if (second.pos == starts.marks[0].pos) {
        const auto pos = static_cast<std::size_t>(std::max(second.pos, 0));
        throw InputError(location(file, second), "YAML syntax error: unexpected '" + text.substr(pos, 1) + "'");
    }
    throw InputError(location(file, second), more);
}

namespace {

// The kind of a file that is not a regular one, for the message.
std::string not_regular(std::filesystem::file_type type) {
    switch (type) {
        case std::filesystem::file_type::directory: return "a directory";
        case std::filesystem::file_type::character: return "a character device";
        case std::filesystem::file_type::block: return "a block device";
        case std::filesystem::file_type::fifo: return "a named pipe";
        case std::filesystem::file_type::socket: return "a socket";
        default: return "not a regular file";
    }
}

}  // namespace

std::string read_input(const std::filesystem::path& path, const std::string& what) {
    const std::string file = path.string();
    // Checked before opening: a named pipe would block in open(), a device never ends.
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found) throw InputError({file, 0, 0}, "no such file (" + what + ")");
    if (error) throw InputError({file, 0, 0}, "cannot open " + what + ": " + error.message());
    if (status.type() != std::filesystem::file_type::regular)
        throw InputError({file, 0, 0}, "is " + not_regular(status.type()) + ", not " + what + ": not read");
    const auto size = std::filesystem::file_size(path, error);
    if (!error && size > input_limit) throw InputError({file, 0, 0}, too_large(what));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({file, 0, 0}, "cannot open " + what);
    std::string text;
    std::vector<char> buffer(1 << 16);
    while (in) {  // the size may change while it is read: the limit holds on what is read too
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > input_limit) throw InputError({file, 0, 0}, too_large(what));
    }
    if (in.bad()) throw InputError({file, 0, 0}, "cannot read " + what);
    return text;
}

}  // namespace secular::yaml
