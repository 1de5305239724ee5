#include "symbolic/analysis/potential.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/analysis/slow_flow.h"

#include <functional>

namespace secular {

using GiNaC::ex;

namespace {

// sin, cos, sinh, cosh as exponentials, merged term by term.
ex exponential_form(const ex& e) {
    const ex u = GiNaC::wild(0);
    const GiNaC::lst rules{GiNaC::sinh(u) == (GiNaC::exp(u) - GiNaC::exp(-u)) / 2,
                           GiNaC::cosh(u) == (GiNaC::exp(u) + GiNaC::exp(-u)) / 2};
    ex x = e;
    while (x.has(GiNaC::sinh(u)) || x.has(GiNaC::cosh(u))) x = x.subs(rules);  // nested ones too
    return combine_exponentials(trig_to_exponentials(x).expand());
}

// One term c * q^n * exp(a): its antiderivative, or nullopt.
std::optional<ex> integrate_term(const ex& term, const GiNaC::symbol& q) {
    ex exponent = 0;
    ex rest = 1;
    const auto take = [&](const ex& factor) {
        if (is_function(factor, "exp")) {
            exponent += factor.op(0);
        } else {
            rest *= factor;
        }
    };
    if (GiNaC::is_a<GiNaC::mul>(term)) {
        for (std::size_t i = 0; i < term.nops(); ++i) take(term.op(i));
    } else {
        take(term);
    }
    exponent = exponent.expand();
    if (!exponent.is_polynomial(q) || exponent.degree(q) > 1) return std::nullopt;
    const ex k = exponent.coeff(q, 1);
    if (!rest.is_polynomial(q)) return std::nullopt;
    const int n = rest.degree(q);
    if (rest.ldegree(q) != n) return std::nullopt;  // expanded: one power of q per term
    const ex c = rest.coeff(q, n);
    if (c.has(q) || k.has(q)) return std::nullopt;
    if (k.is_zero()) return c * GiNaC::exp(exponent) * GiNaC::pow(q, n + 1) / (n + 1);
    // int q^n e^{kq} dq = e^{kq} sum_j (-1)^j n!/(n-j)! q^(n-j) / k^(j+1)
    ex sum = 0;
    ex falling = 1;  // n!/(n-j)!
    for (int j = 0; j <= n; ++j) {
        sum += ((j % 2) ? -1 : 1) * falling * GiNaC::pow(q, n - j) / GiNaC::pow(k, j + 1);
        falling *= n - j;
    }
    return c * GiNaC::exp(exponent) * sum;
}

}  // namespace

std::optional<ex> antiderivative(const ex& e, const GiNaC::symbol& q) {
    const ex x = exponential_form(e);
    if (x.is_zero()) return ex(0);
    ex out = 0;
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) {
            const auto part = integrate_term(x.op(i), q);
            if (!part) return std::nullopt;
            out += *part;
        }
    } else {
        const auto part = integrate_term(x, q);
        if (!part) return std::nullopt;
        out = *part;
    }
    return combine_exponentials(out.expand());
}

std::optional<ex> closed_form_potential(const std::vector<ex>& force, const std::vector<ex>& coordinates) {
    if (force.size() != coordinates.size()) return std::nullopt;
    std::vector<std::reference_wrapper<const GiNaC::symbol>> q;
    for (const auto& c : coordinates) {
        if (!GiNaC::is_a<GiNaC::symbol>(c)) return std::nullopt;
        q.emplace_back(GiNaC::ex_to<GiNaC::symbol>(c));
    }
    // V = -int f_1 dq_1; then each next coordinate adds what its force still needs, which
    // for a gradient does not depend on the coordinates already integrated.
    ex v = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const ex missing = exponential_form(-force[i] - v.diff(q[i]));
        for (std::size_t j = 0; j < i; ++j) {
            if (missing.has(coordinates[j])) return std::nullopt;  // not a gradient
        }
        const auto part = antiderivative(missing, q[i]);
        if (!part) return std::nullopt;
        v = combine_exponentials((v + *part).expand());
    }
    // V(0) = 0.
    GiNaC::exmap zero;
    for (const auto& s : coordinates) zero[s] = 0;
    v = combine_exponentials((v - v.subs(zero, GiNaC::subs_options::no_pattern)).expand());
    // The check: -dV/dq_i = f_i exactly.
    for (std::size_t i = 0; i < q.size(); ++i) {
        const ex residual = exponential_form(v.diff(q[i]) + force[i]);
        if (!residual.is_zero() && !residual.normal().is_zero()) return std::nullopt;
    }
    const ex trig = exponentials_to_trig(v);
    // exponentials_to_trig assumes real arguments; keep it only if it is still the same function.
    const ex back = exponential_form(trig - v);
    if (!back.is_zero() && !back.normal().is_zero()) return v;
    return trig;
}

}  // namespace secular
