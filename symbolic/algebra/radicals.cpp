#include "symbolic/algebra/radicals.h"

#include <map>
#include <utility>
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

namespace {

// n = s^2 r for a positive integer n, the primes below 10^4 taken out of r (contents of
// factored polynomials are small: 256, 1024).
void square_part(numeric n, numeric& s, numeric& r) {
    s = 1;
    for (long p = 2; p < 10000 && numeric(p * p) <= n; ++p) {
        const numeric pp(p * p);
        while (GiNaC::irem(n, pp).is_zero()) {
            n = GiNaC::iquo(n, pp);
            s *= p;
        }
    }
    r = n;
}

// b = outside^2 * inside for b a polynomial with rational coefficients, outside the square part
// of its factors (abs() of them, a positive content), so outside >= 0 for real symbols.
std::pair<ex, ex> square_and_rest(const ex& b) {
    const ex f = GiNaC::factor(b);
    ex outside = 1, inside = 1;
    const auto take = [&](const ex& factor) {
        if (GiNaC::is_a<numeric>(factor)) {
            const numeric c = GiNaC::ex_to<numeric>(factor);
            if (!c.is_rational() || !c.is_positive()) {
                inside *= c;
                return;
            }
            numeric sn, rn, sd, rd;
            square_part(c.numer(), sn, rn);
            square_part(c.denom(), sd, rd);
            outside *= sn / sd;
            inside *= rn / rd;
            return;
        }
        if (GiNaC::is_a<GiNaC::power>(factor) && GiNaC::is_a<numeric>(factor.op(1)) && GiNaC::ex_to<numeric>(factor.op(1)).is_pos_integer()) {
            const long k = GiNaC::ex_to<numeric>(factor.op(1)).to_long();
            outside *= pow(GiNaC::abs(factor.op(0)), k / 2);
            if (k % 2 != 0) inside *= factor.op(0);
            return;
        }
        inside *= factor;
    };
    if (GiNaC::is_a<GiNaC::mul>(f)) {
        for (const auto& factor : f) take(factor);
    } else {
        take(f);
    }
    return {outside, inside};
}

// A polynomial in symbols with rational coefficients (what factor() takes apart).
bool polynomial_in_symbols(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e).is_rational();
    if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
    if (GiNaC::is_a<GiNaC::power>(e))
        return GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_pos_integer() && polynomial_in_symbols(e.op(0));
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        for (const auto& op : e) {
            if (!polynomial_in_symbols(op)) return false;
        }
        return true;
    }
    return false;
}

class TakeSquaresOut : public GiNaC::map_function {
public:
    ex operator()(const ex& e) override {
        const ex m = e.map(*this);
        if (GiNaC::is_a<GiNaC::power>(m) && GiNaC::is_a<numeric>(m.op(1))) {
            const numeric x = GiNaC::ex_to<numeric>(m.op(1));
            if (x == numeric(1, 2) || x == numeric(-1, 2)) {
                const ex nd = m.op(0).normal().numer_denom();
                if (polynomial_in_symbols(nd.op(0)) && polynomial_in_symbols(nd.op(1))) {
                    // sqrt(oN^2 iN / (oD^2 iD)) = oN/oD sqrt(iN/iD), oN, oD >= 0: true for either sign of
                    // iD (sqrt(N)/sqrt(D) would not be, for N > 0 > D).
                    const auto [on, in] = square_and_rest(nd.op(0));
                    const auto [od, id] = square_and_rest(nd.op(1));
                    const ex root = on / od * sqrt(in / id);
                    return x.is_positive() ? root : 1 / root;
                }
            }
        }
        if (GiNaC::is_a<GiNaC::mul>(m)) return combine_with_abs(m);
        return m;
    }

private:
    // a^(2k) beside abs(a)^m in a product -> abs(a)^(m+2k), in one power (GiNaC itself turns
    // abs(a)^(2k) alone back into a^(2k)).
    static ex combine_with_abs(const ex& m) {
        const auto is_abs = [](const ex& x) { return GiNaC::is_a<GiNaC::function>(x) && GiNaC::ex_to<GiNaC::function>(x).get_name() == "abs"; };
        std::map<ex, numeric, GiNaC::ex_is_less> total;  // a -> the exponent of abs(a)
        for (const auto& f : m) {
            if (is_abs(f)) total[f.op(0)] += 1;
            if (GiNaC::is_a<GiNaC::power>(f) && is_abs(f.op(0)) && GiNaC::is_a<numeric>(f.op(1))) total[f.op(0).op(0)] += GiNaC::ex_to<numeric>(f.op(1));
        }
        if (total.empty()) return m;
        bool joined = false;
        ex out = 1;
        for (const auto& f : m) {
            const bool absolute = is_abs(f) || (GiNaC::is_a<GiNaC::power>(f) && is_abs(f.op(0)) && GiNaC::is_a<numeric>(f.op(1)));
            if (absolute) continue;
            const bool even_power = GiNaC::is_a<GiNaC::power>(f) && total.count(f.op(0)) != 0 && GiNaC::is_a<numeric>(f.op(1)) &&
                                    GiNaC::ex_to<numeric>(f.op(1)).is_even();
            if (even_power) {
                total[f.op(0)] += GiNaC::ex_to<numeric>(f.op(1));
                joined = true;
            } else {
                out *= f;
            }
        }
        if (!joined) return m;
        for (const auto& [a, k] : total) out *= pow(GiNaC::abs(a), k);
        return out;
    }
};

}  // namespace

ex take_squares_out_of_roots(const ex& e) {
    TakeSquaresOut take;
    return take(e);
}

}  // namespace secular
