// Internals of `secular verify` shared by verify/*.cpp: a pool of symbols by
// name, the parsing of claim expressions, numerical zero tests at sample points, and
// the derived slow flow carried through a claim's definitions (restrictions,
// linearisation, prescribed solutions, changes of variables).
//
// Not a public interface: verify/verify.h is.
#pragma once

#include "io/text.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/spec/claims.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"
#include "symbolic/print/tex_names.h"
#include "verify/verify.h"

#include <ginac/ginac.h>

#include <complex>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace secular::verify_detail {

using GiNaC::ex;

// Every symbol of a claim's computation, by name: real symbols, and complex variables as
// a pair of independent real symbols (z, zbar) with a conjugation map. Expressions from
// the engine (complex GiNaC symbols, conjugate(A)) are mapped in by name.
class Pool {
public:
    ex real(const std::string& name);
    void make_complex(const std::string& name);
    [[nodiscard]] bool is_complex(const std::string& name) const { return complex_.count(name) != 0; }
    ex z(const std::string& name);
    ex zbar(const std::string& name);
    // A complex GiNaC symbol standing for the variable, for the parser and for printing.
    ex public_symbol(const std::string& name);

    [[nodiscard]] ex conj(const ex& e) const;  // swap z <-> zbar, then conjugate numbers
    ex canon(const ex& e);                     // any symbol, by name, into the pool
    [[nodiscard]] ex to_public(const ex& e) const;  // pairs -> A, conjugate(A); placeholders -> diff(A,T)
    // For a pool symbol: its name and, for zbar, the name of its z.
    [[nodiscard]] bool is_bar(const ex& s) const;
    [[nodiscard]] std::string base_name(const ex& s) const;
    [[nodiscard]] std::optional<ex> partner(const ex& s) const;  // z <-> zbar

    void set_display(const std::string& key, const std::string& name, const std::string& tex);
    // The spec's TeX names (its `tex:` map) take precedence over the built-in rules.
    void set_tex_names(std::map<std::string, std::string> names) { tex_names_ = std::move(names); }
    [[nodiscard]] std::string tex(const std::string& name) const;

private:
    std::map<std::string, std::string> tex_names_;
    std::map<std::string, GiNaC::realsymbol> reals_;
    std::map<std::string, std::pair<GiNaC::realsymbol, GiNaC::realsymbol>> complex_;
    std::map<std::string, GiNaC::symbol> public_;
    std::map<std::string, std::pair<std::string, std::string>> display_;  // placeholder -> (name, tex)
};

using secular::tex_name;  // symbolic/print/tex_names.h

// Sample values by symbol name: reals uniform in their range, complex pairs x + I y and
// its conjugate. Deterministic (the seed comes from the claim's label).
class Sampler {
public:
    Sampler() = default;
    Sampler(std::map<std::string, Range> ranges, unsigned seed) : ranges_(std::move(ranges)), seed_(seed) {}
    // Values for every symbol of e. Give the expressions of a comparison as a GiNaC::lst, not
    // as their sum: a sum may cancel a symbol, which is then left without a value.
    [[nodiscard]] GiNaC::exmap point(const Pool& pool, const ex& e, int index) const;
    [[nodiscard]] double value(const std::string& name, int index, int salt = 0) const;
    [[nodiscard]] Range range(const std::string& name) const;
    void set_range(const std::string& name, Range r) { ranges_[name] = r; }
    [[nodiscard]] bool has_range(const std::string& name) const { return ranges_.count(name) != 0; }

private:
    std::map<std::string, Range> ranges_;
    unsigned seed_ = 1;
};

// A double as an exact rational (nine decimals).
GiNaC::numeric exact_number(const GiNaC::numeric& v);

// A number from an expression at a point; nullopt if not numeric (symbols left, poles).
std::optional<std::complex<double>> evaluate(const ex& e, const GiNaC::exmap& point);
// The sign of a - b at a point, both evaluated at 40 digits (not in doubles, where 0.8^2000 and
// exp(-800) underflow and 1 + 1e-20 rounds to 1); 0 within rounding; nullopt if not real numbers.
std::optional<int> compare_at(const ex& a, const ex& b, const GiNaC::exmap& point);

struct ZeroTest {
    bool zero = false;
    bool symbolic = false;   // decided exactly (expansion)
    int points = 0;          // numerical sample points used
    std::string note;        // e.g. "not numeric at the sample point"
};
// e == 0? Exactly if expansion says so, else at `points` sample points (relative to the
// size of its terms).
ZeroTest test_zero(const ex& e, const Pool& pool, const Sampler& sampler, int points = 5);
ZeroTest test_equal(const ex& a, const ex& b, const Pool& pool, const Sampler& sampler, int points = 5);

// Trigonometric canonical form: sin/cos/exp of linear phases written with sums of
// sin(k x), cos(k x); expanded.
ex trig_canonical(const ex& e);
// The shortest of a few equivalent forms, for display.
ex tidy(const ex& e);
// 1/e for a product of powers, exponentials and numbers (exponentials stay combined).
std::optional<ex> invert_monomial(const ex& e);
// num/den: term by term when den is a monomial, else normal().
ex divide(const ex& num, const ex& den);

// Solves a (possibly overdetermined) linear system A x = b. Returns nullopt when some
// equation is inconsistent; `residuals` gets what the extra equations leave over.
std::optional<std::vector<ex>> solve_linear(const std::vector<std::vector<ex>>& a, const std::vector<ex>& b, const Pool& pool,
                                            const Sampler& sampler, std::vector<ex>* residuals = nullptr);

// The derived slow flow in the claim's variables.
struct Flow {
    ex T;                         // the slow time (pool symbol)
    std::string time_name;        // T1, T2
    std::vector<ex> vars;         // state symbols (complex variables: z then zbar)
    GiNaC::exmap rhs;             // var -> d var / dT
    GiNaC::exmap eliminated;      // a former variable -> its value in the current ones
    GiNaC::exmap named;           // a name defined by the claim -> its value
    std::vector<std::string> steps;  // what was applied, in words
    std::vector<std::string> amplitudes;  // the derived flow's amplitude names
    // Real variables that change sign when the amplitudes are conjugated (phi of A = R*exp(I*phi),
    // Ai of A = Ar + I*Ai, theta = 2*(psi - phi) of two such phases): the e^{-i w t} convention
    // of a real flow, which its equivalences search.
    std::vector<ex> conjugation_odd;

    [[nodiscard]] bool is_var(const ex& s) const;
    [[nodiscard]] ex derivative(const ex& e) const;  // along the flow
    [[nodiscard]] ex express(const ex& e) const;     // named and eliminated substituted (to a fixed point)
};

// An exception for a claim whose definitions do not fit the derived flow: the claim fails
// (it is a finding), with this message as its detail.
struct ClaimMismatch : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Everything one claim's check needs.
class Context {
public:
    Context(const Spec& spec, const Derivation& derivation, const Analysis& analysis, const Claim& claim);

    const Spec& spec;
    const Derivation& derivation;
    const Analysis& analysis;
    const Claim& claim;
    Pool pool;
    Sampler sampler;

    // Names the claim may use, with their role.
    [[nodiscard]] bool known(const std::string& name) const { return roles_.count(name) != 0; }
    void declare(const std::string& name, const std::string& role) { roles_.emplace(name, role); }

    // Parse a claim expression; unknown names and derivatives of unknown variables are
    // InputErrors at the text's location. Derivative placeholders are pool symbols.
    ex parse(const ClaimText& text, std::vector<ClaimDerivative>* derivatives = nullptr);
    ex parse(const std::string& text, const SourceLocation& where, std::vector<ClaimDerivative>* derivatives = nullptr);
    // lhs - rhs of "lhs = rhs" (or the parts of a relation).
    struct ParsedRelation {
        std::vector<ex> parts;
        std::vector<std::string> ops;
        std::vector<ClaimDerivative> derivatives;
        ClaimText source;
    };
    ParsedRelation relation(const ClaimText& text);

    // The derived slow flow through the claim's restrict / linearise / solve_flow / where.
    Flow& flow();
    [[nodiscard]] bool has_flow() const { return flow_.has_value(); }
    // An expression of the claim with derivatives replaced by their values along the flow,
    // names and eliminated variables substituted.
    ex on_flow(const ex& e, const std::vector<ClaimDerivative>& derivatives);
    // The claim's named definitions only (no flow): for identities about formulas.
    ex with_definitions(const ex& e);
    // The derived invariant `derived_<name>` in the current variables.
    std::optional<ex> derived_invariant(const std::string& name);

    // Printing in GiNaC syntax and LaTeX, public symbols.
    [[nodiscard]] std::string text(const ex& e) const;
    [[nodiscard]] std::string latex(const ex& e) const;

    [[noreturn]] void bad(const SourceLocation& where, const std::string& message) const;

private:
    void build_flow();
    void apply_definition(Flow& f, const ClaimText& def);
    // After a change of variables X = value to the real variables `fresh`: which of them the
    // conjugation of X negates, into f.conjugation_odd.
    void record_conjugation_odd(Flow& f, const ex& value, const std::vector<ex>& fresh);
    void substitute_everywhere(Flow& f, const GiNaC::exmap& m);
    void collect_named_without_flow();

    std::map<std::string, std::string> roles_;
    std::map<std::string, ClaimDerivative> placeholders_;  // every diff(...) parsed, by placeholder
    std::optional<Flow> flow_;
    GiNaC::exmap plain_named_;  // definitions when no flow is involved
    bool plain_ready_ = false;
};

// Helpers for verdicts.
ClaimVerdict make_verdict(const Context& c, Verdict verdict, const std::string& derived, const std::string& derived_latex,
                          const std::string& detail);

// Monomials of a polynomial in pairs (z, zbar): exponents by pool symbol and coefficient.
struct ComplexMonomial {
    std::map<std::string, std::pair<int, int>> powers;  // name -> (power of z, power of zbar)
    ex coeff;
};
std::vector<ComplexMonomial> complex_monomials(const ex& e, Pool& pool, const std::vector<std::string>& names);

// Searches a change of convention mapping derived complex equations to the stated ones:
// conjugation, a time scale's normalisation (T -> tau T, tau > 0), per variable z -> c z with
// c = lambda exp(I alpha). Only transformations that keep the physics count: time reversal
// (tau < 0) turns damping into growth, and a factor lambda^2 or tau that is no simple rational
// (3000000/3000001) absorbs a misprinted coefficient. The match is exact (exact rationals,
// 40 digits otherwise): 3 + 1e-12 is not 3.
struct EquivalenceSearch {
    std::optional<std::string> transformation;  // what maps one to the other ("identity" if nothing)
    std::string refused;  // otherwise, a sentence on the nearest match and why it is none (may be empty)
};
EquivalenceSearch complex_equivalence(Context& c, const std::vector<std::string>& names, const std::vector<ex>& stated,
                                      const std::vector<ex>& derived);

// The kind checks (one function per kind), in verify/*.cpp.
ClaimVerdict check_amplitude_equation(Context& c);
ClaimVerdict check_change_of_variables(Context& c);
ClaimVerdict check_identity(Context& c);
ClaimVerdict check_conserved(Context& c);
ClaimVerdict check_lagrangian(Context& c);
ClaimVerdict check_lagrangian_quantity(Context& c);
ClaimVerdict check_solution(Context& c);
ClaimVerdict check_fixed_point(Context& c);
ClaimVerdict check_linearisation(Context& c);
ClaimVerdict check_eigenvalue(Context& c);
ClaimVerdict check_tongue(Context& c);
ClaimVerdict check_stability(Context& c);           // steady.cpp
ClaimVerdict check_frequency_response(Context& c);
ClaimVerdict check_limit_cycle(Context& c);
ClaimVerdict check_taylor(Context& c);
ClaimVerdict check_potential(Context& c);
ClaimVerdict check_full_equations(Context& c);
ClaimVerdict check_equations_of_motion(Context& c);
ClaimVerdict check_expansion(Context& c);
ClaimVerdict check_order_equation(Context& c);
ClaimVerdict check_energy_rate(Context& c);
ClaimVerdict check_average(Context& c);
ClaimVerdict check_value(Context& c);
ClaimVerdict check_trajectory(Context& c);
ClaimVerdict check_sign(Context& c);
ClaimVerdict check_implication(Context& c);
ClaimVerdict check_extremum(Context& c);
ClaimVerdict check_correction(Context& c);
ClaimVerdict check_rotor_rate(Context& c);
ClaimVerdict check_reconstruction(Context& c);

// A point "x = value" list, parsed, with angles given by cos(theta) = c expanded into
// the two solutions theta = +-acos(c).
std::vector<GiNaC::exmap> parse_points(Context& c, const ClaimField& field);
// Jacobian of the flow restricted to `vars` at a point.
GiNaC::matrix jacobian_at(Context& c, const std::vector<ex>& vars, const GiNaC::exmap& at);
// The type of a planar fixed point from the numbers of its Jacobian (the one classifier,
// symbolic/analysis/analysis.h), and the word a claim uses for it: "node" and "focus" of either stability.
FixedPointType planar_type(double trace, double det);
std::string claim_word(FixedPointType type);

using text::join;    // io/text.h
using text::number;  // io/text.h: 6 significant digits by default, for the verdicts' details

}  // namespace secular::verify_detail
