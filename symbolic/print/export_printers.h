// Output for the systems researchers work in: SymPy, Mathematica and Maple.
//
// Expressions go through GiNaC print contexts of our own (print_sympy, print_mathematica,
// print_maple; print methods registered for add, mul, power, numeric, symbol, constant and
// the functions), so that `conjugate(A)*exp(I*T0)` prints `conjugate(A)*exp(I*T0)`,
// `Conjugate[A] Exp[I T0]` and `conjugate(A)*exp(I*T0)` with each system's own rationals,
// powers and brackets. A derivation or an analysis is first gathered into an ExportDocument
// (sections of equations, assignments, intervals and records), which each format writes as a
// complete file that loads as it is: a Python script defining the symbols and `sympy.Eq`
// objects, a Mathematica file of lists of equations and rules, a Maple file of assignments.
#pragma once

#include "symbolic/engine/derivation.h"

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace secular {

enum class ExportFormat { sympy, mathematica, maple };

// "sympy", "mathematica", "maple"; none for any other name.
std::optional<ExportFormat> export_format_named(const std::string& name);

// The common context of the three formats: the print methods are registered once, for it,
// and read `format` to choose the spelling. Constructing one registers them.
class print_export : public GiNaC::print_dflt {
    GINAC_DECLARE_PRINT_CONTEXT(print_export, GiNaC::print_dflt)
public:
    print_export(std::ostream& os, ExportFormat f);
    ExportFormat format = ExportFormat::sympy;
    // A document's spelling of its symbols (export_symbols); export_name() for the others.
    const std::map<std::string, std::string>* names = nullptr;
};

class print_sympy : public print_export {
    GINAC_DECLARE_PRINT_CONTEXT(print_sympy, print_export)
public:
    explicit print_sympy(std::ostream& os) : print_export(os, ExportFormat::sympy) {}
};

class print_mathematica : public print_export {
    GINAC_DECLARE_PRINT_CONTEXT(print_mathematica, print_export)
public:
    explicit print_mathematica(std::ostream& os) : print_export(os, ExportFormat::mathematica) {}
};

class print_maple : public print_export {
    GINAC_DECLARE_PRINT_CONTEXT(print_maple, print_export)
public:
    explicit print_maple(std::ostream& os) : print_export(os, ExportFormat::maple) {}
};

// One expression in a format's syntax.
std::string to_export_string(const GiNaC::ex& e, ExportFormat format, const std::map<std::string, std::string>* names = nullptr);
// How a symbol name is written: a Python identifier for SymPy (`lambda` -> `lambda_`), no
// underscore and no clash with a built-in for Mathematica (`R_A` -> `RA`, `N` -> `N$`), no
// protected name for Maple (`gamma` -> `gamma_`).
std::string export_name(const std::string& name, ExportFormat format);

// A value inside a record: an expression, or what the JSON carries beside expressions (a
// name, a classification, a stability that may be unknown, a count, lists and nested records),
// so that an exported fixed point or response holds every key of its JSON entry.
struct ExportValue {
    enum class Kind {
        expression,
        nonnegative,  // expression >= 0 (an existence condition)
        text,
        boolean,
        null,         // unknown (a stability that depends on the parameters), or absent
        integer,
        list,
        record,
    };
    Kind kind = Kind::expression;
    GiNaC::ex expression;
    std::string text;
    bool flag = false;
    long integer = 0;
    std::vector<std::string> keys;    // record: one per item
    std::vector<ExportValue> items;   // list, record
    ExportValue() = default;
    ExportValue(const GiNaC::ex& e) : expression(e) {}  // NOLINT(google-explicit-constructor): records of expressions read as before
    static ExportValue of_text(std::string s);
    static ExportValue of_flag(std::optional<bool> b);  // none: null
    static ExportValue of_integer(long n);
    static ExportValue nonnegative_condition(const GiNaC::ex& e);
    static ExportValue list(std::vector<ExportValue> items);
    static ExportValue record(const std::vector<std::pair<std::string, ExportValue>>& items);
};

// One result of a document.
struct ExportEntry {
    enum class Kind {
        derivative,  // d variable / d time = value
        assignment,  // key = value (variable: the symbol named key, when there is one)
        equation,    // value = 0
        interval,    // value < variable < upper
        record,      // fields: key -> value
        value,       // data: any value (a section of one value, or a list entry that is not an expression)
    };
    Kind kind = Kind::assignment;
    std::string key;     // the entry's name in a keyed section; `about` of an interval
    GiNaC::ex variable;  // derivative, interval; assignment: optional symbol
    GiNaC::ex time;      // derivative
    GiNaC::ex value;
    GiNaC::ex upper;     // interval
    std::vector<std::pair<std::string, ExportValue>> fields;  // record; interval: the JSON's other keys
    ExportValue data;                                         // value
};

struct ExportSection {
    std::string name;    // snake_case, as the JSON key it mirrors: amplitude_equations
    bool keyed = false;  // by entry key (dict, rules), else a list
    std::vector<ExportEntry> entries;
    bool single = false;  // one value (its one entry's), not a list: timescale = T1
};

struct ExportDocument {
    std::string title;    // the first comment line
    std::string command;  // what produced it, for the second comment line
    std::vector<ExportSection> sections;
};

// A symbol of a document: its name, how the format writes it, whether it is real.
struct ExportSymbol {
    std::string name;
    std::string identifier;
    bool real = false;
};
std::vector<ExportSymbol> export_symbols(const ExportDocument& document, ExportFormat format);

// amplitude_equations (dA/dTk = rhs, in the JSON's order), rotor_rates, corrections and
// leading, keyed by unknown.
ExportDocument export_document(const Derivation& derivation);

// The complete file.
std::string format_export(const ExportDocument& document, ExportFormat format);

}  // namespace secular
