// Issue 21, parts 2 and 5: what "equivalent" may mean, and how exponents are read.
//
// - N13: a claim that matches the derived amplitude equation only under time reversal
//   (growth for decay, an unstable cycle for a stable one) fails; a coefficient off by 1e-6 or
//   1e-12 fails and is named, however close a rescaling comes; -2*I*dA/dT1 is the conjugate
//   amplitude's equation (equivalent); a sign claim with no variable left says so.
// - N20, N18: `a^-b*c` is a^(-b)*c in specs and claims (GiNaC's parser read a^(-b*c)), and a
//   claim with a symbolic exponent no longer overflows the stack in its display.
// - The one expression reader, on a handful of forms.
#include "symbolic/analysis/analysis.h"
#include "symbolic/spec/claims.h"
#include "symbolic/algebra/expression_reader.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"
#include "verify/internal.h"
#include "verify/verify.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef SECULAR_SOURCE_DIR
#define SECULAR_SOURCE_DIR "."
#endif

namespace {

using namespace secular;

std::string source(const std::string& relative) { return std::string(SECULAR_SOURCE_DIR) + "/" + relative; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string str(const GiNaC::ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
}

std::vector<ClaimVerdict> verify_file(const std::string& relative) {
    const ClaimsFile claims = load_claims(source(relative));
    const Spec spec = load_spec(claims.spec);
    const Derivation derivation = derive(spec);
    const Analysis analysis = analyze(spec, derivation);
    return verify_claims(spec, derivation, analysis, claims);
}

// Every claim's verdict is its label's prefix (holds:..., fails:..., equivalent:...).
std::map<std::string, ClaimVerdict> check_prefixes(const std::string& relative) {
    std::map<std::string, ClaimVerdict> out;
    for (const auto& v : verify_file(relative)) {
        EXPECT_EQ(std::string(to_string(v.verdict)), v.label.substr(0, v.label.find(':'))) << v.label << ": " << v.detail;
        out[v.label] = v;
    }
    return out;
}

// --- N13: equivalences keep the physics

TEST(TrustEquivalence, GrowthForDecayIsNoEquivalence) {
    const auto v = check_prefixes("tests/specs/trust/time_reversal_damped.claims.yaml");
    ASSERT_EQ(v.size(), 3U);
    EXPECT_TRUE(contains(v.at("fails:damped-grows").detail, "only under time reversal (T1 -> -T1)")) << v.at("fails:damped-grows").detail;
}

TEST(TrustEquivalence, TimeReversedVanDerPolFails) {
    const auto v = check_prefixes("tests/specs/trust/time_reversal_dissip.claims.yaml");
    ASSERT_EQ(v.size(), 4U);
    for (const char* label : {"fails:vdp-time-reversed", "fails:vdp-sign-of-I"})
        EXPECT_TRUE(contains(v.at(label).detail, "time reversal")) << label << ": " << v.at(label).detail;
}

TEST(TrustEquivalence, CoefficientsCompareExactlyAndConjugationIsAConvention) {
    const auto v = check_prefixes("tests/specs/trust/time_reversal_subtle.claims.yaml");
    ASSERT_EQ(v.size(), 18U);
    // The differing coefficient is named with its exact ratio, not as a rescaling by "1".
    for (const auto& [label, ratio] : std::vector<std::pair<std::string, std::string>>{
             {"fails:cubic+1e-6-rational", "3000001/3000000"},
             {"fails:cubic-float-3.000001", "3000001/3000000"},
             {"fails:cubic+1e-12-rational", "3000000000001/3000000000000"},
             {"fails:cubic-float-3.0000000000001", "30000000000001/30000000000000"}}) {
        const std::string& d = v.at(label).detail;
        EXPECT_TRUE(contains(d, "the coefficient of A^2*conjugate(A)")) << label << ": " << d;
        EXPECT_TRUE(contains(d, ratio)) << label << ": " << d;
        EXPECT_FALSE(contains(d, "identity")) << label << ": " << d;
    }
    EXPECT_TRUE(contains(v.at("fails:half+1e-6-rational").detail, "printed - derived = 1/1000000*conjugate(A)")) << v.at("fails:half+1e-6-rational").detail;
    EXPECT_TRUE(contains(v.at("equivalent:sign-of-I").detail, "complex conjugation")) << v.at("equivalent:sign-of-I").detail;
    EXPECT_FALSE(contains(v.at("equivalent:sign-of-I").detail, "time reversal")) << v.at("equivalent:sign-of-I").detail;
    EXPECT_TRUE(contains(v.at("equivalent:conj-times-I").detail, "phase rotation")) << v.at("equivalent:conj-times-I").detail;
    EXPECT_TRUE(contains(v.at("fails:sign-strict-zero").detail, "violated everywhere")) << v.at("fails:sign-strict-zero").detail;
}

// --- N20, N18: a^-b*c

TEST(TrustCaretMinus, SpecReadsTheSignWithTheNextOperandOnly) {
    const Derivation misparsed = derive(load_spec(source("tests/specs/trust/caret_minus.yaml")));
    const Derivation reference = derive(load_spec(source("tests/specs/trust/caret_minus_reference.yaml")));
    const AmplitudeEquation* a = misparsed.equation("A", 1);
    const AmplitudeEquation* b = reference.equation("A", 1);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(str(a->rhs), str(b->rhs));
    EXPECT_FALSE(contains(str(a->rhs), "2^(")) << str(a->rhs);
}

TEST(TrustCaretMinus, ClaimWithCaretMinusOrSymbolicExponentGetsAVerdict) {
    // Before: SIGSEGV (the display of delta1/eps^(-u^3) recursed without end).
    const auto v = verify_file("tests/specs/trust/caret_minus.claims.yaml");
    ASSERT_EQ(v.size(), 2U);
    for (const auto& c : v) EXPECT_EQ(c.verdict, Verdict::fails) << c.label << ": " << c.detail;
    EXPECT_TRUE(contains(v[0].statement, "eps^-1")) << v[0].statement;
}

TEST(TrustCaretMinus, TidyOfANestedSymbolicPowerReturns) {
    const GiNaC::symbol eps("eps"), u("u"), d("delta1");
    const GiNaC::ex e = d * GiNaC::pow(GiNaC::pow(eps, -GiNaC::pow(u, 3)), -1) + u;  // delta1*(eps^(-u^3))^(-1)+u
    EXPECT_TRUE(verify_detail::tidy(e).has(d));
}

// --- the reader

struct Reading {
    const char* text;
    const char* as;  // the same expression written unambiguously
};

TEST(TrustReader, UnarySignsBindTheNextPowerOperand) {
    GiNaC::symtab t;
    for (const char* n : {"a", "b", "c", "d", "x", "y", "mu", "u"}) t[n] = GiNaC::symbol(n);
    for (const Reading& r : std::vector<Reading>{{"a^-b*c", "a^(-b)*c"},
                                                 {"u^3*2^-1*mu", "mu*u^3/2"},
                                                 {"a^-b+c", "a^(-b)+c"},
                                                 {"a^-(b+c)*d", "a^(-(b+c))*d"},
                                                 {"a^-3*b", "b/a^3"},
                                                 {"a/-b*c", "-a*c/b"},
                                                 {"a/-b/c", "-a/(b*c)"},
                                                 {"a*-b+c", "c-a*b"},
                                                 {"x*-1+y", "y-x"},
                                                 {"a--b+c", "a+b+c"},
                                                 {"--a+b", "a+b"},
                                                 {"-a^2*b", "-(a^2)*b"},
                                                 {"a*-b^2", "-a*(b^2)"},
                                                 {"a*-b^-c*d", "-a*d*b^(-c)"},
                                                 {"a^+b*c", "a^b*c"},
                                                 {"sin(-a+b)*-c+d", "d-c*sin(b-a)"},
                                                 {"1e-3*a", "a/1000"}}) {
        const GiNaC::ex got = read_expression(r.text, t);
        const GiNaC::ex expected = read_expression(r.as, t);
        EXPECT_TRUE((got - expected).expand().is_zero()) << r.text << " read as " << got << ", expected " << expected;
    }
    // GiNaC's own parser, for the record: what the reader is there to avoid.
    EXPECT_FALSE((GiNaC::parser(t, true)("a^-b*c") - read_expression("a^(-b)*c", t)).expand().is_zero());
    for (const char* ambiguous : {"a^b^c", "2^-x^2", "a^-b^c", "a^(b)^c"}) EXPECT_THROW(read_expression(ambiguous, t), GiNaC::parse_error) << ambiguous;
    EXPECT_THROW(read_expression("a + q", t), std::invalid_argument);  // strict: q is no symbol
    // Nesting is bounded before and after grouping (GiNaC's recursive parser overflows the stack).
    std::string deep;
    for (int i = 0; i < 5000; ++i) deep += "-(";
    deep += "a" + std::string(5000, ')');
    EXPECT_THROW(read_expression(deep, t), GiNaC::parse_error);
    std::string shallow;
    for (int i = 0; i < 50; ++i) shallow += "-(";
    shallow += "a" + std::string(50, ')');
    EXPECT_TRUE(read_expression(shallow, t).is_equal(t["a"]));
}

TEST(TrustReader, SpecRefusesAmbiguousSignedExponentAtItsColumn) {
    try {
        (void)parse_spec("name: d\nparameters: [mu]\nequations:\n  u: \"-u - eps*2^-u^2\"\nexpansion:\n  u: \"u0 + eps*u1\"\n"
                         "timescales: [T0, T1]\nleading:\n  u0: {oscillator: 1, amplitude: A}\n",
                         "inline.yaml");
        FAIL() << "a^-b^c accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 4);
        EXPECT_GT(e.where().column, 0);
        EXPECT_TRUE(contains(e.what(), "ambiguous")) << e.what();
    }
}

TEST(TrustReader, ClaimsReadCaretMinusAsWritten) {
    // In a claim's where: and statement, through the verifier's parse (delta1*eps*u^3, no 2^(-mu)).
    const ClaimsFile claims = parse_claims("spec: " + source("derivations/parametric_duffing.yaml") +
                                               "\nclaims:\n  - label: eq:x\n    kind: identity\n    statement: \"delta1/eps^-1*u^3 = delta1*eps*u^3\"\n",
                                           "inline.claims.yaml");
    const Spec spec = load_spec(claims.spec);
    const Derivation derivation = derive(spec);
    const Analysis analysis = analyze(spec, derivation);
    const ClaimVerdict v = verify_claim(spec, derivation, analysis, claims.claims.front());
    EXPECT_EQ(v.verdict, Verdict::holds) << v.detail;
}

}  // namespace
