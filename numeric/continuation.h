// Solution curves of F(x, p) = 0, x in R^m, p a scalar parameter in [lo, hi], by
// pseudo-arclength continuation with Newton corrections (Eigen), with the stability of each
// point (the eigenvalues of dF/dx), the folds (where dp/ds changes sign) refined on the curve,
// and the curves split where the stability changes.
//
// Every curve that meets the range is sought: the roots at a few parameter values (the ends
// and interior ones), found by damped Newton from scattered starts, are start points, and a
// root that a traced curve already passes through is not traced again. An isola strictly
// between two sample values is missed; more samples find it.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace secular::numeric {

struct ContinuationProblem {
    std::size_t dim = 0;  // m
    // f = F(x, p), m values.
    std::function<void(const double* x, double p, double* f)> residual;
    // jx = dF/dx (m x m, row-major), jp = dF/dp (m).
    std::function<void(const double* x, double p, double* jx, double* jp)> jacobian;
};

struct ContinuationOptions {
    double lo = 0, hi = 1;
    int samples = 9;        // parameter values searched for start roots (both ends included)
    int starts = 300;       // Newton starts per sample value
    double scale = 1;       // typical size of x: starts are spread from scale/1000 to 100 scale
    double h_max = 0;       // largest arclength step; 0: (hi - lo)/60
    double tol = 1e-11;     // Newton tolerance (relative to 1 + |z|)
    std::size_t max_points = 20000;  // per curve and direction
    // When set, the start roots at a sample value instead of the scattered search (each is
    // polished by Newton there; one that does not converge is dropped). A fold curve's starts
    // are the folds of the one-parameter curves at that value (study/response.cpp).
    std::function<std::vector<Eigen::VectorXd>(double p)> starts_at;
    // When set, a curve also ends at its first point where this is false (a fold curve whose
    // other parameter leaves the window of the figure: the upper Duffing fold in (sigma, mu)
    // runs off as 1/mu^2).
    std::function<bool(const Eigen::VectorXd& x, double p)> inside;
};

// stability: +1 all real parts < 0, -1 one > 0, 0 neither (a centre, or a boundary point).
struct CurvePoint {
    Eigen::VectorXd x;
    double p = 0;
    double tangent_p = 0;  // dp/ds along the curve as traced
    std::vector<std::complex<double>> eigenvalues;
    int stability = 0;
    bool boundary = false;  // a refined fold or change of stability: ends one segment, starts the next
};

struct Segment {
    int stability = 0;  // that of its interior points
    std::vector<CurvePoint> points;
};

struct Fold {
    double p = 0;
    Eigen::VectorXd x;
};

// Two folds closer than this in (x, p), relative to 1 + |(x, p)|, are the same fold. The folds are
// refined to about 1e-12 on their curve (bisection on dp/ds), so 1e-6 is far above their error
// and far below the distance of two folds of one curve that the step size resolves.
inline constexpr double fold_merge_tolerance = 1e-6;

struct ContinuationResult {
    std::vector<Segment> segments;
    std::vector<Fold> folds;
    std::vector<std::string> notes;  // curves not traced, or stopped early, and why
    std::size_t curves = 0;
    std::size_t newton_solves = 0;
};

// Throws std::invalid_argument for a bad range or problem.
ContinuationResult continue_solutions(const ContinuationProblem& problem, const ContinuationOptions& options);

// Newton at fixed p from x (damped); false when it does not converge.
bool solve_at(const ContinuationProblem& problem, double p, Eigen::VectorXd& x, const ContinuationOptions& options);

// The roots of F(., p) = 0 found from scattered starts (deduplicated), for tests and start points.
std::vector<Eigen::VectorXd> roots_at(const ContinuationProblem& problem, double p, const ContinuationOptions& options);

}  // namespace secular::numeric
