// A canonical order of the terms of sums and the factors of products, for everything printed.
//
// GiNaC (1.8, Debian's) orders the operands of `add` and `mul` by hashes seeded with the
// addresses of type names (ginac/hash_seed.h), so its printed order follows the load address
// of libginac and the layout of the binary: another run, or another build, printed the same
// expression in another order. Here the order is defined on structure and names alone:
//
// - the terms of a sum by their total degree in the symbols (constants first), then their
//   factors compared one by one;
// - the factors of a product by base (numbers, constants, symbols by name, sums, functions by
//   name and arguments, then anything else), then exponent; numbers by value.
//
// Installing it (done once, before main, by this module's own initialiser) replaces GiNaC's
// print methods of `add` and `mul` for the default, LaTeX and C contexts by copies of GiNaC's
// own (same signs, coefficients, denominators and parentheses) that take the operands in this
// order; other contexts (symbolic/print/export_printers.cpp) take theirs from canonical_operands.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace secular {

// Negative, zero or positive as a comes before, with, or after b. Layout-independent; 0 only
// for expressions that print the same (distinct symbols of one name and domain).
int canonical_compare(const GiNaC::ex& a, const GiNaC::ex& b);

// The order of the terms of a sum (canonical_compare) and of the factors of a product.
int compare_terms(const GiNaC::ex& a, const GiNaC::ex& b);
int compare_factors(const GiNaC::ex& a, const GiNaC::ex& b);

struct canonical_less {
    bool operator()(const GiNaC::ex& a, const GiNaC::ex& b) const { return canonical_compare(a, b) < 0; }
};

// The operands of e as they print: the terms of a sum in term order (its number first), the
// factors of a product in factor order (its number first), other expressions' as they are.
std::vector<GiNaC::ex> canonical_operands(const GiNaC::ex& e);

// The sign of the number of e's last term in canonical order (of e itself when it is not a
// sum): -1, or 1 (also for no number). normal(), factor() and numer() leave the overall sign of
// what they return to GiNaC's hash order; e and -e are told apart by this.
int canonical_sign(const GiNaC::ex& e);

// Sorts expressions in canonical order (the entries of a list built from a set or a map keyed
// by GiNaC's ex_is_less, whose order is the hashes').
void canonical_sort(std::vector<GiNaC::ex>& v);

// Registers the print methods (idempotent; also run before main). Returns true.
bool install_canonical_printing();

// For tests: while one lives, GiNaC's own print methods of add and mul are back (its own,
// hash-based order), to compare formatting and show the order depends on the layout.
class GinacOrderForTesting {
public:
    GinacOrderForTesting();
    ~GinacOrderForTesting();
    GinacOrderForTesting(const GinacOrderForTesting&) = delete;
    GinacOrderForTesting& operator=(const GinacOrderForTesting&) = delete;
};

// For tests: while one lives, the canonical print methods take the operands in GiNaC's own
// order, so that their output must equal GiNaC's byte for byte (the formatting is GiNaC's).
class StoredOrderForTesting {
public:
    StoredOrderForTesting();
    ~StoredOrderForTesting();
    StoredOrderForTesting(const StoredOrderForTesting&) = delete;
    StoredOrderForTesting& operator=(const StoredOrderForTesting&) = delete;
};

}  // namespace secular
