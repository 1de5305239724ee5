#include "symbolic/algebra/expression_reader.h"

#include "symbolic/algebra/ginac_util.h"

#include <cctype>
#include <map>
#include <vector>

namespace secular {
namespace {

enum class Kind { number, name, open, close, sign, op, other };  // op: * / ^

struct Token {
    Kind kind;
    char c;
    std::size_t begin, end;  // [begin, end) in the text
};

bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool word(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

std::vector<Token> tokenize(const std::string& s) {
    std::vector<Token> out;
    for (std::size_t i = 0; i < s.size();) {
        const char c = s[i];
        if (std::isspace(static_cast<unsigned char>(c)) != 0) {
            ++i;
            continue;
        }
        const std::size_t begin = i;
        if (digit(c) || (c == '.' && i + 1 < s.size() && digit(s[i + 1]))) {
            while (i < s.size() && digit(s[i])) ++i;
            if (i < s.size() && s[i] == '.')
                for (++i; i < s.size() && digit(s[i]);) ++i;
            // 1e-3: the sign belongs to the number, as GiNaC's lexer reads it.
            if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
                std::size_t k = i + 1;
                if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
                if (k < s.size() && digit(s[k])) {
                    while (k < s.size() && digit(s[k])) ++k;
                    i = k;
                }
            }
            out.push_back({Kind::number, c, begin, i});
            continue;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_') {
            while (i < s.size() && word(s[i])) ++i;
            out.push_back({Kind::name, c, begin, i});
            continue;
        }
        const Kind kind = c == '(' ? Kind::open : c == ')' ? Kind::close : (c == '+' || c == '-') ? Kind::sign
                        : (c == '*' || c == '/' || c == '^') ? Kind::op : Kind::other;
        out.push_back({kind, c, begin, ++i});
    }
    return out;
}

constexpr std::size_t none = static_cast<std::size_t>(-1);

// The token after the ')' matching the '(' at k, or none.
std::size_t after_group(const std::vector<Token>& t, std::size_t k) {
    int depth = 0;
    for (std::size_t i = k; i < t.size(); ++i) {
        if (t[i].kind == Kind::open) ++depth;
        if (t[i].kind == Kind::close && --depth == 0) return i + 1;
    }
    return none;
}

// The token after the primary starting at k (a number, a name, a call, a parenthesis), or none.
std::size_t after_primary(const std::vector<Token>& t, std::size_t k) {
    if (k >= t.size()) return none;
    if (t[k].kind == Kind::number) return k + 1;
    if (t[k].kind == Kind::name) return k + 1 < t.size() && t[k + 1].kind == Kind::open ? after_group(t, k + 1) : k + 1;
    if (t[k].kind == Kind::open) return after_group(t, k);
    return none;
}

std::size_t after_signs(const std::vector<Token>& t, std::size_t k) {
    while (k < t.size() && t[k].kind == Kind::sign) ++k;
    return k;
}

bool is_caret(const std::vector<Token>& t, std::size_t k) { return k < t.size() && t[k].kind == Kind::op && t[k].c == '^'; }

}  // namespace

std::string group_unary_signs(const std::string& text) {
    const std::vector<Token> t = tokenize(text);
    // GiNaC refuses a^b^c with an obscure message, and reads a^-b^c as a^(-b^c): both are refused.
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!is_caret(t, i)) continue;
        const std::size_t end = after_primary(t, after_signs(t, i + 1));
        if (end != none && is_caret(t, end)) {
            const bool signed_exponent = t[i + 1].kind == Kind::sign;
            throw GiNaC::parse_error(std::string(signed_exponent ? "a^-b^c" : "a^b^c") + " is ambiguous: add parentheses (at '" +
                                         text.substr(t[i].begin, t[end].end - t[i].begin) + "')",
                                     0, t[end].begin + 1);
        }
    }
    std::map<std::size_t, int> opens, closes;  // text offset -> parentheses to insert there
    bool previous_unary = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const bool unary = t[i].kind == Kind::sign &&
                           (i == 0 || (t[i - 1].kind != Kind::number && t[i - 1].kind != Kind::name && t[i - 1].kind != Kind::close));
        const bool run_starts = unary && !previous_unary;  // a--b: the second sign starts a run
        previous_unary = unary;
        if (!run_starts) continue;
        // The operand of the run: a primary and at most one power of it (-a^2 is -(a^2)).
        std::size_t end = after_primary(t, after_signs(t, i));
        if (end != none && is_caret(t, end)) end = after_primary(t, after_signs(t, end + 1));
        if (end == none) continue;  // malformed: GiNaC's parser says so
        ++opens[t[i].begin];
        ++closes[t[end - 1].end];
    }
    if (opens.empty()) return text;
    std::string out;
    out.reserve(text.size() + 2 * opens.size());
    for (std::size_t p = 0; p <= text.size(); ++p) {
        if (auto c = closes.find(p); c != closes.end()) out.append(static_cast<std::size_t>(c->second), ')');
        if (auto o = opens.find(p); o != opens.end()) out.append(static_cast<std::size_t>(o->second), '(');
        if (p < text.size()) out += text[p];
    }
    return out;
}

namespace {
void check_nesting(const std::string& text) {
    if (const int depth = expression_nesting(text); depth > max_expression_nesting)
        throw GiNaC::parse_error("nested " + std::to_string(depth) + " deep (parentheses and signs); at most " +
                                 std::to_string(max_expression_nesting) + " are read");
}

// Checked before grouping too: finding the operands of signs is quadratic in the nesting.
std::string grouped_text(const std::string& text) {
    check_nesting(text);
    std::string grouped = group_unary_signs(text);
    check_nesting(grouped);
    return grouped;
}
}  // namespace

GiNaC::ex read_expression(const std::string& text, const GiNaC::symtab& symbols, const GiNaC::prototype_table& functions) {
    const std::string grouped = grouped_text(text);
    GiNaC::parser reader(symbols, true, functions);
    return reader(grouped);
}

GiNaC::ex read_expression_adding(const std::string& text, GiNaC::symtab& symbols) {
    const std::string grouped = grouped_text(text);
    GiNaC::parser reader(symbols, false);
    const GiNaC::ex e = reader(grouped);
    symbols = reader.get_syms();
    return e;
}

}  // namespace secular
