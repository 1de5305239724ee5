// Normal modes (leading: {modes: [A, B, ...]}, symbolic/spec/normal_modes.h): the modes found, the
// modes' amplitude equations against the answers derived by hand in the specs' comments
// (tests/specs/textbook/coupled_pendula*.yaml, pendulum_spring_13.yaml), the second order
// against the single pendulum of each mode, the certification against the full equations, and
// the refusals (tests/specs/bad/modes/) with their messages.
//
// Can these tests fail? Before normal modes every spec here was refused by the loader
// ("'modes' is a leading unknown missing from the expansion"). Tried by hand (then reverted):
// the 1:3 coupling written 2*conj(A)^2*B in InternalResonanceOneToThree fails with
// "difference: (1/8*I)*B*conjugate(A)^2"; and the certification itself sees the coupling
// (InternalResonanceWithoutItsCouplingIsNotCertified).
#include "derivation_checks.h"

#include "study/certification.h"
#include "study/simulation.h"
#include "study/study.h"
#include "symbolic/spec/normal_modes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using secular::test::Derived;
using secular::test::derive_file;
using secular::test::derive_text;
using secular::test::parse;
using secular::test::same_expression;

const std::string textbook = "tests/specs/textbook/";
const std::string bad = "tests/specs/bad/modes/";

void expect_equation(const Derived& d, const std::string& amplitude, int timescale, const std::string& rhs) {
    SCOPED_TRACE("d" + amplitude + "/dT" + std::to_string(timescale) + " of " + d.derivation.name);
    ASSERT_TRUE(secular::test::has_equation(d.derivation, amplitude, timescale));
    EXPECT_TRUE(same_expression(d.derivation.equation(amplitude, timescale)->rhs, parse(rhs, d.symbols)));
}

// The modes as found: amplitude, frequency and shape (u, v), exactly.
void expect_modes(const Derived& d, const std::vector<std::vector<std::string>>& expected) {
    ASSERT_EQ(d.derivation.modes.size(), expected.size());
    for (std::size_t j = 0; j < expected.size(); ++j) {
        const auto& m = d.derivation.modes[j];
        EXPECT_EQ(m.amplitude, expected[j][0]);
        EXPECT_TRUE(same_expression(m.frequency, parse(expected[j][1], d.symbols)));
        ASSERT_EQ(m.shape.size(), expected[j].size() - 2);
        for (std::size_t i = 0; i + 2 < expected[j].size(); ++i) EXPECT_TRUE(same_expression(m.shape[i].second, parse(expected[j][i + 2], d.symbols)));
    }
}

const secular::Correction* physical(const secular::Derivation& d, const std::string& unknown) {
    for (const auto& c : d.physical)
        if (c.unknown == unknown) return &c;
    return nullptr;
}

// Two pendula, k = 8/9: modes 1 (1, 1) and 5/3 (1, -1); the hand derivation is in the spec.
TEST(NormalModes, CoupledPendula) {
    const Derived d = derive_file(textbook + "coupled_pendula.yaml");
    expect_modes(d, {{"A", "1", "1", "1"}, {"B", "5/3", "1", "-1"}});
    EXPECT_EQ(d.derivation.equations.size(), 2U);
    expect_equation(d, "A", 1, "-mu*A - I/4*A^2*conjugate(A) - I/2*A*B*conjugate(B)");
    expect_equation(d, "B", 1, "-mu*B - 3*I/10*A*conjugate(A)*B - 3*I/20*B^2*conjugate(B)");
    // The physical leading order, the superposition of the modes: u0 = a0 + b0, v0 = a0 - b0.
    const GiNaC::ex T0 = d.symbols.at("T0");
    const GiNaC::ex A = d.symbols.at("A");
    const GiNaC::ex B = d.symbols.at("B");
    const GiNaC::ex a0 = A * exp(GiNaC::I * T0) + GiNaC::conjugate(A) * exp(-GiNaC::I * T0);
    const GiNaC::ex b0 = B * exp(GiNaC::I * GiNaC::numeric(5, 3) * T0) + GiNaC::conjugate(B) * exp(-GiNaC::I * GiNaC::numeric(5, 3) * T0);
    ASSERT_NE(physical(d.derivation, "u0"), nullptr);
    ASSERT_NE(physical(d.derivation, "v0"), nullptr);
    ASSERT_NE(physical(d.derivation, "u1"), nullptr);
    ASSERT_NE(physical(d.derivation, "v1"), nullptr);
    EXPECT_TRUE(same_expression(physical(d.derivation, "u0")->value, a0 + b0));
    EXPECT_TRUE(same_expression(physical(d.derivation, "v0")->value, a0 - b0));
    // The spec the engine derived is the modal one; its certify.initial stays physical (the
    // numerics integrate the physical equations), and projects on the modes as eta = Phi^-1 q.
    ASSERT_TRUE(d.spec.normal_modes.has_value());
    EXPECT_EQ(d.spec.coordinates.at(0).name, "etaA");
    EXPECT_EQ(d.spec.coordinates.at(1).name, "etaB");
    EXPECT_EQ(d.spec.physical_coordinates().at(0).name, "u");
    const GiNaC::ex eps = d.spec.small();
    const auto eta0 = d.spec.normal_modes->to_modal({d.spec.certify->initial.at("u").value, d.spec.certify->initial.at("v").value});
    ASSERT_EQ(eta0.size(), 2U);
    EXPECT_TRUE(same_expression(eta0[0], 2 * sqrt(eps) * GiNaC::numeric(1, 2)));
    EXPECT_TRUE(same_expression(eta0[1], 2 * sqrt(eps) * GiNaC::numeric(3, 10)));
}

// The modal equations are the physical ones in q = Phi eta, exactly: Phi eta'' = rhs(Phi eta).
TEST(NormalModes, ModalEquationsAreThePhysicalOnes) {
    for (const char* spec : {"coupled_pendula", "pendulum_spring_13"}) {
        SCOPED_TRACE(spec);
        const secular::Spec s = secular::load_spec(secular::test::source_path(textbook + spec + ".yaml"));
        ASSERT_TRUE(s.normal_modes.has_value());
        const auto& nm = *s.normal_modes;
        GiNaC::exmap q_of_eta;
        for (std::size_t i = 0; i < nm.physical.size(); ++i) {
            GiNaC::ex q = 0;
            GiNaC::ex q_dot = 0;
            for (std::size_t j = 0; j < nm.modes.size(); ++j) {
                q += nm.modes[j].shape[i] * s.symbols.at(s.coordinates[j].name);
                q_dot += nm.modes[j].shape[i] * s.symbols.at(s.coordinates[j].derivative_name);
            }
            q_of_eta[s.symbols.at(nm.physical[i].name)] = q;
            q_of_eta[s.symbols.at(nm.physical[i].derivative_name)] = q_dot;
        }
        for (std::size_t i = 0; i < nm.physical.size(); ++i) {
            GiNaC::ex modal = 0;
            for (std::size_t j = 0; j < nm.modes.size(); ++j) modal += nm.modes[j].shape[i] * s.coordinates[j].rhs;
            EXPECT_TRUE(same_expression(modal, nm.physical[i].rhs.subs(q_of_eta)));
        }
    }
}

// The same modal equations written by hand as one oscillator per modal coordinate: the
// engine derives the same amplitude equations from them.
TEST(NormalModes, EqualsTheHandWrittenModalSpec) {
    const Derived modes = derive_file(textbook + "coupled_pendula.yaml");
    const Derived hand = derive_text(
        "name: by_hand\nparameters: [mu]\nequations:\n"
        "  a: \"-(sin(a + b) + sin(a - b))/2 - 2*eps*mu*diff(a,t)\"\n"
        "  b: \"-(sin(a + b) - sin(a - b))/2 - 16/9*b - 2*eps*mu*diff(b,t)\"\n"
        "expansion:\n  a: \"sqrt(eps)*(a0 + eps*a1)\"\n  b: \"sqrt(eps)*(b0 + eps*b1)\"\n"
        "timescales: [T0, T1]\nleading:\n  a0: {oscillator: 1, amplitude: A}\n  b0: {oscillator: 5/3, amplitude: B}\n");
    ASSERT_EQ(modes.derivation.equations.size(), hand.derivation.equations.size());
    for (const auto& eq : hand.derivation.equations) {
        SCOPED_TRACE(eq.amplitude);
        const auto* m = modes.derivation.equation(eq.amplitude, eq.timescale);
        ASSERT_NE(m, nullptr);
        EXPECT_TRUE(same_expression(m->rhs.subs(GiNaC::lst{modes.symbols.at("A"), modes.symbols.at("B"), modes.symbols.at("mu")},
                                                GiNaC::lst{hand.symbols.at("A"), hand.symbols.at("B"), hand.symbols.at("mu")}),
                                    eq.rhs));
    }
}

// The 1:3 internal resonance (k = 4): conj(A)^2 B in dA/dT1 and A^3 in dB/dT1.
TEST(NormalModes, InternalResonanceOneToThree) {
    const Derived d = derive_file(textbook + "pendulum_spring_13.yaml");
    expect_modes(d, {{"A", "1", "1", "1"}, {"B", "3", "1", "-1"}});
    expect_equation(d, "A", 1, "-mu*A - I/8*(A^2*conjugate(A) + conjugate(A)^2*B + 2*A*B*conjugate(B))");
    expect_equation(d, "B", 1, "-mu*B - I/72*(A^3 + 6*A*conjugate(A)*B + 3*B^2*conjugate(B))");
}

// Unequal masses (a mass matrix already solved for the accelerations): m1 = 1, m2 = 2, ground
// springs 1 and 2, coupling spring 2, a quadratic spring on the first mass:
//   u'' = -u - 2 (u - v) + eps alpha u^2,  2 v'' = -2 v - 2 (v - u).
// S = [[3, -2], [-1, 2]] is not symmetric: w = 1, shape (1, 1); w = 2, shape (1, -1/2), so
// Phi^-1 = [[1/3, 2/3], [2/3, -2/3]] and, with u = a + b,
//   a'' + a = eps alpha/3 (a + b)^2,  b'' + 4 b = 2 eps alpha/3 (a + b)^2.
// A 1:2 internal resonance: e^{i T0} has 2 conj(A) B, e^{2 i T0} has A^2, so
//   -2i A' + 2 alpha/3 conj(A) B = 0,  -4i B' + 2 alpha/3 A^2 = 0:
//   dA/dT1 = -i alpha/3 conj(A) B,  dB/dT1 = -i alpha/6 A^2.
TEST(NormalModes, UnequalMassesOneToTwo) {
    const Derived d = derive_text(
        "name: two_masses\nparameters: [alpha]\nequations:\n"
        "  u: \"-u - 2*(u - v) + eps*alpha*u^2\"\n  v: \"-v - (v - u)\"\n"
        "expansion:\n  u: \"u0 + eps*u1\"\n  v: \"v0 + eps*v1\"\n"
        "timescales: [T0, T1]\nleading: {modes: [A, B]}\n");
    expect_modes(d, {{"A", "1", "1", "1"}, {"B", "2", "1", "-1/2"}});
    expect_equation(d, "A", 1, "-I*alpha/3*conjugate(A)*B");
    expect_equation(d, "B", 1, "-I*alpha/6*A^2");
}

// One mode alone: the amplitude equations of a single pendulum of that frequency, derived by
// the engine from its one-coordinate spec.
Derived single_pendulum(const std::string& rhs, const std::string& frequency) {
    return derive_text("name: single\nparameters: [mu]\nequations:\n  u: \"" + rhs +
                       " - 2*eps*mu*diff(u,t)\"\nexpansion:\n  u: \"sqrt(eps)*(u0 + eps*u1 + eps^2*u2)\"\n"
                       "timescales: [T0, T1, T2]\nleading:\n  u0: {oscillator: " + frequency + ", amplitude: A}\n");
}

TEST(NormalModes, SecondOrderEachModeAloneIsASinglePendulum) {
    const Derived d = derive_file(textbook + "coupled_pendula_second_order.yaml");
    expect_equation(d, "A", 1, "-mu*A - I/4*A^2*conjugate(A) - I/2*A*B*conjugate(B)");
    expect_equation(d, "B", 1, "-mu*B - 3*I/10*A*conjugate(A)*B - 3*I/20*B^2*conjugate(B)");
    // The self-checks of each order passed (they throw otherwise), and were run.
    std::size_t checked = 0;
    for (const auto& order : d.derivation.orders) {
        if (order.solved.empty()) continue;
        EXPECT_FALSE(order.checks.empty()) << order.eps_power;
        ++checked;
    }
    EXPECT_EQ(checked, 3U);
    const GiNaC::ex A = d.symbols.at("A");
    const GiNaC::ex B = d.symbols.at("B");
    const GiNaC::ex mu = d.symbols.at("mu");
    const struct {
        const char* amplitude;
        std::string rhs;
        const char* frequency;
    } alone[] = {{"A", "-sin(u)", "1"}, {"B", "-sin(u) - 16/9*u", "5/3"}};
    for (const auto& mode : alone) {
        SCOPED_TRACE(mode.amplitude);
        const Derived one = single_pendulum(mode.rhs, mode.frequency);
        const GiNaC::ex own = d.symbols.at(mode.amplitude);
        const GiNaC::ex other = own.is_equal(A) ? B : A;
        for (int k : {1, 2}) {
            SCOPED_TRACE("T" + std::to_string(k));
            const auto* eq = d.derivation.equation(mode.amplitude, k);
            ASSERT_NE(eq, nullptr);
            const GiNaC::ex reduced = eq->rhs.subs(GiNaC::lst{other, GiNaC::conjugate(other)}, GiNaC::lst{0, 0})
                                          .subs(GiNaC::lst{own, GiNaC::conjugate(own), mu},
                                                GiNaC::lst{one.symbols.at("A"), GiNaC::conjugate(one.symbols.at("A")), one.symbols.at("mu")});
            EXPECT_TRUE(same_expression(reduced, one.derivation.equation("A", k)->rhs));
        }
    }
    // The coupling reaches the second order: dA/dT2 has terms in B.
    EXPECT_TRUE(d.derivation.equation("A", 2)->rhs.has(B));
}

// Certified against the full equations (the physical ones, as written), at the predicted order.
void expect_certified(const std::string& spec) {
    const auto study = secular::Study::load(textbook + spec + ".yaml");
    const secular::CertifyOutcome out = secular::certify(study, {});
    EXPECT_EQ(out.json.at("verdict").get<std::string>(), "certified") << out.json.dump(2);
}

// simulate integrates the physical state, from certify.initial as written (and
// tests/test_modal_physical.cpp: --initial u=..., `final` against the same equations without modes).
TEST(NormalModes, SimulateGivesThePhysicalCoordinates) {
    const auto study = secular::Study::load(textbook + "coupled_pendula.yaml");
    secular::SimulationRequest request;
    request.eps = 0.05;
    request.t_end = 5;
    const auto result = secular::simulate(study, request);
    const auto& j = result.json;
    const double root = std::sqrt(0.05);
    EXPECT_NEAR(j.at("initial").at("u").get<double>(), 2 * root * 0.8, 1e-14);
    EXPECT_NEAR(j.at("initial").at("v").get<double>(), 2 * root * 0.2, 1e-14);
    EXPECT_TRUE(j.at("final").contains("diff(v,t)"));
    EXPECT_FALSE(j.at("final").contains("etaA"));
}

TEST(NormalModes, CoupledPendulaCertified) { expect_certified("coupled_pendula"); }
TEST(NormalModes, InternalResonanceCertified) { expect_certified("pendulum_spring_13"); }
TEST(NormalModes, SecondOrderCertified) { expect_certified("coupled_pendula_second_order"); }

// The certification sees the resonant coupling: the same equations without conj(A)^2*B and A^3
// are not certified.
TEST(NormalModes, InternalResonanceWithoutItsCouplingIsNotCertified) {
    const auto study = secular::Study::load(textbook + "pendulum_spring_13.yaml");
    secular::CertifyOptions options;
    options.amplitude_equations = secular::test::source_path("tests/specs/modes/pendulum_spring_13_no_coupling.yaml");
    const secular::CertifyOutcome out = secular::certify(study, options);
    EXPECT_EQ(out.json.at("verdict").get<std::string>(), "not certified") << out.json.dump(2);
    EXPECT_LT(out.json.at("fitted_order").get<double>(), 0.5) << out.json.dump(2);
}

// The modes of a stiffness whose characteristic polynomial has an irreducible quadratic factor:
// masses 1, springs 2 and 1 in a chain (S = [[3, -1], [-1, 1]]): w^2 = 2 -+ sqrt(2), shapes with
// first component 1 and second 3 - w^2 = 1 +- sqrt(2), exact.
TEST(NormalModes, QuadraticFactorGivesExactRoots) {
    GiNaC::matrix S{{3, -1}, {-1, 1}};
    const auto modes = secular::normal_modes::find_modes(S, {});
    ASSERT_EQ(modes.frequencies.size(), 2U);
    const GiNaC::ex r2 = GiNaC::sqrt(GiNaC::ex(2));
    EXPECT_TRUE(same_expression(GiNaC::pow(modes.frequencies[0], 2), 2 - r2));
    EXPECT_TRUE(same_expression(GiNaC::pow(modes.frequencies[1], 2), 2 + r2));
    EXPECT_TRUE(same_expression(modes.shapes[0][0], 1));
    EXPECT_TRUE(same_expression(modes.shapes[0][1], 1 + r2));
    EXPECT_TRUE(same_expression(modes.shapes[1][1], 1 - r2));
}

// The symbolic stiffness k: modes 1 and sqrt(1 + 2k), found exactly, then refused until the
// engine has symbolic frequencies.
TEST(NormalModes, SymbolicStiffnessFoundThenRefusedForNow) {
    GiNaC::realsymbol k("k");
    GiNaC::matrix S{{1 + k, -k}, {-k, 1 + k}};
    const auto modes = secular::normal_modes::find_modes(S, {k});
    ASSERT_EQ(modes.frequencies.size(), 2U);
    EXPECT_TRUE(same_expression(modes.frequencies[0], 1));
    EXPECT_TRUE(same_expression(modes.frequencies[1], sqrt(1 + 2 * k)));
    EXPECT_TRUE(same_expression(modes.shapes[1][1], -1));
}

// The symbolic-k twin of CoupledPendula: modes 1 and sqrt(1 + 2k).
TEST(NormalModes, CoupledPendulaSymbolicStiffness) {
    const Derived d = derive_file("tests/specs/modes/coupled_pendula_symbolic.yaml");
    expect_modes(d, {{"A", "1", "1", "1"}, {"B", "sqrt(1 + 2*k)", "1", "-1"}});
    expect_equation(d, "A", 1, "-mu*A - I/4*A^2*conjugate(A) - I/2*A*B*conjugate(B)");
    expect_equation(d, "B", 1, "-mu*B - I/(2*sqrt(1 + 2*k))*A*conjugate(A)*B - I/(4*sqrt(1 + 2*k))*B^2*conjugate(B)");
}

struct Refusal {
    const char* file;
    int line;
    const char* message;  // the whole message after "file:line:column: "
};

class NormalModesRefused : public ::testing::TestWithParam<Refusal> {};

TEST_P(NormalModesRefused, WithItsMessage) {
    const Refusal& r = GetParam();
    const std::string path = secular::test::source_path(bad + r.file);
    try {
        secular::load_spec(path);
        FAIL() << r.file << " loaded";
    } catch (const secular::InputError& e) {
        EXPECT_EQ(e.where().line, r.line) << e.what();
        EXPECT_EQ(e.message(), r.message);
        EXPECT_NE(std::string(e.what()).find(r.file), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Specs, NormalModesRefused,
    ::testing::Values(
        Refusal{"no_closed_form.yaml", 14,
                "leading.modes: the frequencies have no closed form: the characteristic polynomial in W = w^2, -1+6*W-5*W^2+W^3, "
                "of degree 3, does not factor over the rationals and the parameters"},
        Refusal{"different_scalings.yaml", 8,
                "normal modes (leading.modes) need the same expansion, the same powers of eps, for every coordinate, since a mode "
                "mixes them: v = eps*(v0 + eps*v1) and u = sqrt(eps)*(u0 + eps*u1) differ"},
        Refusal{"wrong_count.yaml", 10, "leading.modes: lists 1 amplitude for 2 coordinates (u, v): one mode per coordinate"},
        Refusal{"degenerate.yaml", 11,
                "leading.modes: the modes are degenerate: the factor -1+W of the characteristic polynomial in W = w^2, (-1+W)^2, "
                "is repeated (multiplicity 2), so the shapes of its modes are not unique; choose a basis of them yourself and write "
                "the equations in it (one oscillator per coordinate)"},
        Refusal{"order_one_damping.yaml", 4,
                "normal modes: the equation for u has the order-one term -2*mu in diff(u,t): normal modes are those of the undamped "
                "system; scale damping and gyroscopic terms by eps"},
        Refusal{"unstable.yaml", 10,
                "leading.modes: the squared frequency w^2 = -1 is not positive: the rest state is not a stable equilibrium of the "
                "order-one equations"}),
    [](const ::testing::TestParamInfo<Refusal>& param) {
        std::string name = std::filesystem::path(param.param.file).stem().string();
        for (char& c : name)
            if (c == '.') c = '_';
        return name;
    });

}  // namespace
