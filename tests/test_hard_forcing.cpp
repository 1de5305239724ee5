// Hard (order-one) forcing (docs/spec-format.md, Hard forcing): an explicit forcing of order one
// that is not resonant at the leading order joins u0 with its exact particular solution, and the
// super-, sub- and combination resonances it makes with the nonlinearity come out of the
// solvability conditions. Known answers of Nayfeh & Mook 1979, sec. 4.1.4-4.1.6, compared
// exactly; each textbook spec also certified against the full equations, analysed and charted.
//
// Before hard forcing, each of these specs was refused ("the order-one equation is not linear
// and homogeneous"): every test here failed. Can they fail now? Tried by hand (then reverted):
// Lambda doubled in the engine is caught by its own check of the forced part at order one (an
// EngineError: seven of the tests fail); the certification window left at 2 pi fails the
// superharmonic certification (order with the phase 0.65).
#include "derivation_checks.h"
#include "shell.h"
#include "symbolic/analysis/analysis.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using secular::test::Derived;
using secular::test::derive_file;
using secular::test::derive_text;
using secular::test::parse;
using secular::test::quoted;
using secular::test::same_expression;

// natural_factor * dA/dT_k (2 i w dA/dT_k), as the sources print amplitude equations.
GiNaC::ex natural(const Derived& d, const std::string& amplitude, int timescale) {
    const auto* eq = d.derivation.equation(amplitude, timescale);
    EXPECT_NE(eq, nullptr) << "no d" << amplitude << "/dT" << timescale;
    return eq == nullptr ? GiNaC::ex(0) : eq->natural_factor * eq->rhs;
}

// The forced parts listed for `unknown`, as "frequency|coefficient|slow phase" checked exactly.
void expect_forced(const Derived& d, const std::string& unknown, const std::vector<std::vector<std::string>>& expected) {
    std::vector<const secular::ForcedResponse*> mine;
    for (const auto& f : d.derivation.forced) {
        if (f.unknown == unknown) mine.push_back(&f);
    }
    ASSERT_EQ(mine.size(), expected.size()) << "forced parts of " << unknown;
    for (const auto& e : expected) {
        const GiNaC::ex w = parse(e[0], d.symbols);
        bool found = false;
        for (const auto* f : mine) {
            if (!(f->frequency - w).is_zero()) continue;
            found = true;
            EXPECT_TRUE(same_expression(f->coefficient, parse(e[1], d.symbols))) << unknown << " at " << e[0];
            EXPECT_TRUE(same_expression(f->slow_phase, parse(e[2], d.symbols))) << unknown << " at " << e[0];
        }
        EXPECT_TRUE(found) << "no forced part of " << unknown << " at frequency " << e[0];
    }
}

// Nayfeh & Mook 1979, sec. 4.1.4: 3 Omega = 1 + eps sigma, Lambda = K/(2(1 - 1/9)) = 9K/16,
// 2 i (A' + mu A) + 6 alpha Lambda^2 A + 3 alpha A^2 conj(A) + alpha Lambda^3 e^{i sigma T1} = 0.
TEST(HardForcing, SuperharmonicResonance) {
    const Derived d = derive_file("tests/specs/textbook/duffing_superharmonic.yaml");
    ASSERT_EQ(d.derivation.equations.size(), 1U);
    EXPECT_TRUE(same_expression(natural(d, "A", 1), parse("-2*I*mu*A - 6*alpha*(9/16*K)^2*A - 3*alpha*A^2*conjugate(A)"
                                                           " - alpha*(9/16*K)^3*exp(I*sigma*T1)",
                                                           d.symbols)));
    expect_forced(d, "u0", {{"1/3", "9/16*K", "sigma*T1/3"}});
    EXPECT_TRUE(same_expression(d.derivation.leading_solutions.at("u0"),
                                parse("A*exp(I*T0) + conjugate(A)*exp(-I*T0) + 9/16*K*exp(I*T0/3)*exp(I*sigma*T1/3)"
                                      " + 9/16*K*exp(-I*T0/3)*exp(-I*sigma*T1/3)",
                                      d.symbols)));
    // The order-one equation's own check: the forced part solves it.
    ASSERT_FALSE(d.derivation.orders.empty());
    ASSERT_EQ(d.derivation.orders[0].checks.size(), 1U);
    EXPECT_NE(d.derivation.orders[0].checks[0].find("forced part of u0) solves it and is real"), std::string::npos);
}

// Nayfeh & Mook 1979, sec. 4.1.5: Omega = 3 + eps sigma, Lambda = K/(2(1 - 9)) = -K/16,
// 2 i (A' + mu A) + 6 alpha Lambda^2 A + 3 alpha A^2 conj(A) + 3 alpha conj(A)^2 Lambda e^{i sigma T1} = 0.
TEST(HardForcing, SubharmonicResonance) {
    const Derived d = derive_file("tests/specs/textbook/duffing_subharmonic.yaml");
    ASSERT_EQ(d.derivation.equations.size(), 1U);
    EXPECT_TRUE(same_expression(natural(d, "A", 1), parse("-2*I*mu*A - 6*alpha*(-K/16)^2*A - 3*alpha*A^2*conjugate(A)"
                                                           " - 3*alpha*conjugate(A)^2*(-K/16)*exp(I*sigma*T1)",
                                                           d.symbols)));
    expect_forced(d, "u0", {{"3", "-K/16", "sigma*T1"}});
}

// Nayfeh & Mook 1979, sec. 4.1.6, 2 Omega1 + Omega2 = 1 + eps sigma with Omega1 = 2/5:
// Lambda1 = K1/(2(1 - 4/25)) = 25 K1/42, Lambda2 = K2/(2(1 - 1/25)) = 25 K2/48,
// 2 i (A' + mu A) + 6 alpha (Lambda1^2 + Lambda2^2) A + 3 alpha A^2 conj(A) + 3 alpha Lambda1^2 Lambda2 e^{i sigma T1} = 0.
TEST(HardForcing, CombinationResonance) {
    const Derived d = derive_file("tests/specs/textbook/duffing_combination.yaml");
    ASSERT_EQ(d.derivation.equations.size(), 1U);
    EXPECT_TRUE(same_expression(natural(d, "A", 1),
                                parse("-2*I*mu*A - 6*alpha*((25/42*K1)^2 + (25/48*K2)^2)*A - 3*alpha*A^2*conjugate(A)"
                                      " - 3*alpha*(25/42*K1)^2*(25/48*K2)*exp(I*sigma*T1)",
                                      d.symbols)));
    expect_forced(d, "u0", {{"2/5", "25/42*K1", "0"}, {"1/5", "25/48*K2", "sigma*T1"}});
}

// Second order: the forced part enters u1 and u2 (its slow phase differentiated along T1 with
// the amplitude); the first-order equation is unchanged and every order's checks pass.
TEST(HardForcing, SecondOrderWithEachOrderChecked) {
    const Derived d = derive_file("tests/specs/textbook/duffing_superharmonic_second_order.yaml");
    ASSERT_EQ(d.derivation.equations.size(), 2U);
    EXPECT_TRUE(same_expression(natural(d, "A", 1), parse("-2*I*mu*A - 6*alpha*(9/16*K)^2*A - 3*alpha*A^2*conjugate(A)"
                                                           " - alpha*(9/16*K)^3*exp(I*sigma*T1)",
                                                           d.symbols)));
    ASSERT_TRUE(secular::test::has_equation(d.derivation, "A", 2));
    // dA/dT2 holds the second harmonic balance of the forced part: K^5 e^{i sigma T1}, K^4 A, ...
    EXPECT_TRUE(d.derivation.equation("A", 2)->rhs.has(parse("K", d.symbols)));
    ASSERT_EQ(d.derivation.orders.size(), 3U);
    for (std::size_t m = 1; m < 3; ++m) {
        const auto& checks = d.derivation.orders[m].checks;
        for (const char* check : {"conjugate symmetry of the amplitude equations", "secular terms vanish with the amplitude equations",
                                  "the equations of motion hold with d/dt composed along the slow flows", "corrections are real"}) {
            EXPECT_NE(std::find(checks.begin(), checks.end(), check), checks.end()) << "order " << m << ": " << check;
        }
    }
    ASSERT_NE(secular::test::find_correction(d.derivation, "u2"), nullptr);
}

// sin as well as cos, several frequencies on one coordinate, and a forcing on each of two
// coordinates: each forced part its own exact particular solution (-I K/2 / (1 - 9) for
// K sin(3t) on u, frequency 1; F/2 / (4 - 1) and -I G/2 / (4 - 25/4) on v, frequency 2).
TEST(HardForcing, SinCosAndSeveralCoordinates) {
    const Derived d = derive_text(R"yaml(
name: two_forced
parameters: [K, F, G, beta]
equations:
  u: "-u - eps*(u^3 + beta*u*v) + K*sin(3*t)"
  v: "-4*v - eps*(v^3 + beta*u^2) + F*cos(t) + G*sin(5/2*t)"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
)yaml");
    expect_forced(d, "u0", {{"3", "I*K/16", "0"}});
    expect_forced(d, "v0", {{"1", "F/6", "0"}, {"5/2", "2*I*G/9", "0"}});
    EXPECT_EQ(d.derivation.equations.size(), 2U);
}

std::string expansion_error(const std::string& relative) {
    try {
        (void)derive_file(relative);
    } catch (const secular::ExpansionError& e) {
        return e.what();
    }
    return "(no ExpansionError)";
}

// A forcing of order one at a natural frequency is refused, saying how to write it.
TEST(HardForcing, ResonantAtTheLeadingOrderIsRefused) {
    EXPECT_EQ(expansion_error("tests/specs/bad/hard_forcing_resonant.yaml"),
              "in the equation for u at order one: the forcing K*cos(t*(1+eps*sigma)) is of order one and resonant with the "
              "frequency 1 of u0: its response would grow without bound; a forcing at the natural frequency must be weak, "
              "scaled by eps: write eps*K*cos(t*(1+eps*sigma))");
    EXPECT_EQ(expansion_error("tests/specs/bad/hard_forcing_resonant_sin.yaml"),
              "in the equation for v at order one: the forcing -G*sin(2*t) is of order one and resonant with the frequency 2 "
              "of v0: its response would grow without bound; a forcing at the natural frequency must be weak, scaled by eps: "
              "write -eps*G*sin(2*t)");
}

// What is not an explicit forcing stays refused as before: a constant (it shifts the
// equilibrium), a parametric term at order one (the operator changes).
TEST(HardForcing, OtherOrderOneTermsStayRefused) {
    const std::string tail = R"(
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
)";
    try {
        (void)derive_text("name: c\nparameters: [K]\nequations:\n  u: \"-u - eps*u^3 + K + K*cos(3*t)\"" + tail);
        ADD_FAILURE() << "a constant at order one was taken";
    } catch (const secular::ExpansionError& e) {
        EXPECT_NE(std::string(e.what()).find("the order-one equation is not linear and homogeneous"), std::string::npos) << e.what();
    }
    try {
        (void)derive_text("name: p\nparameters: [K]\nequations:\n  u: \"-u - eps*u^3 + K*u*cos(3*t)\"" + tail);
        ADD_FAILURE() << "a parametric term at order one was taken";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("is not d^2/dT0^2 + 1"), std::string::npos) << e.what();
    }
}

// analyze: the rotating frame, and the frequency response of Nayfeh & Mook (4.1.4):
// a^2 [mu^2 + (sigma - 3 alpha Lambda^2 - 3/8 alpha a^2)^2] = alpha^2 Lambda^6, the nontrivial
// branch (there is no trivial state), its fixed point at the certify values stable.
TEST(HardForcing, SuperharmonicResponse) {
    const secular::Spec spec = secular::load_spec(secular::test::source_path("tests/specs/textbook/duffing_superharmonic.yaml"));
    const secular::Derivation derivation = secular::derive(spec);
    const secular::Analysis a = secular::analyze(spec, derivation);
    ASSERT_EQ(a.frequency_response.size(), 1U);
    const auto& r = a.frequency_response[0];
    EXPECT_EQ(r.parameter, "sigma");
    GiNaC::symtab names = secular::test::symbols_of(spec, derivation);
    names[r.amplitude] = r.amplitude_symbol;
    const GiNaC::ex expected =
        parse("a^2*(mu^2 + (sigma - 3*alpha*(9/16*K)^2 - 3/8*alpha*a^2)^2) - alpha^2*(9/16*K)^6", names);
    EXPECT_TRUE(same_expression(r.relation, expected));
    EXPECT_TRUE(same_expression(r.backbone, parse("3*alpha*(9/16*K)^2 + 3/8*alpha*a^2", names)));
    ASSERT_EQ(a.fixed_points.size(), 1U);
    ASSERT_TRUE(a.fixed_points[0].stable.has_value());
    EXPECT_TRUE(*a.fixed_points[0].stable);
}

// ---- end to end: certify, derive --format json, floquet ---------------------------------

using secular::test::CliRun;

fs::path scratch(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::temp_directory_path() / ("secular_test_hard_forcing_" + std::string(info->name()) + "_" + purpose);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

CliRun secular_run(const std::string& args) { return secular::test::run_cli(SECULAR_EXE, args, SECULAR_SOURCE_DIR, scratch("run") / "stderr.txt"); }

struct Certification {
    const char* spec;
    double expected_order;
};

class CertifyHardForcing : public ::testing::TestWithParam<Certification> {};

// The physical initial state holds the forced part: A(0) from u(0) minus 2 Re(Lambda), and the
// reconstruction of u with it; the window averages over the forcing's period too.
TEST_P(CertifyHardForcing, CertifiesAtItsExpectedOrder) {
    const fs::path json = scratch("certify") / "certify.json";
    const CliRun r = secular_run("certify tests/specs/textbook/" + std::string(GetParam().spec) + ".yaml --json " + quoted(json.string()));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(secular::test::slurp(json));
    EXPECT_EQ(j.at("verdict").get<std::string>(), "certified") << r.out;
    EXPECT_EQ(j.at("expected_order").get<double>(), GetParam().expected_order);
}

INSTANTIATE_TEST_SUITE_P(Textbook, CertifyHardForcing,
                         ::testing::Values(Certification{"duffing_superharmonic", 1}, Certification{"duffing_subharmonic", 1},
                                           Certification{"duffing_combination", 1}, Certification{"duffing_superharmonic_second_order", 2}),
                         [](const auto& p) { return std::string(p.param.spec); });

TEST(HardForcing, JsonListsTheForcedParts) {
    const CliRun r = secular_run("derive tests/specs/textbook/duffing_combination.yaml --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("forced"));
    ASSERT_EQ(j.at("forced").size(), 2U);
    for (const auto& f : j.at("forced")) {
        EXPECT_EQ(f.at("unknown"), "u0");
        EXPECT_EQ(f.at("coordinate"), "u");
        for (const char* key : {"frequency", "coefficient", "slow_phase"}) EXPECT_TRUE(f.contains(key)) << key;
    }
    EXPECT_NE(j.at("leading").at("u0").get<std::string>().find("K1"), std::string::npos) << "leading u0 holds the forced parts";
    // Unforced specs keep their JSON: no "forced" key.
    const CliRun plain = secular_run("derive tests/specs/textbook/forced_duffing.yaml --format json");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("forced"));
}

// floquet linearises about the forced response (a periodic orbit found by shooting): the
// trivial state is no solution of a hard-forced equation (its gap over one period was 2.9).
TEST(HardForcing, FloquetAboutTheForcedResponse) {
    const fs::path out = scratch("floquet");
    const CliRun r = secular_run("floquet tests/specs/textbook/duffing_superharmonic.yaml --x sigma:-1:1 --y K:0:2 --set mu=0.2 --set alpha=1 "
                              "--eps 0.05 --grid 7 --no-render -o " +
                              quoted(out.string()));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(secular::test::slurp(out / "floquet_duffing_superharmonic.json"));
    EXPECT_EQ(j.at("about").get<std::string>(), "forced response (periodic orbit, by shooting)");
    EXPECT_LT(j.at("max_orbit_gap").get<double>(), 1e-8);
}

}  // namespace
