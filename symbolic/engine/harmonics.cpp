#include "symbolic/engine/harmonics.h"

#include "symbolic/engine/derivation.h"

#include <sstream>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

int Scales::position_of(int k) const {
    for (std::size_t i = 0; i < timescales.size(); ++i) {
        if (timescales[i] == k) return static_cast<int>(i);
    }
    return -1;
}

const std::vector<numeric>* Scales::exponents_of(const ex& frequency) const {
    for (const auto& [f, n] : exponents) {
        if (f.is_equal(frequency)) return &n;
    }
    const ex e = frequency.expand();
    for (const auto& [f, n] : exponents) {
        if ((f - e).expand().is_zero()) return &n;
    }
    return nullptr;
}

namespace {

// Adds the exponent of one factor to the key; returns false if the factor is slow.
bool absorb_factor(const ex& f, const Scales& scales, HarmonicKey& key) {
    ex base = f;
    ex expo = 1;
    if (GiNaC::is_a<GiNaC::power>(f)) {
        base = f.op(0);
        expo = f.op(1);
    }
    auto exponent = [&]() {
        if (!GiNaC::is_a<numeric>(expo) || !GiNaC::ex_to<numeric>(expo).is_integer()) {
            std::ostringstream os;
            os << "non-integral power of a fast variable: " << f;
            throw EngineError(os.str());
        }
        return GiNaC::ex_to<numeric>(expo).to_int();
    };
    for (std::size_t j = 0; j < scales.z.size(); ++j) {
        if (base.is_equal(scales.z[j])) {
            key.z[j] += exponent();
            return true;
        }
    }
    if (base.is_equal(scales.T0())) {
        key.t0 += exponent();
        return true;
    }
    for (std::size_t r = 0; r < scales.rotors.size(); ++r) {
        if (base.is_equal(scales.rotors[r].drift)) {
            key.drift[r] += exponent();
            return true;
        }
    }
    return false;
}

bool has_fast(const ex& e, const Scales& scales) {
    if (e.has(scales.T0())) return true;
    for (const auto& z : scales.z) {
        if (e.has(z)) return true;
    }
    for (const auto& r : scales.rotors) {
        if (e.has(r.drift)) return true;
    }
    return false;
}

void split_term(const ex& term, const Scales& scales, HarmonicSum& out) {
    HarmonicKey key;
    key.z.assign(scales.z.size(), 0);
    key.drift.assign(scales.rotors.size(), 0);
    ex coeff = 1;
    auto visit = [&](const ex& f) {
        if (!absorb_factor(f, scales, key)) {
            if (has_fast(f, scales)) {
                std::ostringstream os;
                os << "the term " << f << " (z = exp(i w T0)) is a non-polynomial function of the leading-order solution (an order-one "
                   << "coordinate inside sqrt, a negative or fractional power, exp or a trigonometric function of it): "
                   << "it has no expansion in powers of the small parameter; scale the coordinate so that it is small, "
                   << "or write the term as a polynomial";
                throw ExpansionError(os.str());
            }
            coeff *= f;
        }
    };
    if (GiNaC::is_a<GiNaC::mul>(term)) {
        for (std::size_t i = 0; i < term.nops(); ++i) visit(term.op(i));
    } else {
        visit(term);
    }
    auto [it, inserted] = out.emplace(key, coeff);
    if (!inserted) it->second += coeff;
}

}  // namespace

HarmonicSum split_harmonics(const ex& e, const Scales& scales) {
    HarmonicSum out;
    const ex x = e.expand();
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) split_term(x.op(i), scales, out);
    } else if (!x.is_zero()) {
        split_term(x, scales, out);
    }
    for (auto it = out.begin(); it != out.end();) {
        it->second = it->second.expand();
        if (it->second.is_zero()) {
            it = out.erase(it);
        } else {
            ++it;
        }
    }
    return out;
}

ex harmonic_monomial(const HarmonicKey& key, const Scales& scales) {
    ex m = pow(scales.T0(), key.t0);
    for (std::size_t j = 0; j < scales.z.size(); ++j) m *= pow(scales.z[j], key.z[j]);
    for (std::size_t r = 0; r < scales.rotors.size(); ++r) m *= pow(scales.rotors[r].drift, key.drift[r]);
    return m;
}

ex harmonic_frequency(const HarmonicKey& key, const Scales& scales) {
    ex w = 0;
    for (std::size_t j = 0; j < scales.z.size(); ++j) w += key.z[j] * scales.wb[j];
    for (std::size_t r = 0; r < scales.rotors.size(); ++r) {
        w += key.drift[r] * (scales.rotors[r].rate - scales.rotors[r].r0);
    }
    return w;
}

}  // namespace secular
