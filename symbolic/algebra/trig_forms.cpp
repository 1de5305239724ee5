#include "symbolic/algebra/trig_forms.h"

#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <vector>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// One term of an expanded sum with its exponentials merged.
ex combine_term(const ex& term) {
    if (!GiNaC::is_a<GiNaC::mul>(term)) {
        if (is_exp(term)) {
            const ex arg = term.op(0).expand();
            return arg.is_zero() ? ex(1) : exp(arg);
        }
        return term;
    }
    ex arg = 0;
    ex rest = 1;
    for (std::size_t i = 0; i < term.nops(); ++i) {
        const ex f = term.op(i);
        if (is_exp(f)) {
            arg += f.op(0);
        } else if (GiNaC::is_a<GiNaC::power>(f) && is_exp(f.op(0)) && GiNaC::is_a<numeric>(f.op(1))) {
            arg += f.op(0).op(0) * f.op(1);
        } else {
            rest *= f;
        }
    }
    arg = arg.expand();
    return arg.is_zero() ? rest : rest * exp(arg);
}

}  // namespace

ex combine_exponentials(const ex& e) {
    const ex x = e.expand();
    if (!GiNaC::is_a<GiNaC::add>(x)) return combine_term(x);
    ex out = 0;
    for (std::size_t i = 0; i < x.nops(); ++i) out += combine_term(x.op(i));
    return out;
}

bool looks_negative(const ex& e) {
    // The sign of e at a fixed generic point (each symbol -> sqrt of a distinct prime, in
    // canonical order: the order of appearance is GiNaC's hash order): a canonical choice
    // between x and -x.
    std::vector<ex> symbols;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && std::none_of(symbols.begin(), symbols.end(), [&](const ex& s) { return s.is_equal(*it); })) {
            symbols.push_back(*it);
        }
    }
    canonical_sort(symbols);
    GiNaC::exmap point;
    const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
    for (std::size_t i = 0; i < symbols.size(); ++i) point[symbols[i]] = sqrt(ex(primes[i % 12]));
    const ex v = GiNaC::evalf(e.subs(point));
    return GiNaC::is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).real() < 0;
}

ex trig_to_polynomial(const ex& e, const ex& x, const GiNaC::realsymbol& c, const GiNaC::realsymbol& s) {
    struct Map : GiNaC::map_function {
        const ex& x;
        const GiNaC::realsymbol& c;
        const GiNaC::realsymbol& s;
        Map(const ex& xx, const GiNaC::realsymbol& cc, const GiNaC::realsymbol& ss) : x(xx), c(cc), s(ss) {}
        ex operator()(const ex& e) override {
            if (GiNaC::is_a<GiNaC::function>(e) && e.op(0).has(x)) {
                const auto& name = GiNaC::ex_to<GiNaC::function>(e).get_name();
                const ex m = (e.op(0) / x).normal();
                if ((name == "sin" || name == "cos") && GiNaC::is_a<GiNaC::numeric>(m) &&
                    GiNaC::ex_to<GiNaC::numeric>(m).is_integer()) {
                    const ex z = pow(c + GiNaC::I * s, GiNaC::ex_to<GiNaC::numeric>(m).to_int()).expand();
                    return name == "cos" ? z.real_part().expand() : z.imag_part().expand();
                }
            }
            return e.map(*this);
        }
    } map(x, c, s);
    return map(e).expand();
}

ex exponentials_to_trig(const ex& e) {
    struct ToTrig : GiNaC::map_function {
        ex operator()(const ex& x) override {
            if (is_exp(x)) {
                const ex arg = x.op(0).expand();
                const ex y = (arg / GiNaC::I).expand();
                if ((y.conjugate() - y).expand().is_zero()) {
                    if (looks_negative(y)) return cos(-y) - GiNaC::I * sin(-y);
                    return cos(y) + GiNaC::I * sin(y);
                }
                return x;
            }
            return x.map(*this);
        }
    } to_trig;
    return to_trig(combine_exponentials(e)).expand();
}

ex trig_to_exponentials(const ex& e) {
    struct ToExponentials : GiNaC::map_function {
        ex operator()(const ex& x) override {
            if (is_function(x, "sin")) {
                const ex a = (*this)(x.op(0));
                return (exp(GiNaC::I * a) - exp(-GiNaC::I * a)) / (2 * GiNaC::I);
            }
            if (is_function(x, "cos")) {
                const ex a = (*this)(x.op(0));
                return (exp(GiNaC::I * a) + exp(-GiNaC::I * a)) / 2;
            }
            return x.map(*this);
        }
    } to_exp;
    return to_exp(e);
}

}  // namespace secular
