// Constants of motion of a slow flow: a Hamiltonian (weight_j I dA_j/dT = dH/dconj(A_j))
// and the Noether charges of its phase symmetries. Each is kept only if its
// derivative along the flow vanishes.
#include "symbolic/analysis.h"

#include <optional>

namespace secular {

using GiNaC::ex;

namespace {

// Antiderivative of a polynomial in s, term by term.
ex integrate_polynomial(const ex& e, const GiNaC::realsymbol& s) {
    const ex x = e.expand();
    ex out = 0;
    auto term = [&](const ex& t) {
        const int k = t.degree(s);
        out += t.coeff(s, k) * pow(s, k + 1) / (k + 1);
    };
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) term(x.op(i));
    } else if (!x.is_zero()) {
        term(x);
    }
    return out.expand();
}

bool is_polynomial_in_amplitudes(const SlowFlow& flow) {
    GiNaC::lst vars;
    for (const auto& a : flow.amps) {
        vars.append(a.a);
        vars.append(a.ab);
    }
    for (const auto& a : flow.amps) {
        if (!a.rhs.is_polynomial(vars)) return false;
    }
    return true;
}

std::optional<ex> hamiltonian(const SlowFlow& flow) {
    for (const auto& a : flow.amps) {
        if (a.rhs.has(flow.T)) return std::nullopt;  // not autonomous: no conserved H
    }
    std::vector<ex> g;
    for (const auto& a : flow.amps) g.push_back((a.weight * GiNaC::I * a.rhs).expand());
    ex h = 0;
    for (std::size_t j = 0; j < flow.amps.size(); ++j) {
        h += integrate_polynomial(g[j] - h.diff(flow.amps[j].ab), flow.amps[j].ab);
    }
    // Terms free of every conjugate are fixed by reality: they mirror those free of every A.
    ex pure_conj = 0;
    const ex hx = h.expand();
    auto pick = [&](const ex& t) {
        bool has_a = false;
        for (const auto& a : flow.amps) has_a = has_a || t.has(a.a);
        if (!has_a) pure_conj += t;
    };
    if (GiNaC::is_a<GiNaC::add>(hx)) {
        for (std::size_t i = 0; i < hx.nops(); ++i) pick(hx.op(i));
    } else {
        pick(hx);
    }
    h = (h + flow.conjugate(pure_conj)).expand();
    for (std::size_t j = 0; j < flow.amps.size(); ++j) {
        if (!(h.diff(flow.amps[j].ab) - g[j]).expand().is_zero()) return std::nullopt;
    }
    if (!(flow.conjugate(h) - h).expand().is_zero() || h.is_zero()) return std::nullopt;
    return h;
}

// Phase symmetries A_j -> A_j exp(I q_j s): one linear condition per monomial.
std::vector<std::vector<ex>> phase_symmetries(const SlowFlow& flow) {
    const std::size_t n = flow.amps.size();
    std::vector<GiNaC::symbol> q;
    for (std::size_t j = 0; j < n; ++j) q.emplace_back("q" + std::to_string(j));
    GiNaC::lst eqs;
    GiNaC::lst unknowns;
    for (const auto& s : q) unknowns.append(s);
    for (std::size_t j = 0; j < n; ++j) {
        for (const auto& m : monomials(flow.amps[j].rhs, flow)) {
            ex c = -q[j];
            for (std::size_t l = 0; l < n; ++l) c += (m.a[l] - m.ab[l]) * q[l];
            eqs.append(c == 0);
        }
    }
    const ex sol = GiNaC::lsolve(eqs, unknowns);
    std::vector<std::vector<ex>> basis;
    if (sol.nops() != n) return basis;
    for (const auto& free : q) {
        std::vector<ex> v;
        bool any = false;
        for (std::size_t j = 0; j < n; ++j) {
            v.push_back(sol.op(j).rhs().diff(free));
            any = any || !v.back().is_zero();
        }
        if (any) basis.push_back(v);
    }
    return basis;
}

}  // namespace

std::vector<Invariant> find_invariants(const SlowFlow& flow) {
    std::vector<Invariant> out;
    if (flow.amps.empty() || !is_polynomial_in_amplitudes(flow)) return out;
    if (auto h = hamiltonian(flow)) out.push_back({"H", "Hamiltonian of the amplitude equations", *h, false});
    const auto sym = phase_symmetries(flow);
    for (std::size_t k = 0; k < sym.size(); ++k) {
        ex charge = 0;
        for (std::size_t j = 0; j < flow.amps.size(); ++j) {
            charge += sym[k][j] * flow.amps[j].weight * flow.amps[j].a * flow.amps[j].ab;
        }
        const std::string name = sym.size() == 1 ? "N" : "N" + std::to_string(k + 1);
        out.push_back({name, "phase symmetry (Noether charge)", charge.expand(), false});
    }
    for (auto& inv : out) inv.conserved = flow.derivative(inv.expression).normal().is_zero();
    return out;
}

}  // namespace secular
