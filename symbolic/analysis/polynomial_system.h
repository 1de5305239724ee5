// Exact solutions of small polynomial systems with symbolic parameters, by factoring
// and back-substitution (linear, quadratic and biquadratic factors). Enough for the
// fixed points of planar amplitude equations; a branch it cannot solve is reported.
#pragma once

#include <ginac/ginac.h>

#include <functional>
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
    // What it could not solve: the equations left ("x^3 - 2*x*y + 1 = 0; ... = 0"), each with why
    // ("degree 101 in x, beyond the solver's bound of 24"), or the error GiNaC threw (std::bad_alloc included).
    std::vector<std::string> unsolved;
};

// What the solver attempts (issue 21). GiNaC's factor() and resultant() cannot be interrupted,
// and of polynomials of high degree they run for hours and take tens of GB (the fixed points
// of a (1 - u^100) damping: 24 GB before the kernel killed it; (1 - u^12), a resultant whose
// 26 x 26 Sylvester determinant GiNaC expands by minors, over ten minutes). Beyond these bounds
// an equation is not factored (a binomial a v^n + b is still solved) and no resultant is taken:
// what is left is reported in `unsolved`.
struct SolveLimits {
    int max_degree = 24;     // in one unknown, for factor()
    int max_sylvester = 20;  // deg(p, v) + deg(q, v), for the resultant of p and q in v
    // Called between the steps: may throw to stop the solve (a time limit, a signal); may be empty.
    std::function<void()> check;
};

// The real roots, ascending, of a polynomial in x whose coefficients are numbers (Eigen's
// companion-matrix solver; a root counts as real within 1e-7 relative). Empty when a
// coefficient is not a number.
std::vector<double> numeric_real_roots(const GiNaC::ex& polynomial, const GiNaC::realsymbol& x);

PolynomialSolutions solve_polynomials(const std::vector<GiNaC::ex>& equations, const std::vector<GiNaC::realsymbol>& variables,
                                      const SolveLimits& limits = {});

// An equation as the messages show it: whole when short, else its start, its number of terms
// and its degree in the variables.
std::string shortened(const GiNaC::ex& e, const std::vector<GiNaC::realsymbol>& variables);

}  // namespace secular
