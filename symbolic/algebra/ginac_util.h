// Small GiNaC helpers the symbolic modules share.
#pragma once

#include "symbolic/algebra/canonical_order.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace secular {

// An expression in GiNaC's default print syntax (`3/2*I*A^2*conjugate(A)`), its terms in the
// canonical order (symbolic/algebra/canonical_order.h).
inline std::string to_string(const GiNaC::ex& e) {
    install_canonical_printing();
    std::ostringstream os;
    os << GiNaC::dflt << e;
    return os.str();
}

// Whether e is a call of the GiNaC function `name` (sin, cos, exp, ...).
inline bool is_function(const GiNaC::ex& e, const char* name) {
    return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == name;
}

inline bool is_exp(const GiNaC::ex& e) { return is_function(e, "exp"); }

// The positions `index` gives the symbols that occur in e (index: symbol -> position, an
// ex_is_less map), sorted and without repeats. One traversal of e, where a has() per indexed
// symbol would traverse it once for each.
template <class Index>
std::vector<std::size_t> indices_in(const GiNaC::ex& e, const Index& index) {
    std::vector<std::size_t> out;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        if (auto found = index.find(*it); found != index.end()) out.push_back(found->second);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// The symbol called `name` in e (a parameter by its spec name), if e has one.
inline std::optional<GiNaC::ex> symbol_named(const GiNaC::ex& e, const std::string& name) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name() == name) return *it;
    }
    return std::nullopt;
}

// Splits arg = c*s + b with c free of s; false if arg is not linear in s.
inline bool linear_in(const GiNaC::ex& arg, const GiNaC::symbol& s, GiNaC::ex& c, GiNaC::ex& b) {
    const GiNaC::ex a = arg.expand();
    if (!a.diff(s, 2).expand().is_zero()) return false;
    c = a.diff(s).expand();
    if (c.has(s)) return false;
    b = a.subs(s == 0).expand();
    return true;
}

// GiNaC's parser is recursive descent: each '(' and each unary sign costs stack, and from
// about 7800 levels it overflows the default 8 MiB stack (SIGSEGV). Texts are checked against
// this limit before they are parsed; no expression a user writes comes near it.
inline constexpr int max_expression_nesting = 500;

// The deepest nesting of a text: open parentheses plus the run of unary signs at that point.
inline int expression_nesting(const std::string& text) {
    int depth = 0, deepest = 0, signs = 0;
    char previous = '(';  // the last non-blank character: a sign after it is unary
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
        if ((c == '-' || c == '+') && (previous == '(' || previous == '-' || previous == '+' || previous == '*' ||
                                       previous == '/' || previous == '^' || previous == ',' || previous == '=' ||
                                       previous == '<' || previous == '>')) {
            ++signs;
        } else if (c == '(') {
            ++depth;
        } else {
            signs = 0;
            if (c == ')') --depth;
        }
        deepest = std::max(deepest, depth + signs);
        previous = c;
    }
    return deepest;
}

// Powers beyond a hundred are no weakly nonlinear oscillator's, and they cost without bound:
// u^1001 took minutes in codegen, eps^(2^64+1) overflowed the stack of GiNaC's C printer and
// u^(-1e308) the engine. Spec expressions are checked against this limit when they are read.
inline constexpr int max_exponent = 100;

// The first power in e whose exponent is a number beyond limit in size (numerator or
// denominator), if any. Symbolic exponents are left to the caller's other checks.
inline std::optional<GiNaC::ex> oversized_power(const GiNaC::ex& e, int limit = max_exponent) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::power>(*it) || !GiNaC::is_a<GiNaC::numeric>(it->op(1))) continue;
        const GiNaC::numeric p = GiNaC::ex_to<GiNaC::numeric>(it->op(1));
        if (!p.is_rational() || GiNaC::abs(p.numer()) > limit || p.denom() > limit) return *it;
    }
    return std::nullopt;
}

// A number for a message: itself when short, its size otherwise (an exponent of 309 digits).
inline std::string short_number(const GiNaC::ex& n) {
    std::ostringstream os;
    os << n;
    const std::string text = os.str();
    return text.size() <= 24 ? text : "a number of " + std::to_string(text.size()) + " characters";
}

}  // namespace secular
