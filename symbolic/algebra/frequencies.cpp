#include "symbolic/algebra/frequencies.h"

#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

numeric rational_gcd(const std::vector<numeric>& values) {
    numeric num_gcd = 0;
    numeric den_lcm = 1;
    for (const auto& v : values) {
        if (v.is_zero()) continue;
        const numeric a = abs(v);
        num_gcd = num_gcd.is_zero() ? a.numer() : gcd(num_gcd, a.numer());
        den_lcm = lcm(den_lcm, a.denom());
    }
    if (num_gcd.is_zero()) return 1;
    return num_gcd / den_lcm;
}

namespace {

// The parameters as positive symbols of the same names, and back.
struct Positive {
    GiNaC::exmap to;
    GiNaC::exmap from;
    explicit Positive(const std::vector<ex>& parameters) {
        for (const auto& p : parameters) {
            if (!GiNaC::is_a<GiNaC::symbol>(p)) continue;
            const GiNaC::possymbol s(GiNaC::ex_to<GiNaC::symbol>(p).get_name());
            to[p] = s;
            from[s] = p;
        }
    }
};

// The prime factors of a positive integer with their multiplicities. Trial division: the
// numbers under a radical in a frequency are small; beyond a million the rest must be below
// 10^12 (then it is prime) or the radical is refused.
std::optional<std::map<numeric, int>> factor(numeric n) {
    std::map<numeric, int> out;
    for (numeric p = 2; p * p <= n; p += (p == 2 ? 1 : 2)) {
        if (p > 1000000) {
            if (n > numeric(1000000) * 1000000) return std::nullopt;
            break;  // no factor below a million: n < 10^12 is prime
        }
        while (GiNaC::irem(n, p).is_zero()) {
            ++out[p];
            n = GiNaC::iquo(n, p);
        }
    }
    if (n > 1) ++out[n];
    return out;
}

numeric floor_of(const numeric& q) {  // q rational
    numeric t = GiNaC::iquo(q.numer(), q.denom());
    if (q.is_negative() && t * q.denom() != q.numer()) t -= 1;
    return t;
}

// One term of a frequency, c * radical * function: c rational, the radical a product of
// p^e (p prime, 0 < e < 1), the function of the parameters (or an opaque constant) 1 if none.
struct Atom {
    std::map<numeric, numeric> radical;
    ex function = 1;
    std::size_t first = 0;  // the first frequency it appears in
    [[nodiscard]] ex value() const {
        // Primes of one exponent under one radical: sqrt(6), not sqrt(2)*sqrt(3).
        std::map<numeric, numeric> by_exponent;
        for (const auto& [p, e] : radical) {
            auto [it, fresh] = by_exponent.emplace(e, p);
            if (!fresh) it->second *= p;
        }
        ex v = function;
        for (const auto& [e, product] : by_exponent) v *= pow(ex(product), ex(e));
        return v;
    }
    [[nodiscard]] bool same(const Atom& o) const {
        if (radical.size() != o.radical.size()) return false;
        for (auto a = radical.begin(), b = o.radical.begin(); a != radical.end(); ++a, ++b) {
            if (a->first != b->first || a->second != b->second) return false;
        }
        return function.is_equal(o.function);
    }
};

[[noreturn]] void inexact(std::size_t index, const ex& f, const std::string& why) {
    throw FrequencyError(index, "the frequency " + to_string(f) + " " + why);
}

// term = c * atom.
std::pair<numeric, Atom> split_term(const ex& term, std::size_t index, const ex& whole) {
    numeric c = 1;
    Atom atom;
    std::map<numeric, numeric> radical;
    auto add_radical = [&](const numeric& base, const numeric& e) {
        if (!base.is_positive()) inexact(index, whole, "has a radical of a negative number");
        for (const auto& [part, sign] : {std::pair{base.numer(), 1}, std::pair{base.denom(), -1}}) {
            const auto primes = factor(part);
            if (!primes) inexact(index, whole, "has a radical of a number too large to factor (" + short_number(part) + ")");
            for (const auto& [p, k] : *primes) radical[p] += sign * k * e;
        }
    };
    auto visit = [&](const ex& f) {
        if (GiNaC::is_a<numeric>(f)) {
            const numeric n = GiNaC::ex_to<numeric>(f);
            if (!n.is_rational()) inexact(index, whole, "is not exact (" + to_string(f) + " is not a rational number; write decimals exactly)");
            c *= n;
            return;
        }
        if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(0)) && GiNaC::is_a<numeric>(f.op(1)) &&
            GiNaC::ex_to<numeric>(f.op(0)).is_rational() && GiNaC::ex_to<numeric>(f.op(1)).is_rational()) {
            add_radical(GiNaC::ex_to<numeric>(f.op(0)), GiNaC::ex_to<numeric>(f.op(1)));
            return;
        }
        atom.function *= f;
    };
    if (GiNaC::is_a<GiNaC::mul>(term)) {
        for (std::size_t i = 0; i < term.nops(); ++i) visit(term.op(i));
    } else {
        visit(term);
    }
    // Integral parts of the exponents into c, so that each radical has one canonical form.
    for (const auto& [p, e] : radical) {
        const numeric whole_part = floor_of(e);
        c *= GiNaC::pow(p, whole_part);
        if (e != whole_part) atom.radical[p] = e - whole_part;
    }
    return {c, atom};
}

// Values of the atoms' functions at random positive values of the parameters, one row per
// sample; the fixed seed makes the verdict and its message reproducible.
std::vector<std::vector<double>> sample(const std::vector<ex>& functions, const std::vector<ex>& symbols, std::size_t rows,
                                        const std::vector<std::size_t>& index) {
    std::mt19937 rng(20261224U);
    std::uniform_real_distribution<double> value(0.3, 3.0);
    std::vector<std::vector<double>> out;
    for (std::size_t r = 0; r < rows; ++r) {
        GiNaC::exmap at;
        for (const auto& s : symbols) at[s] = numeric(value(rng));
        std::vector<double> row;
        for (std::size_t j = 0; j < functions.size(); ++j) {
            const ex v = GiNaC::evalf(functions[j].subs(at, GiNaC::subs_options::no_pattern));
            if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_real()) {
                throw FrequencyError(index[j], "the frequency part " + to_string(functions[j]) +
                                                   " is not real for every positive value of its parameters (parameters in a frequency are taken positive)");
            }
            row.push_back(GiNaC::ex_to<numeric>(v).to_double());
        }
        out.push_back(std::move(row));
    }
    return out;
}

// The first column of m that is a linear combination of the columns before it (relative
// tolerance 1e-9 after scaling), if any.
std::optional<std::size_t> dependent_column(std::vector<std::vector<double>> m) {
    const std::size_t rows = m.size();
    const std::size_t cols = rows == 0 ? 0 : m.front().size();
    for (std::size_t j = 0; j < cols; ++j) {
        double scale = 0;
        for (const auto& row : m) scale = std::max(scale, std::abs(row[j]));
        if (scale > 0)
            for (auto& row : m) row[j] /= scale;
    }
    std::size_t rank = 0;
    for (std::size_t j = 0; j < cols; ++j) {
        std::size_t best = rank;
        for (std::size_t r = rank; r < rows; ++r)
            if (std::abs(m[r][j]) > std::abs(m[best][j])) best = r;
        if (best >= rows || std::abs(m[best][j]) < 1e-9) return j;
        std::swap(m[best], m[rank]);
        for (std::size_t r = rank + 1; r < rows; ++r) {
            const double f = m[r][j] / m[rank][j];
            for (std::size_t k = j; k < cols; ++k) m[r][k] -= f * m[rank][k];
        }
        ++rank;
    }
    return std::nullopt;
}

// A small integer relation sum c_i v_i = 0 (|c_i| <= 4, to 12 digits) between constants, as
// text, for the refusal's message: sqrt(5 + 2*sqrt(6)) = sqrt(2) + sqrt(3).
std::string near_relation(const std::vector<ex>& values) {
    if (values.size() < 2 || values.size() > 6) return "";
    std::vector<double> v;
    double top = 0;
    for (const auto& e : values) {
        const ex x = GiNaC::evalf(e);
        if (!GiNaC::is_a<numeric>(x)) return "";
        v.push_back(GiNaC::ex_to<numeric>(x).to_double());
        top = std::max(top, std::abs(v.back()));
    }
    // The smallest coefficients first: 1, 1, -1 before 4, 4, -4.
    for (int span = 1; span <= 4; ++span) {
        std::vector<int> c(v.size(), -span);
        while (true) {
            double s = 0;
            bool any = false;
            for (std::size_t i = 0; i < v.size(); ++i) {
                s += c[i] * v[i];
                any = any || c[i] != 0;
            }
            // The first non-zero coefficient positive: each relation once.
            const auto lead = std::find_if(c.begin(), c.end(), [](int x) { return x != 0; });
            if (any && *lead > 0 && std::abs(s) < 1e-12 * top) {
                ex lhs = 0;
                for (std::size_t i = 0; i < v.size(); ++i) lhs += c[i] * values[i];
                return "; numerically " + to_string(lhs) + " = 0 (to 12 digits)";
            }
            std::size_t i = 0;
            while (i < c.size() && c[i] == span) c[i++] = -span;
            if (i == c.size()) break;
            ++c[i];
        }
    }
    return "";
}

}  // namespace

ex frequency_of(const std::vector<int>& n, const std::vector<ex>& generators) {
    ex w = 0;
    for (std::size_t j = 0; j < n.size() && j < generators.size(); ++j) w += n[j] * generators[j];
    return w;
}

FrequencyBasis frequency_basis(const std::vector<ex>& frequencies, const std::vector<ex>& parameters) {
    FrequencyBasis out;
    // The common case at no cost: rational frequencies have one generator, their gcd.
    if (std::all_of(frequencies.begin(), frequencies.end(),
                    [](const ex& f) { return GiNaC::is_a<numeric>(f) && GiNaC::ex_to<numeric>(f).is_rational(); })) {
        std::vector<numeric> values;
        for (const auto& f : frequencies) values.push_back(GiNaC::ex_to<numeric>(f));
        const numeric g = rational_gcd(values);
        out.generators = {g};
        for (const auto& v : values) out.exponents.push_back({v / g});
        return out;
    }
    const Positive pos(parameters);
    std::vector<Atom> atoms;
    std::vector<std::map<std::size_t, numeric>> coefficients(frequencies.size());
    for (std::size_t i = 0; i < frequencies.size(); ++i) {
        const ex f = frequencies[i].subs(pos.to, GiNaC::subs_options::no_pattern).expand();
        if (f.has(GiNaC::I)) inexact(i, frequencies[i], "is not real");
        std::vector<ex> terms;
        if (GiNaC::is_a<GiNaC::add>(f)) {
            for (std::size_t k = 0; k < f.nops(); ++k) terms.push_back(f.op(k));
        } else if (!f.is_zero()) {
            terms.push_back(f);
        }
        for (const auto& term : terms) {
            auto [c, atom] = split_term(term, i, frequencies[i]);
            std::size_t a = 0;
            while (a < atoms.size() && !atoms[a].same(atom)) ++a;
            if (a == atoms.size()) {
                atom.first = i;
                atoms.push_back(atom);
            }
            coefficients[i][a] += c;
        }
    }
    // Atoms whose coefficients all cancelled are no part of any frequency.
    std::vector<std::size_t> used;
    for (std::size_t a = 0; a < atoms.size(); ++a) {
        if (std::any_of(coefficients.begin(), coefficients.end(), [&](const auto& m) { return m.count(a) && !m.at(a).is_zero(); }))
            used.push_back(a);
    }
    if (used.empty()) {
        out.generators = {numeric(1)};
        out.exponents.assign(frequencies.size(), {numeric(0)});
        return out;
    }

    // Independence: the distinct functions must have no linear relation over the reals.
    std::vector<ex> functions;
    std::vector<std::size_t> function_index;  // the frequency each first appears in
    std::vector<std::vector<std::size_t>> atoms_of;  // per function, its atoms
    for (std::size_t a : used) {
        std::size_t k = 0;
        while (k < functions.size() && !functions[k].is_equal(atoms[a].function)) ++k;
        if (k == functions.size()) {
            functions.push_back(atoms[a].function);
            function_index.push_back(atoms[a].first);
            atoms_of.emplace_back();
        }
        atoms_of[k].push_back(a);
    }
    if (functions.size() > 1) {
        std::vector<ex> symbols;
        for (const auto& [p, s] : pos.from) symbols.push_back(p);
        const auto rows = sample(functions, symbols, functions.size() + 3, function_index);
        if (const auto j = dependent_column(rows)) {
            std::vector<ex> shown;
            std::vector<ex> constants;
            for (std::size_t k = 0; k <= *j; ++k) {
                for (std::size_t a : atoms_of[k]) {
                    const ex v = atoms[a].value().subs(pos.from, GiNaC::subs_options::no_pattern);
                    shown.push_back(v);
                    if (GiNaC::is_a<numeric>(GiNaC::evalf(v))) constants.push_back(v);
                }
            }
            std::sort(shown.begin(), shown.end(), [](const ex& a, const ex& b) { return to_string(a) < to_string(b); });
            std::string list;
            for (std::size_t k = 0; k < shown.size(); ++k) list += (k == 0 ? "" : k + 1 == shown.size() ? " and " : ", ") + to_string(shown[k]);
            throw FrequencyError(
                function_index[*j],
                "cannot decide whether the frequencies are independent over the integers: their parts " + list +
                    " may satisfy a relation with integer coefficients (they are linearly dependent over the reals, at random positive values of the "
                    "parameters if they have any" + near_relation(constants) +
                    "), and the engine would then miss a resonance; it decides exactly only sums of rational multiples of radicals of "
                    "rationals (sqrt(2), 3^(1/3)) times functions of the parameters with no linear relation between them: write the "
                    "frequencies in that form (sqrt(2) + sqrt(3) for sqrt(5 + 2*sqrt(6)), one of sqrt(k/m) and sqrt(k)/sqrt(m))");
        }
    }

    // The generators: each atom's gcd of coefficients times the atom.
    out.exponents.assign(frequencies.size(), std::vector<numeric>(used.size(), 0));
    for (std::size_t j = 0; j < used.size(); ++j) {
        const std::size_t a = used[j];
        std::vector<numeric> values;
        for (const auto& m : coefficients)
            if (m.count(a)) values.push_back(m.at(a));
        const numeric g = rational_gcd(values);
        out.generators.push_back((g * atoms[a].value()).subs(pos.from, GiNaC::subs_options::no_pattern));
        for (std::size_t i = 0; i < frequencies.size(); ++i)
            if (coefficients[i].count(a)) out.exponents[i][j] = coefficients[i].at(a) / g;
    }
    return out;
}

std::optional<std::string> positive_frequency(ex& frequency, const std::vector<ex>& parameters) {
    const Positive pos(parameters);
    const ex f = frequency.subs(pos.to, GiNaC::subs_options::no_pattern);
    if (f.info(GiNaC::info_flags::positive)) {
        frequency = f.subs(pos.from, GiNaC::subs_options::no_pattern);
        return std::nullopt;
    }
    std::vector<ex> symbols;
    for (const auto& [p, s] : pos.from)
        if (f.has(p)) symbols.push_back(p);
    if (symbols.empty()) {
        const ex v = GiNaC::evalf(f);
        if (GiNaC::is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).is_real() && GiNaC::ex_to<numeric>(v).is_positive()) return std::nullopt;
        return "is not positive (it is " + to_string(v) + ")";
    }
    // A value of the parameters where it is not: exact sample values, so that the message is.
    const std::vector<numeric> samples{numeric(1, 2), numeric(2), numeric(1, 10), numeric(10), numeric(3, 7), numeric(7, 3), numeric(1)};
    for (std::size_t s = 0; s < samples.size(); ++s) {
        GiNaC::exmap at;
        std::string where;
        for (std::size_t k = 0; k < symbols.size(); ++k) {
            const numeric x = samples[(s + k) % samples.size()];
            at[symbols[k]] = x;
            where += (k == 0 ? "" : ", ") + to_string(symbols[k]) + " = " + to_string(x);
        }
        ex v;
        try {
            v = f.subs(at, GiNaC::subs_options::no_pattern).eval();
        } catch (const std::exception&) {
            continue;
        }
        const ex x = GiNaC::evalf(v);
        if (!GiNaC::is_a<numeric>(x)) continue;
        const numeric n = GiNaC::ex_to<numeric>(x);
        if (!n.is_real() || !n.is_positive()) return "is not positive for every positive value of its parameters (at " + where + " it is " + to_string(v) + ")";
    }
    return "cannot be shown positive for every positive value of its parameters";
}

std::optional<double> frequency_value(const ex& frequency, const std::map<std::string, double>& values) {
    GiNaC::exmap at;
    for (auto it = frequency.preorder_begin(); it != frequency.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        const auto v = values.find(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
        if (v == values.end()) return std::nullopt;
        at[*it] = numeric(v->second);
    }
    try {
        const ex x = GiNaC::evalf(frequency.subs(at, GiNaC::subs_options::no_pattern));
        if (!GiNaC::is_a<numeric>(x) || !GiNaC::ex_to<numeric>(x).is_real()) return std::nullopt;
        const double d = GiNaC::ex_to<numeric>(x).to_double();
        if (!std::isfinite(d)) return std::nullopt;
        return d;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}


}  // namespace secular
