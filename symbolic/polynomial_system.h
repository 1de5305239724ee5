// Exact solutions of small polynomial systems with symbolic parameters, by factoring
// and back-substitution (linear, quadratic and biquadratic factors). Enough for the
// fixed points of planar amplitude equations; a branch it cannot solve is reported.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace secular {

struct PolynomialSolution {
    GiNaC::exmap values;              // variable -> value
    std::vector<GiNaC::ex> conditions;  // each must be >= 0 (a discriminant) for the solution to be real
};

struct PolynomialSolutions {
    std::vector<PolynomialSolution> solutions;
    std::vector<std::string> unsolved;  // factors it could not solve
};

// The real roots, ascending, of a polynomial in x whose coefficients are numbers (Eigen's
// companion-matrix solver; a root counts as real within 1e-7 relative). Empty when a
// coefficient is not a number.
std::vector<double> numeric_real_roots(const GiNaC::ex& polynomial, const GiNaC::realsymbol& x);

PolynomialSolutions solve_polynomials(const std::vector<GiNaC::ex>& equations, const std::vector<GiNaC::realsymbol>& variables);

}  // namespace secular
