#include "symbolic/engine/hard_forcing.h"

#include "symbolic/algebra/ginac_util.h"

#include <algorithm>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

std::optional<HarmonicSum> order_one_forcing(const ex& rest, bool has_unknowns, const Scales& scales) {
    if (rest.is_zero() || has_unknowns) return std::nullopt;
    HarmonicSum h;
    try {
        h = split_harmonics(rest, scales);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    for (const auto& [key, coeff] : h) {
        if (std::all_of(key.z.begin(), key.z.end(), [](int n) { return n == 0; }) || key.t0 != 0) return std::nullopt;
        for (int p : key.drift) {
            if (p != 0) return std::nullopt;
        }
    }
    return h;
}

std::string resonant_forcing_term(const Spec& spec, const Coordinate& coord, const ex& w) {
    const auto t = spec.time();
    const auto eps = spec.small();
    const ex rhs = coord.rhs;
    std::vector<ex> terms;
    if (GiNaC::is_a<GiNaC::add>(rhs)) {
        for (std::size_t i = 0; i < rhs.nops(); ++i) terms.push_back(rhs.op(i));
    } else {
        terms.push_back(rhs);
    }
    for (const auto& term : terms) {
        if (!term.has(t) || term.subs(eps == 0).is_zero()) continue;
        bool coordinates = false;
        for (const auto& q : spec.coordinates) {
            coordinates = coordinates || term.has(spec.symbols.at(q.name)) || term.has(spec.symbols.at(q.derivative_name));
        }
        if (coordinates) continue;
        std::vector<ex> factors;
        if (GiNaC::is_a<GiNaC::mul>(term)) {
            for (std::size_t i = 0; i < term.nops(); ++i) factors.push_back(term.op(i));
        } else {
            factors.push_back(term);
        }
        int trig = 0;
        bool matches = false;
        for (const auto& f : factors) {
            if (!f.has(t)) continue;
            if (!is_function(f, "sin") && !is_function(f, "cos")) {
                trig = 2;
                break;
            }
            ++trig;
            ex c;
            ex b;
            if (!linear_in(f.op(0), t, c, b)) break;
            const ex c0 = c.expand().subs(eps == 0);
            matches = (c0 - w).expand().is_zero() || (c0 + w).expand().is_zero();
        }
        if (trig == 1 && matches) return to_string(term);
    }
    return "";
}

std::vector<std::pair<ex, ex>> split_slow_phases(const ex& coefficient, const std::vector<ex>& slow) {
    auto is_slow = [&](const ex& e) {
        return std::any_of(slow.begin(), slow.end(), [&](const ex& T) { return e.has(T); });
    };
    std::vector<std::pair<ex, ex>> out;  // (phase, coefficient)
    const ex x = coefficient.expand();
    std::vector<ex> terms;
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) terms.push_back(x.op(i));
    } else if (!x.is_zero()) {
        terms.push_back(x);
    }
    for (const auto& term : terms) {
        std::vector<ex> factors;
        if (GiNaC::is_a<GiNaC::mul>(term)) {
            for (std::size_t i = 0; i < term.nops(); ++i) factors.push_back(term.op(i));
        } else {
            factors.push_back(term);
        }
        ex phase = 0;
        ex amplitude = 1;
        for (const auto& f : factors) {
            if (!is_exp(f) || !is_slow(f)) {
                amplitude *= f;
                continue;
            }
            // exp(I*(phi0 + sigma*T1)): the constant part stays with the coefficient.
            const ex arg = f.op(0).expand();
            std::vector<ex> parts;
            if (GiNaC::is_a<GiNaC::add>(arg)) {
                for (std::size_t i = 0; i < arg.nops(); ++i) parts.push_back(arg.op(i));
            } else {
                parts.push_back(arg);
            }
            ex fixed = 0;
            for (const auto& p : parts) (is_slow(p) ? phase : fixed) += p;
            if (!fixed.is_zero()) amplitude *= exp(fixed);
        }
        phase = (phase / GiNaC::I).expand();
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return (e.first - phase).is_zero(); });
        if (it == out.end()) {
            out.emplace_back(phase, amplitude);
        } else {
            it->second += amplitude;
        }
    }
    std::vector<std::pair<ex, ex>> result;
    for (auto& [phase, amplitude] : out) {
        const ex a = amplitude.normal();
        if (!a.is_zero()) result.emplace_back(a, phase);
    }
    std::sort(result.begin(), result.end(), [](const auto& a, const auto& b) { return to_string(a.second) < to_string(b.second); });
    return result;
}

}  // namespace secular
