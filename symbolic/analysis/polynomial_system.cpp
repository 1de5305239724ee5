#include "symbolic/analysis/polynomial_system.h"

#include "symbolic/algebra/canonical_order.h"
#include "symbolic/engine/derivation.h"

#include <unsupported/Eigen/Polynomials>

#include <algorithm>
#include <cmath>

#include <sstream>

namespace secular {

using GiNaC::ex;

namespace {

std::vector<ex> factors_of(const ex& p) {
    std::vector<ex> out;
    const ex f = factor(p.expand());
    auto add = [&](const ex& x) {
        if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<GiNaC::numeric>(x.op(1))) {
            out.push_back(x.op(0));
        } else {
            out.push_back(x);
        }
    };
    if (GiNaC::is_a<GiNaC::mul>(f)) {
        for (const ex& x : canonical_operands(f)) add(x);  // canonical order: the branches, so the solutions, in it
    } else {
        add(f);
    }
    return out;
}

bool depends(const ex& e, const std::vector<GiNaC::realsymbol>& vars) {
    for (const auto& v : vars) {
        if (e.has(v)) return true;
    }
    return false;
}

ex numerator_of(const ex& e) { return e.normal().numer().expand(); }

// A root s of s^n = radicand (n = 2: a square root; larger n from a binomial a v^n + b).
struct Radical {
    GiNaC::realsymbol symbol;
    ex radicand;
    int n = 2;
};

// A solution under construction: radicals are symbols s with s^n = radicand, so that
// zero tests are polynomial remainders instead of radical simplification.
struct Partial {
    GiNaC::exmap values;
    std::vector<ex> conditions;
    std::vector<Radical> radicals;
};

ex reduce_radicals(const ex& e, const Partial& p) {
    ex r = e.expand();
    for (auto it = p.radicals.rbegin(); it != p.radicals.rend(); ++it) {
        if (r.has(it->symbol)) r = rem(r, pow(it->symbol, it->n) - it->radicand, it->symbol).expand();
    }
    return r;
}

ex residual(const ex& e, const Partial& p) { return reduce_radicals(numerator_of(e.subs(p.values)), p); }

struct Root {
    ex value;
    std::vector<ex> conditions;
    std::vector<Radical> radicals;
};

// a v^n + b with n > 2 and b != 0 free of v (a binomial, R^6 = 1/5 for the limit cycle of a
// (1 - u^6) damping): its n-th root of -b/a.
bool binomial(const ex& p, const GiNaC::realsymbol& v, int deg) {
    if (deg < 3 || p.coeff(v, 0).is_zero()) return false;
    for (int k = 1; k < deg; ++k) {
        if (!p.coeff(v, k).is_zero()) return false;
    }
    return true;
}

// Roots of a factor in v if it is linear, quadratic, biquadratic or binomial in v.
bool roots_in(const ex& f, const GiNaC::realsymbol& v, std::vector<Root>& roots) {
    const ex p = f.expand();
    const int deg = p.degree(v);
    if (deg == 1) {
        roots.push_back({(-p.coeff(v, 0) / p.coeff(v, 1)).normal(), {}, {}});
        return true;
    }
    auto quadratic = [&](const ex& a, const ex& b, const ex& c, std::vector<Root>& out) {
        const ex disc = (b * b - 4 * a * c).expand();
        if (disc.is_zero()) {
            out.push_back({(-b / (2 * a)).normal(), {}, {}});
            return;
        }
        const GiNaC::realsymbol s("sqrt_" + std::to_string(out.size()));
        out.push_back({((-b + s) / (2 * a)).normal(), {disc}, {{s, disc, 2}}});
        out.push_back({((-b - s) / (2 * a)).normal(), {disc}, {{s, disc, 2}}});
    };
    if (deg == 2) {
        quadratic(p.coeff(v, 2), p.coeff(v, 1), p.coeff(v, 0), roots);
        return true;
    }
    if (deg == 4 && p.coeff(v, 3).is_zero() && p.coeff(v, 1).is_zero()) {
        std::vector<Root> squares;
        quadratic(p.coeff(v, 4), p.coeff(v, 2), p.coeff(v, 0), squares);
        for (const auto& s : squares) {
            auto cond = s.conditions;
            cond.push_back(s.value);
            auto rads = s.radicals;
            const GiNaC::realsymbol t("sqrt_sq");
            rads.push_back({t, s.value, 2});
            roots.push_back({t, cond, rads});
            roots.push_back({-t, cond, rads});
        }
        return true;
    }
    if (binomial(p, v, deg)) {
        // The real roots: +-c^(1/n) for even n, where c >= 0; for odd n, c^(1/n) where c >= 0
        // and -(-c)^(1/n) where c <= 0. A number c keeps only the roots that are real.
        const ex c = (-p.coeff(v, 0) / p.coeff(v, deg)).normal();
        const bool known = GiNaC::is_a<GiNaC::numeric>(c);
        const bool positive = known && GiNaC::ex_to<GiNaC::numeric>(c).is_positive();
        const GiNaC::realsymbol s("root_" + std::to_string(deg));
        const std::vector<ex> where = known ? std::vector<ex>{} : std::vector<ex>{c};  // a number: no condition left
        if (!known || positive) {
            roots.push_back({s, where, {{s, c, deg}}});
            if (deg % 2 == 0) roots.push_back({-s, where, {{s, c, deg}}});
        }
        if (deg % 2 == 1 && (!known || !positive)) {
            const GiNaC::realsymbol t("root_" + std::to_string(deg) + "_neg");
            roots.push_back({-t, known ? std::vector<ex>{} : std::vector<ex>{-c}, {{t, -c, deg}}});
        }
        return true;
    }
    return false;
}

// A variable the factor can be solved for without square roots of other unknowns:
// degree one in it, or univariate and (bi)quadratic.
const GiNaC::realsymbol* solvable(const ex& f, const std::vector<GiNaC::realsymbol>& vars, const Partial& partial) {
    const GiNaC::realsymbol* best = nullptr;
    int others = 0;
    for (const auto& v : vars) {
        if (partial.values.count(v) == 0 && f.has(v)) ++others;
    }
    for (const auto& v : vars) {
        if (partial.values.count(v) || !f.has(v)) continue;
        const int deg = f.degree(v);
        if (deg == 1) return &v;
        const ex p = f.expand();
        const bool biquadratic = deg == 4 && p.coeff(v, 3).is_zero() && p.coeff(v, 1).is_zero();
        if (others == 1 && (deg == 2 || biquadratic || binomial(p, v, deg))) best = &v;
    }
    return best;
}

int max_degree_in(const ex& e, const std::vector<GiNaC::realsymbol>& vars) {
    int d = 0;
    for (const auto& v : vars) d = std::max(d, e.degree(v));
    return d;
}

void solve_rec(std::vector<ex> eqs, const std::vector<GiNaC::realsymbol>& vars, Partial partial,
               std::vector<Partial>& out, std::vector<std::string>& unsolved, int depth, const SolveLimits& limits) {
    if (limits.check) limits.check();
    std::vector<ex> live;
    for (const auto& e : eqs) {
        const ex n = residual(e, partial);
        if (n.is_zero()) continue;
        // A nonzero expression in the parameters alone: no solution for generic parameters.
        if (!depends(n, vars)) return;
        live.push_back(n);
    }
    if (live.empty()) {
        out.push_back(partial);
        return;
    }
    if (depth > 12) {
        std::ostringstream os;
        for (std::size_t i = 0; i < live.size(); ++i) os << (i ? "; " : "") << shortened(live[i], vars) << " = 0";
        unsolved.push_back(os.str() + ": left at the solver's depth of 12 eliminations");
        return;
    }
    std::sort(live.begin(), live.end(), [](const ex& a, const ex& b) {
        return a.nops() != b.nops() ? a.nops() < b.nops() : canonical_compare(a, b) < 0;  // ties by structure, not hash
    });
    // Branch on the simplest equation whose factors can all be solved (one of too high a
    // degree to factor is taken whole: a binomial is solvable as it is).
    bool beyond = false;
    for (std::size_t i = 0; i < live.size(); ++i) {
        const bool over = max_degree_in(live[i], vars) > limits.max_degree;
        beyond = beyond || over;
        // A binomial in its one unknown is solved as it is: factoring would split x^5 + 32 into
        // (x + 2) and a quartic it cannot solve.
        bool whole = over;
        for (const auto& v : vars) {
            if (partial.values.count(v) || !live[i].has(v)) continue;
            bool alone = true;
            for (const auto& w : vars) alone = alone && (w.is_equal(v) || partial.values.count(w) || !live[i].has(w));
            const ex p = live[i].expand();
            whole = whole || (alone && binomial(p, v, p.degree(v)));
        }
        const auto factors = whole ? std::vector<ex>{live[i]} : factors_of(live[i]);
        bool all = true;
        for (const auto& f : factors) all = all && (!depends(f, vars) || solvable(f, vars, partial));
        if (!all) continue;
        std::vector<ex> rest;
        for (std::size_t k = 0; k < live.size(); ++k) {
            if (k != i) rest.push_back(live[k]);
        }
        for (const auto& f : factors) {
            if (!depends(f, vars)) continue;  // nonzero for generic parameters
            const GiNaC::realsymbol* v = solvable(f, vars, partial);
            std::vector<Root> roots;
            if (!roots_in(f, *v, roots)) continue;
            for (const auto& r : roots) {
                Partial next = partial;
                for (const auto& rad : r.radicals) next.radicals.push_back(rad);
                for (auto& [var, val] : next.values) val = val.subs(GiNaC::exmap{{*v, r.value}}).normal();
                next.values[*v] = r.value;
                for (const auto& cond : r.conditions) next.conditions.push_back(cond);
                solve_rec(rest, vars, next, out, unsolved, depth + 1, limits);
            }
        }
        return;
    }
    // None can be solved directly: eliminate a variable between the two simplest
    // equations with a resultant (necessary condition; solutions are verified at the end).
    int sylvester = 0;
    for (std::size_t i = 0; i + 1 < live.size(); ++i) {
        for (std::size_t k = i + 1; k < live.size(); ++k) {
            for (const auto& v : vars) {
                if (partial.values.count(v) || !live[i].has(v) || !live[k].has(v)) continue;
                const int size = live[i].degree(v) + live[k].degree(v);
                if (size > limits.max_sylvester) {
                    sylvester = std::max(sylvester, size);
                    continue;
                }
                if (limits.check) limits.check();
                const ex r = resultant(live[i], live[k], v).expand();
                if (r.is_zero()) continue;
                std::vector<ex> next = live;
                next.push_back(r);
                solve_rec(next, vars, partial, out, unsolved, depth + 1, limits);
                return;
            }
        }
    }
    std::ostringstream os;
    for (std::size_t i = 0; i < live.size(); ++i) os << (i ? "; " : "") << shortened(live[i], vars) << " = 0";
    int degree = 0;
    for (const auto& e : live) degree = std::max(degree, max_degree_in(e, vars));
    if (beyond) {
        os << ": degree " << degree << ", beyond the solver's bound of " << limits.max_degree << " for factoring";
    } else if (sylvester > 0) {
        os << ": a resultant of size " << sylvester << " would be needed, beyond the solver's bound of " << limits.max_sylvester;
    } else {
        os << ": no factor of degree 1, 2 or a biquadratic or binomial one, and no resultant eliminates a variable";
    }
    unsolved.push_back(os.str());
}

}  // namespace

std::string shortened(const ex& e, const std::vector<GiNaC::realsymbol>& variables) {
    std::ostringstream os;
    os << e;
    std::string text = os.str();
    if (text.size() <= 400) return text;
    const ex x = e.expand();
    const std::size_t terms = GiNaC::is_a<GiNaC::add>(x) ? x.nops() : 1;
    return text.substr(0, 200) + "... (" + std::to_string(terms) + " terms of degree up to " +
           std::to_string(max_degree_in(x, variables)) + ")";
}

PolynomialSolutions solve_polynomials(const std::vector<ex>& equations, const std::vector<GiNaC::realsymbol>& variables,
                                      const SolveLimits& limits) {
    PolynomialSolutions out;
    std::vector<Partial> found;
    try {
        solve_rec(equations, variables, {}, found, out.unsolved, 0, limits);
    } catch (const ExpansionError&) {
        throw;  // a time limit (SolveLimits::check): the caller's
    } catch (const std::exception& err) {
        out.unsolved.push_back(std::string("GiNaC: ") + err.what());
    }
    for (const auto& p : found) {
        // Keep only solutions of the original system (the resultant step only narrows).
        bool ok = true;
        for (const auto& e : equations) ok = ok && residual(e, p).is_zero();
        if (!ok) continue;
        // Radical symbols back to square roots, innermost last.
        auto radicals_out = [&](ex e) {
            for (auto it = p.radicals.rbegin(); it != p.radicals.rend(); ++it)
                e = e.subs(it->symbol == pow(it->radicand, GiNaC::numeric(1, it->n)));
            return e.normal();
        };
        PolynomialSolution s;
        for (const auto& [v, val] : p.values) s.values[v] = radicals_out(val);
        for (const auto& c : p.conditions) s.conditions.push_back(radicals_out(c));
        bool seen = false;
        for (const auto& u : out.solutions) {
            bool same = u.values.size() == s.values.size();
            for (const auto& [v, val] : s.values) {
                auto it = u.values.find(v);
                same = same && it != u.values.end() && (it->second - val).normal().is_zero();
            }
            seen = seen || same;
        }
        if (!seen) out.solutions.push_back(std::move(s));
    }
    return out;
}

namespace {
// A numeric coefficient as a double (NaN if symbols are left or it is complex).
double coefficient(const GiNaC::ex& e) {
    const GiNaC::ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nan("");
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (std::abs(n.imag().to_double()) > 1e-12 * (1 + std::abs(n.real().to_double()))) return std::nan("");
    return n.real().to_double();
}
}  // namespace

std::vector<double> numeric_real_roots(const GiNaC::ex& polynomial, const GiNaC::realsymbol& x) {
    const GiNaC::ex p = polynomial.expand();
    const int n = p.degree(x);
    if (n < 1) return {};
    Eigen::VectorXd c(n + 1);
    for (int k = 0; k <= n; ++k) c(k) = coefficient(p.coeff(x, k));
    if (!c.allFinite()) return {};
    double scale = c.cwiseAbs().maxCoeff();
    if (scale == 0) return {};
    c /= scale;
    int degree = n;
    while (degree > 0 && std::abs(c(degree)) < 1e-14) --degree;
    if (degree < 1) return {};
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
    solver.compute(Eigen::VectorXd(c.head(degree + 1)));
    std::vector<double> out;
    for (const auto& z : solver.roots()) {
        if (std::abs(z.imag()) <= 1e-7 * (1 + std::abs(z.real()))) out.push_back(z.real());
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace secular
