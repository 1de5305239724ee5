// Reading an expression from text: the one place where GiNaC's parser is called.
//
// GiNaC's parser reads a unary sign after an operator as applying to the whole rest of
// the expression: `a^-b*c` is a^(-b*c), `x*-1+y` is x*(y-1), `a/-b*c` is a/(b*c) (it parses
// "-..." as "0 - ..." at the lowest precedence). read_expression() first groups each such sign
// with the operand it belongs to, as SymPy, Mathematica and Maple read it: `a^-b*c` is
// a^(-b)*c, `-a^2` is -(a^2), `a*-b^2` is a*(-(b^2)), `2^-x^2` is refused (a^-b^c, like
// a^b^c, is ambiguous). Callers rewrite their own syntax (diff(q,t), decimals) before.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace secular {

// `text` with each unary sign run and its operand in parentheses (a^-b*c -> a^(-b)*c).
// Throws GiNaC::parse_error (column: 1-based in text) for a^b^c or a^-b^c.
std::string group_unary_signs(const std::string& text);

// The expression of `text`, symbols strictly from `symbols` (another name is a parse error),
// functions from `functions`. Throws GiNaC::parse_error on a syntax problem or a nesting
// deeper than max_expression_nesting (ginac_util.h), and whatever GiNaC's evaluation throws
// (pole_error for 1/0, ...).
GiNaC::ex read_expression(const std::string& text, const GiNaC::symtab& symbols,
                          const GiNaC::prototype_table& functions = GiNaC::get_default_reader());

// The same, but a name not in `symbols` becomes a new symbol, added to it (tests that read
// printed output back: the same name is then the same symbol in every expression read).
GiNaC::ex read_expression_adding(const std::string& text, GiNaC::symtab& symbols);

}  // namespace secular
