// The printers on a Derivation built by hand, independent of the engine.
#include "symbolic/print/printers.h"
#include "symbolic/algebra/expression_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using GiNaC::ex;
using GiNaC::numeric;

bool contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

// A toy derivation shaped like the parametric Duffing one: 2i dA/dT1 = -delta1 A + conj(A)/2,
// a rotor rate A0 = 1 - eps^2 whose equation dA0/dT1 vanishes, one correction u1.
struct Toy {
    GiNaC::symbol A{"A"};  // complex
    GiNaC::realsymbol A0{"A0", "A_0"};
    GiNaC::realsymbol delta1{"delta1", "\\delta_1"};
    GiNaC::realsymbol eps{"eps", "\\epsilon"};
    GiNaC::realsymbol T0{"T0", "T_0"};
    GiNaC::realsymbol T1{"T1", "T_1"};
    secular::Derivation d;

    Toy() {
        using GiNaC::I;
        d.name = "toy";
        d.title = "Toy oscillator";
        d.small = eps;
        d.timescales = {T0, T1};
        d.amplitudes.push_back({"A", "u0", "u", false, numeric(1), A});
        d.amplitudes.push_back({"A0", "X0", "x", true, numeric(0), A0});
        d.equations.push_back({"A", 1, I / 2 * delta1 * A - I / 4 * GiNaC::conjugate(A), 2 * I});
        d.equations.push_back({"A0", 1, 0, 1});
        d.corrections.push_back({"u1", numeric(1, 8) * GiNaC::pow(A, 3) * GiNaC::exp(3 * I * T0) +
                                           numeric(1, 8) * GiNaC::pow(GiNaC::conjugate(A), 3) *
                                               GiNaC::exp(-3 * I * T0)});
        d.rotor_rates.push_back({"A0", 1 - GiNaC::pow(eps, 2)});
        d.leading_solutions["u0"] = A * GiNaC::exp(I * T0) + GiNaC::conjugate(A) * GiNaC::exp(-I * T0);
        d.orders.push_back({numeric(3, 2), {"u1"}, {"conjugate symmetry"}, 0.25});
    }

    // Parse a printed expression back with the toy's symbols.
    [[nodiscard]] ex parse(const std::string& text) const {
        GiNaC::symtab table{{"A", A}, {"A0", A0}, {"delta1", delta1}, {"eps", eps}, {"T0", T0}, {"T1", T1}};
        return secular::read_expression(text, table);
    }
};

TEST(Printers, TextHasHeaderAndPaperForm) {
    Toy toy;
    const std::string text = secular::format_text(toy.d);
    EXPECT_EQ(text.substr(0, text.find('\n')), "toy: Toy oscillator");
    // Terms sorted by amplitude degree then text, with spaced signs.
    EXPECT_TRUE(contains(text, "\n  2*I*dA/dT1 = -delta1*A + 1/2*conjugate(A)\n")) << text;
    EXPECT_TRUE(contains(text, "\n  dA0/dT1 = 0\n")) << text;
    EXPECT_TRUE(contains(text, "\n  A0 = 1 - eps^2\n")) << text;
    EXPECT_TRUE(contains(text, "Corrections:\n  u1 = 1/8*A^3*exp(3*I*T0) + 1/8*conjugate(A)^3*exp(-3*I*T0)\n"))
        << text;
    EXPECT_TRUE(contains(text, "Leading order:\n  u0 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)\n")) << text;
}

TEST(Printers, TextCorrectionGroupsHarmonics) {
    Toy toy;
    toy.d.corrections[0].value = (toy.A * toy.delta1 + GiNaC::pow(toy.A, 3)) * GiNaC::exp(GiNaC::I * toy.T0) +
                                 toy.delta1;
    const std::string text = secular::format_text(toy.d);
    EXPECT_TRUE(contains(text, "u1 = delta1 + (delta1*A + A^3)*exp(I*T0)\n")) << text;
}

TEST(Printers, TextCorrectionMeansTheSameExpression) {
    Toy toy;
    const std::string text = secular::format_text(toy.d);
    const auto start = text.find("u1 = ") + 5;
    const std::string printed = text.substr(start, text.find('\n', start) - start);
    EXPECT_TRUE((toy.parse(printed) - toy.d.corrections[0].value).expand().is_zero()) << printed;
}

TEST(Printers, LatexFragments) {
    Toy toy;
    const std::string tex = secular::format_latex(toy.d);
    EXPECT_TRUE(contains(tex, "% toy: Toy oscillator\n")) << tex;
    EXPECT_TRUE(contains(tex, "\\begin{aligned}")) << tex;
    EXPECT_TRUE(contains(tex, "\\end{aligned}")) << tex;
    EXPECT_TRUE(contains(tex, "2 i \\frac{\\partial A}{\\partial T_1} &= ")) << tex;
    EXPECT_TRUE(contains(tex, "\\bar{A}")) << tex;
    EXPECT_TRUE(contains(tex, "\\delta_1")) << tex;
    EXPECT_TRUE(contains(tex, "\\frac{\\partial A_0}{\\partial T_1} &= 0")) << tex;
    EXPECT_TRUE(contains(tex, "A_0 &= 1 - \\epsilon^{2}")) << tex;
    EXPECT_TRUE(contains(tex, "u_1 &= \\frac{1}{8} A^{3} e^{3 i T_0} + ")) << tex;
    EXPECT_TRUE(contains(tex, "u_0 &= A e^{i T_0} + \\bar{A} e^{-i T_0}\n")) << tex;
    EXPECT_FALSE(contains(tex, "  ")) << "blanks are collapsed:\n" << tex;
}

TEST(Printers, AmplitudeEquationsOnly) {
    Toy toy;
    EXPECT_EQ(secular::format_text_amplitude_equations(toy.d),
              "2*I*dA/dT1 = -delta1*A + 1/2*conjugate(A)\ndA0/dT1 = 0\nA0 = 1 - eps^2\n");
    const std::string tex = secular::format_latex_amplitude_equations(toy.d);
    EXPECT_TRUE(contains(tex, "\\frac{\\partial A}{\\partial T_1}")) << tex;
    EXPECT_FALSE(contains(tex, "u_1")) << tex;
}

TEST(Printers, JsonKeysAndValues) {
    Toy toy;
    const nlohmann::json j = secular::to_json(toy.d);
    EXPECT_EQ(j.at("name"), "toy");
    EXPECT_EQ(j.at("title"), "Toy oscillator");
    const auto& eqs = j.at("amplitude_equations");
    ASSERT_EQ(eqs.size(), 2U);
    EXPECT_EQ(eqs[0].at("amplitude"), "A");
    EXPECT_EQ(eqs[0].at("timescale"), "T1");
    EXPECT_EQ(eqs[0].size(), 3U);
    // GiNaC's default syntax: the string parses back to the same right-hand side.
    const std::string rhs = eqs[0].at("rhs");
    EXPECT_TRUE((toy.parse(rhs) - toy.d.equations[0].rhs).expand().is_zero()) << rhs;
    EXPECT_TRUE(contains(rhs, "conjugate(A)")) << rhs;
    EXPECT_EQ(eqs[1].at("amplitude"), "A0");
    EXPECT_EQ(eqs[1].at("rhs"), "0");
    const std::string u1 = j.at("corrections").at("u1");
    EXPECT_TRUE((toy.parse(u1) - toy.d.corrections[0].value).expand().is_zero()) << u1;
    EXPECT_EQ(j.at("rotor_rates").at("A0"), "1-eps^2");
    EXPECT_TRUE(j.at("leading").contains("u0"));
    const auto& order = j.at("orders").at(0);
    EXPECT_EQ(order.at("eps_power"), "3/2");
    EXPECT_EQ(order.at("solved"), nlohmann::json::array({"u1"}));
    EXPECT_EQ(order.at("checks"), nlohmann::json::array({"conjugate symmetry"}));
    EXPECT_DOUBLE_EQ(order.at("seconds").get<double>(), 0.25);
}

TEST(Printers, LatexSubscriptsOfUntexedNames) {
    Toy toy;
    toy.d.corrections[0].unknown = "Y12";
    EXPECT_TRUE(contains(secular::format_latex(toy.d), "Y_{12} &= "));
}

TEST(Printers, CollectsParametersOfOneAmplitudeMonomial) {
    // Shaped like the sliding dimer: I dB/dT2 with kappa = 3 kappa4 - 40/3 kappa3^2 expanded.
    using GiNaC::I;
    GiNaC::symbol B("B");
    GiNaC::realsymbol eta("eta"), kappa3("kappa3"), kappa4("kappa4"), T0("T0"), T2("T2");
    secular::Derivation d;
    d.name = "slider";
    d.timescales = {T0, T2};
    d.amplitudes.push_back({"B", "Y1", "y", false, numeric(1, 2), B});
    const ex kappa = 3 * kappa4 - numeric(40, 3) * GiNaC::pow(kappa3, 2);
    d.equations.push_back({"B", 2,
                           -I * eta * B + I * kappa * GiNaC::pow(B, 2) * GiNaC::conjugate(B) +
                               I / 2 * GiNaC::conjugate(B) * GiNaC::exp(-I * T2),
                           I});
    EXPECT_EQ(secular::format_text_amplitude_equations(d),
              "I*dB/dT2 = eta*B - 1/2*conjugate(B)*exp(-I*T2) - (3*kappa4 - 40/3*kappa3^2)*B^2*conjugate(B)\n");
    // Symbols without TeX names get the paper's: kappa4 -> \kappa_4, T2 -> T_2.
    const std::string tex = secular::format_latex_amplitude_equations(d);
    EXPECT_TRUE(contains(tex, "i \\frac{\\partial B}{\\partial T_2} &= \\eta B - \\frac{1}{2} \\bar{B} e^{-i T_2} - "
                              "\\left(3 \\kappa_4 - \\frac{40}{3} \\kappa_3^{2}\\right) B^{2} \\bar{B}\n"))
        << tex;
}

}  // namespace

namespace {

TEST(Printers, ASlowPhaseRateAtZeroPrintsAsItsSymbol) {
    // A slow phase's initial rate "Theta_T2(0) = -1" has no amplitude entry of its own:
    // LaTeX writes it as its symbol in the equations prints.
    Toy t;
    // As the engine publishes a slow phase: dTheta/dT2 = Theta_T2, the rate a symbol with its TeX name.
    const GiNaC::realsymbol theta_t2("Theta_T2", "\\Theta_{T_{2}}");
    t.d.equations.push_back({"Theta", 1, theta_t2, 1});
    t.d.rotor_rates.push_back({"Theta_T2(0)", ex(-1)});
    const std::string tex = secular::format_latex(t.d);
    EXPECT_TRUE(contains(tex, "\\Theta_{T_{2}}(0) &= -1")) << tex;
    EXPECT_FALSE(contains(tex, "Theta_T2")) << tex;
}

}  // namespace
