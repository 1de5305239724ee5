#include "symbolic/print/export_printers.h"

#include "symbolic/algebra/canonical_order.h"
#include "symbolic/algebra/ginac_util.h"  // to_string

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace secular {

GINAC_IMPLEMENT_PRINT_CONTEXT(print_export, GiNaC::print_dflt)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_sympy, print_export)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_mathematica, print_export)
GINAC_IMPLEMENT_PRINT_CONTEXT(print_maple, print_export)

// The default constructors GINAC_DECLARE_PRINT_CONTEXT declares (GiNaC's registry needs them).
print_export::print_export() : print_dflt(std::cout) {}
print_sympy::print_sympy() : print_export(std::cout, ExportFormat::sympy) {}
print_mathematica::print_mathematica() : print_export(std::cout, ExportFormat::mathematica) {}
print_maple::print_maple() : print_export(std::cout, ExportFormat::maple) {}

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// GiNaC's precedences (add.h, mul.h, power.h): a child is parenthesized when its own
// precedence is not above the level its parent prints it at.
constexpr unsigned add_level = 40;
constexpr unsigned mul_level = 50;
constexpr unsigned power_level = 60;
constexpr unsigned atom_level = 70;

const print_export& context(const GiNaC::print_context& c) { return dynamic_cast<const print_export&>(c); }

bool sympy(const print_export& c) { return c.format == ExportFormat::sympy; }
bool mathematica(const print_export& c) { return c.format == ExportFormat::mathematica; }

const char* times(const print_export& c) { return mathematica(c) ? " " : "*"; }
const char* open(const print_export& c) { return mathematica(c) ? "[" : "("; }
const char* close(const print_export& c) { return mathematica(c) ? "]" : ")"; }

// ---- numbers ----------------------------------------------------------------------------

// A real number as text and its precedence: Rational(3, 2) is an atom for SymPy (Python's
// 3/2 would be the float 1.5), 3/2 a quotient elsewhere; floats with 17 digits, exponents
// written 1.5*^-10 in Mathematica.
std::pair<std::string, unsigned> real_text(const numeric& r, const print_export& c) {
    std::ostringstream os;
    unsigned level = atom_level;
    if (r.is_integer()) {
        os << r;
    } else if (r.is_rational()) {
        if (sympy(c)) {
            os << "Rational(" << r.numer() << ", " << r.denom() << ")";
        } else {
            os << r.numer() << "/" << r.denom();
            level = mul_level;
        }
    } else {
        std::array<char, 40> buffer{};
        std::snprintf(buffer.data(), buffer.size(), "%.17g", r.to_double());
        std::string s = buffer.data();
        if (s.find('.') == std::string::npos) {  // a float stays a float: 1e-10 -> 1.0e-10, 2 -> 2.0
            const auto e = s.find('e');
            s.insert(e == std::string::npos ? s.size() : e, ".0");
        }
        if (mathematica(c)) {
            const auto e = s.find('e');
            if (e != std::string::npos) s = s.substr(0, e) + "*^" + s.substr(e + 1);
        }
        os << s;
    }
    if (r.is_negative() && !(sympy(c) && r.is_rational() && !r.is_integer())) level = add_level;
    return {os.str(), level};
}

// A number as a coefficient written in front of a product: `Rational(3, 2)*I`, `3/2 I`.
std::pair<std::string, unsigned> number_text(const numeric& n, const print_export& c) {
    if (n.is_real()) return real_text(n, c);
    const std::string unit = "I";
    if (n.real().is_zero()) {
        const numeric im = n.imag();
        if (im.is_equal(1)) return {unit, atom_level};
        if (im.is_equal(-1)) return {"-" + unit, add_level};
        const auto [text, level] = real_text(abs(im), c);
        return {(im.is_negative() ? "-" : "") + text + times(c) + unit, im.is_negative() ? add_level : mul_level};
    }
    // a + b*I: a sum
    const auto re = real_text(n.real(), c);
    const auto im = number_text(n.imag() * GiNaC::I, c);
    const bool minus = im.first.front() == '-';
    return {re.first + (minus ? " - " + im.first.substr(1) : " + " + im.first), add_level};
}

void print_numeric(const numeric& n, const GiNaC::print_context& pc, unsigned level) {
    const print_export& c = context(pc);
    const auto [text, own] = number_text(n, c);
    if (own <= level) {
        c.s << "(" << text << ")";
    } else {
        c.s << text;
    }
}

// ---- names ------------------------------------------------------------------------------

const std::set<std::string>& python_reserved() {
    // Python's keywords, and the names the SymPy file imports (a symbol must not shadow them).
    static const std::set<std::string> names = {
        "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue", "def", "del",
        "elif", "else", "except", "finally", "for", "from", "global", "if", "import", "in", "is", "lambda", "nonlocal",
        "not", "or", "pass", "raise", "return", "try", "while", "with", "yield",
        // imported
        "Derivative", "Eq", "I", "Rational", "Symbol", "O", "pi", "EulerGamma", "Catalan", "sqrt", "exp", "log", "sin",
        "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "Abs", "conjugate",
        "re", "im", "And", "Float", "sign", "Ge",
        // the file's own variables (sections)
        "amplitude_equations", "corrections", "fixed_points", "frequency_response", "invariants", "leading",
        "limit_cycles", "real_states", "rotor_rates", "tongues", "timescale", "notes", "rotating_frame", "unsolved",
        "reconstituted", "invariant_origins", "real_states_polar", "reduced", "reduced_chi_equations",
        "reduced_theta_coefficients", "fixed_points_skipped", "flow", "autonomous", "polar"};
    return names;
}

const std::set<std::string>& mathematica_reserved() {
    // One-letter built-ins (protected) and capitalized names a physicist might choose.
    static const std::set<std::string> names = {
        "C", "D", "E", "I", "K", "N", "O", "Pi", "Gamma", "Beta", "Zeta", "Re", "Im", "Abs", "Exp", "Log", "Sin", "Cos",
        "Tan", "Sqrt", "Det", "Tr",
        // what the file itself writes: functions, and its variables (sections)
        "Dt", "Conjugate", "ArcSin", "ArcCos", "ArcTan", "Sinh", "Cosh", "Tanh", "ArcSinh", "ArcCosh", "ArcTanh",
        "Sign", "EulerGamma", "Catalan", "realSymbols", "amplitudeEquations", "corrections", "fixedPoints",
        "frequencyResponse", "invariants", "leading", "limitCycles", "realStates", "rotorRates", "tongues", "True",
        "False", "Null", "timescale", "notes", "rotatingFrame", "unsolved", "reconstituted", "invariantOrigins",
        "realStatesPolar", "reduced", "reducedChiEquations", "reducedThetaCoefficients", "fixedPointsSkipped", "flow",
        "autonomous", "polar"};
    return names;
}

const std::set<std::string>& maple_reserved() {
    static const std::set<std::string> names = {
        "D", "I", "O", "Pi", "gamma", "Catalan", "Digits", "infinity", "exp", "sin", "cos", "sqrt", "ln", "log",
        "conjugate", "lambda", "true", "false", "FAIL", "NULL",
        // Maple's keywords
        "and", "assuming", "break", "by", "catch", "description", "do", "done", "elif", "else", "end", "error",
        "export", "fi", "finally", "for", "from", "global", "if", "implies", "in", "intersect", "local", "minus",
        "mod", "module", "next", "not", "od", "option", "options", "or", "proc", "quit", "read", "return", "save",
        "stop", "subset", "then", "to", "try", "union", "use", "uses", "while", "xor",
        // what the file itself writes: functions, and its variables (sections)
        "Diff", "And", "table", "Re", "Im", "abs", "csgn", "tan", "arcsin", "arccos", "arctan", "sinh", "cosh", "tanh",
        "arcsinh", "arccosh", "arctanh", "real_symbols", "amplitude_equations", "corrections", "fixed_points",
        "frequency_response", "invariants", "leading", "limit_cycles", "real_states", "rotor_rates", "tongues",
        "timescale", "notes", "rotating_frame", "unsolved", "reconstituted", "invariant_origins", "real_states_polar",
        "reduced", "reduced_chi_equations", "reduced_theta_coefficients", "fixed_points_skipped", "flow", "autonomous",
        "polar"};
    return names;
}

void print_symbol(const GiNaC::symbol& s, const GiNaC::print_context& pc, unsigned /*level*/) {
    const print_export& c = context(pc);
    if (c.names != nullptr) {
        if (auto it = c.names->find(s.get_name()); it != c.names->end()) {
            c.s << it->second;
            return;
        }
    }
    c.s << export_name(s.get_name(), c.format);
}

void print_constant(const GiNaC::constant& k, const GiNaC::print_context& pc, unsigned /*level*/) {
    const print_export& c = context(pc);
    const std::string name = to_string(k);  // Pi, Euler, Catalan
    if (name == "Pi") {
        c.s << (sympy(c) ? "pi" : "Pi");
    } else if (name == "Euler") {
        c.s << (c.format == ExportFormat::maple ? "gamma" : "EulerGamma");
    } else {
        c.s << name;
    }
}

// ---- sums, products, powers ---------------------------------------------------------------

// A term of a sum that reads with a minus in front: -3*A, -x, -2.
bool negative_term(const ex& t) {
    if (GiNaC::is_a<numeric>(t)) {
        const numeric& n = GiNaC::ex_to<numeric>(t);
        return n.is_real() ? n.is_negative() : n.real().is_zero() && n.imag().is_negative();
    }
    if (GiNaC::is_a<GiNaC::mul>(t)) {  // its number, if it has one, is its first canonical operand
        const ex first = canonical_operands(t).front();
        return GiNaC::is_a<numeric>(first) && negative_term(first);
    }
    return false;
}

void print_add(const GiNaC::add& a, const GiNaC::print_context& pc, unsigned level) {
    const print_export& c = context(pc);
    const bool parens = level >= add_level;
    if (parens) c.s << "(";
    const std::vector<ex> terms = canonical_operands(a);
    for (std::size_t i = 0; i < terms.size(); ++i) {
        const ex& t = terms[i];
        const bool minus = negative_term(t);
        if (i == 0) {
            if (minus) c.s << "-";
        } else {
            c.s << (minus ? " - " : " + ");
        }
        (minus ? -t : t).print(c, add_level);
    }
    if (parens) c.s << ")";
}

bool is_reciprocal(const ex& f) {
    return GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(1)) &&
           GiNaC::ex_to<numeric>(f.op(1)).is_real() && GiNaC::ex_to<numeric>(f.op(1)).is_negative();
}

// coefficient, factors, then `/denominator`: `Rational(3, 2)*I*A**2*conjugate(A)`,
// `3/2 I A^2 Conjugate[A]`, `k/(2*mu)`.
void print_mul(const GiNaC::mul& m, const GiNaC::print_context& pc, unsigned level) {
    const print_export& c = context(pc);
    numeric coefficient = 1;
    std::vector<ex> above, below;
    for (const ex& f : canonical_operands(m)) {
        if (GiNaC::is_a<numeric>(f)) {
            coefficient *= GiNaC::ex_to<numeric>(f);
        } else if (is_reciprocal(f)) {
            below.push_back(GiNaC::pow(f.op(0), -f.op(1)));
        } else {
            above.push_back(f);
        }
    }
    const bool minus = negative_term(coefficient);
    if (minus) coefficient = -coefficient;
    const bool parens = level >= (minus ? add_level : mul_level);
    if (parens) c.s << "(";
    if (minus) c.s << "-";
    bool first = true;
    if (!coefficient.is_equal(1) || above.empty()) {
        const auto [text, own] = number_text(coefficient, c);
        c.s << (own == add_level ? "(" + text + ")" : text);  // a + b*I
        first = false;
    }
    for (const auto& f : above) {
        if (!first) c.s << times(c);
        f.print(c, mul_level);
        first = false;
    }
    if (!below.empty()) {
        c.s << "/";
        if (below.size() > 1) c.s << "(";
        for (std::size_t i = 0; i < below.size(); ++i) {
            if (i > 0) c.s << times(c);
            below[i].print(c, below.size() > 1 ? mul_level : power_level - 1);
        }
        if (below.size() > 1) c.s << ")";
    }
    if (parens) c.s << ")";
}

void print_power(const GiNaC::power& p, const GiNaC::print_context& pc, unsigned level) {
    const print_export& c = context(pc);
    const ex base = p.op(0);
    const ex exponent = p.op(1);
    if (exponent.is_equal(GiNaC::numeric(1, 2))) {
        c.s << (mathematica(c) ? "Sqrt" : "sqrt") << open(c);
        base.print(c, 0);
        c.s << close(c);
        return;
    }
    if (is_reciprocal(p)) {  // 1/x^2 rather than x^(-2)
        const bool parens = level >= mul_level;
        if (parens) c.s << "(";
        c.s << "1/";
        GiNaC::pow(base, -exponent).print(c, power_level - 1);
        if (parens) c.s << ")";
        return;
    }
    const bool parens = level >= power_level;
    if (parens) c.s << "(";
    base.print(c, power_level);
    c.s << (sympy(c) ? "**" : "^");
    exponent.print(c, power_level);
    if (parens) c.s << ")";
}

// ---- functions ------------------------------------------------------------------------------

// GiNaC's one-argument functions and how each system spells them.
struct FunctionNames {
    const char* ginac;
    const char* sympy;
    const char* mathematica;
    const char* maple;
};
constexpr std::array<FunctionNames, 20> function_names{{
    {"exp", "exp", "Exp", "exp"},          {"log", "log", "Log", "ln"},
    {"sin", "sin", "Sin", "sin"},          {"cos", "cos", "Cos", "cos"},
    {"tan", "tan", "Tan", "tan"},          {"asin", "asin", "ArcSin", "arcsin"},
    {"acos", "acos", "ArcCos", "arccos"},  {"atan", "atan", "ArcTan", "arctan"},
    {"sinh", "sinh", "Sinh", "sinh"},      {"cosh", "cosh", "Cosh", "cosh"},
    {"tanh", "tanh", "Tanh", "tanh"},      {"asinh", "asinh", "ArcSinh", "arcsinh"},
    {"acosh", "acosh", "ArcCosh", "arccosh"}, {"atanh", "atanh", "ArcTanh", "arctanh"},
    {"abs", "Abs", "Abs", "abs"},          {"conjugate", "conjugate", "Conjugate", "conjugate"},
    {"real_part", "re", "Re", "Re"},       {"imag_part", "im", "Im", "Im"},
    {"Order", "O", "O", "O"},              {"csgn", "sign", "Sign", "csgn"},
}};

const char* function_name(const FunctionNames& f, ExportFormat format) {
    switch (format) {
        case ExportFormat::sympy: return f.sympy;
        case ExportFormat::mathematica: return f.mathematica;
        case ExportFormat::maple: return f.maple;
    }
    return f.ginac;
}

// Order(eps^3) is O[eps]^3 in Mathematica, O(eps**3) and O(eps^3) elsewhere.
bool print_order_mathematica(const ex& x, const print_export& c) {
    if (!mathematica(c)) return false;
    if (GiNaC::is_a<GiNaC::power>(x)) {
        c.s << "O[";
        x.op(0).print(c, 0);
        c.s << "]^";
        x.op(1).print(c, power_level);
    } else {
        c.s << "O[";
        x.print(c, 0);
        c.s << "]";
    }
    return true;
}

template <std::size_t K>
void print_function(const ex& x, const GiNaC::print_context& pc) {
    const print_export& c = context(pc);
    constexpr FunctionNames names = function_names[K];
    if (std::string(names.ginac) == "Order" && print_order_mathematica(x, c)) return;
    c.s << function_name(names, c.format) << open(c);
    x.print(c, 0);
    c.s << close(c);
}

// function::registered_functions() is protected: a derived class reaches the table to add a
// print method per context to GiNaC's own functions (function_options::print_func is public,
// but only reachable through the table).
struct FunctionTable : GiNaC::function {
    static GiNaC::function_options* find(const std::string& name) {
        for (auto& options : registered_functions()) {
            if (options.get_name() == name && options.get_nparams() == 1) return &options;
        }
        return nullptr;
    }
};

template <std::size_t... K>
void register_functions(std::index_sequence<K...> /*indices*/) {
    const auto one = [](const char* name, GiNaC::print_funcp_1 f) {
        if (GiNaC::function_options* options = FunctionTable::find(name)) options->print_func<print_export>(f);
    };
    (one(function_names[K].ginac, &print_function<K>), ...);
}

// pseries: its polynomial and its order term, `1 + eps + O(eps**2)`.
void print_pseries(const GiNaC::pseries& s, const GiNaC::print_context& pc, unsigned level) {
    const ex full = s.convert_to_poly(false);
    full.print(pc, level);
}

void register_printers() {
    GiNaC::set_print_func<numeric, print_export>(print_numeric);
    GiNaC::set_print_func<GiNaC::symbol, print_export>(print_symbol);
    GiNaC::set_print_func<GiNaC::constant, print_export>(print_constant);
    GiNaC::set_print_func<GiNaC::add, print_export>(print_add);
    GiNaC::set_print_func<GiNaC::mul, print_export>(print_mul);
    GiNaC::set_print_func<GiNaC::power, print_export>(print_power);
    GiNaC::set_print_func<GiNaC::pseries, print_export>(print_pseries);
    register_functions(std::make_index_sequence<function_names.size()>{});
}

}  // namespace

print_export::print_export(std::ostream& os, ExportFormat f) : print_dflt(os), format(f) {
    static std::once_flag once;
    std::call_once(once, register_printers);
}

std::optional<ExportFormat> export_format_named(const std::string& name) {
    if (name == "sympy") return ExportFormat::sympy;
    if (name == "mathematica") return ExportFormat::mathematica;
    if (name == "maple") return ExportFormat::maple;
    return std::nullopt;
}

std::string export_name(const std::string& name, ExportFormat format) {
    switch (format) {
        // A '_' more for a reserved name, and for a name that ends in '_' (lambda_ stays apart
        // from lambda, written lambda_): one-to-one without knowing the other names.
        case ExportFormat::sympy: return python_reserved().count(name) != 0 || (!name.empty() && name.back() == '_') ? name + "_" : name;
        case ExportFormat::mathematica: {
            std::string out;
            for (char ch : name) {
                if (ch != '_') out += ch;
            }
            return mathematica_reserved().count(out) != 0 ? out + "$" : out;
        }
        case ExportFormat::maple: return maple_reserved().count(name) != 0 || (!name.empty() && name.back() == '_') ? name + "_" : name;
    }
    return name;
}

std::string to_export_string(const GiNaC::ex& e, ExportFormat format, const std::map<std::string, std::string>* names) {
    std::ostringstream os;
    switch (format) {
        case ExportFormat::sympy: {
            print_sympy c(os);
            c.names = names;
            e.print(c);
            break;
        }
        case ExportFormat::mathematica: {
            print_mathematica c(os);
            c.names = names;
            e.print(c);
            break;
        }
        case ExportFormat::maple: {
            print_maple c(os);
            c.names = names;
            e.print(c);
            break;
        }
    }
    return os.str();
}

// ---- documents --------------------------------------------------------------------------

ExportValue ExportValue::of_text(std::string s) {
    ExportValue v;
    v.kind = Kind::text;
    v.text = std::move(s);
    return v;
}

ExportValue ExportValue::of_flag(std::optional<bool> b) {
    ExportValue v;
    v.kind = b ? Kind::boolean : Kind::null;
    v.flag = b.value_or(false);
    return v;
}

ExportValue ExportValue::of_integer(long n) {
    ExportValue v;
    v.kind = Kind::integer;
    v.integer = n;
    return v;
}

ExportValue ExportValue::nonnegative_condition(const GiNaC::ex& e) {
    ExportValue v(e);
    v.kind = Kind::nonnegative;
    return v;
}

ExportValue ExportValue::list(std::vector<ExportValue> items) {
    ExportValue v;
    v.kind = Kind::list;
    v.items = std::move(items);
    return v;
}

ExportValue ExportValue::record(const std::vector<std::pair<std::string, ExportValue>>& items) {
    ExportValue v;
    v.kind = Kind::record;
    for (const auto& [key, value] : items) {
        v.keys.push_back(key);
        v.items.push_back(value);
    }
    return v;
}

namespace {

void collect_symbols(const ex& e, std::map<std::string, bool>& symbols) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        const auto& s = GiNaC::ex_to<GiNaC::symbol>(*it);
        // realsymbol and possymbol: real (GiNaC's conjugate leaves them alone).
        const bool real = s.get_domain() != GiNaC::domain::complex;
        symbols.emplace(s.get_name(), real);
    }
}

void collect_symbols(const ExportValue& v, std::map<std::string, bool>& symbols) {
    collect_symbols(v.expression, symbols);
    for (const auto& item : v.items) collect_symbols(item, symbols);
}

}  // namespace

std::vector<ExportSymbol> export_symbols(const ExportDocument& d, ExportFormat format) {
    std::map<std::string, bool> symbols;
    for (const auto& section : d.sections) {
        for (const auto& entry : section.entries) {
            for (const ex* e : {&entry.variable, &entry.time, &entry.value, &entry.upper}) collect_symbols(*e, symbols);
            for (const auto& field : entry.fields) collect_symbols(field.second, symbols);
            collect_symbols(entry.data, symbols);
        }
    }
    // Mathematica drops underscores: R_A and RA would both be RA; a later one gets a $n.
    std::vector<ExportSymbol> out;
    std::set<std::string> used;
    for (const auto& [name, real] : symbols) {
        std::string id = export_name(name, format);
        for (int n = 1; !used.insert(id).second; ++n) id = export_name(name, format) + "$" + std::to_string(n);
        out.push_back({name, id, real});
    }
    return out;
}

namespace {

// The symbol of a slow time: the derivation's own when it declares it, else a real one of
// that name (it prints the same).
ex timescale_symbol(const Derivation& d, int k) {
    const std::string name = "T" + std::to_string(k);
    for (const auto& t : d.timescales) {
        if (GiNaC::is_a<GiNaC::symbol>(t) && GiNaC::ex_to<GiNaC::symbol>(t).get_name() == name) return t;
    }
    return GiNaC::realsymbol(name);
}

ex amplitude_symbol(const Derivation& d, const std::string& name) {
    for (const auto& a : d.amplitudes) {
        if (a.name == name && !a.symbol.is_zero()) return a.symbol;
    }
    return GiNaC::symbol(name);
}

ExportEntry assignment(const std::string& key, const ex& value) {
    ExportEntry e;
    e.kind = ExportEntry::Kind::assignment;
    e.key = key;
    e.variable = GiNaC::symbol(key);
    e.value = value;
    return e;
}

}  // namespace

ExportDocument export_document(const Derivation& d) {
    ExportDocument doc;
    doc.title = d.title.empty() ? d.name : d.name + ": " + d.title;
    doc.command = "secular derive";
    ExportSection equations{"amplitude_equations", false, {}};
    for (const auto& eq : d.equations) {
        ExportEntry e;
        e.kind = ExportEntry::Kind::derivative;
        e.key = eq.amplitude;
        e.variable = amplitude_symbol(d, eq.amplitude);
        e.time = timescale_symbol(d, eq.timescale);
        e.value = eq.rhs;
        equations.entries.push_back(e);
    }
    ExportSection rotors{"rotor_rates", true, {}};
    for (const auto& r : d.rotor_rates) {
        ExportEntry e = assignment(r.amplitude, r.expansion);
        // "Theta_T2(0)", a rate at T = 0: a key, not a symbol.
        if (r.amplitude.find('(') != std::string::npos) e.variable = 0;
        rotors.entries.push_back(e);
    }
    ExportSection corrections{"corrections", true, {}};
    for (const auto& c : d.corrections) corrections.entries.push_back(assignment(c.unknown, c.value));
    ExportSection leading{"leading", true, {}};
    for (const auto& [unknown, value] : d.leading_solutions) leading.entries.push_back(assignment(unknown, value));
    doc.sections = {equations, rotors, corrections, leading};
    return doc;
}

namespace {

#ifdef SECULAR_VERSION
constexpr const char* tool_version = SECULAR_VERSION;
#else
constexpr const char* tool_version = "0.1.0";
#endif

// A format with the document's spelling of its symbols (export_symbols).
struct Style {
    ExportFormat format;
    std::map<std::string, std::string> names;
    operator ExportFormat() const { return format; }  // NOLINT: quoted() and comment() take the format
};

Style style_of(const ExportDocument& d, ExportFormat f) {
    Style s{f, {}};
    for (const auto& sym : export_symbols(d, f)) s.names[sym.name] = sym.identifier;
    return s;
}

std::string expr(const ex& e, const Style& f) { return to_export_string(e, f.format, &f.names); }

// A string literal of each language (names and notes hold no quotes or backslashes, but the
// escapes keep the file loadable if one ever does).
std::string quoted(const std::string& s, ExportFormat f) {
    const char q = f == ExportFormat::sympy ? '\'' : '"';
    std::string out(1, q);
    for (char ch : s) {
        if (ch == q || ch == '\\') out += '\\';
        out += ch;
    }
    return out + q;
}

// A record's value in each language: SymPy {'k': v}, [..], True/False/None, Ge(e, 0);
// Mathematica <|"k" -> v|>, {..}, True/False/Null, e >= 0; Maple table(["k" = v]), [..],
// true/false/FAIL (its third truth value), e >= 0.
std::string value_text(const ExportValue& v, const Style& f) {
    using K = ExportValue::Kind;
    const ExportFormat x = f.format;
    switch (v.kind) {
        case K::expression: return expr(v.expression, f);
        case K::nonnegative:
            return x == ExportFormat::sympy ? "Ge(" + expr(v.expression, f) + ", 0, evaluate=False)" : expr(v.expression, f) + " >= 0";
        case K::text: return quoted(v.text, f);
        case K::boolean:
            if (x == ExportFormat::maple) return v.flag ? "true" : "false";
            return v.flag ? "True" : "False";
        case K::null: return x == ExportFormat::sympy ? "None" : x == ExportFormat::mathematica ? "Null" : "FAIL";
        case K::integer: return std::to_string(v.integer);
        case K::list: {
            std::string s = x == ExportFormat::mathematica ? "{" : "[";
            for (std::size_t i = 0; i < v.items.size(); ++i) s += (i ? ", " : "") + value_text(v.items[i], f);
            return s + (x == ExportFormat::mathematica ? "}" : "]");
        }
        case K::record: {
            const char* open = x == ExportFormat::sympy ? "{" : x == ExportFormat::mathematica ? "<|" : "table([";
            const char* close = x == ExportFormat::sympy ? "}" : x == ExportFormat::mathematica ? "|>" : "])";
            const char* arrow = x == ExportFormat::sympy ? ": " : x == ExportFormat::mathematica ? " -> " : " = ";
            std::string s = open;
            for (std::size_t i = 0; i < v.items.size(); ++i) s += (i ? ", " : "") + quoted(v.keys[i], f) + arrow + value_text(v.items[i], f);
            return s + close;
        }
    }
    return "";
}

// An interval with the JSON's other keys (a tongue's determinant, trace, steps), in Mathematica
// and Maple: a record of the parameter, about, lower, upper, the interval itself and those keys.
std::string interval_record(const ExportEntry& e, const std::string& interval, const Style& f) {
    std::vector<std::pair<std::string, ExportValue>> items{
        {"parameter", e.variable}, {"about", ExportValue::of_text(e.key)}, {"lower", e.value}, {"upper", e.upper}};
    std::string s = value_text(ExportValue::record(items), f);
    const bool mathematica = f.format == ExportFormat::mathematica;
    s.erase(s.size() - 2);  // the record's end, "|>" or "])", to go on with more keys
    s += ", " + quoted("interval", f) + (mathematica ? " -> " : " = ") + interval;
    for (const auto& [key, value] : e.fields) s += ", " + quoted(key, f) + (mathematica ? " -> " : " = ") + value_text(value, f);
    return s + (mathematica ? "|>" : "])");
}

// SymPy: amplitude_equations = [Eq(Derivative(A, T1), ...), ...]; corrections = {'u1': Eq(u1, ...)}.
std::string sympy_entry(const ExportEntry& e, const Style& f) {
    switch (e.kind) {
        case ExportEntry::Kind::derivative:
            return "Eq(Derivative(" + expr(e.variable, f) + ", " + expr(e.time, f) + "), " + expr(e.value, f) + ")";
        case ExportEntry::Kind::assignment:
            if (e.variable.is_zero()) return expr(e.value, f);
            return "Eq(" + expr(e.variable, f) + ", " + expr(e.value, f) + ")";
        case ExportEntry::Kind::equation: return "Eq(" + expr(e.value, f) + ", 0)";
        case ExportEntry::Kind::interval:
        {
            std::string s = "{'parameter': " + expr(e.variable, f) + ", 'about': " + quoted(e.key, f) + ", 'lower': " +
                            expr(e.value, f) + ", 'upper': " + expr(e.upper, f);
            for (const auto& [key, value] : e.fields) s += ", " + quoted(key, f) + ": " + value_text(value, f);
            return s + "}";
        }
        case ExportEntry::Kind::record: return value_text(ExportValue::record(e.fields), f);
        case ExportEntry::Kind::value: return value_text(e.data, f);
    }
    return "";
}

// Mathematica: Dt[A, T1] == ... (Dt stays unevaluated for a symbol A; D[A, T1] would be 0),
// u1 -> ..., lower < delta1 < upper, <|"R" -> ...|>.
std::string mathematica_entry(const ExportEntry& e, const Style& f) {
    switch (e.kind) {
        case ExportEntry::Kind::derivative:
            return "Dt[" + expr(e.variable, f) + ", " + expr(e.time, f) + "] == " + expr(e.value, f);
        case ExportEntry::Kind::assignment:
            return (e.variable.is_zero() ? quoted(e.key, f) : expr(e.variable, f)) + " -> " + expr(e.value, f);
        case ExportEntry::Kind::equation: return expr(e.value, f) + " == 0";
        case ExportEntry::Kind::interval:
            if (e.fields.empty()) return expr(e.value, f) + " < " + expr(e.variable, f) + " < " + expr(e.upper, f);
            return interval_record(e, expr(e.value, f) + " < " + expr(e.variable, f) + " < " + expr(e.upper, f), f);
        case ExportEntry::Kind::record: return value_text(ExportValue::record(e.fields), f);
        case ExportEntry::Kind::value: return value_text(e.data, f);
    }
    return "";
}

// Maple: Diff(A, T1) = ... (the inert derivative), u1 = ..., And(lower < delta1, delta1 < upper).
std::string maple_entry(const ExportEntry& e, const Style& f) {
    switch (e.kind) {
        case ExportEntry::Kind::derivative:
            return "Diff(" + expr(e.variable, f) + ", " + expr(e.time, f) + ") = " + expr(e.value, f);
        case ExportEntry::Kind::assignment:
            return (e.variable.is_zero() ? quoted(e.key, f) : expr(e.variable, f)) + " = " + expr(e.value, f);
        case ExportEntry::Kind::equation: return expr(e.value, f) + " = 0";
        case ExportEntry::Kind::interval:
        {
            const std::string interval = "And(" + expr(e.value, f) + " < " + expr(e.variable, f) + ", " + expr(e.variable, f) + " < " +
                                         expr(e.upper, f) + ")";
            return e.fields.empty() ? interval : interval_record(e, interval, f);
        }
        case ExportEntry::Kind::record: return value_text(ExportValue::record(e.fields), f);
        case ExportEntry::Kind::value: return value_text(e.data, f);
    }
    return "";
}

// amplitude_equations -> amplitudeEquations: Mathematica names have no underscore.
std::string camel(const std::string& name) {
    std::string out;
    bool up = false;
    for (char ch : name) {
        if (ch == '_') {
            up = true;
        } else {
            out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
            up = false;
        }
    }
    return out;
}

// Free text (a spec's title) as comments that nothing in it can end: one comment per line of
// the text (\n, \r, and the other line ends of Unicode: U+0085, U+2028, U+2029; a Python or
// Maple comment ends at the line), and in Mathematica, whose (* *) comments nest, every "(*" and
// "*)" of the text broken apart so that the comment closes where this function closes it.
std::string comment(const std::string& text, ExportFormat f) {
    std::vector<std::string> lines(1);
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        const bool nel = c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x85;
        const bool separator = c == 0xe2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
                               (static_cast<unsigned char>(text[i + 2]) == 0xa8 || static_cast<unsigned char>(text[i + 2]) == 0xa9);
        if (c == '\n' || c == '\r' || c == '\v' || c == '\f' || nel || separator) {
            if (nel) i += 1;
            if (separator) i += 2;
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            lines.emplace_back();
            continue;
        }
        std::string& line = lines.back();
        if (c < 0x20 || c == 0x7f) {
            line += ' ';  // other control characters
        } else if (f == ExportFormat::mathematica && ((c == '*' && !line.empty() && line.back() == '(') ||
                                                      (c == ')' && !line.empty() && line.back() == '*'))) {
            line += ' ';
            line += text[i];
        } else {
            line += text[i];
        }
    }
    std::string out;
    for (const auto& line : lines) {
        switch (f) {
            case ExportFormat::sympy:
            case ExportFormat::maple: out += "# " + line + "\n"; break;
            case ExportFormat::mathematica: out += "(* " + line + (!line.empty() && line.back() == '(' ? " " : "") + " *)\n"; break;
        }
    }
    return out;
}

void sympy_file(std::ostringstream& os, const ExportDocument& d) {
    const Style f = style_of(d, ExportFormat::sympy);
    os << "from sympy import (Abs, And, Catalan, Derivative, Eq, EulerGamma, Float, Ge, I, O, Rational, Symbol, acos, acosh,\n"
          "                   asin, asinh, atan, atanh, conjugate, cos, cosh, exp, im, log, pi, re, sin, sinh, sqrt,\n"
          "                   tan, tanh)\n\n";
    for (const auto& s : export_symbols(d, f)) {
        os << s.identifier << " = Symbol(" << quoted(s.name, f) << (s.real ? ", real=True" : "") << ")\n";
    }
    for (const auto& section : d.sections) {
        if (section.single) {
            os << '\n' << section.name << " = " << (section.entries.empty() ? "None" : sympy_entry(section.entries.front(), f)) << '\n';
            continue;
        }
        os << '\n' << section.name << " = " << (section.keyed ? "{" : "[") << '\n';
        for (const auto& e : section.entries) {
            os << "    " << (section.keyed ? quoted(e.key, f) + ": " : "") << sympy_entry(e, f) << ",\n";
        }
        os << (section.keyed ? "}" : "]") << '\n';
    }
}

void mathematica_file(std::ostringstream& os, const ExportDocument& d) {
    const Style f = style_of(d, ExportFormat::mathematica);
    std::string reals;
    for (const auto& s : export_symbols(d, f)) {
        if (s.identifier != s.name) os << comment(s.name + " is written " + s.identifier, f);
        if (s.real) reals += (reals.empty() ? "" : ", ") + s.identifier;
    }
    // A list for Assuming[Element[realSymbols, Reals], ...]; setting $Assumptions is left to the user.
    os << "realSymbols = {" << reals << "};\n";
    for (const auto& section : d.sections) {
        if (section.single) {
            os << '\n' << camel(section.name) << " = " << (section.entries.empty() ? "Null" : mathematica_entry(section.entries.front(), f)) << ";\n";
            continue;
        }
        os << '\n' << camel(section.name) << " = {";
        for (std::size_t i = 0; i < section.entries.size(); ++i) {
            const ExportEntry& e = section.entries[i];
            // A keyed record (an invariant's origin) is a rule from its key; assignments name theirs.
            const bool rule = section.keyed && (e.kind == ExportEntry::Kind::record || e.kind == ExportEntry::Kind::value);
            os << (i ? ",\n  " : "\n  ") << (rule ? quoted(e.key, f) + " -> " : "") << mathematica_entry(e, f);
        }
        os << (section.entries.empty() ? "};\n" : "\n};\n");
    }
}

void maple_file(std::ostringstream& os, const ExportDocument& d) {
    const Style f = style_of(d, ExportFormat::maple);
    std::string reals;
    for (const auto& s : export_symbols(d, f)) {
        if (s.identifier != s.name) os << comment(s.name + " is written " + s.identifier, f);
        if (s.real) reals += (reals.empty() ? "" : ", ") + s.identifier;
    }
    // For assume() or `assuming`: assume() itself would rename them (delta1~).
    os << "real_symbols := [" << reals << "]:\n";
    for (const auto& section : d.sections) {
        if (section.single) {
            os << '\n' << section.name << " := " << (section.entries.empty() ? "FAIL" : maple_entry(section.entries.front(), f)) << ":\n";
            continue;
        }
        os << '\n' << section.name << " := [";
        for (std::size_t i = 0; i < section.entries.size(); ++i) {
            const ExportEntry& e = section.entries[i];
            const bool rule = section.keyed && (e.kind == ExportEntry::Kind::record || e.kind == ExportEntry::Kind::value);
            os << (i ? ",\n  " : "\n  ") << (rule ? quoted(e.key, f) + " = " : "") << maple_entry(e, f);
        }
        os << (section.entries.empty() ? "]:\n" : "\n]:\n");
    }
}

}  // namespace

std::string format_export(const ExportDocument& d, ExportFormat f) {
    std::ostringstream os;
    // Python reads a coding declaration in either of the first two lines (PEP 263): a title
    // saying "coding: utf-7" would turn +AAo- into a line end. Declared first, it is UTF-8.
    if (f == ExportFormat::sympy) os << "# -*- coding: utf-8 -*-\n";
    os << comment(d.title, f);
    const char* system = f == ExportFormat::sympy ? "SymPy" : f == ExportFormat::mathematica ? "Mathematica" : "Maple";
    os << comment(std::string(system) + " output of `" + d.command + "` (secular " + tool_version + ")", f);
    switch (f) {
        case ExportFormat::sympy: sympy_file(os, d); break;
        case ExportFormat::mathematica: mathematica_file(os, d); break;
        case ExportFormat::maple: maple_file(os, d); break;
    }
    return os.str();
}

}  // namespace secular
