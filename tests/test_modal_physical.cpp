// Normal modes and the numerics: a spec with `leading: {modes: [...]}` is derived in its modal
// coordinates (etaA, ...), but what the numerics integrate stays the physical equations as
// written (Spec::physical_coordinates): codegen's full flow, simulate's state and --initial,
// certify's full run (its amplitudes measured on eta = Phi^-1 q), and the reconstruction
// q = Phi eta. Also an order-one inertial coupling taken through the modes
// (tests/specs/textbook/modal_inertia.yaml) against its hand derivation.
//
// Can these tests fail? Before the physical numerics the full flow, simulate's state and
// `final` were modal (etaA, diff(etaA,t)): SimulateIsPhysical failed on "--initial u=...:
// 'u' is neither a coordinate nor the derivative of one", and FullFlowIsThePhysicalOne on the
// state names etaA, diff(etaA,t), etaB, diff(etaB,t).
#include "derivation_checks.h"
#include "shell.h"

#include "study/certification.h"
#include "study/simulation.h"
#include "study/study.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace {

using secular::test::Derived;
using secular::test::derive_file;
using secular::test::parse;
using secular::test::same_expression;

const std::string textbook = "tests/specs/textbook/";

// coupled_pendula.yaml with one oscillator per coordinate instead of its modes: the same
// physical equations, which the loader takes (the engine would not, the stiffness couples
// them at order one), so that its numerics are those of the equations as written.
secular::Spec pendula_without_modes() {
    std::string text = secular::test::slurp(secular::test::source_path(textbook + "coupled_pendula.yaml"));
    const std::string modes = "leading: {modes: [A, B]}";
    const auto at = text.find(modes);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, modes.size(), "leading:\n  u0: {oscillator: 1, amplitude: A}\n  v0: {oscillator: 1, amplitude: B}");
    return secular::parse_spec(text, "coupled_pendula_without_modes.yaml");
}

double value(const GiNaC::ex& e, const GiNaC::exmap& at) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(at, GiNaC::subs_options::no_pattern));
    EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(v)) << v;
    return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : 0;
}

// codegen's full flow of the modal spec is the physical one: state (u, u', v, v') and the
// right-hand side of the equations as written, at random points.
TEST(ModalPhysical, FullFlowIsThePhysicalOne) {
    const auto study = secular::Study::load(secular::test::source_path(textbook + "coupled_pendula.yaml"));
    const secular::codegen::Flow& full = study.model().flows.at(0);
    ASSERT_EQ(full.state_names, (std::vector<std::string>{"u", "diff(u,t)", "v", "diff(v,t)"}));
    const secular::Spec twin = pendula_without_modes();
    ASSERT_EQ(twin.coordinates.size(), 2U);
    std::mt19937 random(22);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int trial = 0; trial < 5; ++trial) {
        GiNaC::exmap at, twin_at;
        for (const std::string name : {"eps", "mu", "t"}) {
            const double x = uniform(random);
            at[study.spec().symbols.at(name)] = x;
            twin_at[twin.symbols.at(name)] = x;
        }
        for (std::size_t i = 0; i < full.state.size(); ++i) {
            const double x = uniform(random);
            at[full.state[i]] = x;
            twin_at[twin.symbols.at(full.state_names[i])] = x;
        }
        for (std::size_t c = 0; c < twin.coordinates.size(); ++c) {
            SCOPED_TRACE(twin.coordinates[c].name);
            EXPECT_NEAR(value(full.rhs[2 * c], at), value(twin.symbols.at(twin.coordinates[c].derivative_name), twin_at), 1e-14);
            EXPECT_NEAR(value(full.rhs[2 * c + 1], at), value(twin.coordinates[c].rhs, twin_at), 1e-13);
        }
    }
}

// simulate of a modal spec: the state is physical, --initial takes u and diff(v,t), and
// `final` is the physical one, the same as that of the same equations without modes.
TEST(ModalPhysical, SimulateIsPhysical) {
    secular::SimulationRequest request;
    request.eps = 0.05;
    request.t_end = 5;
    request.initial = {"u=0.3", "diff(v,t)=0.1"};
    const auto modal = secular::simulate(secular::Study::load(secular::test::source_path(textbook + "coupled_pendula.yaml")), request);
    const auto plain = secular::simulate(secular::Study::from_spec(pendula_without_modes()), request);
    const auto& f = modal.json.at("final");
    EXPECT_EQ(f.size(), 4U) << f.dump();
    EXPECT_FALSE(f.contains("etaA")) << f.dump();
    EXPECT_DOUBLE_EQ(modal.json.at("initial").at("u").get<double>(), 0.3);
    EXPECT_DOUBLE_EQ(modal.json.at("initial").at("diff(v,t)").get<double>(), 0.1);
    EXPECT_NEAR(modal.json.at("initial").at("v").get<double>(), 2 * std::sqrt(0.05) * 0.2, 1e-15);  // certify.initial's
    for (const std::string name : {"u", "diff(u,t)", "v", "diff(v,t)"}) {
        SCOPED_TRACE(name);
        EXPECT_NEAR(f.at(name).get<double>(), plain.json.at("final").at(name).get<double>(), 1e-8);
    }
}

// An order-one inertial coupling, u'' + v''/5 + 5/3 u + ... = 0, v'' + u''/5 + 5/2 v + ... = 0:
// modes 5/4 (1, 1/3) and 5/3 (1, -2), and the amplitude equations derived by hand in the spec.
TEST(ModalPhysical, InertialCouplingAtOrderOne) {
    const Derived d = derive_file(textbook + "modal_inertia.yaml");
    ASSERT_EQ(d.derivation.modes.size(), 2U);
    const struct {
        const char* amplitude;
        const char* frequency;
        const char* u;
        const char* v;
        const char* rhs;
    } expected[] = {{"A", "5/4", "1", "1/3", "-25/28*mu*A + 27/28*I*A^2*conjugate(A) + 27/14*I*A*B*conjugate(B)"},
                    {"B", "5/3", "1", "-2", "-25/21*mu*B + 3/14*I*B^2*conjugate(B) + 3/7*I*A*conjugate(A)*B"}};
    for (std::size_t j = 0; j < 2; ++j) {
        SCOPED_TRACE(expected[j].amplitude);
        const auto& m = d.derivation.modes[j];
        EXPECT_EQ(m.amplitude, expected[j].amplitude);
        EXPECT_TRUE(same_expression(m.frequency, parse(expected[j].frequency, d.symbols)));
        ASSERT_EQ(m.shape.size(), 2U);
        EXPECT_TRUE(same_expression(m.shape[0].second, parse(expected[j].u, d.symbols)));
        EXPECT_TRUE(same_expression(m.shape[1].second, parse(expected[j].v, d.symbols)));
        ASSERT_NE(d.derivation.equation(expected[j].amplitude, 1), nullptr);
        EXPECT_TRUE(same_expression(d.derivation.equation(expected[j].amplitude, 1)->rhs, parse(expected[j].rhs, d.symbols)));
    }
}

void expect_certified(const std::string& spec, double order, double within) {
    const auto study = secular::Study::load(secular::test::source_path(textbook + spec + ".yaml"));
    const secular::CertifyOutcome out = secular::certify(study, {});
    EXPECT_EQ(out.json.at("verdict").get<std::string>(), "certified") << out.json.dump(2);
    EXPECT_NEAR(out.json.at("fitted_order").get<double>(), order, within) << out.json.dump(2);
}

// Certified against the physical equations (integrated as written, from certify.initial), the
// amplitudes measured on eta = Phi^-1 q: the order of the modal integration kept.
TEST(ModalPhysical, InertialCouplingCertified) { expect_certified("modal_inertia", 1, 0.35); }
TEST(ModalPhysical, CoupledPendulaCertifiedOnThePhysicalEquations) { expect_certified("coupled_pendula", 1.16, 0.05); }

}  // namespace
