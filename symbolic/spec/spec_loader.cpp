// Loading and validating a spec (the format is fixed in design.md, "The spec format").
//
// Every problem in the input becomes an InputError naming the file, the line and column
// of the offending YAML value and what is wrong; nothing else escapes parse_spec.
// Expressions are scanned here before GiNaC's parser sees them: that gives exact
// columns and messages for unknown names, turns diff(q,t) into a symbol and decimals
// into exact rationals, and keeps GiNaC from crashing on calls like sin().
#include "symbolic/spec/spec.h"
#include "symbolic/spec/accelerations.h"
#include "symbolic/algebra/frequencies.h"
#include "symbolic/engine/derivation.h"  // EngineError, which the modal rewrite throws
#include "symbolic/algebra/expression_reader.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/spec/normal_modes.h"
#include "symbolic/spec/yaml_source.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace secular {
namespace {

using GiNaC::ex;
using GiNaC::numeric;
using yaml::Entry;
using yaml::join;
using yaml::kind;
using yaml::line_of;
using yaml::value_or_key;

constexpr std::size_t whole_value = std::string::npos;  // error offset: the value as a whole

// An error inside one expression string, at a byte offset of that string.
struct PieceError {
    PieceError(std::size_t at, std::string what, std::string more = "")
        : offset(at), message(std::move(what)), detail(std::move(more)) {}
    std::size_t offset;
    std::string message;
    std::string detail;  // appended after the context, e.g. GiNaC's own words
};

// ---------------------------------------------------------------------------------------
// Names

const std::set<std::string>& reserved_names() {
    // GiNaC constants, the allowed functions, and what the engine prints around amplitudes.
    static const std::set<std::string> names{"I",    "Pi",   "Euler", "Catalan",   "sin",  "cos",  "exp", "sqrt",
                                             "diff", "sinh", "cosh",  "tanh",      "log",  "conjugate", "abs"};
    return names;
}

bool is_identifier(const std::string& name) {
    if (name.empty() || std::isalpha(static_cast<unsigned char>(name[0])) == 0) return false;
    const bool word = std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
    });
    // "__" is kept for internal aliases such as u__dot.
    return word && name.find("__") == std::string::npos;
}

// Names become C++ identifiers, file names (lib<name>.so in the code cache, figure files) and
// symbols of the exports: 64 characters are plenty and keep every path well inside NAME_MAX.
constexpr std::size_t max_name_length = 64;

bool is_timescale_name(const std::string& name) {
    return name.size() >= 2 && name[0] == 'T' &&
           std::all_of(name.begin() + 1, name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

std::string derivative_symbol_name(const std::string& coordinate, const std::string& time) {
    return "diff(" + coordinate + "," + time + ")";
}

std::string derivative_alias(const std::string& coordinate) { return coordinate + "__dot"; }
std::string acceleration_alias(const std::string& coordinate) { return coordinate + "__ddot"; }

std::string to_text(const ex& e) {
    std::ostringstream out;
    out << e;
    return out.str();
}

// ---------------------------------------------------------------------------------------
// Numbers

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The exact value of a decimal literal: GiNaC would read 0.158 as a float, the spec means 79/500.
numeric exact_decimal(std::string_view literal, std::size_t offset) {
    std::string digits;
    long scale = 0;
    std::size_t i = 0;
    for (; i < literal.size() && is_digit(literal[i]); ++i) digits += literal[i];
    if (i < literal.size() && literal[i] == '.') {
        for (++i; i < literal.size() && is_digit(literal[i]); ++i, --scale) digits += literal[i];
    }
    if (i < literal.size()) {  // exponent, already checked to be [eE][+-]?digits
        ++i;
        const bool negative = literal[i] == '-';
        if (literal[i] == '+' || literal[i] == '-') ++i;
        const std::string_view exponent = literal.substr(i);
        if (exponent.size() > 4) throw PieceError(offset, "number '" + std::string(literal) + "' out of range");
        const long value = std::stol(std::string(exponent));
        scale += negative ? -value : value;
    }
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
    return numeric(digits.c_str()) * numeric(10).power(numeric(scale));
}

// A number the generated code (doubles) can hold: 0 or a normal double in size. Subnormals
// (1e-320) are refused with the rest: they keep a few bits only, and 1e-320 printed as 1/10^320
// reads 1.0/inf in C.
void check_double_range(const numeric& value, std::string_view literal, std::size_t offset) {
    static const numeric largest = numeric(2).power(1024) - numeric(2).power(971);  // DBL_MAX, exactly
    static const numeric smallest = numeric(2).power(-1022);                         // DBL_MIN, exactly
    if (value.is_zero()) return;
    const numeric size = abs(value);
    if (size > largest)
        throw PieceError(offset, "number '" + std::string(literal) + "' is beyond the range of a double (at most 1.8e308 in size)");
    if (size < smallest)
        throw PieceError(offset, "number '" + std::string(literal) +
                                     "' is below the smallest normal double (2.2e-308 in size): the numerics compute in doubles");
}

// ---------------------------------------------------------------------------------------
// Expressions

// What an expression of one context may contain.
struct ExprRules {
    GiNaC::symtab symbols;                      // identifier -> symbol (and diff aliases)
    std::set<std::string> names;                // identifiers the user may write
    std::set<std::string> functions;            // one-argument functions allowed
    std::map<std::string, std::string> diffs;   // coordinate -> alias of diff(q,time)
    std::map<std::string, std::string> accelerations;  // coordinate -> alias of diff(q,time,2)
    std::string time;
    bool free_unknowns = false;                 // other identifiers are unknowns (expansions)
    bool allow_pi = false;
};

struct ParsedExpr {
    ex value;
    std::vector<std::pair<std::string, std::size_t>> unknowns;  // name, offset of first use
    std::map<std::string, ex> unknown_symbols;
    std::map<std::string, std::size_t> acceleration_at;  // coordinate -> offset of its first diff(q,t,2)
};

// Rewrites an expression for GiNaC's parser: checks every character and name, replaces
// diff(q,t) by its alias and decimals by exact rationals. It also checks the order of
// operands and operators, so that most syntax errors get an exact column (GiNaC's own
// parse errors carry none); GiNaC's parser remains the final judge.
class Rewriter {
public:
    Rewriter(std::string_view source, const ExprRules& rules) : src_(source), rules_(rules) {}

    ParsedExpr run() {
        while (skip_space(), pos_ < src_.size()) step();
        if (!open_.empty()) throw PieceError(open_.back(), "unmatched '('");
        if (last_ == Last::op) throw PieceError(last_at_, "incomplete expression (it ends with '" + std::string(1, src_[last_at_]) + "')");
        return std::move(out_);
    }

    [[nodiscard]] const std::string& text() const { return text_; }

private:
    // What the previous token was, to catch "u +* 2", "2 u", "u (v)".
    enum class Last { start, operand, op, open, function };

    void skip_space() {
        while (pos_ < src_.size() && std::isspace(static_cast<unsigned char>(src_[pos_])) != 0) text_ += src_[pos_++];
    }

    [[nodiscard]] std::size_t after_space(std::size_t i) const {
        while (i < src_.size() && std::isspace(static_cast<unsigned char>(src_[i])) != 0) ++i;
        return i;
    }

    void operand_starts(std::size_t at) const {
        if (last_ == Last::operand)
            throw PieceError(at, "missing operator before '" + std::string(src_.substr(at, 1)) + "' (write products with '*')");
    }

    void step() {
        const char c = src_[pos_];
        if (std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_') return word();
        if (is_digit(c) || (c == '.' && pos_ + 1 < src_.size() && is_digit(src_[pos_ + 1]))) return number();
        punctuation(c);
    }

    void punctuation(char c) {
        if (std::string_view("+-*/^()").find(c) == std::string_view::npos) {
            const bool printable = std::isprint(static_cast<unsigned char>(c)) != 0;
            throw PieceError(pos_, printable ? "unexpected character '" + std::string(1, c) + "'"
                                             : "unexpected non-ASCII or control character");
        }
        if (c == '*' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '*')
            throw PieceError(pos_, "'**' is not an operator (write ^ for powers)");
        if (c == '(') opening();
        else if (c == ')') closing();
        else binary_or_sign(c);
        text_ += c;
        last_at_ = pos_++;
    }

    void opening() {
        operand_starts(pos_);
        open_.push_back(pos_);
        power_.push_back(false);
        last_ = Last::open;
    }

    void closing() {
        if (open_.empty()) throw PieceError(pos_, "unmatched ')'");
        exponent_next_ = false;
        if (last_ != Last::operand) throw PieceError(pos_, "unexpected ')'");
        open_.pop_back();
        power_.pop_back();
        last_ = Last::operand;
    }

    void binary_or_sign(char c) {
        const bool sign = c == '+' || c == '-';
        if (!sign && last_ != Last::operand) throw PieceError(pos_, "unexpected '" + std::string(1, c) + "'");
        // GiNaC rejects a^b^c (with an obscure message); say so here, with the column. A unary sign
        // keeps the power pending: a^-b^c is as ambiguous (read_expression refuses it too).
        if (c == '^' && power_.back()) throw PieceError(pos_, "a^b^c and a^-b^c are ambiguous: add parentheses");
        if (!(sign && last_ == Last::op)) power_.back() = c == '^';
        exponent_next_ = c == '^' || (exponent_next_ && sign);  // u^-3, u^(-3): the number is still the exponent
        last_ = Last::op;
    }

    void number() {
        const std::size_t start = pos_;
        operand_starts(start);
        bool exact_integer = true;
        while (pos_ < src_.size() && is_digit(src_[pos_])) ++pos_;
        if (pos_ < src_.size() && src_[pos_] == '.') {
            exact_integer = false;
            for (++pos_; pos_ < src_.size() && is_digit(src_[pos_]);) ++pos_;
        }
        exact_integer = !exponent() && exact_integer;
        const std::string_view literal = src_.substr(start, pos_ - start);
        if (pos_ < src_.size() && (src_[pos_] == '.' || src_[pos_] == '_' || std::isalnum(static_cast<unsigned char>(src_[pos_])) != 0))
            throw PieceError(start, "malformed number '" + std::string(src_.substr(start, pos_ + 1 - start)) +
                                        "' (write products with '*')");
        if (exponent_next_) check_exponent(literal, start);
        exponent_next_ = false;
        const numeric value = exact_integer ? numeric(std::string(literal).c_str()) : exact_decimal(literal, start);
        check_double_range(value, literal, start);
        text_ += exact_integer ? std::string(literal) : "(" + to_text(value) + ")";
        last_ = Last::operand;
    }

    // Consumes [eE][+-]?digits after a mantissa, if present.
    bool exponent() {
        if (pos_ >= src_.size() || (src_[pos_] != 'e' && src_[pos_] != 'E')) return false;
        std::size_t i = pos_ + 1;
        if (i < src_.size() && (src_[i] == '+' || src_[i] == '-')) ++i;
        if (i >= src_.size() || !is_digit(src_[i])) return false;
        while (i < src_.size() && is_digit(src_[i])) ++i;
        pos_ = i;
        return true;
    }

    // An exponent written as a number is bounded before GiNaC sees it: 2^1000000000 would be
    // computed at once, u^(-1e308) expanded, eps^(2^64+1) printed as C through a deep recursion.
    void check_exponent(std::string_view literal, std::size_t start) const {
        const double value = std::strtod(std::string(literal).c_str(), nullptr);  // inf when huge: still refused
        if (value > max_exponent) {
            throw PieceError(start, "the exponent " + (literal.size() <= 24 ? std::string(literal) : "of " + std::to_string(literal.size()) + " digits") +
                                        " is too large (at most " + std::to_string(max_exponent) + ")");
        }
    }

    void word() {
        const std::size_t start = pos_;
        operand_starts(start);
        exponent_next_ = false;
        while (pos_ < src_.size() && (std::isalnum(static_cast<unsigned char>(src_[pos_])) != 0 || src_[pos_] == '_')) ++pos_;
        const std::string name(src_.substr(start, pos_ - start));
        const std::size_t next = after_space(pos_);
        const bool call = next < src_.size() && src_[next] == '(';
        if (name == "diff" && call) return diff_call(start, next);
        if (call) return function_call(name, start, next);
        symbol(name, start);
    }

    void function_call(const std::string& name, std::size_t start, std::size_t paren) {
        if (rules_.functions.count(name) == 0) {
            const std::string allowed = rules_.functions.empty() ? "none here" : "allowed: " + join({rules_.functions.begin(), rules_.functions.end()});
            throw PieceError(start, "unknown function '" + name + "' (" + allowed + ")");
        }
        const std::size_t inside = after_space(paren + 1);
        if (inside < src_.size() && src_[inside] == ')') throw PieceError(start, "'" + name + "()' needs one argument");
        text_ += name;
        last_ = Last::function;
    }

    // diff ( q , t ) with optional spaces: the derivative of coordinate q. Where accelerations
    // are allowed (the equations), also diff(q,t,2), diff(q,t,t) and diff(diff(q,t),t).
    void diff_call(std::size_t start, std::size_t paren) {
        std::size_t i = paren + 1;
        int order = 1;
        std::string coordinate = next_word(i);
        if (coordinate == "diff" && (i = after_space(i)) < src_.size() && src_[i] == '(') {
            ++i;
            coordinate = inner_derivative(start, i);
            order = 2;
        }
        const bool comma = (i = after_space(i)) < src_.size() && src_[i] == ',';
        ++i;
        const std::string variable = comma ? next_word(i) : "";
        if (order == 1 && (i = after_space(i)) < src_.size() && src_[i] == ',') order = derivative_order(start, ++i);
        const bool closed = comma && (i = after_space(i)) < src_.size() && src_[i] == ')';
        if (!closed || coordinate.empty() || variable.empty()) malformed(start);
        if (rules_.diffs.empty()) throw PieceError(start, "derivatives are not allowed");
        if (variable != rules_.time)
            throw PieceError(start, "diff(" + coordinate + "," + variable + "): derivatives are with respect to the time '" + rules_.time + "'");
        const auto& aliases = order == 2 ? rules_.accelerations : rules_.diffs;
        auto alias = aliases.find(coordinate);
        if (alias == aliases.end()) {
            if (rules_.diffs.count(coordinate) == 0)
                throw PieceError(start, "diff(" + coordinate + "," + variable + "): '" + coordinate + "' is not a coordinate");
            throw PieceError(start, "second derivatives are not allowed here");
        }
        if (order == 2) out_.acceleration_at.emplace(coordinate, start);
        text_ += alias->second;
        pos_ = i + 1;
        last_ = Last::operand;
    }

    [[noreturn]] void malformed(std::size_t start) const {
        const std::string t = rules_.time;
        throw PieceError(start, rules_.accelerations.empty() ? "malformed derivative: write diff(q," + t + ") for a coordinate q"
                                                             : "malformed derivative: write diff(q," + t + ") or diff(q," + t + ",2) for a coordinate q");
    }

    // The q of diff(diff(q,t),t), read from after the inner '(' to its ')'.
    std::string inner_derivative(std::size_t start, std::size_t& i) const {
        const std::string coordinate = next_word(i);
        const bool comma = (i = after_space(i)) < src_.size() && src_[i] == ',';
        ++i;
        const std::string variable = comma ? next_word(i) : "";
        const bool closed = comma && (i = after_space(i)) < src_.size() && src_[i] == ')';
        if (!closed || coordinate.empty() || variable != rules_.time) malformed(start);
        ++i;
        return coordinate;
    }

    // The third argument of diff(q,t,n): 1, 2, or the time again (diff(q,t,t)).
    int derivative_order(std::size_t start, std::size_t& i) const {
        const std::size_t at = after_space(i);
        const std::string n = next_word(i);
        if (n == "1") return 1;
        if (n == "2" || n == rules_.time) return 2;
        if (!n.empty() && std::all_of(n.begin(), n.end(), [](char c) { return is_digit(c); }))
            throw PieceError(at, "diff(q," + rules_.time + "," + n + "): derivatives of order " + n +
                                     " are not allowed (the equations are of second order: at most diff(q," + rules_.time + ",2))");
        malformed(start);
    }

    std::string next_word(std::size_t& i) const {
        i = after_space(i);
        const std::size_t start = i;
        while (i < src_.size() && (std::isalnum(static_cast<unsigned char>(src_[i])) != 0 || src_[i] == '_')) ++i;
        return std::string(src_.substr(start, i - start));
    }

    void symbol(const std::string& name, std::size_t start) {
        text_ += name;
        last_ = Last::operand;
        if (rules_.names.count(name) != 0 || (rules_.allow_pi && name == "Pi")) return;
        if (reserved_names().count(name) != 0 && name != "diff") throw PieceError(start, "'" + name + "' is not allowed");
        if (rules_.free_unknowns && is_identifier(name)) return note_unknown(name, start);
        throw PieceError(start, "unknown symbol '" + name + "'");
    }

    void note_unknown(const std::string& name, std::size_t start) {
        if (out_.unknown_symbols.count(name) != 0) return;
        out_.unknowns.emplace_back(name, start);
        out_.unknown_symbols.emplace(name, GiNaC::realsymbol(name));
    }

    std::string_view src_;
    const ExprRules& rules_;
    std::size_t pos_ = 0;
    std::string text_;
    std::vector<std::size_t> open_;   // offsets of unmatched '('
    std::vector<bool> power_{false};  // per nesting level: the last operator was '^'
    Last last_ = Last::start;
    bool exponent_next_ = false;  // after '^' and unary signs or '(': a number is an exponent
    std::size_t last_at_ = 0;  // offset of the last punctuation
    ParsedExpr out_;
};

// GiNaC's message without its "parse error at line 0, column 0:" prefix and source trailer.
std::string ginac_detail(const std::string& what) {
    std::string detail = what;
    if (auto colon = detail.find("column"); colon != std::string::npos) {
        if (auto start = detail.find(": ", colon); start != std::string::npos) detail = detail.substr(start + 2);
    }
    if (auto end = detail.find('\n'); end != std::string::npos) detail.resize(end);
    return detail;
}

GiNaC::prototype_table function_table(const std::set<std::string>& functions) {
    GiNaC::prototype_table table;
    for (const auto& name : functions) {
        auto it = GiNaC::get_default_reader().find(GiNaC::prototype(name, 1));
        if (it != GiNaC::get_default_reader().end()) table.insert(*it);
    }
    return table;
}

ParsedExpr parse_expression(const std::string& source, const ExprRules& rules) {
    Rewriter rewriter(source, rules);
    ParsedExpr parsed = rewriter.run();
    if (rewriter.text().find_first_not_of(" \t\r\n") == std::string::npos) throw PieceError(whole_value, "empty expression");
    if (const int depth = expression_nesting(rewriter.text()); depth > max_expression_nesting)
        throw PieceError(whole_value, "nested " + std::to_string(depth) + " deep (parentheses and signs); at most " +
                                          std::to_string(max_expression_nesting) + " are read");
    GiNaC::symtab table = rules.symbols;
    for (const auto& [name, symbol] : parsed.unknown_symbols) table[name] = symbol;
    try {
        parsed.value = read_expression(rewriter.text(), table, function_table(rules.functions));
    } catch (const GiNaC::parse_error& e) {
        throw PieceError(whole_value, "syntax error", ginac_detail(e.what()));
    } catch (const std::exception& e) {  // e.g. pole_error for 1/0
        throw PieceError(whole_value, "cannot evaluate", e.what());
    }
    if (parsed.value.has(GiNaC::I)) throw PieceError(whole_value, "complex value '" + to_text(parsed.value) + "'");
    if (const auto p = oversized_power(parsed.value))  // an exponent computed, u^(10^10)
        throw PieceError(whole_value, "the power " + short_number(p->op(0)) + "^" + short_number(p->op(1)) + " is too large (exponents at most " +
                                          std::to_string(max_exponent) + " in size)");
    return parsed;
}

// ---------------------------------------------------------------------------------------
// Realness of the equations

// The innermost power of a right-hand side that is not real for every real value of its
// parameters: sqrt(mu), mu^mu, alpha^(-mu) (parameters are real, of either sign). Judged where
// the Taylor expansion takes its coefficients, the coordinates and their derivatives at 0 and
// eps positive (sqrt(1 + u) is real there, sqrt(mu + u) is not). Left to the engine, such a term
// fails its conjugate-symmetry self-check: an internal error for a spec that says too little.
std::optional<ex> unreal_power(const ex& rhs, const GiNaC::exmap& origin) {
    for (GiNaC::const_postorder_iterator it = rhs.postorder_begin(); it != rhs.postorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::power>(*it)) continue;
        const ex& exponent = it->op(1);
        if (GiNaC::is_a<numeric>(exponent) && GiNaC::ex_to<numeric>(exponent).is_integer()) continue;
        try {
            const ex v = it->subs(origin, GiNaC::subs_options::no_pattern);
            if (!(v.conjugate() - v).expand().is_zero()) return *it;
        } catch (const std::exception&) {
            // A pole at the origin (sqrt(1/u)): the engine reports the term it cannot expand.
        }
    }
    return std::nullopt;
}

// A log of a right-hand side whose argument, at rest (`rest`: coordinates, derivatives and eps
// at 0, where the Taylor expansion takes its coefficients), is not zero and not provably positive:
// log(-1 + u), log(alpha + u). Zero (log(u)) is the engine's to judge, with the orders, and so
// is a log of the time (log(2 + cos(t)): not a periodic forcing it expands).
std::optional<std::pair<ex, ex>> nonpositive_log(const ex& rhs, const GiNaC::exmap& rest, const ex& time) {
    for (GiNaC::const_preorder_iterator it = rhs.preorder_begin(); it != rhs.preorder_end(); ++it) {
        if (!GiNaC::is_the_function<GiNaC::log_SERIAL>(*it) || it->has(time)) continue;
        try {
            const ex v = it->op(0).subs(rest, GiNaC::subs_options::no_pattern).normal();
            if (!v.is_zero() && !v.info(GiNaC::info_flags::positive)) return std::make_pair(*it, v);
        } catch (const std::exception&) {
            // A pole at rest (log(1/u)): the engine reports the negative power.
        }
    }
    return std::nullopt;
}

// e complex at one of a few sample values of its symbols (all negative, all positive, mixed).
bool complex_somewhere(const ex& e) {
    std::vector<ex> symbols;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && std::none_of(symbols.begin(), symbols.end(), [&](const ex& s) { return s.is_equal(*it); }))
            symbols.push_back(*it);
    }
    const double samples[][3] = {{-1.3, -0.7, -2.1}, {0.7, 1.9, 0.4}, {-0.6, 1.4, -1.7}, {1.2, -0.9, 2.3}};
    for (const auto& sample : samples) {
        GiNaC::exmap at;
        for (std::size_t i = 0; i < symbols.size(); ++i) {
            // eps stays positive (a possymbol at the origin)
            const double x = GiNaC::is_a<GiNaC::possymbol>(symbols[i]) ? std::abs(sample[i % 3]) : sample[i % 3];
            at[symbols[i]] = GiNaC::numeric(x);
        }
        try {
            const ex v = GiNaC::evalf(e.subs(at, GiNaC::subs_options::no_pattern));
            if (GiNaC::is_a<numeric>(v) && !GiNaC::ex_to<numeric>(v).is_real()) return true;
        } catch (const std::exception&) {
            // a pole at the sample: says nothing
        }
    }
    return false;
}

// ---------------------------------------------------------------------------------------
// Expansions

// eps^p with p rational (1 and eps included): its p, else nullopt.
std::optional<numeric> power_of(const ex& e, const ex& eps) {
    if (e.is_equal(1)) return numeric(0);
    if (e.is_equal(eps)) return numeric(1);
    if (!GiNaC::is_a<GiNaC::power>(e) || !e.op(0).is_equal(eps) || !GiNaC::is_a<numeric>(e.op(1))) return std::nullopt;
    const numeric p = GiNaC::ex_to<numeric>(e.op(1));
    return p.is_rational() ? std::optional<numeric>(p) : std::nullopt;
}

// The numeric factor of a product (1 if none): GiNaC keeps it as the last operand.
numeric numeric_factor(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e);
    if (GiNaC::is_a<GiNaC::mul>(e) && GiNaC::is_a<numeric>(e.op(e.nops() - 1))) return GiNaC::ex_to<numeric>(e.op(e.nops() - 1));
    return 1;
}

ExpansionTerm expansion_term(const ex& term, const ParsedExpr& parsed, const ex& eps) {
    std::vector<std::string> present;
    for (const auto& [name, symbol] : parsed.unknown_symbols)
        if (term.has(symbol)) present.push_back(name);
    if (present.empty()) throw PieceError(whole_value, "term '" + to_text(term) + "' has no unknown");
    if (present.size() > 1) throw PieceError(whole_value, "term '" + to_text(term) + "' is not linear in the unknowns");
    const ex u = parsed.unknown_symbols.at(present.front());
    const ex coefficient = term.coeff(u, 1);
    if (coefficient.has(u) || !(coefficient * u - term).expand().is_zero())
        throw PieceError(whole_value, "term '" + to_text(term) + "' is not linear in " + present.front());
    if (auto power = power_of(coefficient, eps)) return {present.front(), *power};
    const numeric factor = numeric_factor(coefficient);
    if (!factor.is_equal(1) && power_of(coefficient / factor, eps))
        throw PieceError(whole_value, "coefficient " + to_text(factor) + " of " + present.front() +
                                          ": write the coefficient into the unknown (use " + to_text(u * coefficient / factor) + ")");
    throw PieceError(whole_value, "the coefficient of " + present.front() + " must be a power of " + to_text(eps) +
                                      ", got '" + to_text(coefficient) + "'");
}

std::vector<ExpansionTerm> expansion_terms(const ParsedExpr& parsed, const ex& eps) {
    const ex expanded = parsed.value.expand();
    std::vector<ExpansionTerm> terms;
    const bool sum = GiNaC::is_a<GiNaC::add>(expanded);
    for (std::size_t i = 0; i < (sum ? expanded.nops() : 1); ++i) {
        const ex term = sum ? expanded.op(i) : expanded;
        if (term.is_zero()) continue;
        ExpansionTerm found = expansion_term(term, parsed, eps);
        if (found.power.is_negative()) throw PieceError(whole_value, found.unknown + " has a negative power of " + to_text(eps));
        for (const auto& other : terms) {
            if (other.unknown == found.unknown) throw PieceError(whole_value, found.unknown + " appears in two terms");
            if (other.power == found.power)
                throw PieceError(whole_value, other.unknown + " and " + found.unknown + " are both at order " + to_text(GiNaC::pow(eps, found.power)));
        }
        terms.push_back(std::move(found));
    }
    if (terms.empty()) throw PieceError(whole_value, "no unknown");
    std::sort(terms.begin(), terms.end(), [](const ExpansionTerm& a, const ExpansionTerm& b) { return a.power < b.power; });
    return terms;
}

// ---------------------------------------------------------------------------------------
// Raw text

// Length of the UTF-8 sequence at i, 0 if invalid.
std::size_t utf8_length(const std::string& text, std::size_t i) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xe ? 3 : (lead >> 3) == 0x1e ? 4 : 0;
    if (length == 0 || i + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k)
        if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return 0;
    return length;
}

// yaml-cpp accepts binary junk as a scalar; a spec must be UTF-8 text.
void check_text(const std::string& text, const std::string& file) {
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == 0) throw InputError({file, line_of(text, i), 0}, "not a text file (NUL byte)");
        if (c < 0x20 && c != '\n' && c != '\r' && c != '\t')
            throw InputError({file, line_of(text, i), 0}, "not a text file (control character " + std::to_string(c) + ")");
        const std::size_t length = utf8_length(text, i);
        if (length == 0) throw InputError({file, line_of(text, i), 0}, "not UTF-8 text");
        i += length;
    }
}

// ---------------------------------------------------------------------------------------
// The loader

// Records where each YAML document starts, ignoring its content.
class Loader : private yaml::Reader {
public:
    Loader(std::string text, std::string file) : Reader(std::move(file), Found::named), text_(std::move(text)) {}

    Spec run() {
        spec_.file = file();
        const YAML::Node root = load_root();
        check_duplicates(root);
        check_keys(root, {"name", "title", "source", "time", "small", "parameters", "equations", "expansion",
                          "timescales", "leading", "analysis", "certify", "tex"}, "the spec");
        read_header(root);
        read_tex(root);
        read_names(root);
        read_timescales(require(root, "timescales", "the spec"));
        read_coordinates(root);
        read_equations(require(root, "equations", "the spec"));
        read_expansions(require(root, "expansion", "the spec"));
        read_leading(require(root, "leading", "the spec"));
        // One oscillator per coordinate, coupled by an order-one inertia: only normal modes can take it.
        if (coupled_inertia_ && !modes_) throw *coupled_inertia_;
        if (auto analysis = find(root, "analysis")) read_analysis(analysis->second);
        if (auto certify = find(root, "certify")) read_certify(certify->second);
        check_tex(root);
        if (modes_) return normal_modes::modal_spec(std::move(spec_), *modes_);
        return std::move(spec_);
    }

private:
    // --- locations and errors

    using Reader::fail;

    // The column of a piece of a scalar, when the scalar is written on one line as is.
    [[nodiscard]] SourceLocation piece_at(const YAML::Node& node, std::size_t offset) const {
        SourceLocation where = at(node);
        const int pos = node.Mark().pos;
        if (offset == whole_value || pos < 0 || static_cast<std::size_t>(pos) >= text_.size()) return where;
        const char style = text_[static_cast<std::size_t>(pos)];
        if (style == '|' || style == '>') return where;
        const std::size_t shift = (style == '"' || style == '\'') ? 1 : 0;
        const std::string& value = node.Scalar();
        const std::string_view raw = std::string_view(text_).substr(static_cast<std::size_t>(pos) + shift);
        if (offset > value.size() || raw.substr(0, offset) != std::string_view(value).substr(0, offset)) return where;
        where.column += static_cast<int>(shift + offset);
        return where;
    }

    [[noreturn]] void fail(const YAML::Node& node, const PieceError& e, const std::string& context) const {
        throw InputError(piece_at(node, e.offset), e.message + " " + context + (e.detail.empty() ? "" : ": " + e.detail));
    }

    // --- YAML structure

    YAML::Node load_root() {
        check_text(text_, file());
        check_documents();
        YAML::Node root;
        try {
            root = YAML::Load(text_);
        } catch (const YAML::Exception& e) {
            throw InputError(at(e.mark), "YAML syntax error: " + e.msg);
        }
        if (root.IsNull()) throw InputError({file(), 1, 0}, "empty spec");
        if (!root.IsMap()) fail(root, "the spec must be a map of keys (name, equations, expansion, ...), got " + kind(root));
        return root;
    }

    // A spec is one YAML document.
    void check_documents() const { yaml::check_single_document(text_, file(), "more than one YAML document (a spec is one map)"); }

    // --- names

    // Every name of the spec has one role; a second use is a clash.
    void claim(const std::string& name, const std::string& role, const YAML::Node& node, std::size_t offset = whole_value) {
        auto fail_here = [&](const std::string& message) { throw InputError(piece_at(node, offset), message); };
        if (name.size() > max_name_length)
            fail_here("a name of " + std::to_string(name.size()) + " characters cannot name " + role + " (at most " + std::to_string(max_name_length) + ")");
        if (!is_identifier(name)) fail_here("'" + name + "' is not a valid name for " + role + " (letters, digits and single '_', starting with a letter)");
        if (reserved_names().count(name) != 0) fail_here("'" + name + "' is reserved and cannot name " + role);
        if (is_timescale_name(name)) fail_here("'" + name + "' looks like a time scale and cannot name " + role);
        auto [it, fresh] = roles_.emplace(name, role);
        if (!fresh) fail_here("'" + name + "' names both " + it->second + " and " + role);
    }

    void read_header(const YAML::Node& root) {
        const auto name = require(root, "name", "the spec");
        spec_.name = scalar(name, "name");
        if (spec_.name.size() > max_name_length)
            fail(name.second, "the name has " + std::to_string(spec_.name.size()) + " characters, at most " + std::to_string(max_name_length) +
                                  " (it names files and C++ code)");
        if (!is_identifier(spec_.name)) fail(name.second, "name '" + spec_.name + "' must be an identifier (letters, digits, '_')");
        if (auto title = find(root, "title")) spec_.title = scalar(*title, "title");
        if (auto source = find(root, "source")) spec_.source = scalar(*source, "source");
    }

    // time: and small: are optional, with the defaults of Spec.
    void read_symbol_name(const YAML::Node& root, const std::string& key, const std::string& role, std::string& name) {
        auto entry = find(root, key);
        if (entry) name = scalar(*entry, key);
        claim(name, role, entry ? entry->second : root);
    }

    // tex: {Kt: "\\widetilde{K}"}: how names print in LaTeX (checked against the names the spec
    // declares once they are known, check_tex()).
    void read_tex(const YAML::Node& root) {
        auto tex = find(root, "tex");
        if (!tex || tex->second.IsNull()) return;
        expect_map(*tex, "tex");
        for (const auto& entry : tex->second) {
            if (!entry.second.IsScalar() || entry.second.Scalar().empty())
                fail(entry.second, "the TeX name of '" + entry.first.Scalar() + "' must be a non-empty string, got " + kind(entry.second));
            spec_.tex[entry.first.Scalar()] = entry.second.Scalar();
        }
    }

    void check_tex(const YAML::Node& root) {
        auto tex = find(root, "tex");
        if (!tex || tex->second.IsNull()) return;
        for (const auto& entry : tex->second) {
            const std::string& name = entry.first.Scalar();
            bool known = std::find(spec_.parameters.begin(), spec_.parameters.end(), name) != spec_.parameters.end() ||
                         name == spec_.small_name || name == spec_.time_name;
            for (const auto& c : spec_.coordinates) known = known || c.name == name;
            for (const auto& l : spec_.leading) known = known || l.amplitude == name || l.unknown == name || l.phase == name;
            if (modes_) known = known || std::find(modes_->amplitudes.begin(), modes_->amplitudes.end(), name) != modes_->amplitudes.end();
            if (!known) fail(entry.first, "tex: '" + name + "' is not a name of the spec (a parameter, coordinate, unknown or amplitude)");
        }
    }

    void read_names(const YAML::Node& root) {
        read_symbol_name(root, "time", "the time", spec_.time_name);
        read_symbol_name(root, "small", "the small parameter", spec_.small_name);
        spec_.symbols.get(spec_.time_name);
        spec_.symbols.get(spec_.small_name, spec_.small_name == "eps" ? "\\varepsilon" : "");
        auto parameters = find(root, "parameters");
        if (!parameters || parameters->second.IsNull()) return;
        expect_list(*parameters, "parameters");
        for (const auto& item : parameters->second) {
            if (!item.IsScalar()) fail(item, "a parameter must be a name, got " + kind(item));
            claim(item.Scalar(), "a parameter", item);
            spec_.parameters.push_back(item.Scalar());
            const auto tex = spec_.tex.find(item.Scalar());
            spec_.symbols.get(item.Scalar(), tex == spec_.tex.end() ? "" : tex->second);
        }
    }

    void read_timescales(const Entry& entry) {
        expect_list(entry, "timescales");
        for (const auto& item : entry.second) {
            const std::string name = item.IsScalar() ? item.Scalar() : "";
            const bool canonical = is_timescale_name(name) && (name.size() == 2 || name[1] != '0');
            if (!canonical) fail(item, "a time scale must be written T<k> with k = 0, 1, 2, ..., got " + kind(item));
            if (name.size() > 4) fail(item, "time scale '" + name + "' is too large");
            const int k = std::stoi(name.substr(1));
            if (spec_.timescales.empty() && k != 0) fail(item, "the time scales must start with T0, the fast time");
            if (!spec_.timescales.empty() && k <= spec_.timescales.back())
                fail(item, "time scales must be strictly increasing: " + name + " after T" + std::to_string(spec_.timescales.back()));
            spec_.timescales.push_back(k);
        }
        if (spec_.timescales.empty()) fail(entry.first, "timescales must list at least T0");
    }

    // --- equations and expansions

    void read_coordinates(const YAML::Node& root) {
        const auto equations = require(root, "equations", "the spec");
        const auto expansion = require(root, "expansion", "the spec");
        expect_map(equations, "equations");
        expect_map(expansion, "expansion");
        if (equations.second.size() == 0) fail(equations.first, "equations is empty");
        for (const auto& entry : equations.second) {
            const std::string& name = entry.first.Scalar();
            claim(name, "a coordinate", entry.first);
            if (!find(expansion.second, name)) fail(entry.first, "coordinate '" + name + "' has an equation but no expansion");
            Coordinate coordinate;
            coordinate.name = name;
            coordinate.derivative_name = derivative_symbol_name(name, spec_.time_name);
            spec_.symbols.get(name);
            spec_.symbols.get(coordinate.derivative_name, "\\dot{" + name + "}");
            spec_.coordinates.push_back(std::move(coordinate));
        }
        for (const auto& entry : expansion.second)
            if (!find(equations.second, entry.first.Scalar()))
                fail(entry.first, "expansion of '" + entry.first.Scalar() + "', which has no equation");
    }

    [[nodiscard]] ExprRules base_rules(const std::vector<std::string>& names, std::set<std::string> functions) const {
        ExprRules rules;
        rules.symbols = spec_.symbols.table(names);
        rules.names = {names.begin(), names.end()};
        rules.functions = std::move(functions);
        rules.time = spec_.time_name;
        return rules;
    }

    [[nodiscard]] ExprRules equation_rules() const {
        std::vector<std::string> names{spec_.time_name, spec_.small_name};
        names.insert(names.end(), spec_.parameters.begin(), spec_.parameters.end());
        for (const auto& c : spec_.coordinates) names.push_back(c.name);
        ExprRules rules = base_rules(names, {"sqrt", "sin", "cos", "exp", "sinh", "cosh", "tanh", "log"});
        for (const auto& c : spec_.coordinates) {
            rules.diffs[c.name] = derivative_alias(c.name);
            rules.symbols[derivative_alias(c.name)] = spec_.symbols.at(c.derivative_name);
            rules.accelerations[c.name] = acceleration_alias(c.name);
            rules.symbols[acceleration_alias(c.name)] = acceleration(c.name);
        }
        return rules;
    }

    // The symbol standing for diff(q,t,2) while the equations are read; solve_accelerations
    // removes it, so it is the loader's alone (not in spec_.symbols).
    [[nodiscard]] const GiNaC::realsymbol& acceleration(const std::string& coordinate) const {
        auto it = accelerations_.find(coordinate);
        if (it == accelerations_.end())
            it = accelerations_.emplace(coordinate, GiNaC::realsymbol("diff(" + coordinate + "," + spec_.time_name + ",2)")).first;
        return it->second;
    }

    // `what` names the value in messages: "the equation for y".
    ParsedExpr expression(const Entry& entry, const ExprRules& rules, const std::string& what) const {
        const std::string text = scalar(entry, what);
        try {
            return parse_expression(text, rules);
        } catch (const PieceError& e) {
            fail(entry.second, e, "in " + what);
        }
    }

    void read_equations(const Entry& equations) {
        const ExprRules rules = equation_rules();
        std::map<std::string, std::pair<YAML::Node, std::map<std::string, std::size_t>>> places;  // for the accelerations' messages
        for (const auto& item : equations.second) {
            Coordinate& coordinate = coordinate_named(item.first.Scalar());
            const Entry entry{item.first, item.second};
            coordinate.rhs_text = scalar(entry, "the equation for " + coordinate.name);
            ParsedExpr parsed = expression(entry, rules, "the equation for " + coordinate.name);
            coordinate.rhs = parsed.value;
            coordinate.rhs_where = at(item.second);
            check_real(coordinate, item.second);
            places.emplace(coordinate.name, std::make_pair(item.second, std::move(parsed.acceleration_at)));
        }
        solve_for_accelerations(places);
    }

    // Second derivatives on the right-hand sides (a mass matrix): the equations become
    // q'' = M^{-1} F, exactly, for every stage after this one (symbolic/spec/accelerations.h).
    void solve_for_accelerations(const std::map<std::string, std::pair<YAML::Node, std::map<std::string, std::size_t>>>& places) {
        if (std::all_of(places.begin(), places.end(), [](const auto& p) { return p.second.second.empty(); })) return;
        AccelerationSystem system;
        std::string positions, rates;
        for (const auto& c : spec_.coordinates) {
            system.rhs.push_back(c.rhs);
            system.accelerations.push_back(acceleration(c.name));
            system.names.push_back(c.name);
            system.origin[spec_.symbols.at(c.name)] = 0;
            system.origin[spec_.symbols.at(c.derivative_name)] = 0;
            positions += c.name + " = ";
            rates += c.derivative_name + " = ";
        }
        system.origin[spec_.small()] = 0;
        system.origin_text = positions + "0, " + rates + "0, " + spec_.small_name + " = 0";
        std::vector<ex> solved;
        try {
            solved = solve_accelerations(system);
        } catch (const AccelerationError& e) {
            const std::string& name = system.names[e.equation()];
            const auto& [node, at_offsets] = places.at(name);
            std::size_t offset = whole_value;
            if (e.acceleration()) {
                if (auto it = at_offsets.find(system.names[*e.acceleration()]); it != at_offsets.end()) offset = it->second;
            }
            throw InputError(piece_at(node, offset), e.what());
        }
        auto first_acceleration = [&](const std::string& name) {
            const auto& [node, at_offsets] = places.at(name);
            const auto first = std::min_element(at_offsets.begin(), at_offsets.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
            return piece_at(node, first == at_offsets.end() ? whole_value : first->second);
        };
        // An inertia of order one that changes with the time makes no oscillator of constant
        // frequency at order one (the engine would say only that the leading frequency fails).
        const GiNaC::matrix mass0 = mass_at_origin(system);
        for (unsigned i = 0; i < mass0.rows(); ++i) {
            for (unsigned j = 0; j < mass0.cols(); ++j) {
                if (!mass0(i, j).has(spec_.time())) continue;
                throw InputError(first_acceleration(system.names[i]),
                                 "the mass matrix at order one, " + to_text(mass0) + ", depends on the time " + spec_.time_name +
                                     ": the order-one equations are not those of oscillators of constant frequency (put " +
                                     spec_.small_name + " in front of the time-dependent inertia)");
            }
        }
        for (std::size_t i = 0; i < solved.size(); ++i) spec_.coordinates[i].rhs = solved[i];
        std::vector<ex> coordinates, velocities;
        for (const auto& c : spec_.coordinates) {
            coordinates.push_back(spec_.symbols.at(c.name));
            velocities.push_back(spec_.symbols.at(c.derivative_name));
        }
        // Refused once `leading` is read (run()), here where the cause is known: the engine would
        // only see a leading frequency that does not solve the order-one equation. Normal modes,
        // `leading: {modes: ...}`, take such a system: the refusal is for one oscillator per coordinate.
        if (const auto coupling = order_one_coupling(system, solved, coordinates, velocities)) {
            const std::string& name = system.names[coupling->equation];
            coupled_inertia_ = InputError(first_acceleration(name), "the mass matrix at order one, " + to_text(coupling->mass) +
                                                         ", couples the coordinates: solved for the accelerations, the equation for " + name +
                                                         " has the order-one linear term " + to_text(coupling->term) + " in " +
                                                         system.names[coupling->other] +
                                                         ", so the oscillators of `leading` are not its modes; expand in the normal modes "
                                                         "with `leading: {modes: [...]}`");
        }
    }

    // Parameters are real of either sign: a power that is real only for some of their values is
    // refused here (exit 2), with the way out.
    void check_real(const Coordinate& coordinate, const YAML::Node& node) const {
        GiNaC::exmap origin;
        for (const auto& c : spec_.coordinates) {
            origin[spec_.symbols.at(c.name)] = 0;
            origin[spec_.symbols.at(c.derivative_name)] = 0;
        }
        origin[spec_.small()] = GiNaC::possymbol(spec_.small_name);
        check_log(coordinate, node, origin);
        const auto term = unreal_power(coordinate.rhs, origin);
        if (!term) return;
        std::vector<std::string> names;
        for (const auto& p : spec_.parameters) {
            if (term->has(spec_.symbols.at(p))) names.push_back(p);
        }
        const std::string shown = to_text(*term);
        const std::string which = names.empty() ? "its symbols" : join(names);
        const std::string why = complex_somewhere(term->subs(origin, GiNaC::subs_options::no_pattern))
                                    ? " is not real for every real value of " + which + " (parameters are real, of either sign)"
                                    : " may be real for every real value of " + which +
                                          ", but not provably to the engine, whose conjugate-symmetry checks need it";
        fail(node, "in the equation for " + coordinate.name + ": " + shown + why +
                       "; make the real quantity itself a parameter (a new one, e.g. nu, in place of " + shown + ")");
    }

    void check_log(const Coordinate& coordinate, const YAML::Node& node, GiNaC::exmap rest) const {
        rest[spec_.small()] = 0;
        const auto log = nonpositive_log(coordinate.rhs, rest, spec_.time());
        if (!log) return;
        std::vector<std::string> names;
        for (const auto& p : spec_.parameters) {
            if (log->second.has(spec_.symbols.at(p))) names.push_back(p);
        }
        const std::string why = names.empty() ? "which is not positive"
                                              : "which is not positive for every real value of " + join(names) + " (parameters are real, of either sign)";
        fail(node, "in the equation for " + coordinate.name + ": the argument of " + to_text(log->first) + " is " + to_text(log->second) +
                       " at rest (the coordinates, their derivatives and " + spec_.small_name + " at 0), " + why +
                       ": log is real for a positive argument only; write log(a + x) as log(a) + log(1 + x/a), with a new parameter in place of log(a)");
    }

    Coordinate& coordinate_named(const std::string& name) {
        return *std::find_if(spec_.coordinates.begin(), spec_.coordinates.end(), [&](const Coordinate& c) { return c.name == name; });
    }

    void read_expansions(const Entry& expansion) {
        std::vector<std::string> names{spec_.small_name};
        names.insert(names.end(), spec_.parameters.begin(), spec_.parameters.end());
        ExprRules rules = base_rules(names, {"sqrt"});
        rules.free_unknowns = true;
        for (auto& coordinate : spec_.coordinates) {
            const Entry entry = *find(expansion.second, coordinate.name);
            const std::string what = "the expansion of " + coordinate.name;
            const ParsedExpr parsed = expression(entry, rules, what);
            for (const auto& [unknown, offset] : parsed.unknowns) claim(unknown, "an unknown of " + coordinate.name, entry.second, offset);
            try {
                coordinate.expansion = expansion_terms(parsed, spec_.small());
            } catch (const PieceError& e) {
                fail(entry.second, e, "in " + what);
            }
            coordinate.expansion_text = entry.second.Scalar();
            coordinate.expansion_where = at(entry.second);
        }
    }

    // --- numbers

    [[nodiscard]] ex number(const Entry& entry, const std::string& what, bool allow_pi = true) const {
        ExprRules rules = base_rules({}, {"sqrt", "sin", "cos", "exp"});
        rules.allow_pi = allow_pi;
        const ex value = expression(entry, rules, what).value;
        if (!GiNaC::is_a<numeric>(value.evalf()) || !GiNaC::ex_to<numeric>(value.evalf()).is_real())
            fail(entry.second, what + " must be a real number, got '" + entry.second.Scalar() + "'");
        return value;
    }

    [[nodiscard]] numeric rational(const Entry& entry, const std::string& what, const std::string& hint) const {
        if (!entry.second.IsScalar()) fail(value_or_key(entry), what + " must be " + hint + ", got " + kind(entry.second));
        ex value;
        try {
            value = parse_expression(entry.second.Scalar(), base_rules({}, {"sqrt"})).value;
        } catch (const PieceError&) {
            fail(entry.second, what + " must be " + hint + ", got '" + entry.second.Scalar() + "'");
        }
        if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_rational())
            fail(entry.second, what + " must be " + hint + ", got '" + entry.second.Scalar() + "'");
        return GiNaC::ex_to<numeric>(value);
    }

    // An oscillator frequency: a positive number (1, 3/2, sqrt(2)) or an expression of the
    // parameters, positive for every positive value of them (symbolic/algebra/frequencies.h). Read with
    // every name of the equations, so that a coordinate or eps in it is named as such.
    [[nodiscard]] ex frequency(const Entry& entry, const std::string& what) const {
        const std::string hint = "a positive number such as 1, 3/2 or sqrt(2), or an expression of the parameters such as w0 or sqrt(k/m)";
        if (!entry.second.IsScalar()) fail(value_or_key(entry), what + " must be " + hint + ", got " + kind(entry.second));
        std::vector<std::string> names{spec_.time_name, spec_.small_name};
        names.insert(names.end(), spec_.parameters.begin(), spec_.parameters.end());
        for (const auto& c : spec_.coordinates) names.push_back(c.name);
        ex value = expression(entry, base_rules(names, {"sqrt"}), what).value;
        const std::string text = entry.second.Scalar();
        if (value.has(spec_.small()))
            fail(entry.second, what + ", " + text + ", depends on " + spec_.small_name + ": a frequency is of order one; write a detuning in the equations (w0 + " +
                                   spec_.small_name + "*sigma in place of w0 there)");
        if (value.has(spec_.time())) fail(entry.second, what + ", " + text + ", depends on the time " + spec_.time_name);
        for (const auto& c : spec_.coordinates)
            if (value.has(spec_.symbols.at(c.name)))
                fail(entry.second, what + ", " + text + ", depends on the coordinate " + c.name + ": a frequency is a number or an expression of the parameters");
        std::vector<ex> parameters;
        for (const auto& p : spec_.parameters) parameters.push_back(spec_.symbols.at(p));
        const bool number = GiNaC::is_a<numeric>(value.evalf());
        if (const auto why = positive_frequency(value, parameters)) {
            if (number) fail(entry.second, what + " must be positive, got " + text);
            fail(entry.second, what + ", " + text + ", " + *why +
                                   "; parameters inside a frequency are taken positive: make the frequency itself a parameter, or write it so that it is positive");
        }
        return value;
    }

    [[nodiscard]] double positive_double(const Entry& entry, const std::string& what) const {
        const ex value = number(entry, what);
        const double x = GiNaC::ex_to<numeric>(value.evalf()).to_double();
        if (!(x > 0) || !std::isfinite(x)) fail(entry.second, what + " must be a positive number, got '" + entry.second.Scalar() + "'");
        return x;
    }

    // --- leading modes

    void read_leading(const Entry& leading) {
        expect_map(leading, "leading");
        if (auto modes = find(leading.second, "modes")) return read_modes(leading, *modes);
        for (const auto& item : leading.second) spec_.leading.push_back(read_mode({item.first, item.second}));
        for (const auto& coordinate : spec_.coordinates) {
            const std::string& unknown = coordinate.expansion.front().unknown;
            if (spec_.leading_of(unknown) == nullptr)
                fail(leading.first, "no entry for " + unknown + ", the leading unknown of " + coordinate.name);
        }
    }

    // leading: {modes: [A, B, ...]}: the amplitudes of the normal modes, by increasing frequency
    // (symbolic/spec/normal_modes.h builds the modal spec once the rest is read).
    void read_modes(const Entry& leading, const Entry& modes) {
        check_keys(leading.second, {"modes"}, "leading (with modes, nothing else)");
        expect_list(modes, "leading.modes");
        normal_modes::ModeRequest request;
        request.where = at(modes.second);
        for (const auto& item : modes.second) {
            const std::string name = scalar({modes.first, item}, "a mode's amplitude");
            claim(name, "the amplitude of a normal mode", item);
            request.amplitudes.push_back(name);
            request.amplitude_where.push_back(at(item));
        }
        if (request.amplitudes.empty()) fail(modes.second, "leading.modes is empty: list one amplitude per mode");
        // The names the modal spec adds: its coordinates etaA and their unknowns etaA0, ...
        const std::size_t terms = spec_.coordinates.front().expansion.size();
        for (std::size_t j = 0; j < request.amplitudes.size(); ++j) {
            const std::string coordinate = "eta" + request.amplitudes[j];
            const YAML::Node& item = modes.second[j];
            claim(coordinate, "the modal coordinate of " + request.amplitudes[j], item);
            for (std::size_t k = 0; k < terms; ++k) claim(coordinate + std::to_string(k), "an unknown of the modal coordinate " + coordinate, item);
        }
        modes_ = std::move(request);
    }

    LeadingMode read_mode(const Entry& entry) {
        LeadingMode mode;
        mode.unknown = entry.first.Scalar();
        mode.coordinate = coordinate_led_by(entry.first);
        mode.where = at(entry.first);
        const std::string what = "leading." + mode.unknown;
        expect_map(entry, what);
        const bool oscillator = find(entry.second, "oscillator").has_value();
        if (oscillator == find(entry.second, "rotor").has_value())
            fail(entry.second, what + " needs exactly one of oscillator: <frequency> or rotor: <rate name>");
        if (oscillator) read_oscillator(entry, what, mode);
        else read_rotor(entry, what, mode);
        return mode;
    }

    std::string coordinate_led_by(const YAML::Node& key) const {
        const std::string& unknown = key.Scalar();
        for (const auto& coordinate : spec_.coordinates) {
            if (coordinate.expansion.front().unknown == unknown) return coordinate.name;
            for (const auto& term : coordinate.expansion)
                if (term.unknown == unknown)
                    fail(key, "'" + unknown + "' is not the leading unknown of " + coordinate.name + " (that is " +
                                  coordinate.expansion.front().unknown + ", the lowest power of " + spec_.small_name + ")");
        }
        fail(key, "'" + unknown + "' is a leading unknown missing from the expansion (no coordinate's expansion starts with it)");
    }

    void read_oscillator(const Entry& entry, const std::string& what, LeadingMode& mode) {
        check_keys(entry.second, {"oscillator", "amplitude"}, what);
        mode.kind = ModeKind::oscillator;
        mode.frequency = frequency(*find(entry.second, "oscillator"), "the frequency of " + mode.unknown);
        mode.amplitude = amplitude(require(entry.second, "amplitude", what), mode.unknown);
    }

    void read_rotor(const Entry& entry, const std::string& what, LeadingMode& mode) {
        check_keys(entry.second, {"rotor", "initial", "phase"}, what);
        mode.kind = ModeKind::rotor;
        mode.frequency = 0;
        mode.amplitude = amplitude(*find(entry.second, "rotor"), mode.unknown);
        auto phase = find(entry.second, "phase");
        if (phase) mode.phase = amplitude(*phase, mode.unknown);
        auto initial = find(entry.second, "initial");
        if (!initial) {
            if (phase) fail(phase->second, what + ".phase needs `initial` (the order-one rate the phase drifts from)");
            return;
        }
        expect_map(*initial, what + ".initial");
        check_keys(initial->second, {"value", "rate"}, what + ".initial");
        RotorInitial start;
        start.value = number(require(initial->second, "value", what + ".initial"), what + ".initial.value");
        const Entry rate = require(initial->second, "rate", what + ".initial");
        const numeric r = rational(rate, what + ".initial.rate", "a nonzero rational number");
        if (r.is_zero()) fail(rate.second, what + ".initial.rate must be nonzero (a rotor that does not turn is an oscillator)");
        start.rate = r;
        mode.initial = start;
    }

    std::string amplitude(const Entry& entry, const std::string& unknown) {
        const std::string name = scalar(entry, "the amplitude of " + unknown);
        claim(name, "the amplitude of " + unknown, entry.second);
        return name;
    }

    // --- analysis

    void read_analysis(const YAML::Node& node) {
        if (node.IsNull()) return;
        if (!node.IsMap()) fail(node, "analysis must be a map, got " + kind(node));
        check_keys(node, {"tongue"}, "analysis");
        auto tongue = find(node, "tongue");
        if (!tongue) return;
        if (tongue->second.IsSequence()) {
            for (const auto& item : tongue->second) spec_.tongues.push_back(read_tongue({tongue->first, item}));
            return;
        }
        spec_.tongues.push_back(read_tongue(*tongue));
    }

    TongueRequest read_tongue(const Entry& entry) {
        expect_map(entry, "analysis.tongue");
        check_keys(entry.second, {"parameter", "about"}, "analysis.tongue");
        TongueRequest tongue;
        tongue.where = at(entry.second);
        const Entry parameter = require(entry.second, "parameter", "analysis.tongue");
        tongue.parameter = scalar(parameter, "analysis.tongue.parameter");
        if (std::find(spec_.parameters.begin(), spec_.parameters.end(), tongue.parameter) == spec_.parameters.end())
            fail(parameter.second, "tongue parameter '" + tongue.parameter + "' is not one of the parameters (" + join(spec_.parameters) + ")");
        auto about = find(entry.second, "about");
        if (!about) return tongue;
        expect_map(*about, "analysis.tongue.about");
        for (const auto& item : about->second) {
            const std::string& name = item.first.Scalar();
            if (!is_amplitude(name)) fail(item.first, "'" + name + "' in analysis.tongue.about is not an amplitude of leading");
            tongue.about[name] = number({item.first, item.second}, "analysis.tongue.about." + name);
        }
        return tongue;
    }

    [[nodiscard]] bool is_amplitude(const std::string& name) const {
        if (modes_ && std::find(modes_->amplitudes.begin(), modes_->amplitudes.end(), name) != modes_->amplitudes.end()) return true;
        return std::any_of(spec_.leading.begin(), spec_.leading.end(), [&](const LeadingMode& m) { return m.amplitude == name; });
    }

    // --- certify

    void read_certify(const YAML::Node& node) {
        if (!node.IsMap()) fail(node, "certify must be a map, got " + kind(node));
        check_keys(node, {"parameters", "initial", "eps", "horizon", "tolerance"}, "certify");
        CertifyRequest request;
        request.where = at(node);
        read_certify_parameters(node, request);
        read_certify_initial(require(node, "initial", "certify"), request);
        const Entry eps = require(node, "eps", "certify");
        request.eps_where = at(eps.second);
        read_certify_eps(eps, request);
        const Entry horizon = require(node, "horizon", "certify");
        request.horizon_where = at(horizon.second);
        request.horizon = positive_double(horizon, "certify.horizon");
        if (const auto tolerance = find(node, "tolerance")) {
            request.tolerance_where = at(tolerance->second);
            request.tolerance = positive_double(*tolerance, "certify.tolerance");
            if (*request.tolerance > 1) fail(tolerance->second, "certify.tolerance (the largest error with the phase, relative to the slow amplitude) must be at most 1, got '" + tolerance->second.Scalar() + "'");
        }
        spec_.certify = std::move(request);
    }

    [[nodiscard]] ExprRules eps_rules() const {
        ExprRules rules = base_rules({spec_.small_name}, {"sqrt", "sin", "cos", "exp"});
        rules.allow_pi = true;
        return rules;
    }

    void read_certify_parameters(const YAML::Node& node, CertifyRequest& request) const {
        auto parameters = find(node, "parameters");
        if (parameters && !parameters->second.IsNull()) {
            expect_map(*parameters, "certify.parameters");
            for (const auto& item : parameters->second) {
                const std::string& name = item.first.Scalar();
                if (std::find(spec_.parameters.begin(), spec_.parameters.end(), name) == spec_.parameters.end())
                    fail(item.first, "'" + name + "' in certify.parameters is not one of the parameters (" + join(spec_.parameters) + ")");
                request.parameters[name] = expression({item.first, item.second}, eps_rules(), "certify.parameters." + name).value;
            }
        }
        for (const auto& name : spec_.parameters)
            if (request.parameters.count(name) == 0) fail(parameters ? parameters->first : node, "certify.parameters has no value for '" + name + "'");
    }

    void read_certify_initial(const Entry& initial, CertifyRequest& request) const {
        expect_map(initial, "certify.initial");
        for (const auto& item : initial.second) {
            const std::string& name = item.first.Scalar();
            if (!spec_.symbols.contains(name) || std::none_of(spec_.coordinates.begin(), spec_.coordinates.end(), [&](const Coordinate& c) { return c.name == name; }))
                fail(item.first, "'" + name + "' in certify.initial is not a coordinate");
            const std::string what = "certify.initial." + name;
            const Entry entry{item.first, item.second};
            expect_map(entry, what);
            check_keys(item.second, {"value", "rate"}, what);
            InitialCondition condition;
            condition.value = expression(require(item.second, "value", what), eps_rules(), what + ".value").value;
            condition.rate = expression(require(item.second, "rate", what), eps_rules(), what + ".rate").value;
            request.initial[name] = condition;
        }
        for (const auto& coordinate : spec_.coordinates)
            if (request.initial.count(coordinate.name) == 0) fail(initial.first, "certify.initial has no entry for '" + coordinate.name + "'");
    }

    void read_certify_eps(const Entry& entry, CertifyRequest& request) const {
        expect_list(entry, "certify.eps");
        for (const auto& item : entry.second) {
            const double eps = positive_double({entry.first, item}, "each value of certify.eps");
            if (eps >= 1) fail(item, "certify.eps values must be small (below 1), got '" + item.Scalar() + "'");
            if (std::find(request.eps.begin(), request.eps.end(), eps) != request.eps.end()) fail(item, "certify.eps lists " + item.Scalar() + " twice");
            request.eps.push_back(eps);
        }
        if (request.eps.size() < 2) fail(entry.first, "certify.eps needs at least two values to fit an order");
    }

    std::string text_;
    Spec spec_;
    std::map<std::string, std::string> roles_;  // name -> what it names, to catch clashes
    mutable std::map<std::string, GiNaC::realsymbol> accelerations_;  // coordinate -> diff(q,t,2) while reading
    std::optional<InputError> coupled_inertia_;  // an order-one mass matrix that couples the oscillators of `leading`
    std::optional<normal_modes::ModeRequest> modes_;  // leading: {modes: [...]}
};

}  // namespace

Spec parse_spec(const std::string& yaml_text, const std::string& file) {
    try {
        Spec spec = Loader(yaml_text, file).run();
        spec.text = yaml_text;
        return spec;
    } catch (const InputError&) {
        throw;
    } catch (const EngineError&) {  // a self-check of the modal rewrite (symbolic/spec/normal_modes.cpp): exit 3
        throw;
    } catch (const YAML::Exception& e) {
        throw InputError(yaml::location(file, e.mark), "YAML: " + e.msg);
    } catch (const std::exception& e) {
        throw InputError({file, 0, 0}, std::string("cannot read the spec: ") + e.what());
    }
}

Spec load_spec(const std::filesystem::path& path) {
    return parse_spec(yaml::read_input(path, "a spec file"), path.string());
}

}  // namespace secular
