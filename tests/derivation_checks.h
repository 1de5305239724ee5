// Small helpers shared by the engine tests (test_engine, test_textbook, test_sympy_crosscheck):
// derive a spec, parse an expected expression in its symbols, compare exactly.
#pragma once

#include "symbolic/algebra/expression_reader.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace secular::test {

inline std::string source_path(const std::string& relative) {
    return std::string(SECULAR_SOURCE_DIR) + "/" + relative;
}

// A spec and what the engine derived from it, with the names an expected expression may use.
struct Derived {
    Spec spec;
    Derivation derivation;
    GiNaC::symtab symbols;  // amplitudes (conjugate(A) written literally), parameters, T0.., epsilon
};

inline GiNaC::symtab symbols_of(const Spec& spec, const Derivation& derivation) {
    GiNaC::symtab table;
    for (const auto& amplitude : derivation.amplitudes) table[amplitude.name] = amplitude.symbol;
    for (const auto& name : spec.parameters) table[name] = spec.symbols.at(name);
    for (const auto& T : derivation.timescales) table[GiNaC::ex_to<GiNaC::symbol>(T).get_name()] = T;
    table[spec.small_name] = derivation.small;
    return table;
}

inline Derived derive_spec(Spec spec) {
    Derivation derivation = derive(spec);
    GiNaC::symtab symbols = symbols_of(spec, derivation);
    return {std::move(spec), std::move(derivation), std::move(symbols)};
}

inline Derived derive_file(const std::string& relative) { return derive_spec(load_spec(source_path(relative))); }

inline Derived derive_text(const std::string& yaml) { return derive_spec(parse_spec(yaml, "inline.yaml")); }

// Strict: a name missing from the table is an error, not a fresh symbol.
inline GiNaC::ex parse(const std::string& text, const GiNaC::symtab& symbols) { return read_expression(text, symbols); }

inline std::string str(const GiNaC::ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
}

// Exact comparison, (derived - expected).expand() == 0; a failure prints both and the difference.
inline ::testing::AssertionResult same_expression(const GiNaC::ex& derived, const GiNaC::ex& expected) {
    const GiNaC::ex difference = (derived - expected).expand();
    if (difference.is_zero()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\n  derived:    " << derived << "\n  expected:   " << expected
                                         << "\n  difference: " << difference;
}

// The equation dA/dTk, or a failure listing the equations that were derived.
inline ::testing::AssertionResult has_equation(const Derivation& d, const std::string& amplitude, int timescale) {
    if (d.equation(amplitude, timescale)) return ::testing::AssertionSuccess();
    auto failure = ::testing::AssertionFailure();
    failure << "no equation d" << amplitude << "/dT" << timescale << " in " << d.name << "; derived:";
    for (const auto& eq : d.equations) failure << "\n  d" << eq.amplitude << "/dT" << eq.timescale << " = " << eq.rhs;
    return failure;
}

inline const Correction* find_correction(const Derivation& d, const std::string& unknown) {
    for (const auto& c : d.corrections) {
        if (c.unknown == unknown) return &c;
    }
    return nullptr;
}

}  // namespace secular::test
