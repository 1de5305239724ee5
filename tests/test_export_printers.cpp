// The SymPy, Mathematica and Maple print contexts (symbolic/print/export_printers.h) on single
// expressions; whole files are tested end to end by tests/python/test_formats.py.
#include "symbolic/print/export_printers.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using GiNaC::ex;
using secular::ExportFormat;
using secular::to_export_string;

std::string sympy(const ex& e) { return to_export_string(e, ExportFormat::sympy); }
std::string mathematica(const ex& e) { return to_export_string(e, ExportFormat::mathematica); }
std::string maple(const ex& e) { return to_export_string(e, ExportFormat::maple); }

const GiNaC::symbol A("A");
const GiNaC::realsymbol T0("T0");
const GiNaC::realsymbol x("x");

TEST(ExportPrinters, ConjugateAndExponential) {
    EXPECT_EQ(mathematica(GiNaC::conjugate(A)), "Conjugate[A]");
    EXPECT_EQ(sympy(GiNaC::conjugate(A)), "conjugate(A)");
    EXPECT_EQ(maple(GiNaC::conjugate(A)), "conjugate(A)");
    EXPECT_EQ(mathematica(GiNaC::exp(GiNaC::I * T0)), "Exp[I T0]");
    EXPECT_EQ(sympy(GiNaC::exp(GiNaC::I * T0)), "exp(I*T0)");
    EXPECT_EQ(maple(GiNaC::exp(-3 * GiNaC::I * T0)), "exp(-3*I*T0)");
    EXPECT_EQ(mathematica(GiNaC::sin(x) + 0), "Sin[x]");
    EXPECT_EQ(maple(GiNaC::log(x)), "ln(x)");
}

TEST(ExportPrinters, RationalsStayExact) {
    const ex e = GiNaC::numeric(3, 2) * GiNaC::I * x;
    EXPECT_EQ(sympy(e), "Rational(3, 2)*I*x");  // Python's 3/2 is the float 1.5
    EXPECT_EQ(mathematica(e), "3/2 I x");
    EXPECT_EQ(maple(e), "3/2*I*x");
    EXPECT_EQ(sympy(-GiNaC::numeric(1, 4) * x), "-Rational(1, 4)*x");
    EXPECT_EQ(sympy(GiNaC::pow(x, GiNaC::numeric(1, 3))), "x**Rational(1, 3)");
    EXPECT_EQ(mathematica(GiNaC::pow(x, GiNaC::numeric(1, 3))), "x^(1/3)");
}

TEST(ExportPrinters, PowersRootsAndQuotients) {
    EXPECT_EQ(sympy(GiNaC::pow(x, 2)), "x**2");
    EXPECT_EQ(mathematica(GiNaC::pow(x, 2)), "x^2");
    EXPECT_EQ(sympy(GiNaC::pow(x, -2)), "1/x**2");
    EXPECT_EQ(mathematica(GiNaC::sqrt(x)), "Sqrt[x]");
    EXPECT_EQ(sympy(GiNaC::sqrt(x)), "sqrt(x)");
    EXPECT_EQ(sympy(GiNaC::pow(1 + x, 2)), "(1 + x)**2");  // a sum's number first (symbolic/algebra/canonical_order.h)
    EXPECT_EQ(sympy(GiNaC::pow(-x, 3)), "-x**3");
    EXPECT_EQ(sympy(GiNaC::pow(GiNaC::conjugate(A), 3)), "conjugate(A)**3");
    EXPECT_EQ(mathematica(GiNaC::pow(GiNaC::conjugate(A), 3)), "Conjugate[A]^3");
    EXPECT_EQ(maple(2 / (1 + x)), "2/(1 + x)");
}

TEST(ExportPrinters, SignsOfSums) {
    EXPECT_EQ(sympy(x - 2 * GiNaC::pow(x, 2)), "x - 2*x**2");  // by degree, on every build
    EXPECT_EQ(mathematica(-x), "-x");
}

TEST(ExportPrinters, FloatsAndComplexNumbers) {
    EXPECT_EQ(sympy(GiNaC::numeric(0.25)), "0.25");
    EXPECT_EQ(mathematica(GiNaC::numeric(1.5e-10)), "1.5*^-10");
    EXPECT_EQ(mathematica(GiNaC::numeric(1e-10)), "1.0*^-10");  // 1*^-10 would be an exact rational
    EXPECT_EQ(sympy(GiNaC::numeric(2.0)), "2.0");
    EXPECT_EQ(sympy(GiNaC::numeric(1, 2) + GiNaC::numeric(3, 2) * GiNaC::I), "Rational(1, 2) + Rational(3, 2)*I");
    EXPECT_EQ(sympy(-GiNaC::I * x), "-I*x");
    // Constants before symbols, in every build (symbolic/algebra/canonical_order.h).
    EXPECT_EQ(mathematica(GiNaC::Pi * x), "Pi x");
    EXPECT_EQ(sympy(GiNaC::Pi * x), "pi*x");
}

TEST(ExportPrinters, ReservedNamesAreRenamed) {
    EXPECT_EQ(secular::export_name("lambda", ExportFormat::sympy), "lambda_");
    EXPECT_EQ(secular::export_name("delta1", ExportFormat::sympy), "delta1");
    EXPECT_EQ(secular::export_name("R_A", ExportFormat::mathematica), "RA");
    EXPECT_EQ(secular::export_name("N", ExportFormat::mathematica), "N$");
    EXPECT_EQ(secular::export_name("gamma", ExportFormat::maple), "gamma_");
    EXPECT_EQ(sympy(GiNaC::realsymbol("lambda") * 2), "2*lambda_");
}

}  // namespace
