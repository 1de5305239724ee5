// `secular verify`: claims files, verdicts, reports.
//
// - For each kind of claim, a claim that holds is not flagged and a deliberately corrupted
//   one is (tests/specs/claims/*.claims.yaml; the expected verdict is in the label).
// - Verdicts on the paper's claims are pinned (derivations/*.claims.yaml).
// - Malformed claims files are rejected with file:line.
// - Every claim of the paper that does not hold is checked by a second route here: the
//   tool's verdict and what it derived, against plain numbers at sample points, finite
//   differences, or a short integration with Boost.Odeint of the amplitude equations.
#include "shell.h"
#include "study/study.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/spec/claims.h"
#include "symbolic/algebra/expression_reader.h"
#include "symbolic/engine/multiple_scales.h"
#include "verify/verify.h"
#include "verify/labels.h"
#include "verify/verdict_report.h"

#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#ifndef SECULAR_SOURCE_DIR
#define SECULAR_SOURCE_DIR "."
#endif

namespace {

using namespace secular;

std::string source(const std::string& relative) { return std::string(SECULAR_SOURCE_DIR) + "/" + relative; }

// A spec derived and analysed once per test run: a study (study/study.h) per path.
const Study& prepared(const std::string& spec_path) {
    static std::map<std::string, Study> cache;
    auto it = cache.find(spec_path);
    if (it == cache.end()) it = cache.emplace(spec_path, Study::load(spec_path)).first;
    return it->second;
}

std::vector<ClaimVerdict> verify_file(const std::string& claims_path) {
    const ClaimsFile claims = load_claims(claims_path);
    const Study& p = prepared(claims.spec.lexically_normal().string());
    return verify_claims(p.spec(), p.derivation(), p.analysis(), claims);
}

const std::vector<ClaimVerdict>& paper(const std::string& name) {
    static std::map<std::string, std::vector<ClaimVerdict>> cache;
    auto it = cache.find(name);
    if (it == cache.end()) it = cache.emplace(name, verify_file(source("derivations/" + name + ".claims.yaml"))).first;
    return it->second;
}

const ClaimVerdict& verdict_of(const std::vector<ClaimVerdict>& verdicts, const std::string& label) {
    for (const auto& v : verdicts) {
        if (v.label == label) return v;
    }
    static ClaimVerdict none;
    ADD_FAILURE() << "no claim labelled " << label;
    return none;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The claims of these labels have that verdict.
void expect_verdict(const std::vector<ClaimVerdict>& verdicts, const std::string& verdict, const std::vector<std::string>& labels) {
    for (const auto& label : labels) EXPECT_EQ(secular::to_string(verdict_of(verdicts, label).verdict), verdict) << label;
}

// ---------------------------------------------------------------------------------------
// Each kind: holds / fails / equivalent, as the label says.

TEST(VerifyKinds, EveryKindFlagsItsCorruptedClaimAndPassesItsGoodOne) {
    std::map<std::string, std::set<std::string>> seen;  // kind -> expected verdicts exercised
    for (const char* file : {"tests/specs/claims/duffing.claims.yaml", "tests/specs/claims/well.claims.yaml",
                             "tests/specs/claims/sliding.claims.yaml", "tests/specs/claims/damped_mathieu.claims.yaml",
                             "tests/specs/claims/forced_duffing.claims.yaml", "tests/specs/claims/van_der_pol.claims.yaml"}) {
        for (const auto& v : verify_file(source(file))) {
            const std::string expected = v.label.substr(5, v.label.find('-') - 5);  // test:<verdict>-...
            EXPECT_EQ(secular::to_string(v.verdict), expected) << v.label << ": " << v.derived << " | " << v.detail;
            seen[v.kind].insert(expected);
        }
    }
    for (const auto& [kind, description] : claim_kinds()) {
        const auto& s = seen[kind];
        // Every kind is exercised by a failing claim, and by one that holds or is equivalent.
        EXPECT_TRUE(s.count("fails") == 1) << kind << " has no corrupted claim in tests/specs/claims";
        EXPECT_TRUE(s.count("holds") + s.count("equivalent") >= 1) << kind << " has no good claim in tests/specs/claims";
    }
}

TEST(VerifyKinds, APointClaimMatchesAtThePrecisionWrittenAndAMissNamesTheNearestPoint) {
    // analyze prints the forced response's point as a = 0.150522; a claim copying 4 digits of it
    // matches (before: 1e-6, "not a fixed point"), saying at which precision; a = 0.16 matches
    // nothing, and the verdict names the nearest point and how far it is.
    const auto v = verify_file(source("tests/specs/claims/forced_duffing.claims.yaml"));
    const ClaimVerdict& printed = verdict_of(v, "test:holds-stability-response-printed");
    EXPECT_EQ(secular::to_string(printed.verdict), "holds") << printed.detail;
    EXPECT_TRUE(contains(printed.detail, "Compared at the precision written (half a unit of the last digit): a = 0.1505 +- 5e-05."))
        << printed.detail;
    const ClaimVerdict& exact = verdict_of(v, "test:holds-stability-response");
    EXPECT_FALSE(contains(exact.detail, "precision written")) << exact.detail;  // 6 digits: within 1e-6 anyway
    const ClaimVerdict& miss = verdict_of(v, "test:fails-stability-response-nearest");
    EXPECT_EQ(miss.derived, "not a fixed point");
    EXPECT_TRUE(contains(miss.detail, "the nearest is the stable focus at R = 0.0752609, a = 0.150522, phi = -3.04108 (stable), "
                                      "at a distance 0.00948 from the stated values"))
        << miss.detail;
}

TEST(VerifyKinds, ACorrectionUnderWhereIsComparedInTheClaimsVariables) {
    // u1 printed in a and beta under A = a/2*exp(I*beta): the derived u1 is taken through the
    // same definition, so the right coefficients hold and a wrong one fails.
    const auto v = verify_file(source("tests/specs/claims/duffing.claims.yaml"));
    const ClaimVerdict& good = verdict_of(v, "test:holds-correction-polar");
    EXPECT_EQ(secular::to_string(good.verdict), "holds") << good.detail;
    EXPECT_TRUE(contains(good.derived, "beta")) << good.derived;
    EXPECT_FALSE(contains(good.derived, "conjugate(A)")) << good.derived;
    const ClaimVerdict& bad = verdict_of(v, "test:fails-correction-polar");
    EXPECT_EQ(secular::to_string(bad.verdict), "fails");
    EXPECT_TRUE(contains(bad.detail, "printed - derived")) << bad.detail;
}

TEST(VerifyKinds, AnImplicationSamplesEachSidesVariables) {
    // mu cancels in the sum of the four sides (2*delta1^2); it is sampled all the same.
    const auto v = verify_file(source("tests/specs/claims/damped_mathieu.claims.yaml"));
    const ClaimVerdict& holds = verdict_of(v, "test:holds-implication-cancelling");
    EXPECT_EQ(secular::to_string(holds.verdict), "holds") << holds.detail;
    EXPECT_FALSE(contains(holds.detail, "(0 sample points)")) << holds.detail;
    EXPECT_TRUE(contains(verdict_of(v, "test:fails-implication-cancelling").detail, "counterexample"));
    // A premise that no sample satisfies supports nothing: never `holds`, and it says so.
    const ClaimVerdict& never = verdict_of(v, "test:fails-implication-never");
    EXPECT_EQ(secular::to_string(never.verdict), "fails");
    EXPECT_TRUE(contains(never.detail, "inconclusive")) << never.detail;
    EXPECT_TRUE(contains(never.detail, "none of the")) << never.detail;
}

TEST(VerifyKinds, EquivalencesNameTheirTransformation) {
    const auto v = verify_file(source("tests/specs/claims/duffing.claims.yaml"));
    const std::string conj = verdict_of(v, "test:equivalent-amplitude_equation-conjugate").detail;
    EXPECT_TRUE(contains(conj, "equivalent under time reversal") || contains(conj, "equivalent under complex conjugation")) << conj;
    EXPECT_TRUE(contains(verdict_of(v, "test:equivalent-amplitude_equation-rotation").detail, "phase rotation"));
    EXPECT_TRUE(contains(verdict_of(v, "test:equivalent-amplitude_equation-scaling").detail, "rescaling A_derived = 2*A_stated"));
    EXPECT_TRUE(contains(verdict_of(v, "test:equivalent-conserved").detail, "H = -H_derived + const"));
    EXPECT_TRUE(contains(verdict_of(v, "test:equivalent-change_of_variables").detail, "angle shift"));
    // A failure says where the two differ.
    EXPECT_TRUE(contains(verdict_of(v, "test:fails-amplitude_equation").detail, "printed - derived"));
    EXPECT_TRUE(contains(verdict_of(v, "test:fails-amplitude_equation").detail, "conjugate(A)"));
}

// ---------------------------------------------------------------------------------------
// The paper's claims: pinned verdicts.

TEST(VerifyPaper, DuffingVerdicts) {
    const auto& v = paper("parametric_duffing");
    expect_verdict(v, "holds", {"eq:amplitudeparametric", "eq:equaparametric", "eq:hamiltonianparametric", "eq:portraitparametric",
                                "eq:stabAzero", "eq:derivHamMathieu", "fig:compaMathieu#R0"});
    expect_verdict(v, "fails", {"sec:mathieuamplitude#nodal-point-half-pi", "sec:mathieuamplitude#effective-detuning-half"});
    EXPECT_EQ(verdict_of(v, "sec:mathieuamplitude#nodal-point-half-pi").derived, "centre");
    EXPECT_EQ(verdict_of(v, "sec:mathieuamplitude#A0-node-above").derived, "centre");
}

TEST(VerifyPaper, DimerWellVerdicts) {
    const auto& v = paper("dimer_well");
    expect_verdict(v, "holds", {"eq:Amplitude", "eq:FuscoExact", "eq:FuscoStiff", "eq:equaampldim3", "eq:equaamplchi", "eq:Horak",
                                "eq:fpsepa", "fig:PortraitPhaseCalc#chi0-0.64-J"});
    expect_verdict(v, "fails", {"eq:fpnode", "eq:stabfpsepa", "sec:wellparametric#B-solution", "eq:solchiplusmoins#condition",
                                "fig:PortraitPhaseCalc#chi0-0.001-J", "fig:evoltimedata#chi0-J"});
    expect_verdict(v, "equivalent", {"eq:parametricD", "eq:potadim", "eq:constW"});
    EXPECT_EQ(verdict_of(v, "eq:fpnode").derived, "centre");
    const std::string stab = verdict_of(v, "eq:stabfpsepa").detail;
    EXPECT_TRUE(contains(stab, "coefficient of dtheta in ddtheta: printed sin(theta), derived 1/2*sin(theta)")) << stab;
    EXPECT_TRUE(contains(stab, "coefficient of dchi in ddtheta: printed 0, derived 4*Kt")) << stab;
    EXPECT_TRUE(contains(verdict_of(v, "eq:parametricD").detail, "D_derived = exp(I*Pi/2)*D_stated"));
    EXPECT_EQ(verdict_of(v, "eq:solchiplusmoins#condition").derived, "J <= 1/8 - Kt");
    EXPECT_EQ(verdict_of(v, "fig:evoltimedata#open").derived, "closed");
}

TEST(VerifyPaper, SlidingDimerVerdicts) {
    const auto& v = paper("dimer_sliding");
    expect_verdict(v, "holds", {"eq:formenormaleB", "eq:formenormaleD", "eq:dimereO3", "eq:dimereO2Ysolu", "eq:hamiltonianparametricmod",
                                "eq:resparadim", "sec:sliding#A0"});
}

TEST(VerifyPaper, NoVerdictIsWrittenInTheClaimsFiles) {
    for (const char* name : {"parametric_duffing", "dimer_well", "dimer_sliding"}) {
        const ClaimsFile f = load_claims(source(std::string("derivations/") + name + ".claims.yaml"));
        for (const auto& c : f.claims) {
            EXPECT_FALSE(c.has("verdict")) << c.label;
            EXPECT_FALSE(c.statement.empty() && c.kind != "fixed_point" && c.kind != "extremum") << c.label;
        }
    }
}

TEST(VerifyPaper, ReportsCarryTheContractKeys) {
    SystemVerification s;
    s.name = "dimer_well";
    s.claims_file = "derivations/dimer_well.claims.yaml";
    s.verdicts = paper("dimer_well");
    const nlohmann::json j = verification_json({s});
    ASSERT_TRUE(j.contains("claims"));
    ASSERT_FALSE(j["claims"].empty());
    for (const auto& c : j["claims"]) {
        for (const char* key : {"label", "kind", "verdict", "statement", "derived", "detail"}) EXPECT_TRUE(c.contains(key)) << key;
    }
    const std::string md = verification_markdown({s});
    // Failures first, then equivalents, then holds.
    const auto f = md.find("## Claims that fail");
    const auto e = md.find("## Claims that hold up to a transformation");
    const auto h = md.find("## Claims that hold\n");
    ASSERT_NE(f, std::string::npos);
    EXPECT_LT(f, e);
    EXPECT_LT(e, h);
    EXPECT_TRUE(contains(md.substr(f, e - f), "eq:fpnode"));
    // The paper's printed form is read from its source at run time (the claims hold none).
    EXPECT_FALSE(contains(md, "| LaTeX | $"));
    const std::filesystem::path tex = std::filesystem::path(SECULAR_SOURCE_DIR) / ".." / "shared" / "paper" / "000_eda5bf1ee8af256e.txt";
    if (std::filesystem::exists(tex)) {
        std::vector<SystemVerification> quoted{s};
        quote_from_source(quoted, read_tex(tex));
        EXPECT_TRUE(contains(verification_markdown(quoted), "| LaTeX | $"));
    }
}

// ---------------------------------------------------------------------------------------
// Malformed claims files.

struct BadCase {
    const char* file;
    int line;
    const char* message;
};

TEST(VerifyClaimsFile, MalformedFilesAreRejectedWithFileAndLine) {
    const BadCase cases[] = {
        {"unknown_kind", 4, "did you mean 'amplitude_equation'"},
        {"missing_statement", 6, "missing key 'statement'"},
        {"bad_label", 3, "must be the paper's label"},
        {"unknown_key", 5, "did you mean 'statement'"},
        {"expression_syntax", 5, "syntax error"},
        {"duplicate_label", 6, "duplicate label"},
        {"bad_ranges", 6, "lower bound"},
        {"not_a_relation", 5, "expected a relation"},
        {"value_not_number", 6, "printed number"},
        {"bad_type", 6, "type must be"},
        {"no_claims", 1, "missing key 'claims'"},
        {"yaml_syntax", 0, "YAML"},
        {"stray_comma", 2, "YAML syntax error"},  // used to hang (YAML::LoadAll)
        {"two_documents", 5, "more than one YAML document"},
        // issue 13: each was an internal error of the verifier (stoi, floating point overflow)
        {"order_overflow", 7, "order must be a positive integer of at most 100"},
        {"range_overflow", 9, "the bounds must be finite numbers"},
        {"exponent_huge", 6, "is too large (exponents at most 10000 in size)"},
        // scripts/fuzz: a YAML node that contains itself was walked until the stack overflowed
        {"yaml_alias_cycle", 5, "a YAML alias inside the node its anchor names"},
        {"function_no_argument", 7, "'cos' takes one argument"},  // was SIGSEGV inside GiNaC (scripts/fuzz)
    };
    for (const auto& c : cases) {
        const std::string path = source(std::string("tests/specs/claims/bad/") + c.file + ".claims.yaml");
        try {
            (void)load_claims(path);
            ADD_FAILURE() << c.file << ": accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().file, path) << c.file;
            if (c.line > 0) {
                EXPECT_EQ(e.where().line, c.line) << c.file << ": " << e.what();
            } else {
                EXPECT_GT(e.where().line, 0) << c.file << ": " << e.what();
            }
            EXPECT_TRUE(contains(e.what(), c.message)) << c.file << ": " << e.what();
            EXPECT_TRUE(contains(e.what(), path + ":")) << e.what();
        }
    }
}

TEST(VerifyClaimsFile, UnknownNamesAreRejectedAtTheirLine) {
    const std::string path = source("tests/specs/claims/bad/unknown_name.claims.yaml");
    try {
        (void)verify_file(path);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 8) << e.what();
        EXPECT_TRUE(contains(e.what(), "unknown name 'delta2'")) << e.what();
    }
}

TEST(VerifyClaimsFile, ExpressionsAreRewrittenExactly) {
    const RewrittenExpression r = rewrite_claim_expression("2*I*diff(A,T1) + 0.158*x + 1e-4/6 + diff(chi,t,2)");
    EXPECT_TRUE(contains(r.text, "(158/1000)"));
    EXPECT_TRUE(contains(r.text, "(1/10000)"));
    ASSERT_EQ(r.derivatives.size(), 2U);
    EXPECT_EQ(r.derivatives[1].order, 2);
    EXPECT_EQ(r.identifiers, std::set<std::string>{"x"});  // diff's arguments are not symbols of the expression
    EXPECT_THROW(rewrite_claim_expression("sinus(x)"), std::invalid_argument);
    const Relation rel = split_relation("-1/2 <= delta1 < 1/2");
    ASSERT_EQ(rel.parts.size(), 3U);
    EXPECT_EQ(rel.ops[0], "<=");
    EXPECT_EQ(rel.ops[1], "<");
}

// ---------------------------------------------------------------------------------------
// Second routes for the paper's claims that do not hold: each takes the tool's verdict on
// the claim and what it derived (the expression, the value, the kind of point), and checks
// it by another route than the verifier's: a short integration, finite differences, plain
// numbers. A change of the verifier's answer fails them.

using State2 = std::array<double, 2>;
using C = std::complex<double>;
using Values = std::map<std::string, C>;

// Integrates s from 0 to t_end with fixed RK4 steps dt, observing each step.
template <class Rhs, class Observer = boost::numeric::odeint::null_observer>
void rk4(const Rhs& rhs, State2& s, double t_end, double dt, Observer observe = {}) {
    boost::numeric::odeint::integrate_const(boost::numeric::odeint::runge_kutta4<State2>(), rhs, s, 0.0, t_end, dt, observe);
}

// The smallest and the largest distance(x) along the trajectory from s over [0, t_end]
// (RK4, step 0.01); min starts at 1, max at 0.
template <class Rhs, class Distance>
std::pair<double, double> distance_range(const Rhs& rhs, State2 s, double t_end, const Distance& distance) {
    double min_r = 1, max_r = 0;
    rk4(rhs, s, t_end, 0.01, [&](const State2& x, double) {
        const double r = distance(x);
        min_r = std::min(min_r, r);
        max_r = std::max(max_r, r);
    });
    return {min_r, max_r};
}

// The tool's verdict on the claim `label` of derivations/<system>.claims.yaml, expected to be `verdict`.
const ClaimVerdict& tool_verdict(const std::string& system, const std::string& label, const std::string& verdict) {
    const ClaimVerdict& v = verdict_of(paper(system), label);
    EXPECT_EQ(secular::to_string(v.verdict), verdict) << label << ": " << v.derived << " | " << v.detail;
    return v;
}

// The parts of the tool's text `text` between `separator`s ("lhs = rhs; lhs = rhs").
std::vector<std::string> split_text(const std::string& text, const std::string& separator) {
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (auto at = text.find(separator); at != std::string::npos; at = text.find(separator, from)) {
        parts.push_back(text.substr(from, at - from));
        from = at + separator.size();
    }
    parts.push_back(text.substr(from));
    return parts;
}

// The right-hand side of "lhs = rhs" as the tool printed it.
std::string rhs_of(const std::string& equation) {
    const auto parts = split_text(equation, " = ");
    EXPECT_EQ(parts.size(), 2U) << equation;
    return parts.back();
}

// z as a GiNaC number (a floating-point one: the expressions are evaluated, not simplified).
GiNaC::ex number(C z) { return GiNaC::numeric(z.real()) + GiNaC::numeric(z.imag()) * GiNaC::I; }

// The expression the tool printed, as a function of the complex variable `variable`, its
// other names at `values` (a name left over is a failure naming it).
std::function<C(C)> tool_function(const std::string& text, const std::string& variable, const Values& values) {
    GiNaC::symtab table;
    GiNaC::ex e = read_expression_adding(text, table);
    GiNaC::exmap given;
    for (const auto& [name, value] : values) {
        if (table.count(name)) given[table.at(name)] = number(value);
    }
    e = e.subs(given);
    const GiNaC::ex x = table.count(variable) ? table.at(variable) : GiNaC::ex(GiNaC::symbol(variable));
    return [e, x, text](C z) {
        const GiNaC::ex v = e.subs(x == number(z)).evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v)) {
            ADD_FAILURE() << "not a number: " << v << " (from the tool's " << text << ")";
            return C(std::nan(""), 0);
        }
        const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(v);
        return C(GiNaC::real(n).to_double(), GiNaC::imag(n).to_double());
    };
}

// The expression the tool printed at `values` (every name given).
C tool_value(const std::string& text, const Values& values) { return tool_function(text, "", values)(C(0, 0)); }

// eq:fpnode and the Duffing "nodal points": the tool says centres, not nodes. Integrating the
// flow from near the fixed point, the distance neither decays nor grows: it oscillates about
// its initial size and comes back (a node would approach or leave monotonically).
TEST(SecondRoute, FpnodeIsACentreByIntegration) {
    EXPECT_EQ(tool_verdict("dimer_well", "eq:fpnode", "fails").derived, "centre");
    const double K = 0.2;
    auto rhs = [K](const State2& s, State2& d, double) {
        const double chi = s[0], th = s[1];
        d[0] = -0.5 * chi * (1 - chi) * std::sin(th);
        d[1] = 2 * K + 0.5 * (2 * chi - 1) * (1 + std::cos(th));
    };
    const double chi_star = 0.5 - K;
    const auto [min_r, max_r] = distance_range(rhs, {chi_star + 0.01, 0.0}, 40.0,
                                               [&](const State2& x) { return std::hypot(x[0] - chi_star, 0.1 * x[1]); });
    // Period 2 pi / sqrt(1/4 - K^2) ~ 13.7: about three turns; the orbit stays at a finite
    // distance from the fixed point and never escapes.
    EXPECT_GT(min_r, 1e-3);
    EXPECT_LT(max_r, 0.05);
}

TEST(SecondRoute, DuffingNodalPointIsACentreByIntegration) {
    EXPECT_EQ(tool_verdict("parametric_duffing", "sec:mathieuamplitude#nodal-point-half-pi", "fails").derived, "centre");
    const double d1 = 0.25;
    auto rhs = [d1](const State2& s, State2& d, double) {
        d[0] = -s[0] / 4 * std::sin(2 * s[1]);
        d[1] = d1 / 2 - std::cos(2 * s[1]) / 4 - 1.5 * s[0] * s[0];
    };
    const double R_star = std::sqrt((d1 + 0.5) / 3);
    const auto [min_r, max_r] = distance_range(rhs, {R_star * 1.02, M_PI / 2}, 60.0,
                                               [&](const State2& x) { return std::hypot(x[0] - R_star, R_star * (x[1] - M_PI / 2)); });
    EXPECT_GT(min_r, 1e-3);
    EXPECT_LT(max_r, 0.1);
}

// sec:mathieuamplitude#A0-node-*: outside the tongue, A = 0 of eq:amplitudeparametric is
// surrounded by closed orbits (a centre, as the tool says): a small orbit keeps its size.
TEST(SecondRoute, DuffingOriginOutsideTheTongueIsACentre) {
    EXPECT_EQ(tool_verdict("parametric_duffing", "sec:mathieuamplitude#A0-node-above", "fails").derived, "centre");
    EXPECT_EQ(tool_verdict("parametric_duffing", "sec:mathieuamplitude#A0-node-below", "fails").derived, "centre");
    for (const double d1 : {0.8, -0.8}) {
        auto rhs = [d1](const State2& s, State2& d, double) {
            const C A(s[0], s[1]);
            const C dA = (-d1 * A + 0.5 * std::conj(A) + 3.0 * std::norm(A) * A) / C(0, 2);
            d[0] = dA.real();
            d[1] = dA.imag();
        };
        const auto [min_r, max_r] = distance_range(rhs, {1e-3, 0}, 100.0, [](const State2& x) { return std::hypot(x[0], x[1]); });
        EXPECT_GT(min_r, 1e-4) << d1;  // neither attracted (a stable node would be)...
        EXPECT_LT(max_r, 1e-2) << d1;  // ...nor repelled
    }
}

// eq:stabfpsepa: the tool's linearisation at chi = 0, cos theta = 4K - 1 against finite
// differences of the (chi, theta) flow there.
TEST(SecondRoute, StabfpsepaByFiniteDifferences) {
    const auto equations = split_text(tool_verdict("dimer_well", "eq:stabfpsepa", "fails").derived, "; ");
    ASSERT_EQ(equations.size(), 2U);
    const double K = 0.2;
    const double th = std::acos(4 * K - 1);
    auto f = [K](double chi, double t, int i) {
        return i == 0 ? -0.5 * chi * (1 - chi) * std::sin(t) : 2 * K + 0.5 * (2 * chi - 1) * (1 + std::cos(t));
    };
    const double h = 1e-6;
    const double dth_dth = (f(0, th + h, 1) - f(0, th - h, 1)) / (2 * h);
    const double dth_dchi = (f(h, th, 1) - f(-h, th, 1)) / (2 * h);
    const double dchi_dchi = (f(h, th, 0) - f(-h, th, 0)) / (2 * h);
    const double dchi_dth = (f(0, th + h, 0) - f(0, th - h, 0)) / (2 * h);
    // The tool's coefficients: each right-hand side at (dchi, dtheta) = (1, 0) and (0, 1).
    const auto coefficient = [&](int row, double dchi, double dtheta) {
        return tool_value(rhs_of(equations[static_cast<std::size_t>(row)]), {{"Kt", K}, {"theta", th}, {"dchi", dchi}, {"dtheta", dtheta}}).real();
    };
    EXPECT_NEAR(coefficient(0, 1, 0), dchi_dchi, 1e-8);
    EXPECT_NEAR(coefficient(0, 0, 1), dchi_dth, 1e-8);
    EXPECT_NEAR(coefficient(1, 1, 0), dth_dchi, 1e-6);  // 4 Kt: the printed linearisation drops it
    EXPECT_NEAR(coefficient(1, 0, 1), dth_dth, 1e-8);   // sin(theta)/2: printed sin(theta)
    EXPECT_GT(std::abs(dth_dth - std::sin(th)), 0.1);
}

// eq:parametricD: B from the amplitude equation with A = a0 exp(-i a0^2 T/4), integrated;
// D = B exp(i a0^2 T/4) follows the tool's equation for D (its conj(D) term -i a0^2/4), not
// the printed one (+i a0^2/4), which the tool calls equivalent under D -> i D.
TEST(SecondRoute, ParametricDByIntegration) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "eq:parametricD", "equivalent");
    EXPECT_TRUE(contains(v.detail, "D_derived = exp(I*Pi/2)*D_stated")) << v.detail;
    const double K = 0.1, a0 = 0.8;
    const std::function<C(C)> derived = tool_function(rhs_of(v.derived), "D", {{"Kt", K}, {"a0", a0}});
    auto b_rhs = [=](const State2& s, State2& d, double T) {
        const C B(s[0], s[1]);
        const C A = a0 * std::exp(C(0, -a0 * a0 * T / 4));
        const C dB = (-2 * K * B + 0.5 * std::norm(B) * B + std::norm(A) * B + 0.5 * A * A * std::conj(B)) / C(0, 2);
        d[0] = dB.real();
        d[1] = dB.imag();
    };
    auto d_rhs = [&derived](const State2& s, State2& d, double) {
        const C dD = derived(C(s[0], s[1]));
        d[0] = dD.real();
        d[1] = dD.imag();
    };
    auto printed_rhs = [=](const State2& s, State2& d, double) {
        const C D(s[0], s[1]);
        const C dD = C(0, 1) * (K - a0 * a0 / 4) * D + C(0, 1) * (a0 * a0 / 4) * std::conj(D) - C(0, 0.25) * std::norm(D) * D;
        d[0] = dD.real();
        d[1] = dD.imag();
    };
    State2 b{0.3, 0.1};
    State2 dd{0.3, 0.1};
    State2 dp{0.3, 0.1};
    const double T = 5;
    rk4(b_rhs, b, T, 1e-3);
    rk4(d_rhs, dd, T, 1e-3);
    rk4(printed_rhs, dp, T, 1e-3);
    const C D_from_B = C(b[0], b[1]) * std::exp(C(0, a0 * a0 * T / 4));
    EXPECT_LT(std::abs(D_from_B - C(dd[0], dd[1])), 1e-8);  // the tool's equation
    EXPECT_GT(std::abs(D_from_B - C(dp[0], dp[1])), 1e-2);  // printed: +i a0^2/4 conj(D)
    // ... and the printed one is the derived one for i D (the tool's constant phase rotation by pi/2).
    State2 dq{0.1, -0.3};  // -i * (0.3 + 0.1 i)
    rk4(printed_rhs, dq, T, 1e-3);
    EXPECT_LT(std::abs(C(0, 1) * C(dq[0], dq[1]) - D_from_B), 1e-8);
}

// sec:wellparametric#B-solution: 4 i dB/dT2 = -4 K B + |B|^2 B integrated from b0 e^{i psi0}
// ends where the tool's solution is at T, not where the printed one is.
TEST(SecondRoute, BSolutionByIntegration) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "sec:wellparametric#B-solution", "fails");
    const double K = 0.3, b0 = 0.5, psi0 = 0.4, T = 3;
    auto rhs = [=](const State2& s, State2& d, double) {
        const C B(s[0], s[1]);
        const C dB = (-4 * K * B + std::norm(B) * B) / C(0, 4);
        d[0] = dB.real();
        d[1] = dB.imag();
    };
    State2 s{b0 * std::cos(psi0), b0 * std::sin(psi0)};
    rk4(rhs, s, T, 1e-3);
    const C B(s[0], s[1]);
    const C printed = b0 * std::exp(C(0, -1) * ((K - b0 * b0 / 4) * T + psi0));
    const C derived = tool_value(rhs_of(v.derived), {{"b0", b0}, {"psi0", psi0}, {"Kt", K}, {"T2", T}});
    EXPECT_LT(std::abs(B - derived), 1e-9);
    EXPECT_GT(std::abs(B - printed), 0.1);
}

// The J of the captions from eq:valJ (Kt = 0.158, theta0 = 0) in plain arithmetic against the
// tool's values, and the open/closed classification against J_sep = 1/8 - Kt against the tool's.
TEST(SecondRoute, CaptionValuesOfJ) {
    const double K = 0.158;
    auto J = [K](double chi) { return 0.125 - 0.5 * chi * (1 - chi) - K * (1 - chi); };
    // The value the tool computed: "J = -0.033 (-0.0333415)", the full number in parentheses.
    const auto tool_J = [](const std::string& label, const std::string& verdict) {
        const std::string derived = tool_verdict("dimer_well", label, verdict).derived;
        const auto open = derived.rfind('(');
        EXPECT_NE(open, std::string::npos) << label << ": " << derived;
        return open == std::string::npos ? std::nan("") : std::stod(derived.substr(open + 1));
    };
    for (const auto& [label, chi, verdict] : std::vector<std::tuple<std::string, double, std::string>>{
             {"fig:PortraitPhaseCalc#chi0-0.8-J", 0.8, "holds"},
             {"fig:PortraitPhaseCalc#chi0-0.64-J", 0.64, "holds"},
             {"fig:PortraitPhaseCalc#chi0-0.48-J", 0.48, "holds"},
             {"fig:PortraitPhaseCalc#chi0-0.32-J", 0.32, "holds"},
             {"fig:PortraitPhaseCalc#chi0-0.16-J", 0.16, "holds"},
             {"fig:PortraitPhaseCalc#chi0-0.001-J", 0.001, "fails"},  // printed -0.034
             {"fig:evoltimedata#chi0-J", 0.52, "fails"},              // printed -0.082 (that is J(0.48))
             {"fig:evoltimedata#chi0-J-bottom", 0.999, "fails"},      // printed -0.034 (that is about J(0.001))
         }) {
        EXPECT_NEAR(tool_J(label, verdict), J(chi), 1e-6) << label;
    }
    EXPECT_NEAR(J(0.8), 0.013, 5e-4);
    EXPECT_NEAR(J(0.001), -0.0333, 1e-4);
    const double sep = 0.125 - K;
    EXPECT_LT(J(0.52), sep);  // closed, printed "open"
    EXPECT_EQ(tool_verdict("dimer_well", "fig:evoltimedata#open", "fails").derived, "closed");
    EXPECT_GT(J(0.999), sep);  // open, printed "closed"
    EXPECT_EQ(tool_verdict("dimer_well", "fig:evoltimedata#closed", "fails").derived, "open");
    EXPECT_LT(J(0.001), sep);  // chi0 = 0.001 is (barely) closed
}

// eq:solchiplusmoins#condition: chi_-^+ >= 0 goes with J <= 1/8 - Kt, the tool's implication.
TEST(SecondRoute, ChiMinusConditionByNumbers) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "eq:solchiplusmoins#condition", "fails");
    const Relation derived = split_relation(v.derived);
    ASSERT_EQ(derived.ops, std::vector<std::string>{"<="}) << v.derived;
    const double K = 0.2;
    auto chi_minus = [K](double J) { return 0.5 - K - std::sqrt((K + 0.5) * (K + 0.5) - 0.25 + 2 * J); };
    const auto tool_says = [&](double J) {
        const Values at{{"J", J}, {"Kt", K}};
        return tool_value(derived.parts[0], at).real() <= tool_value(derived.parts[1], at).real();
    };
    // J where chi_-^+ is real ((Kt + 1/2)^2 - 1/4 + 2 J >= 0: J >= -0.12), on both sides of 1/8 - Kt = -0.075.
    for (const double J : {-0.11, 0.125 - K - 0.01, 0.125 - K + 0.01, 0.05}) {
        EXPECT_EQ(chi_minus(J) >= 0, tool_says(J)) << "J = " << J;
    }
    EXPECT_GE(chi_minus(0.125 - K - 0.01), 0.0);
    EXPECT_LT(chi_minus(0.125 - K + 0.01), 0.0);
}

// sec:wellportrait#theta-increases: dtheta/dT2 < 0 near chi = 0, theta = 0 in the AP regime;
// the tool's dtheta/dT2 is the (chi, theta) flow's there, and negative.
TEST(SecondRoute, ThetaDecreasesSomewhere) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "sec:wellportrait#theta-increases", "fails");
    const auto sides = split_text(v.derived, " > ");
    ASSERT_EQ(sides.size(), 2U) << v.derived;
    EXPECT_TRUE(contains(v.detail, "is violated at")) << v.detail;
    const double K = 0.2, chi = 0.1, theta = 0;
    const double dtheta = 2 * K + 0.5 * (2 * chi - 1) * (1 + std::cos(theta));
    EXPECT_LT(dtheta, 0);
    EXPECT_NEAR(tool_value(sides[0], {{"Kt", K}, {"chi", chi}, {"theta", theta}}).real(), dtheta, 1e-12);
}

// sec:wellportrait#J-local-minimum: around chi = 0, cos theta* = 4K - 1, J takes values
// below and above J_sep = 1/8 - K: a saddle of J, as the tool says, not a minimum.
TEST(SecondRoute, JIsNotMinimalOnTheSeparatrixPoints) {
    EXPECT_EQ(tool_verdict("dimer_well", "sec:wellportrait#J-local-minimum", "fails").derived, "saddle");
    const double K = 0.2;
    const double th = std::acos(4 * K - 1);
    auto J = [K](double chi, double t) { return 0.125 - 0.25 * chi * (1 - chi) * (1 + std::cos(t)) - K * (1 - chi); };
    const double sep = 0.125 - K;
    EXPECT_NEAR(J(0, th), sep, 1e-12);
    EXPECT_LT(J(0.01, th - 0.3), sep);
    EXPECT_GT(J(0.01, th + 0.3), sep);
}

// sec:wellparametric#dA-prime: the part of 2i dA/dT2 (eq:Amplitude) linear in A, with
// B = b0 exp(i psi), at a small A: the tool's b0^2 A + (b0^2/2) e^{2 i psi} conj(A), not the
// printed b0^2/4 A + (a b0^2/2) e^{2 i psi} conj(A).
TEST(SecondRoute, LinearisedAEquationByNumbers) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "sec:wellparametric#dA-prime", "fails");
    const double b0 = 0.7, psi = 0.3, a = 0.9;
    const C B = b0 * std::exp(C(0, psi));
    const C A(1e-7, -2e-7);
    const C full = 0.5 * std::norm(A) * A + std::norm(B) * A + 0.5 * B * B * std::conj(A);
    const C derived = tool_value(rhs_of(v.derived), {{"b0", b0}, {"psi", psi}, {"dAp", A}});
    const C printed = b0 * b0 / 4 * A + a * b0 * b0 / 2 * std::exp(C(0, 2 * psi)) * std::conj(A);
    EXPECT_LT(std::abs(full - derived), 1e-6 * std::abs(full));
    EXPECT_GT(std::abs(full - printed), 0.1 * std::abs(full));
}

// eq:potadim: -grad U by finite differences is the tool's -dU/dq, twice the right-hand side
// of eq:FuscoExact (the tool's equivalence: mass 2 per normal mode).
TEST(SecondRoute, PotentialGradientIsTwiceTheForce) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "eq:potadim", "equivalent");
    const auto gradient = split_text(v.derived, "; ");
    ASSERT_EQ(gradient.size(), 2U) << v.derived;
    const double K = 0.05;  // K = eps^2 Kt
    auto U = [K](double x, double y) { return 2 * (1 - std::cos(x) * std::cos(y) + K * y * y); };
    const double x = 0.3, y = -0.2, h = 1e-6;
    const double fx = -(U(x + h, y) - U(x - h, y)) / (2 * h);
    const double fy = -(U(x, y + h) - U(x, y - h)) / (2 * h);
    const Values at{{"x", x}, {"y", y}, {"Kt", K}, {"eps", 1}};
    EXPECT_NEAR(tool_value(rhs_of(gradient[0]), at).real(), fx, 1e-8);
    EXPECT_NEAR(tool_value(rhs_of(gradient[1]), at).real(), fy, 1e-8);
    EXPECT_NEAR(fx, 2 * (-std::sin(x) * std::cos(y)), 1e-8);
    EXPECT_NEAR(fy, 2 * (-2 * K * y - std::cos(x) * std::sin(y)), 1e-8);
}

// eq:constW: with the stated convention -H = sum qdot dL/dqdot - L, the Lagrangian's energy
// function is +V, the tool's invariant; the printed H is -V (the tool: H = -H_derived).
TEST(SecondRoute, ConstWSign) {
    const ClaimVerdict& v = tool_verdict("dimer_well", "eq:constW", "equivalent");
    EXPECT_TRUE(contains(v.detail, "H = -H_derived")) << v.detail;
    const double K = 0.2;
    const C A(0.3, -0.2), B(0.1, 0.4);
    const double V = (std::pow(std::norm(A), 2) + std::pow(std::norm(B), 2)) / 4 + std::norm(A) * std::norm(B) - 2 * K * std::norm(B) +
                     ((B * B * std::conj(A) * std::conj(A) + A * A * std::conj(B) * std::conj(B)) / 4.0).real();
    // L = kinetic (linear and homogeneous in the velocities) + V, so sum qdot dL/dqdot - L = -V,
    // and -H = -V gives H = V.
    const double printed = 2 * K * std::norm(B) - std::norm(A) * std::norm(B) - (std::pow(std::norm(A), 2) + std::pow(std::norm(B), 2)) / 4 -
                           ((B * B * std::conj(A) * std::conj(A) + A * A * std::conj(B) * std::conj(B)) / 4.0).real();
    EXPECT_NEAR(tool_value(rhs_of(v.derived), {{"A", A}, {"B", B}, {"Kt", K}}).real(), V, 1e-14);
    EXPECT_NEAR(printed, -V, 1e-14);
}

// ---------------------------------------------------------------------------------------
// The command line: `secular verify` end to end.

#ifdef SECULAR_EXE
struct CliRun {
    int status = -1;
    std::string out;
    std::string err;
};

CliRun run_secular(const std::string& args) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "secular_test_verify";
    fs::create_directories(dir);
    // One file per test process: ctest runs the tests of this file in parallel.
    const fs::path err = dir / ("stderr." + std::to_string(getpid()) + ".txt");
    const std::string command = "cd '" + std::string(SECULAR_SOURCE_DIR) + "' && '" + SECULAR_EXE + "' " + args + " 2>'" + err.string() + "'";
    const secular::test::ShellRun shell = secular::test::run_shell(command);
    CliRun r;
    r.status = shell.status;
    r.out = shell.out;
    std::ifstream in(err);
    std::ostringstream os;
    os << in.rdbuf();
    r.err = os.str();
    return r;
}

TEST(VerifyCli, DefaultRunReportsAndExitStatuses) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "secular_test_verify_reports";
    fs::remove_all(dir);
    const CliRun r = run_secular("verify --report '" + (dir / "verify.md").string() + "' --json '" + (dir / "verify.json").string() + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "eq:fpnode"));
    EXPECT_TRUE(contains(r.out, "claims:"));
    std::ifstream in(dir / "verify.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_GT(j["claims"].size(), 100U);
    EXPECT_GT(j["summary"]["fails"].get<int>(), 0);
    EXPECT_TRUE(fs::exists(dir / "verify.md"));
    // Failures are findings: exit 1 only with --strict.
    EXPECT_EQ(run_secular("verify derivations/dimer_well.yaml --strict").status, 1);
    EXPECT_EQ(run_secular("verify tests/specs/claims/sliding.claims.yaml").status, 0);
}

TEST(VerifyCli, BadClaimsFileExitsTwoWithFileAndLine) {
    const CliRun r = run_secular("verify tests/specs/claims/bad/unknown_kind.claims.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "tests/specs/claims/bad/unknown_kind.claims.yaml:4:")) << r.err;
    const CliRun u = run_secular("verify tests/specs/claims/bad/unknown_name.claims.yaml");
    EXPECT_EQ(u.status, 2);
    EXPECT_TRUE(contains(u.err, "unknown_name.claims.yaml:8:")) << u.err;
    EXPECT_EQ(run_secular("verify no/such/dir").status, 2);
    EXPECT_EQ(run_secular("verify tests/specs/textbook").status, 2);  // no claims files there
}
TEST(VerifyCli, ASpecOfAFolderThatCannotBeExpandedIsNamed) {
    // A folder of claims whose spec the engine cannot expand: exit 2, and the message says which spec.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("secular_test_verify_unexpandable_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(fs::path(SECULAR_SOURCE_DIR) / "tests/specs/bad/sqrt_of_coordinate.yaml", dir / "sq.yaml");
    std::ofstream(dir / "sq.claims.yaml") << "spec: sq.yaml\nclaims:\n  - label: eq:x\n    kind: identity\n    statement: \"x = x\"\n";
    const CliRun r = run_secular("verify '" + dir.string() + "'");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find((dir / "sq.yaml").string()), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    fs::remove_all(dir);
}

TEST(VerifyCli, ASpecThatCannotBeAnalysedIsAnErrorEntryAndTheOthersAreVerified) {
    // A folder of two specs: a self-excited Mathieu equation whose tongue cannot be found
    // (trace > 0: unstable for every delta1) and the parametric Duffing oscillator. The first
    // is an error naming its analysis.tongue line; the second is verified all the same.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("secular_test_verify_one_bad_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "self_excited.yaml") << "name: self_excited\nparameters: [delta1]\nequations:\n"
                                                "  u: \"eps/5*diff(u,t) - (1 + eps*delta1 - eps*cos(2*t))*u\"\n"
                                                "expansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\n"
                                                "leading:\n  u0: {oscillator: 1, amplitude: A}\n"
                                                "analysis:\n  tongue: {parameter: delta1}\n";  // the tongue at line 11
    std::ofstream(dir / "self_excited.claims.yaml") << "spec: self_excited.yaml\nclaims:\n  - label: eq:x\n    kind: identity\n"
                                                       "    statement: \"delta1 = delta1\"\n";
    fs::copy_file(fs::path(SECULAR_SOURCE_DIR) / "derivations/parametric_duffing.yaml", dir / "duffing.yaml");
    std::ofstream(dir / "duffing.claims.yaml") << "spec: duffing.yaml\nclaims:\n  - label: eq:u1\n    kind: correction\n"
                                                  "    statement: \"u1 = -(1/16*A + 1/8*A^3)*exp(3*I*T0) - (1/16*conjugate(A) + 1/8*conjugate(A)^3)*exp(-3*I*T0)\"\n";
    const fs::path json = dir / "out" / "verify.json";
    const fs::path md = dir / "out" / "verify.md";
    const CliRun r = run_secular("verify '" + dir.string() + "' --json '" + json.string() + "' --report '" + md.string() + "'");
    // Input to change: exit 2, after the other file's verdicts and both reports were written.
    EXPECT_EQ(r.status, 2) << r.err;
    const std::string place = (dir / "self_excited.yaml").string() + ":11:";
    EXPECT_TRUE(contains(r.err, place)) << r.err;
    EXPECT_TRUE(contains(r.out, place)) << r.out;
    EXPECT_TRUE(contains(r.out, "holds      eq:u1")) << r.out;
    EXPECT_TRUE(contains(r.out, "1 claims file not verified")) << r.out;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("errors").size(), 1U) << j.dump(2);
    const auto& e = j.at("errors").at(0);
    EXPECT_EQ(e.at("file").get<std::string>(), (dir / "self_excited.yaml").string());
    EXPECT_EQ(e.at("line").get<int>(), 11);
    EXPECT_TRUE(contains(e.at("message").get<std::string>(), "trace")) << e.dump();
    EXPECT_FALSE(e.at("internal").get<bool>());
    ASSERT_EQ(j.at("claims").size(), 1U);
    EXPECT_EQ(j.at("claims").at(0).at("verdict"), "holds");
    EXPECT_EQ(j.at("summary").at("errors"), 1);
    std::ifstream mdin(md);
    std::ostringstream mds;
    mds << mdin.rdbuf();
    EXPECT_TRUE(contains(mds.str(), "Files that could not be verified")) << mds.str();
    EXPECT_TRUE(contains(mds.str(), place)) << mds.str();
    // The same spec alone through analyze: exit 2 at the same place.
    const CliRun a = run_secular("analyze '" + (dir / "self_excited.yaml").string() + "'");
    EXPECT_EQ(a.status, 2) << a.err;
    EXPECT_TRUE(contains(a.err, place + "11: cannot analyse: tongue")) << a.err;
    fs::remove_all(dir);
}
#endif

}  // namespace

namespace {

// Verdicts that know what certified: a claim resting on an expansion that does not certify
// does not simply hold; one about the full equations does; a failure stays a failure.
TEST(VerifyCertification, AClaimOnAnUncertifiedExpansionIsKeptApartFromHolds) {
    auto make = [](const std::string& kind, secular::Verdict verdict) {
        ClaimVerdict v;
        v.label = "eq:" + kind;
        v.kind = kind;
        v.verdict = verdict;
        return v;
    };
    SystemVerification s;
    s.name = "sys";
    s.verdicts = {make("amplitude_equation", secular::Verdict::holds), make("tongue", secular::Verdict::equivalent),
                  make("taylor", secular::Verdict::holds), make("correction", secular::Verdict::fails)};
    std::vector<SystemVerification> certified{s};
    apply_certification(certified, {{"sys", {true, "order 2"}}});
    EXPECT_EQ(secular::to_string(certified[0].verdicts[0].verdict), "holds");  // certified: unchanged
    std::vector<SystemVerification> not_certified{s};
    apply_certification(not_certified, {{"sys", {false, "expected order 2, fitted 0.53"}}});
    const auto& v = not_certified[0].verdicts;
    EXPECT_EQ(secular::to_string(v[0].verdict), "holds_uncertified");
    EXPECT_NE(v[0].detail.find("fitted 0.53"), std::string::npos) << v[0].detail;
    EXPECT_EQ(secular::to_string(v[1].verdict), "equivalent_uncertified");
    EXPECT_EQ(secular::to_string(v[2].verdict), "holds");  // about the full equations: it does not rest on the expansion
    EXPECT_EQ(secular::to_string(v[3].verdict), "fails");
    const VerdictCounts c = count_verdicts(not_certified);
    EXPECT_EQ(c.holds, 1);
    EXPECT_EQ(c.uncertified, 2);
    EXPECT_EQ(c.fails, 1);
    EXPECT_EQ(c.total(), 4);
    // The JSON's counts and its claims say the same.
    const auto j = verification_json(not_certified);
    EXPECT_EQ(j.at("summary").at("uncertified"), 2);
    EXPECT_EQ(j.at("claims")[0].at("verdict"), "holds_uncertified");
}

}  // namespace
