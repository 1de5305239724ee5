// Constants of motion of a slow flow: a Hamiltonian (weight_j I dA_j/dT = dH/dconj(A_j))
// and the Noether charges of its phase symmetries; with real states (a slow rotor phase
// and its rate), the conserved combinations of a linear ansatz over a few candidate
// terms. Each is kept only if its derivative along the full flow vanishes.
#include "symbolic/analysis/analysis.h"

#include "symbolic/algebra/ginac_util.h"

#include <optional>
#include <sstream>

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

// A real state that enters some right-hand side inside a function (exp(I*Theta)) is an
// angle: it is not a polynomial candidate of the ansatz.
bool is_angle(const SlowFlow& flow, const ex& s) {
    auto inside_function = [&](const ex& e) {
        for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
            if (GiNaC::is_a<GiNaC::function>(*it) && it->has(s)) return true;
        }
        return false;
    };
    for (const auto& a : flow.amps) {
        if (inside_function(a.rhs)) return true;
    }
    for (const auto& st : flow.states) {
        if (inside_function(st.rhs)) return true;
    }
    return false;
}


// The conditions that a linear combination sum c_i D_i vanishes identically in the
// variables of the flow: one linear equation in the c_i per (monomial, exponential).
// False when a term is not of the form coeff * monomial * exp(arg) with coeff free
// of the variables.
bool vanishing_conditions(const ex& sum, const std::vector<ex>& vars, GiNaC::lst& eqs) {
    struct Group {
        std::vector<int> degrees;
        ex arg;
        ex coeff;
    };
    std::vector<Group> groups;
    const ex x = combine_exponentials(sum);
    auto add_term = [&](const ex& term) -> bool {
        ex arg = 0;
        ex rest = 1;
        if (GiNaC::is_a<GiNaC::mul>(term)) {
            for (std::size_t i = 0; i < term.nops(); ++i) {
                if (is_exp(term.op(i))) {
                    arg += term.op(i).op(0);
                } else {
                    rest *= term.op(i);
                }
            }
        } else if (is_exp(term)) {
            arg = term.op(0);
        } else {
            rest = term;
        }
        arg = arg.expand();
        Group g{{}, arg, rest};
        for (const auto& v : vars) {
            const int k = g.coeff.degree(v);
            if (g.coeff.ldegree(v) < 0) return false;
            g.degrees.push_back(k);
            g.coeff = g.coeff.coeff(v, k);
        }
        for (const auto& v : vars) {
            if (g.coeff.has(v)) return false;
        }
        for (auto& other : groups) {
            if (other.degrees == g.degrees && (other.arg - g.arg).expand().is_zero()) {
                other.coeff += g.coeff;
                return true;
            }
        }
        groups.push_back(std::move(g));
        return true;
    };
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) {
            if (!add_term(x.op(i))) return false;
        }
    } else if (!x.is_zero() && !add_term(x)) {
        return false;
    }
    for (const auto& g : groups) {
        const ex c = g.coeff.expand();
        if (!c.is_zero()) eqs.append(c == 0);
    }
    return true;
}

struct Candidate {
    ex term;   // in the flow's symbols
    ex label;  // how it reads in a report: Theta_T2, 1/2*Theta_T2^2, H, |B|^2
};

std::string text(const ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
}

// Conserved combinations of the candidates: a linear ansatz sum c_i t_i whose derivative
// along the full flow vanishes identically. The solution space, in reduced row echelon
// form (pivots in the candidates' order), one invariant per row.
std::vector<Invariant> ansatz_invariants(const SlowFlow& flow, const std::optional<ex>& h) {
    std::vector<Invariant> out;
    std::vector<ex> momenta;  // real states that are not angles
    for (const auto& s : flow.states) {
        if (!is_angle(flow, s.symbol)) momenta.push_back(s.symbol);
    }
    std::vector<Candidate> cands;
    for (const auto& p : momenta) cands.push_back({p, p});
    for (const auto& p : momenta) cands.push_back({pow(p, 2) / 2, pow(p, 2) / 2});
    for (std::size_t i = 0; i < momenta.size(); ++i) {
        for (std::size_t j = i + 1; j < momenta.size(); ++j) cands.push_back({momenta[i] * momenta[j], momenta[i] * momenta[j]});
    }
    std::vector<ex> norms;  // |A_j|^2 and its label
    std::vector<ex> norm_labels;
    for (const auto& a : flow.amps) {
        norms.push_back(a.a * a.ab);
        norm_labels.push_back(GiNaC::symbol("|" + a.name + "|^2"));
    }
    for (const auto& p : momenta) {
        for (std::size_t j = 0; j < norms.size(); ++j) cands.push_back({p * norms[j], p * norm_labels[j]});
    }
    std::optional<std::size_t> h_index;
    if (h) {
        h_index = cands.size();
        cands.push_back({*h, GiNaC::symbol("H")});
    }
    for (std::size_t j = 0; j < norms.size(); ++j) cands.push_back({norms[j], norm_labels[j]});
    if (cands.empty()) return out;

    // Symbols kept as ex: a realsymbol copied into a GiNaC::symbol is another symbol.
    std::vector<ex> vars{flow.T};
    for (const auto& a : flow.amps) {
        vars.push_back(a.a);
        vars.push_back(a.ab);
    }
    for (const auto& s : flow.states) vars.push_back(s.symbol);
    std::vector<GiNaC::symbol> c;
    GiNaC::lst unknowns;
    ex sum = 0;
    for (std::size_t i = 0; i < cands.size(); ++i) {
        c.emplace_back("c" + std::to_string(i));
        unknowns.append(c.back());
        sum += c.back() * flow.derivative(cands[i].term);
    }
    GiNaC::lst eqs;
    if (!vanishing_conditions(sum.expand(), vars, eqs)) return out;
    std::vector<std::vector<ex>> rows;  // basis of the solution space
    if (eqs.nops() == 0) return out;
    const ex sol = GiNaC::lsolve(eqs, unknowns);
    if (sol.nops() != cands.size()) return out;
    for (const auto& free : c) {
        std::vector<ex> v;
        bool any = false;
        for (std::size_t i = 0; i < cands.size(); ++i) {
            v.push_back(sol.op(i).rhs().diff(free).normal());
            any = any || !v.back().is_zero();
        }
        if (any) rows.push_back(v);
    }
    // Reduced row echelon form: each invariant normalised on its first candidate.
    std::size_t rank = 0;
    for (std::size_t col = 0; col < cands.size() && rank < rows.size(); ++col) {
        std::size_t pivot = rank;
        while (pivot < rows.size() && rows[pivot][col].is_zero()) ++pivot;
        if (pivot == rows.size()) continue;
        std::swap(rows[rank], rows[pivot]);
        const ex lead = rows[rank][col];
        for (auto& x : rows[rank]) x = (x / lead).normal();
        for (std::size_t r = 0; r < rows.size(); ++r) {
            if (r == rank || rows[r][col].is_zero()) continue;
            const ex f = rows[r][col];
            for (std::size_t i = 0; i < cands.size(); ++i) rows[r][i] = (rows[r][i] - f * rows[rank][i]).normal();
        }
        ++rank;
    }
    rows.resize(rank);
    std::string angles;
    for (const auto& s : flow.states) {
        if (is_angle(flow, s.symbol)) angles += (angles.empty() ? "" : ", ") + s.name;
    }
    int energies = 0;
    int momenta_found = 0;
    auto is_energy = [&](const std::vector<ex>& row) { return h_index && !row[*h_index].is_zero(); };
    for (const auto& row : rows) (is_energy(row) ? energies : momenta_found)++;
    int e_count = 0;
    int p_count = 0;
    for (const auto& row : rows) {
        ex expression = 0;
        ex label = 0;
        for (std::size_t i = 0; i < cands.size(); ++i) {
            expression += row[i] * cands[i].term;
            label += row[i] * cands[i].label;
        }
        const bool energy = is_energy(row);
        std::string name = energy ? "K" : "P";
        const int count = energy ? ++e_count : ++p_count;
        if ((energy ? energies : momenta_found) > 1) name += std::to_string(count);
        std::string origin = name + " = " + text(label.expand());
        if (energy) {
            origin += ", H the Hamiltonian of the amplitude equations" + (angles.empty() ? std::string() : " at fixed " + angles) +
                      ": energy of the full flow (linear ansatz)";
        } else {
            origin += ": momentum of the rotor state (linear ansatz)";
        }
        out.push_back({name, origin, expression.expand(), false});
    }
    return out;
}

}  // namespace

bool is_conserved(const SlowFlow& flow, const ex& e) {
    const ex d = combine_exponentials(flow.derivative(e));
    return d.is_zero() || d.normal().is_zero();
}

std::vector<Invariant> find_invariants(const SlowFlow& flow) {
    std::vector<Invariant> out;
    if (flow.amps.empty() || !is_polynomial_in_amplitudes(flow)) return out;
    const auto h = hamiltonian(flow);
    if (h) out.push_back({"H", "Hamiltonian of the amplitude equations", *h, false});
    const auto sym = phase_symmetries(flow);
    for (std::size_t k = 0; k < sym.size(); ++k) {
        ex charge = 0;
        for (std::size_t j = 0; j < flow.amps.size(); ++j) {
            charge += sym[k][j] * flow.amps[j].weight * flow.amps[j].a * flow.amps[j].ab;
        }
        const std::string name = sym.size() == 1 ? "N" : "N" + std::to_string(k + 1);
        out.push_back({name, "phase symmetry (Noether charge)", charge.expand(), false});
    }
    for (auto& inv : out) inv.conserved = is_conserved(flow, inv.expression);
    if (flow.states.empty()) return out;
    // With real states: the conserved combinations of the ansatz, each re-checked; those
    // proportional to a candidate already conserved are not repeated.
    std::vector<ex> vars;
    for (const auto& a : flow.amps) {
        vars.push_back(a.a);
        vars.push_back(a.ab);
    }
    for (const auto& s : flow.states) vars.push_back(s.symbol);
    auto constant = [&](const ex& e) {
        for (const auto& v : vars) {
            if (e.has(v)) return false;
        }
        return true;
    };
    for (auto& inv : ansatz_invariants(flow, h)) {
        bool repeated = false;
        for (const auto& known : out) {
            repeated = repeated || (known.conserved && !known.expression.is_zero() && constant((inv.expression / known.expression).normal()));
        }
        if (repeated) continue;
        inv.conserved = is_conserved(flow, inv.expression);
        out.push_back(std::move(inv));
    }
    return out;
}

}  // namespace secular
