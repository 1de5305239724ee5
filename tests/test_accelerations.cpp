// Second derivatives on the right-hand side (issue 22, part 3): the loader solves the equations
// for the accelerations exactly (symbolic/spec/accelerations.h), the engine expands the solved
// equations, certify integrates them.
//
// Before the change every spec here was refused at its first diff(q,t,2) ("malformed
// derivative: write diff(q,t) for a coordinate q"). Can these tests fail? Tried by hand (then
// reverted): with the cofactors' signs flipped in solve_accelerations, the known answers, the
// hand-solved system, the order-one inertia and the refusals' messages (a mass matrix printed)
// all fail.
#include "derivation_checks.h"
#include "shell.h"
#include "study/certification.h"
#include "study/study.h"
#include "symbolic/spec/accelerations.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using secular::test::Derived;
using secular::test::derive_file;
using secular::test::derive_text;
using secular::test::has_equation;
using secular::test::parse;
using secular::test::same_expression;
using secular::test::source_path;

// The spec's text with one equation's right-hand side replaced (the same system, written
// another way).
std::string with_equation(std::string text, const std::string& old_rhs, const std::string& new_rhs) {
    const std::string quoted = "\"" + old_rhs + "\"";
    const auto at = text.find(quoted);
    EXPECT_NE(at, std::string::npos) << old_rhs;
    if (at != std::string::npos) text.replace(at, quoted.size(), "\"" + new_rhs + "\"");
    return text;
}

struct Expected {
    std::string amplitude;
    int timescale;
    std::string rhs;  // dA/dTk itself
};

void expect_equations(const Derived& d, const std::vector<Expected>& expected) {
    EXPECT_EQ(d.derivation.equations.size(), expected.size()) << "the number of amplitude equations of " << d.derivation.name;
    for (const auto& e : expected) {
        SCOPED_TRACE("d" + e.amplitude + "/dT" + std::to_string(e.timescale) + " of " + d.derivation.name);
        ASSERT_TRUE(has_equation(d.derivation, e.amplitude, e.timescale));
        EXPECT_TRUE(same_expression(d.derivation.equation(e.amplitude, e.timescale)->rhs, parse(e.rhs, d.symbols)));
    }
}

// The same amplitude equations, each exactly (the derivations of two specs of one system).
void expect_same_equations(const Derived& a, const Derived& b) {
    ASSERT_EQ(a.derivation.equations.size(), b.derivation.equations.size());
    for (const auto& eq : a.derivation.equations) {
        SCOPED_TRACE("d" + eq.amplitude + "/dT" + std::to_string(eq.timescale));
        ASSERT_TRUE(has_equation(b.derivation, eq.amplitude, eq.timescale));
        // Each derivation has its own amplitude symbols: compare through the printed form read
        // back in the second one's symbols.
        EXPECT_TRUE(same_expression(parse(secular::test::str(eq.rhs), b.symbols), b.derivation.equation(eq.amplitude, eq.timescale)->rhs));
    }
}

GiNaC::ex rhs_of(const secular::Spec& spec, const std::string& coordinate) { return spec.coordinate(coordinate).rhs; }

// Each spec has its own symbols: a's expression in b's, by name.
GiNaC::ex in_symbols_of(const secular::Spec& b, const secular::Spec& a, const GiNaC::ex& e) {
    GiNaC::exmap m;
    std::vector<std::string> names{a.time_name, a.small_name};
    names.insert(names.end(), a.parameters.begin(), a.parameters.end());
    for (const auto& c : a.coordinates) {
        names.push_back(c.name);
        names.push_back(c.derivative_name);
    }
    for (const auto& n : names) m[a.symbols.at(n)] = b.symbols.at(n);
    return e.subs(m, GiNaC::subs_options::no_pattern);
}

// The right-hand sides of coordinate q in two specs of one system are equal.
::testing::AssertionResult same_rhs(const secular::Spec& a, const secular::Spec& b, const std::string& q) {
    const GiNaC::ex ea = in_symbols_of(b, a, rhs_of(a, q)), eb = rhs_of(b, q);
    if ((ea - eb).normal().is_zero()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << q << "'' = " << ea << "\n  and " << eb;
}

bool has_symbol_named(const GiNaC::ex& e, const std::string& name) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name() == name) return true;
    return false;
}

// ---------------------------------------------------------------------------------------
// Known answers

// tests/specs/textbook/inertial_coupling.yaml: the mass matrix [[1, eps*beta], [eps*gamma, 1]]
// shifts the normal-mode frequencies at eps^2 by -beta*gamma/6 and +4/3*beta*gamma (the roots
// of det(K - w^2 M)); the cubic's terms are the free Duffing oscillator's.
TEST(Accelerations, InertialCouplingToSecondOrderHasTheNormalModeShifts) {
    expect_equations(derive_file("tests/specs/textbook/inertial_coupling.yaml"),
                     {{"A", 1, "3/2*I*alpha*A^2*conjugate(A)"},
                      {"A", 2, "-15/16*I*alpha^2*A^3*conjugate(A)^2 - I*beta*gamma/6*A"},
                      {"B", 1, "0"},
                      {"B", 2, "4/3*I*beta*gamma*B"}});
}

TEST(Accelerations, InertialCouplingIsTheSystemSolvedByHand) {
    // a_u = (F_u - eps*beta*F_v)/(1 - eps^2*beta*gamma), a_v = (F_v - eps*gamma*F_u)/(...),
    // with F_u = -u - eps*alpha*u^3, F_v = -4*v: the loader's solution exactly, and the same
    // amplitude equations from the spec written so.
    const std::string text = secular::test::slurp(secular::test::source_path("tests/specs/textbook/inertial_coupling.yaml"));
    const std::string u_hand = "(-u - eps*alpha*u^3 + 4*eps*beta*v)/(1 - eps^2*beta*gamma)";
    const std::string v_hand = "(-4*v + eps*gamma*(u + eps*alpha*u^3))/(1 - eps^2*beta*gamma)";
    std::string hand = with_equation(text, "-u - eps*(alpha*u^3 + beta*diff(v,t,2))", u_hand);
    hand = with_equation(hand, "-4*v - eps*gamma*diff(u,t,2)", v_hand);
    const secular::Spec solved = secular::parse_spec(text, "inertial_coupling.yaml");
    const secular::Spec by_hand = secular::parse_spec(hand, "by_hand.yaml");
    for (const char* q : {"u", "v"}) {
        SCOPED_TRACE(q);
        EXPECT_TRUE(same_rhs(solved, by_hand, q));
        EXPECT_FALSE(has_symbol_named(rhs_of(solved, q), "diff(v,t,2)")) << rhs_of(solved, q);
        EXPECT_FALSE(has_symbol_named(rhs_of(solved, q), "diff(u,t,2)")) << rhs_of(solved, q);
    }
    EXPECT_EQ(solved.coordinate("u").rhs_text, "-u - eps*(alpha*u^3 + beta*diff(v,t,2))") << "the text as written, for messages";
    expect_same_equations(secular::test::derive_spec(solved), secular::test::derive_spec(by_hand));
}

TEST(Accelerations, TheThreeSpellingsOfTheAccelerationAreOne) {
    const std::string text = secular::test::slurp(secular::test::source_path("tests/specs/textbook/inertial_coupling.yaml"));
    const secular::Spec plain = secular::parse_spec(text, "plain.yaml");
    for (const std::string spelling : {"diff(u,t,t)", "diff(diff(u,t),t)", "diff( diff( u , t ) , t )", "diff(u, t, 2)"}) {
        SCOPED_TRACE(spelling);
        const secular::Spec other = secular::parse_spec(with_equation(text, "-4*v - eps*gamma*diff(u,t,2)", "-4*v - eps*gamma*" + spelling), "other.yaml");
        for (const char* q : {"u", "v"}) EXPECT_TRUE(same_rhs(plain, other, q));
    }
}

// tests/specs/textbook/order_one_inertia.yaml: masses 4 and 2 on the diagonal, divided out
// exactly; the damped Duffing oscillator with cubic alpha/4 (Nayfeh 1981, 6.1.3 and 6.2.1).
TEST(Accelerations, OrderOneDiagonalInertiaIsDividedOut) {
    const Derived d = derive_file("tests/specs/textbook/order_one_inertia.yaml");
    expect_equations(d, {{"A", 1, "-mu*A + 3/8*I*alpha*A^2*conjugate(A)"}, {"B", 1, "0"}});
    // v'' = -4*v - eps*gamma/2*u'' with u'' = -u - eps*(...): the order-one part is -4*v.
    const auto& s = d.spec;
    const GiNaC::ex v = s.symbols.at("v"), u = s.symbols.at("u"), eps = s.small();
    EXPECT_TRUE((rhs_of(s, "v").subs(eps == 0) + 4 * v).normal().is_zero()) << rhs_of(s, "v");
    EXPECT_TRUE((rhs_of(s, "u").diff(GiNaC::ex_to<GiNaC::symbol>(u)).subs(GiNaC::lst{u == 0, v == 0, eps == 0}) + 1).is_zero());
}

// tests/specs/textbook/nonlinear_inertia.yaml: (1 + eps*u^2) u'' + eps*u*u'^2 + u = 0. The
// mass depends on the coordinate: the quotient is expanded in eps; against the same system
// with the quotient expanded by hand to eps^2, which is all the second order sees.
TEST(Accelerations, APositionDependentMassIsExpandedExactly) {
    const Derived d = derive_file("tests/specs/textbook/nonlinear_inertia.yaml");
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", 1)->rhs, parse("-I*A^2*conjugate(A)", d.symbols)));
    const std::string text = secular::test::slurp(secular::test::source_path("tests/specs/textbook/nonlinear_inertia.yaml"));
    const Derived by_hand = derive_text(with_equation(text, "-u - eps*(u^2*diff(u,t,2) + u*diff(u,t)^2)",
                                                      "-u + eps*(u^3 - u*diff(u,t)^2) - eps^2*(u^5 - u^3*diff(u,t)^2)"));
    expect_same_equations(d, by_hand);
    // The full equation is the exact quotient, not its expansion.
    const auto& s = d.spec;
    const GiNaC::ex u = s.symbols.at("u"), du = s.symbols.at("diff(u,t)"), eps = s.small();
    EXPECT_TRUE((rhs_of(s, "u") + (u + eps * u * du * du) / (1 + eps * u * u)).normal().is_zero()) << rhs_of(s, "u");
}

// A parametric inertia, (1 + eps*beta*cos(2t)) u'' + u = 0: the time enters the denominator,
// which the engine expands with the forcing's harmonics. At first order it is Mathieu's
// equation u'' + (1 - eps*beta*cos(2t)) u = 0 (Nayfeh 1981, sec. 6.1.4: dA/dT1 =
// -I*beta/4*conj(A)); the second order against the quotient expanded by hand to eps^2.
TEST(Accelerations, AParametricInertiaIsExpandedWithItsForcing) {
    auto spec = [](const std::string& rhs) {
        return "name: parametric_inertia\nparameters: [beta]\nequations:\n  u: \"" + rhs +
               "\"\nexpansion:\n  u: \"u0 + eps*u1 + eps^2*u2\"\ntimescales: [T0, T1, T2]\nleading:\n"
               "  u0: {oscillator: 1, amplitude: A}\n";
    };
    const Derived d = derive_text(spec("-u - eps*beta*cos(2*t)*diff(u,t,2)"));
    ASSERT_TRUE(has_equation(d.derivation, "A", 1));
    EXPECT_TRUE(same_expression(d.derivation.equation("A", 1)->rhs, parse("-I*beta/4*conjugate(A)", d.symbols)));
    expect_same_equations(d, derive_text(spec("-u + eps*beta*cos(2*t)*u - eps^2*beta^2*cos(2*t)^2*u")));
}

// ---------------------------------------------------------------------------------------
// Refusals, each with its place and its words

std::string refusal(const std::string& relative) {
    try {
        (void)secular::test::derive_file(relative);
    } catch (const secular::InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(Accelerations, SpecsThatCannotBeSolvedForTheAccelerationsAreRefusedWithTheReason) {
    const std::string bad = source_path("tests/specs/bad/");
    const std::pair<const char*, std::string> cases[] = {
        {"acceleration_squared.yaml",
         ":5:21: the equation for u is not linear in the accelerations (in diff(v,t,2)^2): the engine solves M*a = F for them, "
         "so each may appear only to the first power, times a factor free of accelerations"},
        {"acceleration_in_function.yaml",
         ":6:24: the equation for v is not linear in the accelerations (in sin(diff(v,t,2))): the engine solves M*a = F for them, "
         "so each may appear only to the first power, times a factor free of accelerations"},
        {"mass_matrix_singular.yaml",
         ":6:12: the accelerations cannot be solved for: the mass matrix [[1,1],[1,1]] of (diff(u,t,2), diff(v,t,2)) is singular "
         "at every state (its determinant vanishes identically)"},
        {"mass_matrix_singular_at_rest.yaml",
         ":6:28: the accelerations cannot be solved for: the mass matrix [[-2*eps+u]] of (diff(u,t,2)) is singular at u = 0, "
         "diff(u,t) = 0, eps = 0, where the expansion starts (its determinant -2*eps+u vanishes there)"},
        {"acceleration_third_order.yaml",
         ":5:25: diff(q,t,3): derivatives of order 3 are not allowed (the equations are of second order: at most diff(q,t,2)) "
         "in the equation for u"},
        {"inertia_coupled_at_order_one.yaml",
         ":6:16: the mass matrix at order one, [[1,1/2],[1/2,1]], couples the coordinates: solved for the accelerations, the "
         "equation for u has the order-one linear term 8/3*v in v, so the oscillators of `leading` are not its modes; expand in "
         "the normal modes with `leading: {modes: [...]}`"},
        {"inertia_depends_on_time.yaml",
         ":6:19: the mass matrix at order one, [[1+cos(t)]], depends on the time t: the order-one equations are not those of "
         "oscillators of constant frequency (put eps in front of the time-dependent inertia)"},
    };
    for (const auto& [file, message] : cases) EXPECT_EQ(refusal("tests/specs/bad/" + std::string(file)), bad + file + message);
}

TEST(Accelerations, SecondDerivativesStayRefusedOutsideTheEquations) {
    const std::string text = secular::test::slurp(secular::test::source_path("tests/specs/textbook/nonlinear_inertia.yaml"));
    const auto at = text.find("u: {value: 1, rate: 0}");
    ASSERT_NE(at, std::string::npos);
    std::string bad = text;
    bad.replace(at, std::string("u: {value: 1, rate: 0}").size(), "u: {value: \"diff(u,t,2)\", rate: 0}");
    try {
        (void)secular::parse_spec(bad, "bad.yaml");
        ADD_FAILURE() << "accepted";
    } catch (const secular::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("derivatives are not allowed in certify.initial.u.value"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------------------------------
// The solved equations through certify (code compiled at run time, a fresh cache)

struct Certified {
    const char* spec;
    double order;  // the predicted order
};

class CertifyAccelerations : public ::testing::TestWithParam<Certified> {};

TEST_P(CertifyAccelerations, TheSolvedFullEquationsCertifyTheAmplitudeEquations) {
    const auto cache = std::filesystem::temp_directory_path() / ("secular-accelerations-" + std::string(GetParam().spec));
    std::filesystem::remove_all(cache);
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    const auto study = secular::Study::load(source_path("tests/specs/textbook/" + std::string(GetParam().spec) + ".yaml"));
    const auto outcome = secular::certify(study);
    unsetenv("XDG_CACHE_HOME");
    std::filesystem::remove_all(cache);
    const auto& r = outcome.result;
    EXPECT_EQ(r.expected_order, GetParam().order);
    EXPECT_EQ(r.verdict, secular::numeric::Certification::certified) << "fitted " << r.fitted_order << ", with the phase " << r.phase_fitted_order;
    EXPECT_NEAR(r.phase_fitted_order, GetParam().order, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Textbook, CertifyAccelerations,
                         ::testing::Values(Certified{"inertial_coupling", 2}, Certified{"order_one_inertia", 1},
                                           Certified{"nonlinear_inertia", 2}),
                         [](const auto& p) { return std::string(p.param.spec); });

}  // namespace
