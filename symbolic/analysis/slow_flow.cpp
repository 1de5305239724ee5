#include "symbolic/analysis/slow_flow.h"

#include "symbolic/algebra/ginac_util.h"

#include <sstream>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

ex SlowFlow::conjugate(const ex& e) const {
    GiNaC::exmap swap;
    for (const auto& amp : amps) {
        swap[amp.a] = amp.ab;
        swap[amp.ab] = amp.a;
    }
    return positive.conjugate(e.subs(swap, GiNaC::subs_options::no_pattern));
}

ex SlowFlow::derivative(const ex& e) const {
    ex r = e.diff(T);
    for (const auto& amp : amps) r += e.diff(amp.a) * amp.rhs + e.diff(amp.ab) * conjugate(amp.rhs);
    for (const auto& s : states) r += e.diff(GiNaC::ex_to<GiNaC::symbol>(s.symbol)) * s.rhs;
    return r.expand();
}

bool SlowFlow::amplitudes_closed() const {
    for (const auto& amp : amps) {
        for (const auto& s : states) {
            if (amp.rhs.has(s.symbol)) return false;
        }
    }
    return true;
}

std::string SlowFlow::state_names() const {
    std::string out;
    for (const auto& s : states) out += (out.empty() ? "" : ", ") + s.name;
    return out;
}

int SlowFlow::index(const std::string& name) const {
    for (std::size_t i = 0; i < amps.size(); ++i) {
        if (amps[i].name == name) return static_cast<int>(i);
    }
    return -1;
}

ex SlowFlow::internal(const ex& e, const std::vector<ex>& public_symbols) const {
    GiNaC::exmap conj;
    GiNaC::exmap plain;
    for (std::size_t i = 0; i < amps.size() && i < public_symbols.size(); ++i) {
        conj[GiNaC::conjugate(public_symbols[i])] = amps[i].ab;
        plain[public_symbols[i]] = amps[i].a;
    }
    return e.subs(conj).subs(plain, GiNaC::subs_options::no_pattern);
}

ex SlowFlow::to_public(const ex& e) const {
    GiNaC::exmap m;
    for (const auto& amp : amps) {
        const GiNaC::symbol s(amp.name);
        m[amp.a] = s;
        m[amp.ab] = GiNaC::conjugate(s);
    }
    return e.subs(m, GiNaC::subs_options::no_pattern);
}

SlowFlow slow_flow(const Derivation& d) {
    SlowFlow flow;
    flow.positive = d.positive;
    // The first slow time scale at which an oscillator amplitude moves.
    int k = -1;
    for (const auto& eq : d.equations) {
        bool rotor = false;
        for (const auto& info : d.amplitudes) rotor = rotor || (info.name == eq.amplitude && info.rotor);
        if (rotor || eq.rhs.is_zero()) continue;
        if (k < 0 || eq.timescale < k) k = eq.timescale;
    }
    if (k < 0) k = d.timescales.size() > 1 ? 1 : 0;
    flow.timescale = k;
    for (const auto& T : d.timescales) {
        if (GiNaC::ex_to<GiNaC::symbol>(T).get_name() == "T" + std::to_string(k)) {
            flow.T = GiNaC::ex_to<GiNaC::realsymbol>(T);
        }
    }
    std::vector<ex> publics;
    std::vector<const AmplitudeEquation*> state_equations;
    for (const auto& info : d.amplitudes) {
        if (info.rotor) {
            // A rotor state that moves on the flow's scale (a slow phase Theta, its rate
            // Theta_T2) is a real state of the flow; one that moves on another scale is
            // left out, noted.
            for (const auto& eq : d.equations) {
                if (eq.amplitude != info.name || eq.rhs.is_zero()) continue;
                if (eq.timescale == k && GiNaC::is_a<GiNaC::symbol>(info.symbol)) {
                    flow.states.push_back({info.name, info.symbol, 0});
                    state_equations.push_back(&eq);
                } else {
                    flow.notes.push_back("the rotor rate " + info.name + " varies on T" + std::to_string(eq.timescale) +
                                         "; left out of the analysis");
                }
            }
            continue;
        }
        SlowAmplitude amp{info.name, GiNaC::realsymbol(info.name), GiNaC::realsymbol(info.name + "b", "\\bar{" + info.name + "}"),
                          2 * info.frequency, 0};
        flow.amps.push_back(amp);
        publics.push_back(info.symbol);
    }
    for (auto& amp : flow.amps) {
        for (const auto& eq : d.equations) {
            if (eq.amplitude != amp.name) continue;
            if (eq.timescale == k) {
                amp.rhs = flow.internal(eq.rhs, publics).expand();
            } else if (!eq.rhs.is_zero() && eq.timescale > k) {
                flow.notes.push_back("d" + amp.name + "/dT" + std::to_string(eq.timescale) +
                                     " (a higher-order correction) is not part of this flow; analyze's reconstituted flow, limit cycles, " +
                                     "frequencies and tongue series carry it");
            }
        }
    }
    for (std::size_t i = 0; i < flow.states.size(); ++i) flow.states[i].rhs = flow.internal(state_equations[i]->rhs, publics).expand();
    if (!flow.states.empty()) {
        flow.notes.push_back("the rotor state" + std::string(flow.states.size() > 1 ? "s " : " ") + flow.state_names() + " var" +
                             (flow.states.size() > 1 ? "y" : "ies") + " on T" + std::to_string(k) +
                             ": real state" + (flow.states.size() > 1 ? "s" : "") + " of the flow");
    }
    return flow;
}

std::vector<Monomial> monomials(const ex& e, const SlowFlow& flow) {
    std::vector<Monomial> out;
    const ex x = e.expand();
    auto add_term = [&](const ex& term) {
        Monomial m{std::vector<int>(flow.amps.size(), 0), std::vector<int>(flow.amps.size(), 0), term};
        for (std::size_t j = 0; j < flow.amps.size(); ++j) {
            m.a[j] = term.degree(flow.amps[j].a);
            m.ab[j] = term.degree(flow.amps[j].ab);
            m.coeff = m.coeff.coeff(flow.amps[j].a, m.a[j]).coeff(flow.amps[j].ab, m.ab[j]);
        }
        out.push_back(m);
    };
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) add_term(x.op(i));
    } else if (!x.is_zero()) {
        add_term(x);
    }
    return out;
}

namespace {

// The frequency nu of the explicit exp(I*nu*T) factor of a coefficient, 0 if none.
ex explicit_frequency(const ex& coeff, const GiNaC::realsymbol& T) {
    const ex c = combine_exponentials(coeff);
    ex nu = 0;
    auto visit = [&](const ex& f) {
        if (is_exp(f) && f.op(0).has(T)) nu += (f.op(0).diff(T) / GiNaC::I).expand();
    };
    if (GiNaC::is_a<GiNaC::mul>(c)) {
        for (std::size_t i = 0; i < c.nops(); ++i) visit(c.op(i));
    } else {
        visit(c);
    }
    return nu;
}

}  // namespace

RotatingFrame find_rotating_frame(const SlowFlow& flow) {
    RotatingFrame frame;
    const std::size_t n = flow.amps.size();
    frame.omega.assign(n, 0);
    for (const auto& amp : flow.amps) frame.new_names.push_back(amp.name);
    std::vector<GiNaC::symbol> w;
    for (std::size_t j = 0; j < n; ++j) w.emplace_back("omega" + std::to_string(j));
    GiNaC::lst eqs;
    GiNaC::lst unknowns;
    for (const auto& s : w) unknowns.append(s);
    for (std::size_t j = 0; j < n; ++j) {
        for (const auto& m : monomials(flow.amps[j].rhs, flow)) {
            const ex nu = explicit_frequency(m.coeff, flow.T);
            if (!nu.is_zero()) frame.needed = true;
            ex phase = nu - w[j];
            for (std::size_t l = 0; l < n; ++l) phase += (m.a[l] - m.ab[l]) * w[l];
            eqs.append(phase == 0);
        }
    }
    frame.found = true;
    if (!frame.needed) return frame;
    const ex sol = GiNaC::lsolve(eqs, unknowns);
    if (sol.nops() != n) {
        frame.found = false;
        return frame;
    }
    GiNaC::exmap free_to_zero;
    for (const auto& s : w) free_to_zero[s] = 0;
    std::vector<std::string> taken;
    for (const auto& amp : flow.amps) taken.push_back(amp.name);
    for (std::size_t j = 0; j < n; ++j) {
        frame.omega[j] = sol.op(j).rhs().subs(free_to_zero).expand();
        if (frame.omega[j].is_zero()) continue;
        // The paper's name for the rotated B is D; then E, F, ...
        for (char c = 'D'; c <= 'Z'; ++c) {
            const std::string candidate(1, c);
            if (std::find(taken.begin(), taken.end(), candidate) == taken.end()) {
                frame.new_names[j] = candidate;
                taken.push_back(candidate);
                break;
            }
        }
    }
    return frame;
}

SlowFlow apply_frame(const SlowFlow& flow, const RotatingFrame& frame) {
    SlowFlow out = flow;
    GiNaC::exmap subs;
    for (std::size_t j = 0; j < flow.amps.size(); ++j) {
        auto& amp = out.amps[j];
        amp.name = frame.new_names[j];
        amp.a = GiNaC::realsymbol(amp.name);
        amp.ab = GiNaC::realsymbol(amp.name + "b", "\\bar{" + amp.name + "}");
        subs[flow.amps[j].a] = amp.a * exp(GiNaC::I * frame.omega[j] * flow.T);
        subs[flow.amps[j].ab] = amp.ab * exp(-GiNaC::I * frame.omega[j] * flow.T);
    }
    for (std::size_t j = 0; j < flow.amps.size(); ++j) {
        const ex f = flow.amps[j].rhs.subs(subs, GiNaC::subs_options::no_pattern);
        out.amps[j].rhs =
            combine_exponentials(exp(-GiNaC::I * frame.omega[j] * flow.T) * f - GiNaC::I * frame.omega[j] * out.amps[j].a);
    }
    for (auto& s : out.states) s.rhs = combine_exponentials(s.rhs.subs(subs, GiNaC::subs_options::no_pattern));
    return out;
}

GiNaC::ex linear_part(const GiNaC::ex& e, const std::vector<const SlowAmplitude*>& amps) {
    GiNaC::symbol h("h");
    GiNaC::exmap scale;
    for (const auto* a : amps) {
        scale[a->a] = h * a->a;
        scale[a->ab] = h * a->ab;
    }
    return e.subs(scale, GiNaC::subs_options::no_pattern).expand().coeff(h, 1).expand();
}

}  // namespace secular
