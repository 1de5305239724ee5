#include "symbolic/algebra/canonical_order.h"

#include <algorithm>
#include <array>
#include <mutex>
#include <sstream>
#include <string>
#include <unordered_map>

namespace secular {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// The pairs and the number of a sum or product are protected members of expairseq; a pointer
// to member named through a derived class reaches them without any cast.
struct SeqAccess : GiNaC::expairseq {
    static const GiNaC::epvector& pairs(const GiNaC::expairseq& e) { return e.*(&SeqAccess::seq); }
    static const ex& number(const GiNaC::expairseq& e) { return e.*(&SeqAccess::overall_coeff); }
};

bool stored_order = false;  // StoredOrderForTesting

// ---- memos ----------------------------------------------------------------------------------

// The sorted terms of each sum, factors of each product and keys of each term met, computed
// once: generated code prints Horner forms, sums nested in products dozens deep, and every
// comparison of two sums sorted their terms again, so that the time grew exponentially with the
// depth (the code of a fifth-order Duffing oscillator took two minutes to print). Keyed by the
// expression itself (its hash is only for the lookup, never for the order); per thread, and
// emptied when it grows large, so that it holds no more than a long print needs.
template <class Value>
class Memo {
public:
    // A copy (of a few refcounted expressions): emptying the memo must not leave a caller with
    // a dangling reference, and make() may fill the memo itself (nested sums).
    template <class Make>
    Value get(const ex& e, Make make) {
        if (const auto it = map_.find(e); it != map_.end()) return it->second;
        Value v = make();
        if (map_.size() >= max_entries) map_.clear();
        map_.emplace(e, v);
        return v;
    }

private:
    static constexpr std::size_t max_entries = 1 << 16;
    std::unordered_map<ex, Value, std::hash<ex>, GiNaC::ex_is_equal> map_;
};

// ---- the order ------------------------------------------------------------------------------

// Numbers by value, an exact number before a float of the same value.
int compare_numbers(const numeric& a, const numeric& b) {
    if (const int c = a.compare(b); c != 0) return c;
    return static_cast<int>(b.is_rational()) - static_cast<int>(a.is_rational());
}

int compare_ints(long a, long b) { return a < b ? -1 : (a > b ? 1 : 0); }

int compare_strings(const std::string& a, const std::string& b) {
    const int c = a.compare(b);
    return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

bool has_symbol(const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) return true;
    }
    return false;
}

// Total degree in the symbols: a function of symbols counts as one (conjugate(A), exp(I*T0)),
// a symbolic exponent as one.
numeric degree(const ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return 1;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        numeric most = 0;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            const numeric d = degree(e.op(i));
            if (i == 0 || d.real() > most.real()) most = d.real();
        }
        return most;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        numeric sum = 0;
        for (std::size_t i = 0; i < e.nops(); ++i) sum += degree(e.op(i));
        return sum;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const numeric d = degree(e.op(0));
        const ex x = e.op(1);
        return GiNaC::is_a<numeric>(x) ? d * GiNaC::ex_to<numeric>(x).real() : d;
    }
    if (GiNaC::is_a<GiNaC::function>(e)) return has_symbol(e) ? 1 : 0;
    return 0;
}

// A term as its sort key: degree, factors in factor order, number.
struct TermKey {
    numeric degree;
    std::vector<ex> factors;
    numeric number = 1;
};

// A product with the signs of its sums settled and its factors in factor order.
struct Product {
    numeric number;
    GiNaC::epvector factors;
    bool settled = false;  // a sum's sign was changed
};
Product canonical_product(const GiNaC::mul& m);

// A factor as a power held as it is: evaluating (sum)^n would take its sign out again, by the
// sum's first term in GiNaC's order (power::eval), and undo the settled sign.
ex recombine_factor(const GiNaC::expair& p) {
    return p.coeff.is_equal(1) ? p.rest : GiNaC::power(p.rest, p.coeff).hold();
}

TermKey compute_term_key(const ex& e);

TermKey term_key(const ex& e) {
    if (stored_order) return compute_term_key(e);
    thread_local Memo<TermKey> memo;
    return memo.get(e, [&] { return compute_term_key(e); });
}

TermKey compute_term_key(const ex& e) {
    TermKey k;
    k.degree = degree(e);
    if (GiNaC::is_a<numeric>(e)) {
        k.number = GiNaC::ex_to<numeric>(e);
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
        const Product p = canonical_product(GiNaC::ex_to<GiNaC::mul>(e));
        k.number = p.number;
        for (const auto& f : p.factors) k.factors.push_back(recombine_factor(f));
    } else {
        k.factors.push_back(e);
    }
    return k;
}

int compare_keys(const TermKey& a, const TermKey& b) {
    if (const int c = compare_numbers(a.degree.real(), b.degree.real()); c != 0) return c;
    const std::size_t n = std::min(a.factors.size(), b.factors.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (const int c = compare_factors(a.factors[i], b.factors[i]); c != 0) return c;
    }
    if (const int c = compare_ints(static_cast<long>(a.factors.size()), static_cast<long>(b.factors.size())); c != 0) {
        return c;
    }
    return compare_numbers(a.number, b.number);
}

// The kinds of bases, in the order they come in a product.
int rank(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) return 0;
    if (GiNaC::is_a<GiNaC::constant>(e)) return 1;
    if (GiNaC::is_a<GiNaC::symbol>(e)) return 2;
    if (GiNaC::is_a<GiNaC::add>(e)) return 3;
    if (GiNaC::is_a<GiNaC::function>(e)) return 4;
    if (GiNaC::is_a<GiNaC::power>(e)) return 5;
    if (GiNaC::is_a<GiNaC::mul>(e)) return 6;
    return 7;
}

std::string plain(const ex& e) {
    std::ostringstream os;
    os << GiNaC::dflt << e;
    return os.str();
}

int compare_sequences(const std::vector<ex>& a, const std::vector<ex>& b, int (*compare)(const ex&, const ex&)) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (const int c = compare(a[i], b[i]); c != 0) return c;
    }
    return compare_ints(static_cast<long>(a.size()), static_cast<long>(b.size()));
}

std::vector<ex> operands(const ex& e) {
    std::vector<ex> v;
    v.reserve(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i) v.push_back(e.op(i));
    return v;
}

int compare_bases(const ex& a, const ex& b) {
    if (const int c = compare_ints(rank(a), rank(b)); c != 0) return c;
    switch (rank(a)) {
        case 0: return compare_numbers(GiNaC::ex_to<numeric>(a), GiNaC::ex_to<numeric>(b));
        case 1: return compare_strings(plain(a), plain(b));
        case 2: {
            const auto& x = GiNaC::ex_to<GiNaC::symbol>(a);
            const auto& y = GiNaC::ex_to<GiNaC::symbol>(b);
            if (const int c = compare_strings(x.get_name(), y.get_name()); c != 0) return c;
            return compare_ints(x.get_domain(), y.get_domain());
        }
        case 3: return compare_sequences(canonical_operands(a), canonical_operands(b), compare_terms);
        case 4: {
            const auto& f = GiNaC::ex_to<GiNaC::function>(a);
            const auto& g = GiNaC::ex_to<GiNaC::function>(b);
            if (const int c = compare_strings(f.get_name(), g.get_name()); c != 0) return c;
            if (const int c = compare_strings(f.class_name(), g.class_name()); c != 0) return c;  // fderivative
            return compare_sequences(operands(a), operands(b), canonical_compare);
        }
        case 5: return compare_factors(a, b);
        case 6: return compare_terms(a, b);
        default: {
            const auto& x = GiNaC::ex_to<GiNaC::basic>(a);
            const auto& y = GiNaC::ex_to<GiNaC::basic>(b);
            if (const int c = compare_strings(x.class_name(), y.class_name()); c != 0) return c;
            if (const int c = compare_sequences(operands(a), operands(b), canonical_compare); c != 0) return c;
            return compare_strings(plain(a), plain(b));  // relations of the same sides: by operator
        }
    }
}

// A factor as base^exponent (exponent 1 for a non-power).
int compare_factor_parts(const ex& base_a, const ex& exp_a, const ex& base_b, const ex& exp_b) {
    if (const int c = compare_bases(base_a, base_b); c != 0) return c;
    return canonical_compare(exp_a, exp_b);
}

bool sorts_before(const GiNaC::expair& a, const GiNaC::expair& b) {
    return compare_factor_parts(a.rest, a.coeff, b.rest, b.coeff) < 0;
}

// GiNaC leaves the sign of a sum in a product to whichever algorithm made it (normal(),
// factor() and gcd() choose it by a leading coefficient in a variable order that follows the
// hashes): -1/64*(2*A^3-3*A^4) in one run, 1/64*(-2*A^3+3*A^4) in another. A sum raised to an
// integer power is taken with its last term (the highest in term order) positive, the sign
// going to the product's number when the power is odd.
GiNaC::expair settled_sign(const GiNaC::expair& p, bool& flipped) {
    flipped = false;
    if (stored_order || !GiNaC::is_a<GiNaC::add>(p.rest) || !GiNaC::is_a<numeric>(p.coeff)) return p;
    const numeric& n = GiNaC::ex_to<numeric>(p.coeff);
    if (!n.is_integer()) return p;
    if (canonical_sign(p.rest) > 0) return p;
    flipped = n.is_odd();
    const ex negated = -p.rest;  // GiNaC distributes the number: a sum of the negated terms
    return {GiNaC::is_a<GiNaC::add>(negated) ? negated : negated.expand(), p.coeff};
}

Product compute_canonical_product(const GiNaC::mul& m);

Product canonical_product(const GiNaC::mul& m) {
    if (stored_order) return compute_canonical_product(m);
    thread_local Memo<Product> memo;
    return memo.get(ex(m), [&] { return compute_canonical_product(m); });
}

Product compute_canonical_product(const GiNaC::mul& m) {
    Product out{GiNaC::ex_to<numeric>(SeqAccess::number(m)), {}};
    for (const auto& p : SeqAccess::pairs(m)) {
        bool flipped = false;
        out.factors.push_back(settled_sign(p, flipped));
        if (flipped) out.number = -out.number;
        out.settled = out.settled || !out.factors.back().rest.is_equal(p.rest);
    }
    if (!stored_order) std::stable_sort(out.factors.begin(), out.factors.end(), sorts_before);
    return out;
}

// The product of the factors (number 1), as GiNaC builds it.
ex product_of(const GiNaC::epvector& factors) {
    GiNaC::exvector v;
    v.reserve(factors.size());
    for (const auto& f : factors) v.push_back(recombine_factor(f));
    return GiNaC::mul(v);
}

// The terms of a sum as (rest, coefficient) in term order, each rest with its signs settled
// (a sign it gives up goes to the coefficient).
GiNaC::epvector compute_canonical_terms(const GiNaC::add& a);

GiNaC::epvector canonical_terms(const GiNaC::add& a) {
    if (stored_order) return SeqAccess::pairs(a);
    thread_local Memo<GiNaC::epvector> memo;
    return memo.get(ex(a), [&] { return compute_canonical_terms(a); });
}

GiNaC::epvector compute_canonical_terms(const GiNaC::add& a) {
    GiNaC::epvector pairs = SeqAccess::pairs(a);
    for (auto& p : pairs) {
        if (GiNaC::is_a<GiNaC::mul>(p.rest)) {
            const Product q = canonical_product(GiNaC::ex_to<GiNaC::mul>(p.rest));
            if (q.settled) p = GiNaC::expair(product_of(q.factors), p.coeff * q.number);
        } else if (GiNaC::is_a<GiNaC::power>(p.rest)) {  // (sum)^n alone
            bool flipped = false;
            const GiNaC::expair settled = settled_sign({p.rest.op(0), p.rest.op(1)}, flipped);
            if (!settled.rest.is_equal(p.rest.op(0))) p = GiNaC::expair(recombine_factor(settled), flipped ? -p.coeff : p.coeff);
        }
    }
    std::vector<std::pair<TermKey, GiNaC::expair>> keyed;
    keyed.reserve(pairs.size());
    for (const auto& p : pairs) keyed.emplace_back(term_key(p.rest), p);
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) { return compare_keys(x.first, y.first) < 0; });
    for (std::size_t i = 0; i < pairs.size(); ++i) pairs[i] = keyed[i].second;
    return pairs;
}

// ---- the print methods: GiNaC's own (add.cpp, mul.cpp), the operands taken in order --------

const numeric& as_number(const ex& e) { return GiNaC::ex_to<numeric>(e); }

// A term's or a product's number as GiNaC writes it: its sign, then its size unless it is one,
// then the multiplication sign (`precedence`: the enclosing sum's or product's).
void print_coefficient(const numeric& coeff, const GiNaC::print_context& c, const char* mul_sym, unsigned precedence) {
    if (coeff.csgn() == -1) c.s << '-';
    if (!coeff.is_equal(1) && !coeff.is_equal(-1)) {
        if (coeff.is_rational()) {
            (coeff.is_negative() ? -coeff : coeff).print(c);
        } else {
            (coeff.csgn() == -1 ? -coeff : coeff).print(c, precedence);
        }
        c.s << mul_sym;
    }
}

void print_sum(const GiNaC::add& a, const GiNaC::print_context& c, const char* openbrace, const char* closebrace,
               const char* mul_sym, unsigned level) {
    if (a.precedence() <= level) c.s << openbrace << '(';
    bool first = true;
    const ex& overall = SeqAccess::number(a);
    if (!overall.is_zero()) {
        overall.print(c, 0);
        first = false;
    }
    for (const auto& p : canonical_terms(a)) {
        const numeric& coeff = as_number(p.coeff);
        if (!first && coeff.csgn() != -1) c.s << '+';
        first = false;
        print_coefficient(coeff, c, mul_sym, a.precedence());
        p.rest.print(c, a.precedence());
    }
    if (a.precedence() <= level) c.s << ')' << closebrace;
}

void print_add_dflt(const GiNaC::add& a, const GiNaC::print_context& c, unsigned level) {
    print_sum(a, c, "", "", "*", level);
}

void print_add_latex(const GiNaC::add& a, const GiNaC::print_latex& c, unsigned level) {
    print_sum(a, c, "{", "}", " ", level);
}

void print_add_csrc(const GiNaC::add& a, const GiNaC::print_csrc& c, unsigned level) {
    if (a.precedence() <= level) c.s << "(";
    char separator = ' ';
    for (const auto& p : canonical_terms(a)) {
        const numeric& coeff = as_number(p.coeff);
        if (coeff.is_equal(-1) || coeff.numer().is_equal(-1)) separator = '-';
        c.s << separator;
        if (coeff.is_equal(1) || coeff.is_equal(-1)) {
            p.rest.print(c, a.precedence());
        } else if (coeff.numer().is_equal(1) || coeff.numer().is_equal(-1)) {
            p.rest.print(c, a.precedence());
            c.s << '/';
            coeff.denom().print(c, a.precedence());
        } else {
            p.coeff.print(c, a.precedence());
            c.s << '*';
            p.rest.print(c, a.precedence());
        }
        separator = '+';
    }
    const ex& overall = SeqAccess::number(a);
    if (!overall.is_zero()) {
        if (overall.info(GiNaC::info_flags::positive) || GiNaC::is_a<GiNaC::print_csrc_cl_N>(c) ||
            !overall.info(GiNaC::info_flags::real)) {
            c.s << '+';  // sign inside ctor argument
        }
        overall.print(c, a.precedence());
    }
    if (a.precedence() <= level) c.s << ")";
}


void print_mul_dflt(const GiNaC::mul& m, const GiNaC::print_context& c, unsigned level) {
    if (m.precedence() <= level) c.s << '(';
    const Product product = canonical_product(m);
    print_coefficient(product.number, c, "*", m.precedence());
    bool first = true;
    for (const auto& p : product.factors) {
        if (!first) c.s << '*';
        first = false;
        recombine_factor(p).print(c, m.precedence());
    }
    if (m.precedence() <= level) c.s << ')';
}

void print_mul_latex(const GiNaC::mul& m, const GiNaC::print_latex& c, unsigned level) {
    if (m.precedence() <= level) c.s << "{(";
    const Product product = canonical_product(m);
    print_coefficient(product.number, c, " ", m.precedence());
    // Factors with a negative exponent as a fraction.
    GiNaC::exvector neg_powers, others;
    for (const auto& p : product.factors) {
        if (as_number(p.coeff).is_negative()) {
            neg_powers.push_back(recombine_factor(GiNaC::expair(p.rest, -p.coeff)));
        } else {
            others.push_back(recombine_factor(p));
        }
    }
    if (!neg_powers.empty()) {
        c.s << "\\frac{";
        GiNaC::mul(others).eval().print(c);
        c.s << "}{";
        GiNaC::mul(neg_powers).eval().print(c);
        c.s << "}";
    } else {
        for (const auto& f : others) {
            c.s << ' ';
            f.print(c, m.precedence());
        }
    }
    if (m.precedence() <= level) c.s << ")}";
}

void print_mul_csrc(const GiNaC::mul& m, const GiNaC::print_csrc& c, unsigned level) {
    if (m.precedence() <= level) c.s << "(";
    const Product product = canonical_product(m);
    const numeric& overall = product.number;
    if (!overall.is_equal(1)) {
        if (overall.is_equal(-1)) {
            c.s << "-";
        } else {
            overall.print(c, m.precedence());
            c.s << "*";
        }
    }
    const GiNaC::epvector& pairs = product.factors;
    for (auto it = pairs.begin(); it != pairs.end();) {
        // A first factor with a negative integer power is printed as "1.0/<expr>".
        bool close = false;
        if (it == pairs.begin() && it->coeff.info(GiNaC::info_flags::negint)) {
            if (GiNaC::is_a<GiNaC::print_csrc_cl_N>(c)) {
                c.s << "recip(";
                close = true;
            } else {
                c.s << "1.0/";
            }
        }
        if (it->coeff.is_equal(1) || it->coeff.is_equal(-1)) {
            it->rest.print(c, m.precedence());
        } else if (it->coeff.info(GiNaC::info_flags::negint)) {
            recombine_factor(GiNaC::expair(it->rest, -as_number(it->coeff))).print(c, level);
        } else {
            recombine_factor(*it).print(c, level);
        }
        if (close) c.s << ")";
        ++it;
        if (it != pairs.end()) c.s << (it->coeff.info(GiNaC::info_flags::negint) ? "/" : "*");
    }
    if (m.precedence() <= level) c.s << ")";
}

// GiNaC's own print methods, kept to put them back for GinacOrderForTesting.
struct Saved {
    std::array<GiNaC::print_functor, 3> add, mul;
};

std::array<unsigned, 3> context_ids() {
    return {GiNaC::print_context::get_class_info_static().options.get_id(),
            GiNaC::print_latex::get_class_info_static().options.get_id(),
            GiNaC::print_csrc::get_class_info_static().options.get_id()};
}

Saved& saved() {
    static Saved s;
    return s;
}

void save_ginac_methods() {
    const auto ids = context_ids();
    const auto& add_table = GiNaC::add::get_class_info_static().options.get_print_dispatch_table();
    const auto& mul_table = GiNaC::mul::get_class_info_static().options.get_print_dispatch_table();
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (ids[i] < add_table.size()) saved().add[i] = add_table[ids[i]];
        if (ids[i] < mul_table.size()) saved().mul[i] = mul_table[ids[i]];
    }
}

void set_canonical_methods() {
    GiNaC::set_print_func<GiNaC::add, GiNaC::print_context>(print_add_dflt);
    GiNaC::set_print_func<GiNaC::add, GiNaC::print_latex>(print_add_latex);
    GiNaC::set_print_func<GiNaC::add, GiNaC::print_csrc>(print_add_csrc);
    GiNaC::set_print_func<GiNaC::mul, GiNaC::print_context>(print_mul_dflt);
    GiNaC::set_print_func<GiNaC::mul, GiNaC::print_latex>(print_mul_latex);
    GiNaC::set_print_func<GiNaC::mul, GiNaC::print_csrc>(print_mul_csrc);
}

// Before main, so that no printed expression escapes the order (GiNaC's classes are set up
// when libginac is loaded, before this executable's initialisers).
const bool installed_at_start = install_canonical_printing();

}  // namespace

int compare_factors(const ex& a, const ex& b) {
    const bool pa = GiNaC::is_a<GiNaC::power>(a);
    const bool pb = GiNaC::is_a<GiNaC::power>(b);
    return compare_factor_parts(pa ? a.op(0) : a, pa ? a.op(1) : ex(1), pb ? b.op(0) : b, pb ? b.op(1) : ex(1));
}

int compare_terms(const ex& a, const ex& b) { return compare_keys(term_key(a), term_key(b)); }

int canonical_compare(const ex& a, const ex& b) { return compare_terms(a, b); }

std::vector<ex> canonical_operands(const ex& e) {
    std::vector<ex> out;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        const auto& a = GiNaC::ex_to<GiNaC::add>(e);
        if (!SeqAccess::number(a).is_zero()) out.push_back(SeqAccess::number(a));
        for (const auto& p : canonical_terms(a)) out.push_back(p.coeff.is_equal(1) ? p.rest : p.rest * p.coeff);
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
        const Product product = canonical_product(GiNaC::ex_to<GiNaC::mul>(e));
        if (!product.number.is_equal(1)) out.push_back(product.number);
        for (const auto& p : product.factors) out.push_back(recombine_factor(p));
    } else {
        out = operands(e);
    }
    return out;
}

int canonical_sign(const ex& e) {
    const ex last = GiNaC::is_a<GiNaC::add>(e) ? canonical_operands(e).back() : e;
    const ex number = GiNaC::is_a<GiNaC::mul>(last) ? canonical_operands(last).front() : last;
    return GiNaC::is_a<numeric>(number) && GiNaC::ex_to<numeric>(number).csgn() == -1 ? -1 : 1;
}

void canonical_sort(std::vector<ex>& v) { std::stable_sort(v.begin(), v.end(), canonical_less{}); }

bool install_canonical_printing() {
    static std::once_flag once;
    std::call_once(once, [] {
        save_ginac_methods();
        set_canonical_methods();
    });
    return true;
}

GinacOrderForTesting::GinacOrderForTesting() {
    install_canonical_printing();
    const auto ids = context_ids();
    for (std::size_t i = 0; i < ids.size(); ++i) {
        GiNaC::add::get_class_info_static().options.set_print_func(ids[i], saved().add[i]);
        GiNaC::mul::get_class_info_static().options.set_print_func(ids[i], saved().mul[i]);
    }
}

GinacOrderForTesting::~GinacOrderForTesting() { set_canonical_methods(); }

StoredOrderForTesting::StoredOrderForTesting() { stored_order = true; }

StoredOrderForTesting::~StoredOrderForTesting() { stored_order = false; }

}  // namespace secular
