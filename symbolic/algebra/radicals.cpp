#include "symbolic/algebra/radicals.h"

#include <map>
#include <vector>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool is_radical(const ex& e) {
    return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_rational() &&
           !GiNaC::ex_to<numeric>(e.op(1)).is_integer();
}

struct Radical {
    ex base;
    numeric q = 1;  // the lcm of the exponents' denominators
    GiNaC::symbol s;
};

// Each radical base^(p/d) of e -> s^(p*q/d), with the base's symbol s (s^q = base).
class ToSymbols : public GiNaC::map_function {
public:
    explicit ToSymbols(std::vector<Radical>& radicals) : radicals_(radicals) {}
    ex operator()(const ex& e) override {
        if (!is_radical(e)) return e.map(*this);
        const ex base = e.op(0).map(*this);
        const numeric exponent = GiNaC::ex_to<numeric>(e.op(1));
        for (const auto& r : radicals_) {
            if (r.base.is_equal(base)) return pow(r.s, exponent * r.q);
        }
        return pow(base, exponent);  // not collected: left as it is
    }

private:
    std::vector<Radical>& radicals_;
};

// Whether the polynomial n in the radicals' symbols (from `index` on) vanishes modulo s^q - base.
bool reduces_to_zero(const ex& n, const std::vector<Radical>& radicals, std::size_t index) {
    if (index == radicals.size()) return n.normal().is_zero();
    const Radical& r = radicals[index];
    const ex e = n.expand();
    const int q = r.q.to_int();
    const int degree = e.degree(r.s), low = e.ldegree(r.s);
    // s^j = base^floor(j/q) s^(j mod q), also for negative j (s^-1 = base^-1 s^(q-1)).
    std::vector<ex> coefficient(static_cast<std::size_t>(q), ex(0));
    for (int j = low; j <= degree; ++j) {
        const ex c = e.coeff(r.s, j);
        if (c.is_zero()) continue;
        const int rest = ((j % q) + q) % q;
        coefficient[static_cast<std::size_t>(rest)] += c * pow(r.base, (j - rest) / q);
    }
    for (const auto& c : coefficient) {
        if (!reduces_to_zero(c.normal().numer(), radicals, index + 1)) return false;
    }
    return true;
}

}  // namespace

bool vanishes(const ex& e) {
    const ex n = e.normal();
    if (n.is_zero()) return true;
    std::vector<Radical> radicals;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!is_radical(*it)) continue;
        const numeric d = GiNaC::ex_to<numeric>(it->op(1)).denom();
        bool known = false;
        for (auto& r : radicals) {
            if (!r.base.is_equal(it->op(0))) continue;
            r.q = GiNaC::lcm(r.q, d);
            known = true;
        }
        if (!known) radicals.push_back({it->op(0), d, GiNaC::symbol()});
    }
    if (radicals.empty()) return false;
    // A root of degree beyond this is no oscillator's frequency, and the reduction keeps q
    // coefficients: lcm(97, 89, 83, 79, 73) of one base's exponents would not fit an int.
    // Not decided: "not zero", which the caller reports.
    constexpr int max_degree = 1000;
    for (const auto& r : radicals) {
        if (r.q > max_degree) return false;
    }
    ToSymbols to(radicals);
    const ex rational = to(e).normal();
    return reduces_to_zero(rational.numer(), radicals, 0);
}

}  // namespace secular
