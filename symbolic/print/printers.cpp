#include "symbolic/print/printers.h"

#include "symbolic/print/tex_names.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

namespace secular {

namespace {

using GiNaC::ex;

enum class Style { text, latex };

std::string print(const ex& e, Style style) { return style == Style::text ? to_string(e) : to_latex(e); }

// One top-level term of a sum, printed without its sign so that sums can be joined
// with spaced " + " and " - ", which GiNaC's own printing does not do.
struct Piece {
    bool negative = false;
    std::string text;
};

Piece piece_of(const ex& term, Style style) {
    std::string s = print(term, style);
    if (!s.empty() && s.front() == '-') return {true, print(-term, style)};
    return {false, std::move(s)};
}

std::string join(const std::vector<Piece>& pieces) {
    if (pieces.empty()) return "0";
    std::string out;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece& p = pieces[i];
        if (i == 0) {
            out += p.negative ? "-" + p.text : p.text;
        } else {
            out += p.negative ? " - " : " + ";
            out += p.text;
        }
    }
    return out;
}

std::vector<ex> terms_of(const ex& expanded) {
    std::vector<ex> terms;
    if (expanded.is_zero()) return terms;
    if (GiNaC::is_a<GiNaC::add>(expanded)) {
        terms = canonical_operands(expanded);  // ties of the sorts below keep this order
    } else {
        terms.push_back(expanded);
    }
    return terms;
}

// Degree of a monomial in the amplitudes and their conjugates, total and conjugate
// part, so that linear terms come before the cubic ones and A before conjugate(A), as
// in the paper.
std::pair<int, int> amplitude_degree(const ex& term, const Derivation& d) {
    int total = 0;
    int conjugates = 0;
    for (const auto& a : d.amplitudes) {
        if (a.symbol.is_zero()) continue;  // not set by whoever built the Derivation
        try {
            total += term.degree(a.symbol);
            const ex bar = a.symbol.conjugate();
            if (!bar.is_equal(a.symbol)) {
                const int n = term.degree(bar);
                total += n;
                conjugates += n;
            }
        } catch (const std::exception&) {
            // Non-integer powers: no meaningful degree; keep GiNaC's order for them.
        }
    }
    return {total, conjugates};
}

std::string format_plain_sum(const ex& e, const Derivation& d, Style style);

// exp(3*I*T0) rather than GiNaC's exp((3*I)*T0); e^{3 i T_0} in LaTeX, as papers write it.
// Sums inside products are sorted too: `(A0 + A0^2)^(-1)` reads the same everywhere.
std::string print_factor(const ex& f, const Derivation& d, Style style) {
    if (GiNaC::is_a<GiNaC::add>(f)) return format_plain_sum(f, d, style);
    if (!GiNaC::is_the_function<GiNaC::exp_SERIAL>(f)) return print(f, style);
    const std::string arg = format_plain_sum(f.op(0), d, style);
    return style == Style::text ? "exp(" + arg + ")" : "e^{" + arg + "}";
}

// How a factor of a monomial sorts: parameters first (rank 0), then the amplitudes in the
// spec's order, A before conjugate(A) (rank 1), then anything with a time scale such as
// exp(-I*T2) (rank 2), as the paper writes `-delta1*A + 3*A^2*conjugate(A)`; GiNaC's own
// order follows hashes.
using FactorKey = std::tuple<int, std::size_t, int>;

FactorKey factor_rank(const ex& f, const Derivation& d) {
    for (const auto& t : d.timescales) {
        if (!t.is_zero() && f.has(t)) return {2, 0, 0};
    }
    for (std::size_t i = 0; i < d.amplitudes.size(); ++i) {
        const ex& a = d.amplitudes[i].symbol;
        if (a.is_zero() || !f.has(a)) continue;
        const ex bar = a.conjugate();
        return {1, i, !bar.is_equal(a) && f.has(bar) ? 1 : 0};
    }
    return {0, 0, 0};
}

// The numeric coefficient of a monomial as a sign and a magnitude ("" for 1): `3/2*I`.
Piece coefficient_piece(const GiNaC::numeric& c, Style style) {
    if (c.is_real()) return {c.is_negative(), c.is_equal(1) || c.is_equal(-1) ? "" : print(abs(c), style)};
    if (c.real().is_zero()) {
        const GiNaC::numeric im = c.imag();
        return {im.is_negative(), print(abs(im) * GiNaC::I, style)};
    }
    const std::string s = print(c, style);
    return {false, style == Style::text ? "(" + s + ")" : "\\left(" + s + "\\right)"};
}

bool is_denominator(const ex& f) {
    return GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
           GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative();
}

std::string joined(const std::vector<std::string>& parts, const std::string& separator) {
    std::string out;
    for (const auto& part : parts) out += (out.empty() ? "" : separator) + part;
    return out;
}

// In LaTeX a monomial with negative powers as one fraction, time-scale factors after it:
// \frac{i}{2 A_0^{2}} e^{i A_0 T_0}. Other monomials need no fraction.
Piece latex_fraction(const GiNaC::numeric& c, const std::vector<std::tuple<FactorKey, std::string, ex>>& factors,
                     const Derivation& d, bool& done) {
    done = false;
    GiNaC::numeric magnitude;
    bool negative = false;
    bool imaginary = false;
    if (c.is_real()) {
        negative = c.is_negative();
        magnitude = abs(c);
    } else if (c.real().is_zero()) {
        negative = c.imag().is_negative();
        magnitude = abs(c.imag());
        imaginary = true;
    } else {
        return {};  // a general complex coefficient: GiNaC's own LaTeX
    }
    std::vector<std::string> numerator, denominator, after;
    if (magnitude.is_rational()) {
        if (!magnitude.numer().is_equal(1)) numerator.push_back(to_latex(magnitude.numer()));
        if (!magnitude.denom().is_equal(1)) denominator.push_back(to_latex(magnitude.denom()));
    } else {
        numerator.push_back(to_latex(magnitude));
    }
    if (imaginary) numerator.emplace_back("i");
    std::vector<ex> below;
    for (const auto& [key, printed, f] : factors) {
        if (is_denominator(f)) {
            below.push_back(GiNaC::pow(f.op(0), -f.op(1)));
        } else if (std::get<0>(key) == 2) {
            after.push_back(printed);
        } else {
            numerator.push_back(GiNaC::is_a<GiNaC::add>(f) ? "\\left(" + printed + "\\right)" : printed);
        }
    }
    const bool several = denominator.size() + below.size() > 1;
    for (const auto& b : below) {
        const std::string printed = print_factor(b, d, Style::latex);
        denominator.push_back(several && GiNaC::is_a<GiNaC::add>(b) ? "\\left(" + printed + "\\right)" : printed);
    }
    done = true;
    std::string text = "\\frac{" + (numerator.empty() ? "1" : joined(numerator, " ")) + "}{" +
                       joined(denominator, " ") + "}";
    if (!after.empty()) text += " " + joined(after, " ");
    return {negative, text};
}

// One term of a sum with its factors in the paper's order.
Piece monomial_piece(const ex& term, const Derivation& d, Style style) {
    if (GiNaC::is_the_function<GiNaC::exp_SERIAL>(term)) return {false, print_factor(term, d, style)};
    if (!GiNaC::is_a<GiNaC::mul>(term)) return piece_of(term, style);
    GiNaC::numeric coefficient = 1;
    bool has_denominator = false;
    std::vector<std::tuple<FactorKey, std::string, ex>> factors;
    for (const auto& f : canonical_operands(term)) {
        if (GiNaC::is_a<GiNaC::numeric>(f)) {
            coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
            continue;
        }
        has_denominator = has_denominator || is_denominator(f);
        factors.emplace_back(factor_rank(f, d), print_factor(f, d, style), f);
    }
    std::stable_sort(factors.begin(), factors.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
    });
    if (style == Style::latex && has_denominator) {
        bool done = false;
        Piece p = latex_fraction(coefficient, factors, d, done);
        return done ? p : piece_of(term, style);
    }
    Piece p = coefficient_piece(coefficient, style);
    const std::string times = style == Style::text ? "*" : " ";
    for (const auto& [key, printed, f] : factors) {
        std::string text = printed;
        if (GiNaC::is_a<GiNaC::add>(f)) text = style == Style::text ? "(" + text + ")" : "\\left(" + text + "\\right)";
        p.text += (p.text.empty() ? "" : times) + text;
    }
    return p;
}

// A monomial as (parameter part, amplitude part): 3*kappa4*B^2*conjugate(B) gives
// (3*kappa4, B^2*conjugate(B)).
std::pair<ex, ex> split_monomial(const ex& term, const Derivation& d) {
    ex coefficient = 1;
    ex amplitudes = 1;
    const auto take = [&](const ex& f) {
        if (std::get<0>(factor_rank(f, d)) == 0) {
            coefficient *= f;
        } else {
            amplitudes *= f;
        }
    };
    if (GiNaC::is_a<GiNaC::mul>(term)) {
        for (const auto& f : canonical_operands(term)) take(f);
    } else {
        take(term);
    }
    return {coefficient, amplitudes};
}

// The terms of an expression, expanded and collected by amplitude monomial, so that
// `-(a + 2*b)*B^2*conjugate(B)` reads as a paper would write it; sorted by
// amplitude degree then by text, which also makes the order independent of GiNaC's
// hash-based ordering.
std::vector<Piece> sorted_pieces(const ex& e, const Derivation& d, Style style) {
    std::vector<std::pair<ex, ex>> groups;  // amplitude part -> sum of parameter parts
    for (const auto& t : terms_of(e.expand())) {
        auto [coefficient, amplitudes] = split_monomial(t, d);
        auto it = std::find_if(groups.begin(), groups.end(),
                               [&](const auto& g) { return g.first.is_equal(amplitudes); });
        if (it == groups.end()) {
            groups.emplace_back(amplitudes, coefficient);
        } else {
            it->second += coefficient;
        }
    }
    using Key = std::tuple<std::pair<int, int>, std::string, std::string>;
    std::vector<std::pair<Key, Piece>> keyed;
    const auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
    const std::string times = style == Style::text ? "*" : " ";
    for (const auto& [amplitudes, sum] : groups) {
        const ex coefficient = sum.expand();
        if (coefficient.is_zero()) continue;
        const std::pair<int, int> degree = amplitude_degree(amplitudes, d);
        const std::string amp = amplitudes.is_equal(1) ? "" : monomial_piece(amplitudes, d, style).text;
        if (amplitudes.is_equal(1) || !GiNaC::is_a<GiNaC::add>(coefficient)) {
            for (const auto& t : terms_of((coefficient * amplitudes).expand())) {
                Piece p = monomial_piece(t, d, style);
                keyed.push_back({{degree, amp, p.text}, p});
            }
            continue;
        }
        std::vector<std::pair<Key, Piece>> inner;
        for (const auto& t : terms_of(coefficient)) {
            Piece p = monomial_piece(t, d, style);
            inner.push_back({{{0, 0}, "", p.text}, p});
        }
        std::stable_sort(inner.begin(), inner.end(), by_key);
        // The leading sign goes outside: -(a + 2*b)*B^2*conjugate(B).
        const bool negative = inner.front().second.negative;
        std::vector<Piece> parts;
        for (auto& [key, p] : inner) {
            if (negative) p.negative = !p.negative;
            parts.push_back(p);
        }
        const std::string text = style == Style::text ? "(" + join(parts) + ")" + times + amp
                                                      : "\\left(" + join(parts) + "\\right)" + times + amp;
        keyed.push_back({{degree, amp, text}, {negative, text}});
    }
    std::stable_sort(keyed.begin(), keyed.end(), by_key);
    std::vector<Piece> pieces;
    for (auto& k : keyed) pieces.push_back(std::move(k.second));
    return pieces;
}

bool is_fast_exp(const ex& f, const ex& fast) {
    return GiNaC::is_the_function<GiNaC::exp_SERIAL>(f) && f.op(0).has(fast);
}

// The exponent contributed by a factor exp(a) or exp(a)^n depending on the fast time;
// false when the factor is not a fast harmonic.
bool fast_exponent(const ex& f, const ex& fast, ex& exponent) {
    if (is_fast_exp(f, fast)) {
        exponent = f.op(0);
        return true;
    }
    if (GiNaC::is_a<GiNaC::power>(f) && is_fast_exp(f.op(0), fast)) {
        exponent = f.op(1) * f.op(0).op(0);
        return true;
    }
    return false;
}

struct Harmonic {
    ex exponent;  // of exp(exponent), 0 for the mean part
    ex coefficient;
    double frequency = 0;  // the coefficient of I*T0 in the exponent, for sorting
    bool negative = false;  // of that coefficient, also when it is symbolic (exp(-I*A0*T0))
};

// Groups an expression by fast harmonic exp(I*k*T0): sum of coefficient*exp(exponent).
std::vector<Harmonic> harmonics_of(const ex& e, const Derivation& d) {
    std::vector<Harmonic> out;
    const bool have_fast = !d.timescales.empty() && !d.timescales.front().is_zero();
    const ex fast = have_fast ? d.timescales.front() : ex(0);
    for (const auto& term : terms_of(e.expand())) {
        ex exponent = 0;
        ex coefficient = 1;
        const auto take = [&](const ex& f) {
            ex a;
            if (have_fast && fast_exponent(f, fast, a)) {
                exponent += a;
            } else {
                coefficient *= f;
            }
        };
        if (GiNaC::is_a<GiNaC::mul>(term)) {
            for (const auto& f : canonical_operands(term)) take(f);
        } else {
            take(term);
        }
        exponent = exponent.expand();
        auto it = std::find_if(out.begin(), out.end(),
                               [&](const Harmonic& h) { return h.exponent.is_equal(exponent); });
        if (it == out.end()) {
            double k = 0;
            bool negative = false;
            if (have_fast) {
                const ex kk = (exponent.coeff(fast, 1) / GiNaC::I).evalf();
                if (GiNaC::is_a<GiNaC::numeric>(kk) && GiNaC::ex_to<GiNaC::numeric>(kk).is_real()) {
                    k = GiNaC::ex_to<GiNaC::numeric>(kk).to_double();
                    negative = k < 0;
                } else {
                    negative = canonical_sign(kk) < 0;
                }
            }
            out.push_back({exponent, coefficient, k, negative});
        } else {
            it->coefficient += coefficient;
        }
    }
    for (auto& h : out) h.coefficient = h.coefficient.expand();
    std::erase_if(out, [](const Harmonic& h) { return h.coefficient.is_zero(); });
    // Mean part first, then each harmonic next to its conjugate: k = 1, -1, 2, -2... (a symbolic
    // k, such as a rotor's A0, before -k)
    std::stable_sort(out.begin(), out.end(), [](const Harmonic& a, const Harmonic& b) {
        return std::make_tuple(std::abs(a.frequency), !a.exponent.is_zero(), a.negative) <
               std::make_tuple(std::abs(b.frequency), !b.exponent.is_zero(), b.negative);
    });
    return out;
}

// A correction or leading solution: grouped by harmonic, each coefficient in parentheses
// when it is a sum, e.g. `-(1/16*A + 1/8*A^3)*exp(3*I*T0) + ...`.
std::string format_harmonic_sum(const ex& e, const Derivation& d, Style style) {
    if (GiNaC::is_a<GiNaC::pseries>(e)) return print(e, style);
    std::vector<Piece> pieces;
    for (const auto& h : harmonics_of(e, d)) {
        if (h.exponent.is_zero()) {
            auto mean = sorted_pieces(h.coefficient, d, style);
            pieces.insert(pieces.end(), mean.begin(), mean.end());
            continue;
        }
        // coefficient first, then the harmonic: `1/8*conjugate(A)^3*exp(-(3*I)*T0)`
        const std::string e_text = print_factor(GiNaC::exp(h.exponent), d, style);
        const std::string times = style == Style::text ? "*" : " ";
        if (GiNaC::is_a<GiNaC::numeric>(h.coefficient)) {
            Piece p = coefficient_piece(GiNaC::ex_to<GiNaC::numeric>(h.coefficient), style);
            p.text += (p.text.empty() ? "" : times) + e_text;
            pieces.push_back(std::move(p));
        } else if (!GiNaC::is_a<GiNaC::add>(h.coefficient)) {
            Piece p = monomial_piece(h.coefficient, d, style);
            p.text += times + e_text;
            pieces.push_back(std::move(p));
        } else {
            std::vector<Piece> inner = sorted_pieces(h.coefficient, d, style);
            if (inner.size() == 1) {  // collected into one term, already parenthesized
                inner.front().text += times + e_text;
                pieces.push_back(std::move(inner.front()));
                continue;
            }
            // The leading sign goes outside: -(1/16*A + 1/8*A^3)*exp(3*I*T0).
            const bool negative = inner.front().negative;
            for (auto& p : inner) p.negative = p.negative != negative;
            const std::string sum = join(inner);
            pieces.push_back({negative, style == Style::text ? "(" + sum + ")*" + e_text
                                                             : "\\left(" + sum + "\\right) " + e_text});
        }
    }
    return join(pieces);
}

std::string format_plain_sum(const ex& e, const Derivation& d, Style style) {
    if (GiNaC::is_a<GiNaC::pseries>(e)) return print(e, style);
    return join(sorted_pieces(e, d, style));
}

// u1 -> u_{1}: a name with trailing digits as a LaTeX subscript.
std::string latex_name(const std::string& name) {
    std::size_t cut = name.size();
    while (cut > 0 && std::isdigit(static_cast<unsigned char>(name[cut - 1])) != 0) --cut;
    if (cut == 0 || cut == name.size()) return name;
    const std::string digits = name.substr(cut);
    return name.substr(0, cut) + (digits.size() == 1 ? "_" + digits : "_{" + digits + "}");
}

const AmplitudeInfo* amplitude_info(const Derivation& d, const std::string& name) {
    for (const auto& a : d.amplitudes) {
        if (a.name == name) return &a;
    }
    return nullptr;
}

// The amplitude as it prints inside expressions, so that both sides of an equation agree.
std::string amplitude_latex(const Derivation& d, const std::string& name) {
    const AmplitudeInfo* info = amplitude_info(d, name);
    if (info != nullptr && !info->symbol.is_zero()) return to_latex(info->symbol);
    return latex_name(name);
}

// A rotor rate or a slow phase's rate (Theta_T2, no amplitude of its own) as it prints: the
// symbol of that name in the amplitude equations (dTheta/dT2 = Theta_T2), with the TeX name
// the engine gave it.
std::string rate_latex(const Derivation& d, const std::string& name) {
    if (amplitude_info(d, name) != nullptr) return amplitude_latex(d, name);
    for (const auto& eq : d.equations) {
        if (auto symbol = symbol_named(eq.rhs, name)) return to_latex(*symbol);
    }
    return latex_name(name);
}

// The numeric coefficient of a product when it is not real (2*I of 2*I*w0), printed apart.
std::optional<ex> complex_coefficient(const ex& factor) {
    if (!GiNaC::is_a<GiNaC::mul>(factor)) return std::nullopt;
    for (std::size_t i = 0; i < factor.nops(); ++i) {
        if (GiNaC::is_a<GiNaC::numeric>(factor.op(i)) && !GiNaC::ex_to<GiNaC::numeric>(factor.op(i)).is_real()) return factor.op(i);
    }
    return std::nullopt;
}

ex factor_of(const AmplitudeEquation& eq) { return eq.natural_factor.is_zero() ? ex(1) : eq.natural_factor; }

// Appended rather than `"T" + std::to_string(k)`, which trips a GCC 12 -Wrestrict false positive.
std::string timescale_name(int k) {
    std::string name = "T";
    name += std::to_string(k);
    return name;
}

// `2*I*dA/dT1 = ...`; the factor is dropped when it is 1 or the right-hand side vanishes.
std::string text_equation(const AmplitudeEquation& eq, const Derivation& d) {
    const std::string dd = "d" + eq.amplitude + "/d" + timescale_name(eq.timescale);
    const ex factor = factor_of(eq);
    if (eq.rhs.is_zero() || factor.is_equal(1)) return dd + " = " + format_plain_sum(eq.rhs, d, Style::text);
    std::string f = to_string(factor);
    if (GiNaC::is_a<GiNaC::add>(factor)) f = "(" + f + ")";
    // 2*I*w0, not GiNaC's (2*I)*w0, for a symbolic or irrational frequency.
    if (const auto c = complex_coefficient(factor)) f = to_string(*c) + "*" + to_string(factor / *c);
    return f + "*" + dd + " = " + format_plain_sum(factor * eq.rhs, d, Style::text);
}

std::string latex_equation(const AmplitudeEquation& eq, const Derivation& d) {
    const std::string k = std::to_string(eq.timescale);
    const std::string dd = "\\frac{\\partial " + amplitude_latex(d, eq.amplitude) + "}{\\partial T_" +
                           (k.size() == 1 ? k : "{" + k + "}") + "}";
    const ex factor = factor_of(eq);
    if (eq.rhs.is_zero() || factor.is_equal(1)) return dd + " &= " + format_plain_sum(eq.rhs, d, Style::latex);
    std::string f = to_latex(factor);
    if (GiNaC::is_a<GiNaC::add>(factor)) f = "\\left(" + f + "\\right)";
    if (const auto c = complex_coefficient(factor)) f = to_latex(*c) + " " + to_latex(factor / *c);
    return f + " " + dd + " &= " + format_plain_sum(factor * eq.rhs, d, Style::latex);
}

void text_section(std::ostringstream& os, const std::string& heading, const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    os << '\n' << heading << ":\n";
    for (const auto& l : lines) os << "  " << l << '\n';
}

void latex_block(std::ostringstream& os, const std::string& heading, const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    os << "% " << heading << "\n\\begin{equation*}\n\\begin{aligned}\n";
    for (std::size_t i = 0; i < lines.size(); ++i) os << lines[i] << (i + 1 < lines.size() ? " \\\\\n" : "\n");
    os << "\\end{aligned}\n\\end{equation*}\n";
}

std::vector<std::string> text_amplitude_lines(const Derivation& d) {
    std::vector<std::string> lines;
    for (const auto& eq : d.equations) lines.push_back(text_equation(eq, d));
    return lines;
}

std::vector<std::string> text_rotor_lines(const Derivation& d) {
    std::vector<std::string> lines;
    for (const auto& r : d.rotor_rates) lines.push_back(r.amplitude + " = " + format_plain_sum(r.expansion, d, Style::text));
    return lines;
}

std::vector<std::string> latex_amplitude_lines(const Derivation& d) {
    std::vector<std::string> lines;
    for (const auto& eq : d.equations) lines.push_back(latex_equation(eq, d));
    return lines;
}

std::vector<std::string> latex_rotor_lines(const Derivation& d) {
    std::vector<std::string> lines;
    for (const auto& r : d.rotor_rates) {
        // "Theta_T2(0)": a slow phase's rate at T = 0, written as its symbol prints.
        std::string name = r.amplitude;
        std::string at;
        if (name.size() > 3 && name.compare(name.size() - 3, 3, "(0)") == 0) {
            name.resize(name.size() - 3);
            at = "(0)";
        }
        lines.push_back(rate_latex(d, name) + at + " &= " + format_plain_sum(r.expansion, d, Style::latex));
    }
    return lines;
}

std::string header(const Derivation& d) { return d.title.empty() ? d.name : d.name + ": " + d.title; }

}  // namespace

namespace {

// Symbols without a TeX name of their own, renamed for printing only (GiNaC would print
// kappa4 as `kappa4`). Symbols whose TeX name was set are left alone.
ex with_tex_names(const ex& e) {
    GiNaC::exmap renames;
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        const auto& s = GiNaC::ex_to<GiNaC::symbol>(*it);
        const std::string current = s.get_TeX_name();
        if (current != s.get_name() && current != "\\" + s.get_name()) continue;  // set explicitly
        const std::string wanted = tex_symbol_name(s.get_name());
        if (wanted == current) continue;
        switch (s.get_domain()) {
            case GiNaC::domain::positive: renames[*it] = GiNaC::possymbol(s.get_name(), wanted); break;
            case GiNaC::domain::real: renames[*it] = GiNaC::realsymbol(s.get_name(), wanted); break;
            default: renames[*it] = GiNaC::symbol(s.get_name(), wanted); break;
        }
    }
    return renames.empty() ? e : e.subs(renames);
}

}  // namespace

std::string to_latex(const GiNaC::ex& e) {
    std::ostringstream os;
    os << GiNaC::latex << with_tex_names(e);
    // GiNaC pads products with blanks ("- A delta1", "i  T0"): collapse and trim them.
    std::string out;
    for (char c : os.str()) {
        if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
        out += c;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    if (out.rfind("- ", 0) == 0) out.erase(1, 1);
    return out;
}

std::string latex_standalone(const std::string& title, const std::string& body) {
    std::string escaped;
    for (char c : title) {
        switch (c) {
            case '&': case '%': case '$': case '#': case '_': case '{': case '}': escaped += '\\'; escaped += c; break;
            case '~': escaped += "\\textasciitilde{}"; break;
            case '^': escaped += "\\textasciicircum{}"; break;
            case '\\': escaped += "\\textbackslash{}"; break;
            case '\n': case '\r': escaped += ' '; break;  // a blank line would end \section*'s argument
            default: escaped += c;
        }
    }
    std::ostringstream os;
    os << "\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{amssymb}\n\\allowdisplaybreaks\n"
       << "\\begin{document}\n\\section*{" << escaped << "}\n"
       << body << "\\end{document}\n";
    return os.str();
}

namespace {

// Normal modes (leading: {modes: [...]}): "A: frequency 1, shape u = 1, v = 1".
std::vector<std::string> mode_lines(const Derivation& d, Style style) {
    std::vector<std::string> lines;
    for (const auto& m : d.modes) {
        std::string shape;
        for (const auto& [coordinate, component] : m.shape) {
            shape += (shape.empty() ? "" : style == Style::text ? ", " : ",\\ ") +
                     (style == Style::text ? coordinate + " = " + to_string(component) : latex_name(coordinate) + " = " + to_latex(component));
        }
        if (style == Style::text) {
            lines.push_back(m.amplitude + ": frequency " + to_string(m.frequency) + ", shape " + shape);
        } else {
            lines.push_back("\\omega_{" + amplitude_latex(d, m.amplitude) + "} &= " + to_latex(m.frequency) + ",\\quad \\text{shape } " + shape);
        }
    }
    return lines;
}

std::vector<std::string> physical_lines(const Derivation& d, Style style) {
    std::vector<std::string> lines;
    for (const auto& c : d.physical) {
        lines.push_back(style == Style::text ? c.unknown + " = " + format_harmonic_sum(c.value, d, Style::text)
                                             : latex_name(c.unknown) + " &= " + format_harmonic_sum(c.value, d, Style::latex));
    }
    return lines;
}

}  // namespace

std::string format_text_amplitude_equations(const Derivation& d) {
    std::ostringstream os;
    for (const auto& l : text_amplitude_lines(d)) os << l << '\n';
    for (const auto& l : text_rotor_lines(d)) os << l << '\n';
    return os.str();
}

std::string format_latex_amplitude_equations(const Derivation& d) {
    std::ostringstream os;
    std::vector<std::string> lines = latex_amplitude_lines(d);
    for (auto& l : latex_rotor_lines(d)) lines.push_back(std::move(l));
    latex_block(os, "Amplitude equations", lines);
    return os.str();
}

std::string format_text(const Derivation& d) {
    std::ostringstream os;
    os << header(d) << '\n';
    text_section(os, "Amplitude equations", text_amplitude_lines(d));
    text_section(os, "Rotor rates", text_rotor_lines(d));
    std::vector<std::string> lines;
    for (const auto& c : d.corrections) lines.push_back(c.unknown + " = " + format_harmonic_sum(c.value, d, Style::text));
    text_section(os, "Corrections", lines);
    lines.clear();
    for (const auto& [unknown, value] : d.leading_solutions) {
        lines.push_back(unknown + " = " + format_harmonic_sum(value, d, Style::text));
    }
    text_section(os, "Leading order", lines);
    text_section(os, "Normal modes", mode_lines(d, Style::text));
    text_section(os, "Physical coordinates (q = sum of mode shape times modal coordinate)", physical_lines(d, Style::text));
    text_section(os, "Warnings", d.warnings);
    return os.str();
}

std::string format_latex(const Derivation& d) {
    std::ostringstream os;
    os << "% " << header(d) << '\n';
    latex_block(os, "Amplitude equations", latex_amplitude_lines(d));
    latex_block(os, "Rotor rates", latex_rotor_lines(d));
    std::vector<std::string> lines;
    for (const auto& c : d.corrections) {
        lines.push_back(latex_name(c.unknown) + " &= " + format_harmonic_sum(c.value, d, Style::latex));
    }
    latex_block(os, "Corrections", lines);
    lines.clear();
    for (const auto& [unknown, value] : d.leading_solutions) {
        lines.push_back(latex_name(unknown) + " &= " + format_harmonic_sum(value, d, Style::latex));
    }
    latex_block(os, "Leading order", lines);
    latex_block(os, "Normal modes", mode_lines(d, Style::latex));
    latex_block(os, "Physical coordinates", physical_lines(d, Style::latex));
    return os.str();
}

nlohmann::json to_json(const Derivation& d) {
    nlohmann::json j;
    j["name"] = d.name;
    j["title"] = d.title;
    j["amplitude_equations"] = nlohmann::json::array();
    for (const auto& eq : d.equations) {
        j["amplitude_equations"].push_back(
            {{"amplitude", eq.amplitude}, {"timescale", timescale_name(eq.timescale)}, {"rhs", to_string(eq.rhs)}});
    }
    j["corrections"] = nlohmann::json::object();
    for (const auto& c : d.corrections) j["corrections"][c.unknown] = to_string(c.value);
    j["rotor_rates"] = nlohmann::json::object();
    for (const auto& r : d.rotor_rates) j["rotor_rates"][r.amplitude] = to_string(r.expansion);
    j["leading"] = nlohmann::json::object();
    for (const auto& [unknown, value] : d.leading_solutions) j["leading"][unknown] = to_string(value);
    if (!d.modes.empty()) {
        j["modes"] = nlohmann::json::array();
        for (const auto& m : d.modes) {
            nlohmann::json shape = nlohmann::json::object();
            for (const auto& [coordinate, component] : m.shape) shape[coordinate] = to_string(component);
            j["modes"].push_back({{"amplitude", m.amplitude}, {"frequency", to_string(m.frequency)}, {"shape", shape}});
        }
        j["physical"] = nlohmann::json::object();
        for (const auto& c : d.physical) j["physical"][c.unknown] = to_string(c.value);
    }
    // Hard forcing: the forced parts within `leading`, one per frequency and slow phase (the key
    // only when there is one, so that the output of other specs is unchanged).
    for (const auto& f : d.forced) {
        j["forced"].push_back({{"unknown", f.unknown},
                               {"coordinate", f.coordinate},
                               {"frequency", to_string(f.frequency)},
                               {"coefficient", to_string(f.coefficient)},
                               {"slow_phase", to_string(f.slow_phase)}});
    }
    j["orders"] = nlohmann::json::array();
    for (const auto& o : d.orders) {
        j["orders"].push_back({{"eps_power", to_string(o.eps_power)},
                               {"solved", o.solved},
                               {"checks", o.checks},
                               {"seconds", o.seconds}});
    }
    j["warnings"] = d.warnings;
    return j;
}

}  // namespace secular
