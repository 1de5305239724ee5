// The toolkit of `secular verify` (verify/internal.h): symbols, parsing, zero
// tests, linear solves, and the derived flow carried through a claim's definitions.
#include "verify/internal.h"

#include "symbolic/algebra/expression_reader.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/print/printers.h"
#include "symbolic/analysis/slow_flow.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace secular::verify_detail {

using GiNaC::ex;
using GiNaC::numeric;

// ---------------------------------------------------------------------------------------
// Pool

namespace {
const std::string bar_suffix = "__bar";

}  // namespace

ex Pool::real(const std::string& name) {
    if (auto it = complex_.find(name); it != complex_.end()) return it->second.first;
    auto it = reals_.find(name);
    if (it == reals_.end()) it = reals_.emplace(name, GiNaC::realsymbol(name, tex(name))).first;
    return it->second;
}

void Pool::make_complex(const std::string& name) {
    if (complex_.count(name) != 0) return;
    complex_.emplace(name, std::make_pair(GiNaC::realsymbol(name, tex(name)), GiNaC::realsymbol(name + bar_suffix, "\\bar{" + tex(name) + "}")));
}

ex Pool::z(const std::string& name) {
    make_complex(name);
    return complex_.at(name).first;
}

ex Pool::zbar(const std::string& name) {
    make_complex(name);
    return complex_.at(name).second;
}

ex Pool::public_symbol(const std::string& name) {
    auto it = public_.find(name);
    if (it == public_.end()) it = public_.emplace(name, GiNaC::symbol(name, tex(name))).first;
    return it->second;
}

ex Pool::conj(const ex& e) const {
    GiNaC::exmap swap;
    for (const auto& [name, pair] : complex_) {
        swap[pair.first] = pair.second;
        swap[pair.second] = pair.first;
    }
    return e.subs(swap, GiNaC::subs_options::no_pattern).conjugate();
}

ex Pool::canon(const ex& e) {
    struct Canon : GiNaC::map_function {
        Pool& pool;
        explicit Canon(Pool& p) : pool(p) {}
        ex operator()(const ex& x) override {
            if (GiNaC::is_a<GiNaC::symbol>(x)) {
                const std::string name = GiNaC::ex_to<GiNaC::symbol>(x).get_name();
                if (name.size() > bar_suffix.size() && name.compare(name.size() - bar_suffix.size(), bar_suffix.size(), bar_suffix) == 0) {
                    const std::string base = name.substr(0, name.size() - bar_suffix.size());
                    if (pool.is_complex(base)) return pool.zbar(base);
                }
                if (pool.is_complex(name)) return pool.z(name);
                return pool.real(name);
            }
            if (is_function(x, "conjugate")) return pool.conj((*this)(x.op(0)));
            if (is_function(x, "abs")) {
                const ex inner = (*this)(x.op(0));
                return sqrt((inner * pool.conj(inner)).expand());
            }
            return x.map(*this);
        }
    } canon(*this);
    return canon(e);
}

ex Pool::to_public(const ex& e) const {
    GiNaC::exmap m;
    for (const auto& [name, pair] : complex_) {
        auto it = public_.find(name);
        const ex s = it != public_.end() ? ex(it->second) : ex(GiNaC::symbol(name));
        m[pair.first] = s;
        m[pair.second] = GiNaC::conjugate(s);
    }
    for (const auto& [key, shown] : display_) {
        auto it = reals_.find(key);
        if (it != reals_.end()) m[it->second] = GiNaC::realsymbol(shown.first, shown.second);
    }
    return e.subs(m, GiNaC::subs_options::no_pattern);
}

bool Pool::is_bar(const ex& s) const {
    for (const auto& [name, pair] : complex_) {
        if (ex(pair.second).is_equal(s)) return true;
    }
    return false;
}

std::string Pool::base_name(const ex& s) const {
    for (const auto& [name, pair] : complex_) {
        if (ex(pair.first).is_equal(s) || ex(pair.second).is_equal(s)) return name;
    }
    if (GiNaC::is_a<GiNaC::symbol>(s)) return GiNaC::ex_to<GiNaC::symbol>(s).get_name();
    return "";
}

std::optional<ex> Pool::partner(const ex& s) const {
    for (const auto& [name, pair] : complex_) {
        if (ex(pair.first).is_equal(s)) return ex(pair.second);
        if (ex(pair.second).is_equal(s)) return ex(pair.first);
    }
    return std::nullopt;
}

void Pool::set_display(const std::string& key, const std::string& name, const std::string& tex) { display_[key] = {name, tex}; }

std::string Pool::tex(const std::string& name) const { return tex_name(name, tex_names_); }


// ---------------------------------------------------------------------------------------
// Sampling and zero tests

numeric exact_number(const numeric& v) {
    const double d = v.to_double();
    return numeric(static_cast<long>(std::llround(d * 1e9)), 1000000000L);
}

namespace {
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}
std::uint64_t hash_name(const std::string& s) {
    std::uint64_t h = 1469598103934665603ULL;
    for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    return h;
}
}  // namespace

Range Sampler::range(const std::string& name) const {
    auto it = ranges_.find(name);
    if (it != ranges_.end()) return it->second;
    return Range{0.15, 0.85};
}

double Sampler::value(const std::string& name, int index, int salt) const {
    const std::uint64_t h = mix(hash_name(name) ^ mix(seed_ + 7919ULL * static_cast<std::uint64_t>(index) + 104729ULL * static_cast<std::uint64_t>(salt)));
    const double u = static_cast<double>(h >> 11) / 9007199254740992.0;
    const Range r = range(name);
    return r.lower + u * (r.upper - r.lower);
}

GiNaC::exmap Sampler::point(const Pool& pool, const ex& e, int index) const {
    GiNaC::exmap m;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it) || m.count(*it) != 0) continue;
        if (auto other = pool.partner(*it)) {
            const std::string base = pool.base_name(*it);
            const numeric x = exact_number(numeric(value(base, index, 1)));
            const numeric y = exact_number(numeric(value(base, index, 2)));
            const ex zv = x + GiNaC::I * y;
            const ex zb = x - GiNaC::I * y;
            if (pool.is_bar(*it)) {
                m[*it] = zb;
                m[*other] = zv;
            } else {
                m[*it] = zv;
                m[*other] = zb;
            }
            continue;
        }
        const std::string name = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
        m[*it] = exact_number(numeric(value(name, index)));
    }
    return m;
}

namespace {
struct DigitsGuard {
    long saved;
    DigitsGuard() : saved(GiNaC::Digits) { GiNaC::Digits = 40; }
    ~DigitsGuard() { GiNaC::Digits = saved; }
    DigitsGuard(const DigitsGuard&) = delete;
    DigitsGuard& operator=(const DigitsGuard&) = delete;
};

std::optional<numeric> evaluate_exact(const ex& e, const GiNaC::exmap& point) {
    try {
        const ex v = GiNaC::evalf(e.subs(point, GiNaC::subs_options::no_pattern));
        if (!GiNaC::is_a<numeric>(v)) return std::nullopt;
        return GiNaC::ex_to<numeric>(v);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}
}  // namespace

std::optional<int> compare_at(const ex& a, const ex& b, const GiNaC::exmap& point) {
    DigitsGuard guard;
    const auto x = evaluate_exact(a, point), y = evaluate_exact(b, point);
    if (!x || !y) return std::nullopt;
    const numeric size = abs(x->real()) + abs(y->real());
    if (abs(x->imag()) > (size + 1) * numeric(1, 1000000000) || abs(y->imag()) > (size + 1) * numeric(1, 1000000000)) return std::nullopt;
    // At 40 digits a difference below 1e-30 of the sides' sizes is rounding, not a sign (relative:
    // 0.3^2000 > 0 is a sign, however small).
    const numeric d = x->real() - y->real();
    if (abs(d) <= size * GiNaC::pow(numeric(10), -30)) return 0;
    return d > 0 ? 1 : -1;
}

std::optional<std::complex<double>> evaluate(const ex& e, const GiNaC::exmap& point) {
    DigitsGuard guard;
    const auto v = evaluate_exact(e, point);
    if (!v) return std::nullopt;
    return std::complex<double>(v->real().to_double(), v->imag().to_double());
}

ZeroTest test_zero(const ex& e, const Pool& pool, const Sampler& sampler, int points) {
    ZeroTest out;
    ex x;
    try {
        x = e.expand();
    } catch (const std::exception&) {
        x = e;
    }
    if (x.is_zero()) {
        out.zero = true;
        out.symbolic = true;
        return out;
    }
    DigitsGuard guard;
    std::vector<ex> terms;
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (std::size_t i = 0; i < x.nops(); ++i) terms.push_back(x.op(i));
    } else {
        terms.push_back(x);
    }
    int used = 0;
    for (int k = 0; k < points; ++k) {
        const GiNaC::exmap p = sampler.point(pool, x, k);
        const auto v = evaluate_exact(x, p);
        if (!v) {
            out.note = "not numeric at a sample point";
            continue;
        }
        numeric scale = 0;
        for (const auto& t : terms) {
            if (auto tv = evaluate_exact(t, p)) scale += GiNaC::abs(*tv);
        }
        ++used;
        const numeric limit = numeric(1, 1000000) * numeric(1, 1000000) * numeric(1, 1000000) * numeric(1, 10000000) * (scale + numeric(1, 1000000000));
        if (GiNaC::abs(*v) > limit) {
            out.zero = false;
            out.points = used;
            return out;
        }
    }
    out.points = used;
    out.zero = used > 0;
    if (used == 0 && out.note.empty()) out.note = "could not be evaluated";
    return out;
}

ZeroTest test_equal(const ex& a, const ex& b, const Pool& pool, const Sampler& sampler, int points) {
    return test_zero(a - b, pool, sampler, points);
}

// ---------------------------------------------------------------------------------------
// Simplification

namespace {
bool has_trig_or_exp(const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (is_function(*it, "sin") || is_function(*it, "cos") || is_function(*it, "exp")) return true;
    }
    return false;
}

std::size_t printed_size(const ex& e) {
    std::ostringstream os;
    os << e;
    return os.str().size();
}

// Whether GiNaC's factor() is sure to be quick on this rational function: a polynomial of
// low degree in each symbol and few terms, numerator and denominator alike. Its modular
// recombination is exponential in the number of factors mod p: (1 + x)^100 - 1, a false
// identity's difference, took minutes (issue 13's claims_factor_slow), for a display form only.
bool cheap_to_factor(const ex& e) {
    constexpr int max_degree = 16;
    constexpr std::size_t max_terms = 64;
    try {
        for (const ex& part : {e.numer().expand(), e.denom().expand()}) {
            if (GiNaC::is_a<GiNaC::add>(part) && part.nops() > max_terms) return false;
            for (auto it = part.preorder_begin(); it != part.preorder_end(); ++it) {
                if (GiNaC::is_a<GiNaC::symbol>(*it) && part.degree(*it) > max_degree) return false;
            }
        }
    } catch (const std::exception&) {
        return false;  // not a polynomial (degree() refuses a symbolic exponent)
    }
    return true;
}
}  // namespace

ex trig_canonical(const ex& e) {
    if (!has_trig_or_exp(e)) return e.expand();
    return exponentials_to_trig(combine_exponentials(trig_to_exponentials(e).expand()));
}

namespace {
// A power with a symbolic exponent (eps^(-u^3), a claim's a^(-b*c)). GiNaC's
// collect_common_factors and normal() rewrite (x^y)^(-1) into itself through
// power::to_polynomial without end: 74800 frames, then SIGSEGV (issue 21, N18). Such a
// display keeps the forms that do not go there.
bool symbolic_exponent(const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::power>(*it) && !GiNaC::is_a<numeric>(it->op(1))) return true;
    }
    return false;
}
}  // namespace

ex tidy(const ex& e) {
    std::vector<ex> forms{e};
    if (symbolic_exponent(e)) {
        try {
            forms.push_back(e.expand());
        } catch (const std::exception&) {
        }
        return printed_size(forms.back()) < printed_size(e) ? forms.back() : e;
    }
    try {
        forms.push_back(e.expand());
        const ex t = trig_canonical(e);
        forms.push_back(t);
        forms.push_back(t.normal());
        forms.push_back(GiNaC::collect_common_factors(t));
        const ex n = t.normal();
        if (cheap_to_factor(n)) forms.push_back(GiNaC::factor(n));
    } catch (const std::exception&) {
    }
    ex best = forms.front();
    std::size_t size = printed_size(best);
    for (const auto& f : forms) {
        const std::size_t s = printed_size(f);
        if (s < size) {
            best = f;
            size = s;
        }
    }
    return best;
}

std::optional<ex> invert_monomial(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) {
        if (e.is_zero()) return std::nullopt;
        return ex(1) / e;
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) return pow(e, -1);
    if (is_function(e, "exp")) return exp(-e.op(0));
    if (GiNaC::is_a<GiNaC::power>(e)) {
        if (is_function(e.op(0), "exp")) return exp(-e.op(0).op(0) * e.op(1));
        return pow(e.op(0), -e.op(1));
    }
    if (GiNaC::is_a<GiNaC::function>(e)) return pow(e, -1);
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        ex out = 1;
        for (std::size_t i = 0; i < e.nops(); ++i) {
            auto f = invert_monomial(e.op(i));
            if (!f) return std::nullopt;
            out *= *f;
        }
        return out;
    }
    return std::nullopt;
}

ex divide(const ex& num, const ex& den) {
    const ex d = combine_exponentials(den.expand());
    if (!GiNaC::is_a<GiNaC::add>(d)) {
        if (auto inv = invert_monomial(d)) return combine_exponentials((num * *inv).expand());
    }
    // Write exponentials as powers of one symbol per exponential so that normal() cancels them.
    return (num / d).normal();
}

std::optional<std::vector<ex>> solve_linear(const std::vector<std::vector<ex>>& a, const std::vector<ex>& b, const Pool& pool,
                                            const Sampler& sampler, std::vector<ex>* residuals) {
    const std::size_t rows = a.size();
    const std::size_t cols = rows == 0 ? 0 : a.front().size();
    std::vector<std::vector<ex>> m = a;
    std::vector<ex> r = b;
    auto simplify = [](const ex& x) { return combine_exponentials(x.expand()); };
    std::vector<int> pivot_row(cols, -1);
    std::vector<bool> used(rows, false);
    for (std::size_t col = 0; col < cols; ++col) {
        int best = -1;
        bool best_monomial = false;
        for (std::size_t i = 0; i < rows; ++i) {
            if (used[i]) continue;
            m[i][col] = simplify(m[i][col]);
            if (m[i][col].is_zero() || test_zero(m[i][col], pool, sampler, 3).zero) {
                m[i][col] = 0;
                continue;
            }
            const bool mono = !GiNaC::is_a<GiNaC::add>(m[i][col]);
            if (best < 0 || (mono && !best_monomial)) {
                best = static_cast<int>(i);
                best_monomial = mono;
            }
        }
        if (best < 0) return std::nullopt;  // singular: the unknown is not determined
        const auto p = static_cast<std::size_t>(best);
        used[p] = true;
        pivot_row[col] = best;
        const ex piv = m[p][col];
        for (std::size_t j = 0; j < cols; ++j) m[p][j] = divide(m[p][j], piv);
        r[p] = divide(r[p], piv);
        for (std::size_t i = 0; i < rows; ++i) {
            if (i == p) continue;
            const ex f = simplify(m[i][col]);
            if (f.is_zero()) continue;
            for (std::size_t j = 0; j < cols; ++j) m[i][j] = simplify(m[i][j] - f * m[p][j]);
            r[i] = simplify(r[i] - f * r[p]);
        }
    }
    bool consistent = true;
    for (std::size_t i = 0; i < rows; ++i) {
        if (used[i]) continue;
        if (residuals != nullptr) residuals->push_back(r[i]);
        if (!test_zero(r[i], pool, sampler, 4).zero) consistent = false;
    }
    if (!consistent) return std::nullopt;
    std::vector<ex> x(cols);
    for (std::size_t col = 0; col < cols; ++col) x[col] = r[static_cast<std::size_t>(pivot_row[col])];
    return x;
}

// ---------------------------------------------------------------------------------------
// Flow

bool Flow::is_var(const ex& s) const {
    return std::any_of(vars.begin(), vars.end(), [&](const ex& v) { return v.is_equal(s); });
}

ex Flow::derivative(const ex& e) const {
    ex out = e.diff(GiNaC::ex_to<GiNaC::symbol>(T));
    for (const auto& v : vars) {
        const ex d = e.diff(GiNaC::ex_to<GiNaC::symbol>(v));
        if (!d.is_zero()) out += d * rhs.at(v);
    }
    return out;
}

ex Flow::express(const ex& e) const {
    ex x = e;
    for (int k = 0; k < 20; ++k) {
        const ex y = x.subs(named, GiNaC::subs_options::no_pattern).subs(eliminated, GiNaC::subs_options::no_pattern);
        if (y.is_equal(x)) break;
        x = y;
    }
    return x;
}

// ---------------------------------------------------------------------------------------
// Context

namespace {
unsigned seed_of(const std::string& label) { return static_cast<unsigned>(hash_name(label) & 0x7fffffffU); }
}  // namespace

Context::Context(const Spec& s, const Derivation& d, const Analysis& a, const Claim& c)
    : spec(s), derivation(d), analysis(a), claim(c), sampler(c.scope.ranges, seed_of(c.label)) {
    pool.set_tex_names(spec.tex);
    for (const auto& p : spec.parameters) declare(p, "parameter");
    declare(spec.small_name, "small parameter");
    declare(spec.time_name, "time");
    for (const auto& T : derivation.timescales) declare(GiNaC::ex_to<GiNaC::symbol>(T).get_name(), "time scale");
    for (const auto& info : derivation.amplitudes) {
        declare(info.name, info.rotor ? "rotor rate" : "amplitude");
        if (!info.rotor) pool.make_complex(info.name);
    }
    for (const auto& coord : spec.coordinates) {
        declare(coord.name, "coordinate");
        for (const auto& term : coord.expansion) declare(term.unknown, "unknown of the expansion");
    }
    for (const auto& inv : analysis.invariants) declare("derived_" + inv.name, "derived invariant");
    for (const auto& v : claim.scope.variables) declare(v, "variable");
    for (const auto& v : claim.scope.complex) {
        declare(v, "complex variable");
        pool.make_complex(v);
    }
    for (const auto& v : claim.scope.constants) declare(v, "constant");
    for (const auto& def : claim.where) {
        const Relation rel = split_relation(def.text);
        if (!rel.parts.empty()) declare(rel.parts.front(), "defined name");
    }
    if (const ClaimField* t = claim.field("time")) declare(t->scalar.text, "time");
    if (claim.kind == "average") declare("average", "the average");
    if (claim.kind == "frequency_response") {
        const ClaimField* amplitude = claim.field("amplitude");
        declare(amplitude ? amplitude->scalar.text : "a", "the response amplitude");
    }
    // The left side of "Q = ..." names the stated quantity (H, L, U, diff(calH,t)).
    static const std::set<std::string> named_lhs{"conserved", "lagrangian", "lagrangian_quantity", "potential", "energy_rate", "limit_cycle"};
    if (named_lhs.count(claim.kind) != 0) {
        for (const auto& st : claim.statement) {
            const Relation rel = split_relation(st.text);
            if (rel.parts.size() != 2) continue;
            try {
                const RewrittenExpression r = rewrite_claim_expression(rel.parts[0]);
                for (const auto& id : r.identifiers) declare(id, "the stated quantity");
                for (const auto& dv : r.derivatives) declare(dv.variable, "the stated quantity");
            } catch (const std::invalid_argument&) {
            }
        }
    }
}

void Context::bad(const SourceLocation& where, const std::string& message) const {
    throw InputError(where, "claim " + claim.label + ": " + message);
}

ex Context::parse(const ClaimText& t, std::vector<ClaimDerivative>* derivatives) { return parse(t.text, t.where, derivatives); }

ex Context::parse(const std::string& text, const SourceLocation& where, std::vector<ClaimDerivative>* derivatives) {
    RewrittenExpression r;
    try {
        r = rewrite_claim_expression(text);
    } catch (const std::invalid_argument& e) {
        bad(where, e.what());
    }
    GiNaC::symtab table;
    for (const auto& name : r.identifiers) {
        if (!known(name)) {
            bad(where, "unknown name '" + name + "' in '" + text +
                           "' (not a name of the spec; declare it in variables, complex or constants, or define it in where)");
        }
        table[name] = pool.is_complex(name) ? pool.public_symbol(name) : pool.real(name);
    }
    for (const auto& d : r.derivatives) {
        std::string var = d.variable;
        const bool conj = var.size() > 6 && var.compare(var.size() - 6, 6, "__conj") == 0;
        if (conj) var = var.substr(0, var.size() - 6);
        if (!known(var)) bad(where, "diff of unknown variable '" + var + "'");
        if (!known(d.time)) bad(where, "diff with respect to unknown time '" + d.time + "'");
        if (!d.second_time.empty()) {
            if (claim.kind != "order_equation") bad(where, "a mixed derivative diff(" + var + ", " + d.time + ", " + d.second_time + ") is for order_equation claims");
            if (!known(d.second_time)) bad(where, "diff with respect to unknown time '" + d.second_time + "'");
        }
        table[d.placeholder] = pool.real(d.placeholder);
        placeholders_[d.placeholder] = d;
        std::string shown = "diff(" + std::string(conj ? "conjugate(" + var + ")" : var) + "," + d.time +
                            (!d.second_time.empty() ? "," + d.second_time : d.order == 2 ? ",2" : "") + ")";
        std::string tex = !d.second_time.empty()
                              ? "\\frac{\\partial^2 " + pool.tex(var) + "}{\\partial " + pool.tex(d.time) + "\\partial " + pool.tex(d.second_time) + "}"
                          : d.order == 2 ? "\\frac{d^2 " + pool.tex(var) + "}{d " + pool.tex(d.time) + "^2}"
                                         : "\\frac{d " + (conj ? "\\bar{" + pool.tex(var) + "}" : pool.tex(var)) + "}{d " + pool.tex(d.time) + "}";
        pool.set_display(d.placeholder, shown, tex);
        if (derivatives != nullptr) {
            bool seen = false;
            for (const auto& o : *derivatives) seen = seen || o.placeholder == d.placeholder;
            if (!seen) derivatives->push_back(d);
        }
    }
    try {
        return pool.canon(read_expression(r.text, table));
    } catch (const std::exception& e) {
        std::string msg = e.what();
        if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
        bad(where, "cannot read '" + text + "': " + msg);
    }
}

Context::ParsedRelation Context::relation(const ClaimText& t) {
    ParsedRelation out;
    out.source = t;
    const Relation rel = split_relation(t.text);
    out.ops = rel.ops;
    for (const auto& part : rel.parts) out.parts.push_back(parse(part, t.where, &out.derivatives));
    return out;
}

std::string Context::text(const ex& e) const { return to_string(pool.to_public(e)); }
std::string Context::latex(const ex& e) const { return to_latex(pool.to_public(e)); }

Flow& Context::flow() {
    if (!flow_) build_flow();
    return *flow_;
}

void Context::substitute_everywhere(Flow& f, const GiNaC::exmap& m) {
    for (auto& [v, r] : f.rhs) r = r.subs(m, GiNaC::subs_options::no_pattern);
    for (auto& [v, r] : f.eliminated) r = r.subs(m, GiNaC::subs_options::no_pattern);
    for (auto& [v, r] : f.named) r = r.subs(m, GiNaC::subs_options::no_pattern);
    for (const auto& [from, to] : m) {
        if (f.is_var(from)) f.eliminated[from] = to;
    }
}

namespace {

// Symbols of an expression.
std::vector<ex> symbols_of(const ex& e) {
    std::vector<ex> out;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && std::none_of(out.begin(), out.end(), [&](const ex& s) { return s.is_equal(*it); })) out.push_back(*it);
    }
    return out;
}

ex light(const ex& e) { return combine_exponentials(e.expand()); }

}  // namespace

void Context::build_flow() {
    Flow f;
    const SlowFlow& sf = analysis.flow;
    f.T = pool.real(sf.T.get_name());
    f.time_name = sf.T.get_name();
    GiNaC::exmap internal;
    for (const auto& amp : sf.amps) {
        pool.make_complex(amp.name);
        internal[amp.a] = pool.z(amp.name);
        internal[amp.ab] = pool.zbar(amp.name);
        f.amplitudes.push_back(amp.name);
    }
    for (const auto& amp : sf.amps) {
        const ex z = pool.z(amp.name);
        const ex zb = pool.zbar(amp.name);
        f.vars.push_back(z);
        f.vars.push_back(zb);
        f.rhs[z] = pool.canon(amp.rhs.subs(internal, GiNaC::subs_options::no_pattern)).expand();
        f.rhs[zb] = pool.conj(f.rhs[z]).expand();
    }
    // The derived invariants, in the variables of the derived flow (undoing a rotating frame).
    for (const auto& inv : analysis.invariants) {
        GiNaC::exmap m;
        for (std::size_t j = 0; j < analysis.autonomous.amps.size() && j < sf.amps.size(); ++j) {
            const auto& aa = analysis.autonomous.amps[j];
            const ex omega = j < analysis.frame.omega.size() ? analysis.frame.omega[j] : ex(0);
            const ex Tn = pool.real(sf.T.get_name());
            m[aa.a] = pool.z(sf.amps[j].name) * exp(-GiNaC::I * pool.canon(omega) * Tn);
            m[aa.ab] = pool.zbar(sf.amps[j].name) * exp(GiNaC::I * pool.canon(omega) * Tn);
        }
        f.named[pool.real("derived_" + inv.name)] = light(pool.canon(inv.expression.subs(m, GiNaC::subs_options::no_pattern)));
    }
    flow_ = std::move(f);
    Flow& fl = *flow_;
    if (!sf.notes.empty()) fl.steps.push_back("derived flow on " + fl.time_name + " (" + join(sf.notes, "; ") + ")");

    // restrict: amplitudes set to zero, their equations dropped.
    if (const ClaimField* r = claim.field("restrict")) {
        GiNaC::exmap zero;
        for (const auto& [name, value] : r->map) {
            if (!pool.is_complex(name) || !fl.is_var(pool.z(name))) bad(r->where, "restrict: '" + name + "' is not an amplitude of the derived flow");
            const ex v = parse(value);
            if (!v.is_zero()) bad(value.where, "restrict: only " + name + ": 0 is supported");
            zero[pool.z(name)] = 0;
            zero[pool.zbar(name)] = 0;
        }
        substitute_everywhere(fl, zero);
        for (const auto& [from, to] : zero) {
            fl.rhs.erase(from);
            fl.vars.erase(std::remove_if(fl.vars.begin(), fl.vars.end(), [&](const ex& v) { return v.is_equal(from); }), fl.vars.end());
        }
        std::vector<std::string> names;
        for (const auto& [name, value] : r->map) names.push_back(name + " = 0");
        fl.steps.push_back("restricted to " + join(names, ", "));
    }
    // linearise: keep what is linear in the listed amplitudes.
    if (const ClaimField* l = claim.field("linearise")) {
        std::vector<ClaimText> items = l->shape == ClaimField::Shape::list ? l->list : std::vector<ClaimText>{l->scalar};
        GiNaC::symbol h("h__lin");
        GiNaC::exmap scale;
        std::vector<ex> small;
        for (const auto& it : items) {
            if (!pool.is_complex(it.text) || !fl.is_var(pool.z(it.text))) bad(it.where, "linearise: '" + it.text + "' is not an amplitude of the derived flow");
            scale[pool.z(it.text)] = h * pool.z(it.text);
            scale[pool.zbar(it.text)] = h * pool.zbar(it.text);
            small.push_back(pool.z(it.text));
            small.push_back(pool.zbar(it.text));
        }
        for (auto& [v, r] : fl.rhs) {
            const bool own = std::any_of(small.begin(), small.end(), [&](const ex& s) { return s.is_equal(v); });
            const ex scaled = r.subs(scale, GiNaC::subs_options::no_pattern).expand();
            r = scaled.coeff(h, own ? 1 : 0).expand();
        }
        std::vector<std::string> names;
        for (const auto& it : items) names.push_back(it.text);
        fl.steps.push_back("linearised in " + join(names, ", "));
    }
    // solve_flow: an amplitude on its own solution from a given initial value.
    if (const ClaimField* s = claim.field("solve_flow")) {
        for (const auto& [name, value] : s->map) {
            if (!pool.is_complex(name) || !fl.is_var(pool.z(name))) bad(s->where, "solve_flow: '" + name + "' is not an amplitude of the flow");
            const ex z = pool.z(name);
            const ex zb = pool.zbar(name);
            const ex a0 = parse(value);
            const ex f0 = fl.rhs.at(z);
            ex g = 0;
            const ex fx = f0.expand();
            const std::vector<ex> terms = GiNaC::is_a<GiNaC::add>(fx) ? std::vector<ex>(fx.begin(), fx.end()) : std::vector<ex>{fx};
            for (const auto& t : terms) {
                if (t.degree(z) < 1) throw ClaimMismatch("solve_flow: d" + name + "/dT has a term " + text(t) + " without " + name + "; no solution of the form A(0) exp(I Omega T)");
                g += (t / z).expand();
            }
            g = light(g.subs(GiNaC::exmap{{z, a0}, {zb, pool.conj(a0)}}, GiNaC::subs_options::no_pattern));
            const ex omega = (g / GiNaC::I).expand();
            for (const auto& v : fl.vars) {
                if (!v.is_equal(z) && !v.is_equal(zb) && omega.has(v)) {
                    throw ClaimMismatch("solve_flow: the rate of " + name + " depends on the other variables (" + text(omega) + ")");
                }
            }
            const ex sol = light(a0 * exp(GiNaC::I * omega * fl.T));
            const ex solb = pool.conj(sol);
            // The candidate must solve its own equation.
            const ex residual = fl.derivative(sol) - f0.subs(GiNaC::exmap{{z, sol}, {zb, solb}}, GiNaC::subs_options::no_pattern);
            if (!test_zero(residual, pool, sampler).zero) {
                throw ClaimMismatch("solve_flow: " + name + " = " + text(sol) + " does not solve d" + name + "/dT = " + text(f0));
            }
            substitute_everywhere(fl, GiNaC::exmap{{z, sol}, {zb, solb}});
            fl.rhs.erase(z);
            fl.rhs.erase(zb);
            fl.vars.erase(std::remove_if(fl.vars.begin(), fl.vars.end(), [&](const ex& v) { return v.is_equal(z) || v.is_equal(zb); }), fl.vars.end());
            fl.steps.push_back(name + " = " + text(sol) + " (its own solution)");
        }
    }
    for (const auto& def : claim.where) apply_definition(fl, def);
}

namespace {

// The conjugation of a real flow's variables: each odd one negated.
GiNaC::exmap odd_flip(const Flow& f) {
    GiNaC::exmap m;
    for (const auto& v : f.conjugation_odd) m[v] = -v;
    return m;
}

}  // namespace

void Context::record_conjugation_odd(Flow& f, const ex& value, const std::vector<ex>& fresh) {
    // Only real new variables, a few of them: the subsets of those negated, smallest first, until
    // the amplitude's definition becomes its conjugate (the one with odd variables already known
    // negated too). None when no such subset exists (a rotating frame exp(I*T1/2)).
    if (fresh.empty() || fresh.size() > 4) return;
    for (const auto& s : fresh) {
        if (pool.partner(s)) return;
    }
    const ex target = pool.conj(value);
    const unsigned n = static_cast<unsigned>(fresh.size());
    for (unsigned size = 1; size <= n; ++size) {
        for (unsigned mask = 1; mask < (1U << n); ++mask) {
            if (static_cast<unsigned>(std::popcount(mask)) != size) continue;
            GiNaC::exmap flip = odd_flip(f);
            for (unsigned k = 0; k < n; ++k) {
                if ((mask & (1U << k)) != 0) flip[fresh[k]] = -fresh[k];
            }
            if (!test_equal(value.subs(flip, GiNaC::subs_options::no_pattern), target, pool, sampler).zero) continue;
            for (unsigned k = 0; k < n; ++k) {
                if ((mask & (1U << k)) != 0) f.conjugation_odd.push_back(fresh[k]);
            }
            return;
        }
    }
}

void Context::apply_definition(Flow& f, const ClaimText& def) {
    const Relation rel = split_relation(def.text);
    const std::string name = rel.parts.front();
    RewrittenExpression lhs_check;
    try {
        lhs_check = rewrite_claim_expression(name);
    } catch (const std::invalid_argument&) {
    }
    if (lhs_check.identifiers.size() != 1 || *lhs_check.identifiers.begin() != name) {
        bad(def.where, "the left side of a definition must be a single name, got '" + name + "'");
    }
    const ex value = parse(rel.parts[1], def.where);
    const bool complex = pool.is_complex(name);
    const ex x = complex ? pool.z(name) : pool.real(name);
    const bool declared_var = std::find(claim.scope.variables.begin(), claim.scope.variables.end(), name) != claim.scope.variables.end() ||
                              std::find(claim.scope.complex.begin(), claim.scope.complex.end(), name) != claim.scope.complex.end();
    const std::vector<ex> syms = symbols_of(value);
    auto is_declared_new = [&](const ex& s) {
        if (f.is_var(s)) return false;
        const std::string b = pool.base_name(s);
        if (pool.is_complex(b)) {
            return std::find(claim.scope.complex.begin(), claim.scope.complex.end(), b) != claim.scope.complex.end();
        }
        return std::find(claim.scope.variables.begin(), claim.scope.variables.end(), b) != claim.scope.variables.end();
    };

    if (f.is_var(x)) {
        // A state variable replaced by an expression.
        std::vector<ex> replaced{x};
        std::vector<ex> values{value};
        if (complex) {
            replaced.push_back(pool.zbar(name));
            values.push_back(pool.conj(value));
        }
        std::vector<ex> fresh;
        std::vector<ex> old;
        auto add_unique = [](std::vector<ex>& to, const ex& s) {
            if (std::none_of(to.begin(), to.end(), [&](const ex& t) { return t.is_equal(s); })) to.push_back(s);
        };
        for (const auto& v : values) {
            for (const auto& s : symbols_of(v)) {
                if (is_declared_new(s)) {
                    add_unique(fresh, s);
                    if (auto p = pool.partner(s)) add_unique(fresh, *p);
                } else if (f.is_var(s)) {
                    add_unique(old, s);
                }
            }
        }
        // Order the fresh complex pairs as z, zbar.
        std::vector<ex> ordered;
        for (const auto& s : fresh) {
            if (pool.is_bar(s)) continue;
            ordered.push_back(s);
            if (auto p = pool.partner(s)) ordered.push_back(*p);
        }
        fresh = ordered;
        // In the order the claim declares its variables (deterministic output).
        auto rank = [&](const ex& s) {
            const std::string b = pool.base_name(s);
            std::vector<std::string> all = claim.scope.variables;
            all.insert(all.end(), claim.scope.complex.begin(), claim.scope.complex.end());
            const auto it = std::find(all.begin(), all.end(), b);
            return static_cast<long>(it - all.begin()) * 2 + (pool.is_bar(s) ? 1 : 0);
        };
        std::stable_sort(fresh.begin(), fresh.end(), [&](const ex& a, const ex& b) { return rank(a) < rank(b); });
        GiNaC::exmap m;
        for (std::size_t i = 0; i < replaced.size(); ++i) m[replaced[i]] = values[i];
        if (fresh.empty()) {
            if (old.empty()) {
                f.steps.push_back(text(x) + " = " + text(value) + " (prescribed; its own equation is not imposed)");
            } else {
                // A function of the other variables: its equation must follow from theirs.
                for (std::size_t i = 0; i < replaced.size(); ++i) {
                    const ex lhs = f.derivative(values[i]).subs(m, GiNaC::subs_options::no_pattern);
                    const ex rhs = f.rhs.at(replaced[i]).subs(m, GiNaC::subs_options::no_pattern);
                    if (!test_equal(lhs, rhs, pool, sampler).zero) {
                        throw ClaimMismatch("definition " + def.text + " does not fit the derived flow: d/d" + f.time_name + " of the right side is " +
                                            text(tidy(lhs)) + ", the flow gives " + text(tidy(rhs)));
                    }
                }
                f.steps.push_back(text(x) + " = " + text(value) + " (consistent with the flow)");
            }
            const GiNaC::exmap mm = m;
            for (const auto& r : replaced) f.rhs.erase(r);
            substitute_everywhere(f, mm);
            f.vars.erase(std::remove_if(f.vars.begin(), f.vars.end(), [&](const ex& v) { return mm.count(v) != 0; }), f.vars.end());
            return;
        }
        // New variables: their rates from d(value)/dT = rhs, linear in the rates.
        std::vector<std::vector<ex>> a;
        std::vector<ex> b;
        for (std::size_t i = 0; i < replaced.size(); ++i) {
            std::vector<ex> row;
            for (const auto& s : fresh) row.push_back(values[i].diff(GiNaC::ex_to<GiNaC::symbol>(s)));
            ex known_part = values[i].diff(GiNaC::ex_to<GiNaC::symbol>(f.T));
            for (const auto& s : old) known_part += values[i].diff(GiNaC::ex_to<GiNaC::symbol>(s)) * f.rhs.at(s);
            a.push_back(row);
            b.push_back(f.rhs.at(replaced[i]).subs(m, GiNaC::subs_options::no_pattern) - known_part.subs(m, GiNaC::subs_options::no_pattern));
        }
        std::vector<ex> residuals;
        const auto rates = solve_linear(a, b, pool, sampler, &residuals);
        if (!rates) {
            std::string what;
            for (const auto& r : residuals) what += (what.empty() ? "" : ", ") + text(tidy(r));
            throw ClaimMismatch("definition " + def.text + " does not fit the derived flow" + (what.empty() ? " (the new variables' rates are not determined)" : ": left over " + what));
        }
        const auto pos = std::find_if(f.vars.begin(), f.vars.end(), [&](const ex& v) { return v.is_equal(x); }) - f.vars.begin();
        for (const auto& r : replaced) f.rhs.erase(r);
        substitute_everywhere(f, m);
        f.vars.erase(std::remove_if(f.vars.begin(), f.vars.end(), [&](const ex& v) { return m.count(v) != 0; }), f.vars.end());
        for (std::size_t k = 0; k < fresh.size(); ++k) {
            const bool complex_var = pool.partner(fresh[k]).has_value();
            f.rhs[fresh[k]] = complex_var ? light((*rates)[k]) : trig_canonical((*rates)[k]);
        }
        f.vars.insert(f.vars.begin() + std::min<std::ptrdiff_t>(pos, static_cast<std::ptrdiff_t>(f.vars.size())), fresh.begin(), fresh.end());
        if (complex) record_conjugation_odd(f, value, fresh);
        f.steps.push_back(text(x) + " = " + text(value));
        return;
    }

    bool uses_state = false;
    for (const auto& s : syms) uses_state = uses_state || f.is_var(s);
    if (declared_var && uses_state) {
        // A new variable defined from the state: eliminate one of the variables it uses.
        const ex rate = f.derivative(value);
        for (auto it = f.vars.rbegin(); it != f.vars.rend(); ++it) {
            const ex w = *it;
            if (!value.has(w) || pool.partner(w)) continue;
            const ex p = value.expand();
            if (!p.is_polynomial(w) || p.degree(w) != 1) continue;
            const ex coeff = p.coeff(w, 1);
            if (coeff.has(w)) continue;
            const ex sol = ((x - p.coeff(w, 0)) / coeff).expand();
            const auto pos = std::find_if(f.vars.begin(), f.vars.end(), [&](const ex& v) { return v.is_equal(w); }) - f.vars.begin();
            f.rhs.erase(w);
            f.vars.erase(f.vars.begin() + pos);
            substitute_everywhere(f, GiNaC::exmap{{w, sol}});
            f.rhs[x] = trig_canonical(rate.subs(GiNaC::exmap{{w, sol}}, GiNaC::subs_options::no_pattern));
            f.vars.insert(f.vars.begin() + pos, x);
            // odd under conjugation when made of odd variables only (a phase difference)
            if (!f.conjugation_odd.empty() && test_equal(value.subs(odd_flip(f), GiNaC::subs_options::no_pattern), -value, pool, sampler).zero) {
                f.conjugation_odd.push_back(x);
            }
            f.steps.push_back(text(x) + " = " + text(value) + " (eliminating " + text(w) + ")");
            return;
        }
        bad(def.where, "cannot eliminate a variable with " + def.text + " (it must be linear in one of " + text(value) + "'s variables)");
    }
    // A name for an expression.
    const ex v = f.express(value);
    GiNaC::exmap m{{x, v}};
    for (auto& [k, r] : f.rhs) r = r.subs(m, GiNaC::subs_options::no_pattern);
    for (auto& [k, r] : f.eliminated) r = r.subs(m, GiNaC::subs_options::no_pattern);
    for (auto& [k, r] : f.named) r = r.subs(m, GiNaC::subs_options::no_pattern);
    f.named[x] = v;
    if (complex) f.named[pool.zbar(name)] = pool.conj(v);
}

ex Context::on_flow(const ex& e, const std::vector<ClaimDerivative>& derivatives) {
    Flow& f = flow();
    std::string alias;
    if (const ClaimField* t = claim.field("time")) alias = t->scalar.text;
    GiNaC::exmap m;
    for (const auto& d : derivatives) {
        if (d.time != f.time_name && d.time != alias) {
            bad(claim.location, "diff(" + d.variable + ", " + d.time + "): the derived flow is on " + f.time_name +
                                    (alias.empty() ? "" : " (or its alias " + alias + ")"));
        }
        std::string var = d.variable;
        const bool conj = var.size() > 6 && var.compare(var.size() - 6, 6, "__conj") == 0;
        if (conj) var = var.substr(0, var.size() - 6);
        ex s = pool.is_complex(var) ? (conj ? pool.zbar(var) : pool.z(var)) : pool.real(var);
        ex value = f.express(s);
        ex rate = f.is_var(s) ? f.rhs.at(s) : f.derivative(value);
        if (d.order == 2) rate = f.derivative(f.express(rate));
        m[pool.real(d.placeholder)] = f.express(rate);
    }
    return f.express(e.subs(m, GiNaC::subs_options::no_pattern));
}

void Context::collect_named_without_flow() {
    if (plain_ready_) return;
    plain_ready_ = true;
    for (const auto& def : claim.where) {
        const Relation rel = split_relation(def.text);
        const std::string name = rel.parts.front();
        ex value = parse(rel.parts[1], def.where);
        for (int k = 0; k < 10; ++k) {
            const ex y = value.subs(plain_named_, GiNaC::subs_options::no_pattern);
            if (y.is_equal(value)) break;
            value = y;
        }
        if (pool.is_complex(name)) {
            plain_named_[pool.z(name)] = value;
            plain_named_[pool.zbar(name)] = pool.conj(value);
        } else {
            plain_named_[pool.real(name)] = value;
        }
        // Earlier definitions may use this name.
        for (auto& [k, v] : plain_named_) {
            if (!k.is_equal(pool.real(name))) v = v.subs(plain_named_, GiNaC::subs_options::no_pattern);
        }
    }
}

ex Context::with_definitions(const ex& e) {
    collect_named_without_flow();
    ex x = e;
    for (int k = 0; k < 20; ++k) {
        // diff(F, v) of a defined name F: the derivative of its definition.
        GiNaC::exmap dm;
        for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
            auto p = placeholders_.find(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
            if (p == placeholders_.end()) continue;
            const ClaimDerivative& d = p->second;
            const ex var = pool.is_complex(d.variable) ? pool.z(d.variable) : pool.real(d.variable);
            if (plain_named_.count(var) == 0) continue;
            ex value = var;
            for (int j = 0; j < 20; ++j) {
                const ex y = value.subs(plain_named_, GiNaC::subs_options::no_pattern);
                if (y.is_equal(value)) break;
                value = y;
            }
            ex r = value.diff(GiNaC::ex_to<GiNaC::symbol>(pool.real(d.time)), static_cast<unsigned>(d.order));
            dm[*it] = r;
        }
        const ex y = x.subs(plain_named_, GiNaC::subs_options::no_pattern).subs(dm, GiNaC::subs_options::no_pattern);
        if (y.is_equal(x)) break;
        x = y;
    }
    return x;
}

std::optional<ex> Context::derived_invariant(const std::string& name) {
    Flow& f = flow();
    auto it = f.named.find(pool.real("derived_" + name));
    if (it == f.named.end()) return std::nullopt;
    return f.express(it->second);
}

ClaimVerdict make_verdict(const Context& c, Verdict verdict, const std::string& derived, const std::string& derived_latex,
                          const std::string& detail) {
    ClaimVerdict v;
    v.system = c.spec.name;
    v.label = c.claim.label;
    v.kind = c.claim.kind;
    v.uses = c.claim.uses;
    v.verdict = verdict;
    std::vector<std::string> st;
    for (const auto& s : c.claim.statement) st.push_back(s.text);
    if (st.empty()) {
        for (const std::string key : {"function", "point", "type"}) {
            const ClaimField* f = c.claim.field(key);
            if (f == nullptr) continue;
            std::vector<std::string> items;
            if (f->shape == ClaimField::Shape::scalar) items.push_back(f->scalar.text);
            for (const auto& i : f->list) items.push_back(i.text);
            st.push_back(key + ": " + join(items, ", "));
        }
    }
    v.statement = join(st, "; ");
    v.statement_latex = c.claim.latex;
    std::vector<std::string> defs;
    for (const auto& d : c.claim.where) defs.push_back(d.text);
    v.definitions = join(defs, "; ");
    v.derived = derived;
    v.derived_latex = derived_latex;
    v.detail = detail;
    v.note = c.claim.note;
    v.location = c.claim.location;
    return v;
}

// ---------------------------------------------------------------------------------------
// Complex equivalences

std::vector<ComplexMonomial> complex_monomials(const ex& e, Pool& pool, const std::vector<std::string>& names) {
    std::vector<ComplexMonomial> out;
    const ex x = combine_exponentials(e.expand());
    const std::vector<ex> terms = GiNaC::is_a<GiNaC::add>(x) ? std::vector<ex>(x.begin(), x.end()) : std::vector<ex>{x};
    for (const auto& t : terms) {
        if (t.is_zero()) continue;
        ComplexMonomial m;
        m.coeff = t;
        for (const auto& n : names) {
            const ex z = pool.z(n);
            const ex zb = pool.zbar(n);
            // A term such as A^(-1) or sqrt(A) is no monomial: GiNaC's degree() would throw.
            if (!t.is_polynomial(GiNaC::lst{z, zb})) {
                throw ClaimMismatch("the term " + to_string(pool.to_public(t)) + " is not a polynomial in " + n + " and conjugate(" + n +
                                    "), as every term of the derived flow is");
            }
            const int p = t.degree(z);
            const int q = t.degree(zb);
            m.powers[n] = {p, q};
            m.coeff = m.coeff.coeff(z, p).coeff(zb, q);
        }
        bool merged = false;
        for (auto& o : out) {
            if (o.powers == m.powers) {
                o.coeff += m.coeff;
                merged = true;
            }
        }
        if (!merged) out.push_back(m);
    }
    return out;
}

namespace {

// Least squares for a small dense system (normal equations, Gaussian elimination).
std::vector<double> least_squares(const std::vector<std::vector<double>>& m, const std::vector<double>& b) {
    const std::size_t n = m.empty() ? 0 : m.front().size();
    std::vector<std::vector<double>> a(n, std::vector<double>(n + 1, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            for (std::size_t r = 0; r < m.size(); ++r) a[i][j] += m[r][i] * m[r][j];
        }
        a[i][i] += 1e-12;
        for (std::size_t r = 0; r < m.size(); ++r) a[i][n] += m[r][i] * b[r];
    }
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t p = c;
        for (std::size_t r = c + 1; r < n; ++r) {
            if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
        }
        std::swap(a[c], a[p]);
        if (std::abs(a[c][c]) < 1e-300) continue;
        for (std::size_t r = 0; r < n; ++r) {
            if (r == c) continue;
            const double f = a[r][c] / a[c][c];
            for (std::size_t k = c; k <= n; ++k) a[r][k] -= f * a[c][k];
        }
    }
    std::vector<double> x(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::abs(a[i][i]) < 1e-300 ? 0.0 : a[i][n] / a[i][i];
    return x;
}

std::string angle_text(int eighths) {
    eighths = ((eighths % 8) + 8) % 8;
    static const char* names[] = {"0", "Pi/4", "Pi/2", "3*Pi/4", "Pi", "-3*Pi/4", "-Pi/2", "-Pi/4"};
    return names[eighths];
}


}  // namespace

namespace {

// The simplest rational near v > 0 with numerator and denominator at most `height`: the last
// convergent of its continued fraction within that height (1 for 1.000000333). The factors
// of a change of convention are such numbers (2, 1/2, 3/8); a factor absorbing a misprinted
// digit (3000000/3000001) is not, and is then more than 1e-9 away from its nearest.
numeric nearest_simple(double v, long height = 1000) {
    long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
    double x = v;
    for (int k = 0; k < 40; ++k) {
        const double a = std::floor(x);
        if (a > 1e12) break;
        const long ai = static_cast<long>(a);
        const long p2 = ai * p1 + p0, q2 = ai * q1 + q0;
        if (p2 > height || q2 > height) break;
        p0 = p1, q0 = q1, p1 = p2, q1 = q2;
        if (x - a < 1e-15) break;
        x = 1 / (x - a);
    }
    return q1 == 0 || p1 == 0 ? numeric(1) : numeric(p1, q1);
}

bool is_near(const numeric& q, double v) { return std::abs(q.to_double() - v) <= 1e-9 * v; }

// |a - b| within rounding at 40 digits (relative 1e-30): an exact comparison of two numbers.
bool same_number(const ex& a, const ex& b) {
    DigitsGuard guard;
    const auto d = evaluate_exact(a - b, {});
    const auto s = evaluate_exact(a, {});
    if (!d || !s) return false;
    return GiNaC::abs(*d) <= (GiNaC::abs(*s) + 1) * GiNaC::pow(numeric(10), -30);
}

}  // namespace

EquivalenceSearch complex_equivalence(Context& c, const std::vector<std::string>& names, const std::vector<ex>& stated,
                                      const std::vector<ex>& derived) {
    EquivalenceSearch out;
    const std::size_t n = names.size();
    if (n == 0 || n > 3 || stated.size() != n || derived.size() != n) return out;
    std::string time_reversal, near;  // the first refusal of each kind
    for (int conj = 0; conj < 2; ++conj) {
        struct Row {
            std::size_t eq;
            std::map<std::string, std::pair<int, int>> powers;
            std::complex<double> ratio;
            ex exact;  // the ratio stated/derived of the coefficients, as computed
            ex monomial;
        };
        std::vector<Row> rows;
        bool ok = true;
        for (std::size_t j = 0; j < n && ok; ++j) {
            const ex d = conj != 0 ? derived[j].conjugate() : derived[j];
            const auto sm = complex_monomials(stated[j], c.pool, names);
            const auto dm = complex_monomials(d, c.pool, names);
            if (sm.size() != dm.size()) {
                ok = false;
                break;
            }
            for (const auto& s : sm) {
                const auto it = std::find_if(dm.begin(), dm.end(), [&](const ComplexMonomial& m) { return m.powers == s.powers; });
                if (it == dm.end()) {
                    ok = false;
                    break;
                }
                const ex r = combine_exponentials((s.coeff / it->coeff).normal());
                const auto v = evaluate(r, {});
                // Coefficients depending on parameters: the ratio must still be a number.
                bool numeric_ratio = !r.has(c.flow().T);
                for (auto p = r.preorder_begin(); p != r.preorder_end(); ++p) numeric_ratio = numeric_ratio && !GiNaC::is_a<GiNaC::symbol>(*p);
                if (!v || !numeric_ratio) {
                    ok = false;
                    break;
                }
                ex monomial = 1;
                for (const auto& [name, pq] : s.powers) monomial *= pow(c.pool.z(name), pq.first) * pow(c.pool.zbar(name), pq.second);
                rows.push_back({j, s.powers, *v, r, monomial});
            }
        }
        if (!ok || rows.empty()) continue;
        // Magnitudes: log|r| = log|tau| - log(lambda_j) + sum (p+q) log(lambda_l).
        std::vector<std::vector<double>> m;
        std::vector<double> b;
        for (const auto& r : rows) {
            std::vector<double> row(n + 1, 0.0);
            row[0] = 1.0;
            row[1 + r.eq] -= 1.0;
            for (std::size_t l = 0; l < n; ++l) {
                const auto& pq = r.powers.at(names[l]);
                row[1 + l] += pq.first + pq.second;
            }
            m.push_back(row);
            if (std::abs(r.ratio) == 0.0) {
                ok = false;
                break;
            }
            b.push_back(std::log(std::abs(r.ratio)));
        }
        if (!ok) continue;
        const std::vector<double> x = least_squares(m, b);
        // The factors as exact numbers: |tau| and lambda_l^2 rationals of a convention, when they are.
        std::vector<ex> lambda2(n);
        bool simple = true;
        std::vector<std::string> unsupported;
        // Not near one (3000000/3000001): the nearest is used to name the coefficients that differ.
        for (std::size_t l = 0; l < n; ++l) {
            const double v = std::exp(2 * x[1 + l]);
            const numeric q = nearest_simple(v);
            lambda2[l] = q;
            if (!is_near(q, v)) {
                simple = false;
                unsupported.push_back(names[l] + "_derived = " + number(std::sqrt(v), 10) + "*" + names[l] + "_stated");
            }
        }
        const numeric tau_q = nearest_simple(std::exp(x[0]));
        if (!is_near(tau_q, std::exp(x[0]))) {
            simple = false;
            unsupported.push_back("a time rescaling by " + number(std::exp(x[0]), 10));
        }
        const ex tau_abs = tau_q;
        // Phases: arg r = arg tau - alpha_j + sum (p - q) alpha_l, alpha in multiples of pi/4.
        const std::size_t combos = 2 * static_cast<std::size_t>(std::pow(8, n));
        for (std::size_t code = 0; code < combos; ++code) {
            std::size_t rest = code;
            const int tau_sign = (rest % 2) == 0 ? 1 : -1;
            rest /= 2;
            std::vector<int> alpha(n);
            for (std::size_t l = 0; l < n; ++l) {
                alpha[l] = static_cast<int>(rest % 8);
                rest /= 8;
            }
            // A first, numerical test (in doubles), then the exact one with the factors as numbers.
            bool all = true;
            for (const auto& r : rows) {
                double logmag = x[0] - x[1 + r.eq];
                double phase = (tau_sign < 0 ? M_PI : 0.0) - alpha[r.eq] * M_PI / 4;
                for (std::size_t l = 0; l < n; ++l) {
                    const auto& pq = r.powers.at(names[l]);
                    logmag += (pq.first + pq.second) * x[1 + l];
                    phase += (pq.first - pq.second) * alpha[l] * M_PI / 4;
                }
                const std::complex<double> predicted = std::polar(std::exp(logmag), phase);
                if (std::abs(predicted - r.ratio) > 1e-9 * (1 + std::abs(r.ratio))) {
                    all = false;
                    break;
                }
            }
            if (!all) continue;
            std::vector<std::string> differing;
            for (const auto& r : rows) {
                int eighths = (tau_sign < 0 ? 4 : 0) - alpha[r.eq];
                ex predicted = tau_abs * pow(lambda2[r.eq], numeric(-1, 2));
                for (std::size_t l = 0; l < n; ++l) {
                    const auto& pq = r.powers.at(names[l]);
                    predicted *= pow(lambda2[l], numeric(pq.first + pq.second, 2));
                    eighths += (pq.first - pq.second) * alpha[l];
                }
                predicted *= exp(GiNaC::I * GiNaC::Pi * numeric(eighths, 4));
                if (!same_number(r.exact, predicted)) {
                    differing.push_back("the coefficient of " + c.text(r.monomial) + (n > 1 ? " (d" + names[r.eq] + "/d" + c.flow().time_name + ")" : "") +
                                        ": printed/derived = " + c.text(r.exact) + ", where the others give " + c.text(tidy(predicted)));
                }
            }
            std::vector<std::string> parts;
            if (conj != 0) parts.push_back("complex conjugation of the amplitude" + std::string(n > 1 ? "s" : "") + " (the stated variable is the conjugate of the derived one)");
            for (std::size_t l = 0; l < n; ++l) {
                const bool scaled = !lambda2[l].is_equal(1);
                if (!scaled && alpha[l] == 0) continue;
                std::string factor = scaled ? c.text(tidy(sqrt(lambda2[l]))) : "";
                if (alpha[l] != 0) factor += (factor.empty() ? "" : "*") + std::string("exp(I*") + angle_text(alpha[l]) + ")";
                parts.push_back((alpha[l] != 0 && !scaled ? "constant phase rotation " : "rescaling ") + names[l] + "_derived = " + factor + "*" + names[l] + "_stated");
            }
            if (!tau_abs.is_equal(1)) parts.push_back("time rescaling by " + c.text(tau_abs));
            if (!simple || !differing.empty()) {
                if (near.empty()) {
                    near = "not equivalent: " + join(differing, "; ");
                    if (!unsupported.empty())
                        near += (differing.empty() ? "" : "; ") + std::string("it would take ") + join(unsupported, " and ") +
                                ", a factor no convention explains (the claim's numbers differ from the derived ones)";
                }
                continue;
            }
            if (tau_sign < 0) {
                parts.push_back("time reversal (" + c.flow().time_name + " -> -" + c.flow().time_name + ")");
                if (time_reversal.empty())
                    time_reversal = "not equivalent: it is the derived equation only under " + join(parts, "; ") +
                                    ", which is no change of convention (it turns decay into growth, a stable state into an unstable one)";
                continue;
            }
            out.transformation = parts.empty() ? std::string("identity") : join(parts, "; ");
            return out;
        }
    }
    out.refused = !time_reversal.empty() ? time_reversal : near;
    return out;
}

// ---------------------------------------------------------------------------------------
// Points and Jacobians

std::vector<GiNaC::exmap> parse_points(Context& c, const ClaimField& field) {
    std::vector<ClaimText> items = field.shape == ClaimField::Shape::list ? field.list : std::vector<ClaimText>{field.scalar};
    std::vector<GiNaC::exmap> points{GiNaC::exmap{}};
    for (const auto& item : items) {
        const Relation rel = split_relation(item.text);
        const ex value = c.parse(rel.parts[1], item.where);
        RewrittenExpression lhs;
        try {
            lhs = rewrite_claim_expression(rel.parts[0]);
        } catch (const std::invalid_argument& e) {
            c.bad(item.where, e.what());
        }
        const ex l = c.parse(rel.parts[0], item.where);
        std::vector<std::pair<ex, ex>> options;
        if (GiNaC::is_a<GiNaC::symbol>(l)) {
            options.emplace_back(l, value);
        } else if (GiNaC::is_a<GiNaC::function>(l) && GiNaC::is_a<GiNaC::symbol>(l.op(0)) &&
                   GiNaC::ex_to<GiNaC::function>(l).get_name() == "cos") {
            options.emplace_back(l.op(0), acos(value));
            options.emplace_back(l.op(0), -acos(value));
        } else if (GiNaC::is_a<GiNaC::function>(l) && GiNaC::is_a<GiNaC::symbol>(l.op(0)) &&
                   GiNaC::ex_to<GiNaC::function>(l).get_name() == "sin") {
            options.emplace_back(l.op(0), asin(value));
            options.emplace_back(l.op(0), GiNaC::Pi - asin(value));
        } else {
            c.bad(item.where, "a point is given as 'x = value' or 'cos(x) = value', got '" + item.text + "'");
        }
        std::vector<GiNaC::exmap> next;
        for (const auto& p : points) {
            for (const auto& [sym, val] : options) {
                GiNaC::exmap q = p;
                q[sym] = val;
                next.push_back(q);
            }
        }
        points = next;
    }
    // Values may refer to each other (theta = theta_s): resolve.
    for (auto& p : points) {
        for (int k = 0; k < 5; ++k) {
            for (auto& [s, v] : p) v = v.subs(p, GiNaC::subs_options::no_pattern);
        }
    }
    return points;
}

GiNaC::matrix jacobian_at(Context& c, const std::vector<ex>& vars, const GiNaC::exmap& at) {
    Flow& f = c.flow();
    GiNaC::matrix j(static_cast<unsigned>(vars.size()), static_cast<unsigned>(vars.size()));
    for (std::size_t a = 0; a < vars.size(); ++a) {
        for (std::size_t b = 0; b < vars.size(); ++b) {
            const ex d = f.rhs.at(vars[a]).diff(GiNaC::ex_to<GiNaC::symbol>(vars[b]));
            j(static_cast<unsigned>(a), static_cast<unsigned>(b)) = d.subs(at, GiNaC::subs_options::no_pattern);
        }
    }
    return j;
}

FixedPointType planar_type(double trace, double det) {
    const auto l = planar_eigenvalues(trace, det);
    return fixed_point_type(l);
}

std::string claim_word(FixedPointType type) {
    switch (type) {
        case FixedPointType::stable_node:
        case FixedPointType::unstable_node: return "node";
        case FixedPointType::stable_focus:
        case FixedPointType::unstable_focus: return "focus";
        default: return to_string(type);
    }
}

}  // namespace secular::verify_detail
