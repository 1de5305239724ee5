// Normal modes of the order-one linear part, and the spec rewritten in modal coordinates
// (symbolic/spec/normal_modes.h; docs/spec.md, "Normal modes").
#include "symbolic/spec/normal_modes.h"

#include "symbolic/algebra/frequencies.h"
#include "symbolic/engine/derivation.h"  // EngineError: the modal rewrite checks itself (exit 3)
#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

namespace secular::normal_modes {
namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::numeric;

// Arithmetic in F(sigma), sigma^2 = D, F the rational functions of the parameters: the field of
// the roots of one irreducible quadratic factor. Without a D (a linear factor) it is F itself.
// GiNaC's normal() would treat sqrt(D) as a fresh symbol and miss that sigma^2 = D, so shapes
// built from such a root would not simplify (nor a zero component be seen as zero).
class Field {
public:
    Field() = default;
    Field(GiNaC::symbol sigma, ex D) : sigma_(std::move(sigma)), D_(std::move(D)), quadratic_(true) {}

    // e as c0 + c1*sigma, c0 and c1 normal (c1 = 0 for a linear factor).
    [[nodiscard]] ex reduce(const ex& e) const {
        const ex n = GiNaC::normal(e);
        if (!quadratic_) return n;
        const ex num = mod(GiNaC::numer(n).expand());
        const ex den = mod(GiNaC::numer_denom(n).op(1).expand());
        const ex d0 = den.coeff(sigma_, 0);
        const ex d1 = den.coeff(sigma_, 1);
        const ex conj = d0 - d1 * sigma_;
        const ex norm = GiNaC::normal((d0 * d0 - d1 * d1 * D_).expand());
        if (norm.is_zero()) throw NoModes("a shape component divides by zero in the quadratic field (engine error)");
        const ex top = mod((num * conj).expand());
        return GiNaC::normal(top.coeff(sigma_, 0) / norm) + GiNaC::normal(top.coeff(sigma_, 1) / norm) * sigma_;
    }

    [[nodiscard]] ex value(const ex& reduced) const {
        return quadratic_ ? reduced.subs(sigma_ == GiNaC::sqrt(D_), GiNaC::subs_options::no_pattern) : reduced;
    }

private:
    [[nodiscard]] ex mod(const ex& p) const { return GiNaC::rem(p, GiNaC::pow(sigma_, 2) - D_, sigma_).expand(); }

    GiNaC::symbol sigma_{"sigma"};
    ex D_ = 0;
    bool quadratic_ = false;
};

// A root w^2 of the characteristic polynomial, with the field its shape lives in.
struct Root {
    ex value;   // exact
    ex in_field;  // the same, as an element of `field` (sigma for sqrt(D))
    Field field;
    double sample = 0;  // at the sample values of the parameters, to order the modes
};

double sample_of(const ex& e, const GiNaC::exmap& sample) {
    const ex v = GiNaC::evalf(e.subs(sample, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_real())
        throw NoModes("the frequency squared " + to_string(e) + " is not real");
    return GiNaC::ex_to<numeric>(v).to_double();
}

// sqrt(q) for a positive rational q as s*sqrt(t), t a square-free integer (GiNaC leaves sqrt(8)
// as it is, and the shapes read better with sqrt(2)): {s, t}. Square factors are sought up to
// 10^4 only; a larger one stays under the root (still exact).
std::pair<numeric, numeric> square_part(const numeric& q) {
    numeric m = q.numer() * q.denom();
    numeric s = 1;
    for (numeric p = 2; p * p <= m && p <= 10000; ++p) {
        while (GiNaC::irem(m, p * p).is_zero()) {
            m = GiNaC::iquo(m, p * p);
            s *= p;
        }
    }
    return {s / q.denom(), m};
}

std::vector<Root> roots_of(const matrix& S, const GiNaC::symbol& lambda, const GiNaC::exmap& sample) {
    ex p = GiNaC::numer(GiNaC::normal(S.charpoly(lambda))).expand();
    if (const ex lead = p.lcoeff(lambda); GiNaC::is_a<numeric>(lead) && GiNaC::ex_to<numeric>(lead).is_negative()) p = (-p).expand();
    const ex factored = GiNaC::factor(p);
    std::vector<ex> factors;
    if (GiNaC::is_a<GiNaC::mul>(factored)) {
        for (std::size_t i = 0; i < factored.nops(); ++i) factors.push_back(factored.op(i));
    } else {
        factors.push_back(factored);
    }
    std::vector<Root> roots;
    for (const ex& f : factors) {
        if (!f.has(lambda)) continue;
        if (GiNaC::is_a<GiNaC::power>(f)) {
            std::ostringstream os;
            os << "the modes are degenerate: the factor " << to_string(f.op(0)) << " of the characteristic polynomial in W = w^2, "
               << to_string(factored) << ", is repeated (multiplicity " << f.op(1)
               << "), so the shapes of its modes are not unique; choose a basis of them yourself and write the equations in it"
                  " (one oscillator per coordinate)";
            throw NoModes(os.str());
        }
        const ex& base = f;
        const int degree = base.degree(lambda);
        if (degree == 1) {
            const ex r = GiNaC::normal(-base.coeff(lambda, 0) / base.coeff(lambda, 1));
            roots.push_back({r, r, Field(), sample_of(r, sample)});
        } else if (degree == 2) {
            const ex a = base.coeff(lambda, 2);
            const ex b = base.coeff(lambda, 1);
            const ex c = base.coeff(lambda, 0);
            ex D = GiNaC::normal((b * b - 4 * a * c).expand());
            // sqrt(D) = scale*sqrt(D'), the rational square part of D's content taken out.
            ex scale = 1;
            const ex num = GiNaC::numer(D);
            const ex den = GiNaC::numer_denom(D).op(1);
            const numeric content = num.integer_content() / den.integer_content();
            if (content.is_positive()) {
                const auto [s, t] = square_part(content);
                scale = s;
                D = GiNaC::normal(D / (s * s));
            }
            GiNaC::symbol sigma("sigma");
            const Field field(sigma, D);
            for (int sign : {-1, 1}) {
                const ex r = (-b + sign * scale * GiNaC::sqrt(D)) / (2 * a);
                roots.push_back({r.expand(), field.reduce((-b + sign * scale * sigma) / (2 * a)), field, sample_of(r, sample)});
            }
        } else {
            const bool whole = factored.is_equal(base);
            throw NoModes("the frequencies have no closed form: the characteristic polynomial in W = w^2, " + to_string(factored) +
                          (whole ? "," : ", has the factor " + to_string(base) + " which,") + " of degree " + std::to_string(degree) +
                          ", does not factor over the rationals and the parameters");
        }
    }
    return roots;
}

// The determinant of M without row r and column c.
ex minor_det(const matrix& M, unsigned r, unsigned c) {
    const unsigned n = M.rows();
    if (n == 1) return 1;
    matrix m(n - 1, n - 1);
    for (unsigned i = 0, ii = 0; i < n; ++i) {
        if (i == r) continue;
        for (unsigned j = 0, jj = 0; j < n; ++j) {
            if (j == c) continue;
            m(ii, jj++) = M(i, j);
        }
        ++ii;
    }
    return m.determinant();
}

// The shape of a simple root: a non-zero column of adj(S - w^2 I), whose columns all lie in the
// kernel (M adj(M) = det(M) I = 0), scaled so that its first non-zero component is 1.
std::vector<ex> shape_of(const matrix& S, const GiNaC::symbol& lambda, const Root& root) {
    const unsigned n = S.rows();
    matrix M = S;
    for (unsigned i = 0; i < n; ++i) M(i, i) = S(i, i) - lambda;
    for (unsigned col = 0; col < n; ++col) {
        std::vector<ex> v(n);
        std::optional<unsigned> first;
        for (unsigned i = 0; i < n; ++i) {
            // adj(M)(i, col) = (-1)^(i+col) det(M without row col and column i)
            const ex entry = ((i + col) % 2 == 0 ? 1 : -1) * minor_det(M, col, i);
            v[i] = root.field.reduce(entry.subs(lambda == root.in_field, GiNaC::subs_options::no_pattern));
            if (!first && !v[i].is_zero()) first = i;
        }
        if (!first) continue;
        const ex scale = v[*first];
        std::vector<ex> out(n);
        for (unsigned i = 0; i < n; ++i) out[i] = root.field.value(root.field.reduce(v[i] / scale));
        return out;
    }
    throw NoModes("no mode shape for w^2 = " + to_string(root.value) + " (engine error: the adjugate vanishes)");
}

[[noreturn]] void refuse(const ModeRequest& request, const std::string& message) {
    throw InputError(request.where, "leading.modes: " + message);
}

// The expansion's powers of each coordinate must be the same: a mode mixes the coordinates,
// so its own expansion has the powers they share.
void check_expansions(const Spec& spec) {
    const auto powers = [](const Coordinate& c) {
        std::vector<numeric> p;
        for (const auto& term : c.expansion) p.push_back(term.power);
        return p;
    };
    const Coordinate& first = spec.coordinates.front();
    for (const auto& c : spec.coordinates) {
        if (powers(c) == powers(first)) continue;
        throw InputError(c.expansion_where, "normal modes (leading.modes) need the same expansion, the same powers of " + spec.small_name +
                                                ", for every coordinate, since a mode mixes them: " + c.name + " = " +
                                                c.expansion_text + " and " + first.name + " = " + first.expansion_text + " differ");
    }
}

// S = -d rhs/dq at rest and eps = 0, with the checks that make it the stiffness of normal modes.
matrix stiffness(const Spec& spec) {
    const std::size_t n = spec.coordinates.size();
    GiNaC::exmap rest;
    for (const auto& c : spec.coordinates) {
        rest[spec.symbols.at(c.name)] = 0;
        rest[spec.symbols.at(c.derivative_name)] = 0;
    }
    rest[spec.small()] = 0;
    const auto at_rest = [&](const ex& e, const Coordinate& c) {
        try {
            return GiNaC::normal(e.subs(rest, GiNaC::subs_options::no_pattern));
        } catch (const std::exception& err) {
            throw InputError(c.rhs_where, "normal modes: the order-one linear part of the equation for " + c.name +
                                              " cannot be taken at rest and " + spec.small_name + " = 0 (" + err.what() + ")");
        }
    };
    matrix S(static_cast<unsigned>(n), static_cast<unsigned>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const Coordinate& c = spec.coordinates[i];
        for (std::size_t j = 0; j < n; ++j) {
            const Coordinate& q = spec.coordinates[j];
            const ex k = -at_rest(c.rhs.diff(spec.symbols.at(q.name)), c);
            if (k.has(spec.time()))
                throw InputError(c.rhs_where, "normal modes: the order-one stiffness of " + c.name + " in " + q.name + ", " +
                                                  to_string(k) + ", depends on the time " + spec.time_name +
                                                  " (normal modes are those of a constant stiffness; scale the excitation by " +
                                                  spec.small_name + ")");
            S(static_cast<unsigned>(i), static_cast<unsigned>(j)) = k;
            const ex damping = at_rest(c.rhs.diff(spec.symbols.at(q.derivative_name)), c);
            if (!damping.is_zero())
                throw InputError(c.rhs_where, "normal modes: the equation for " + c.name + " has the order-one term " +
                                                  to_string(damping) + " in diff(" + q.name + "," + spec.time_name +
                                                  "): normal modes are those of the undamped system; scale damping and"
                                                  " gyroscopic terms by " + spec.small_name);
        }
    }
    return S;
}

// etaA, and its unknowns etaA0, etaA1, ...: no '_' before the digits, which LaTeX prints as a
// subscript (etaA_0).
std::string modal_coordinate(const std::string& amplitude) { return "eta" + amplitude; }

}  // namespace

Modes find_modes(const matrix& S, const std::vector<ex>& parameters) {
    GiNaC::exmap sample;
    for (const auto& p : parameters) sample[p] = 1;
    const GiNaC::symbol lambda("W");
    std::vector<Root> roots = roots_of(S, lambda, sample);
    std::stable_sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.sample < b.sample; });
    for (std::size_t j = 0; j < roots.size(); ++j) {
        if (!(roots[j].sample > 0))
            throw NoModes("the squared frequency w^2 = " + to_string(roots[j].value) +
                          " is not positive: the rest state is not a stable equilibrium of the order-one equations");
        if (j > 0 && roots[j].sample - roots[j - 1].sample < 1e-12 * roots[j].sample)
            throw NoModes("the squared frequencies " + to_string(roots[j - 1].value) + " and " + to_string(roots[j].value) +
                          " cannot be ordered (equal with the parameters at 1)");
    }
    Modes out;
    for (const auto& root : roots) {
        out.frequencies.push_back(GiNaC::sqrt(root.value));
        out.shapes.push_back(shape_of(S, lambda, root));
    }
    return out;
}

Spec modal_spec(Spec spec, const ModeRequest& request) {
    const std::size_t n = spec.coordinates.size();
    if (request.amplitudes.size() != n) {
        std::vector<std::string> names;
        for (const auto& c : spec.coordinates) names.push_back(c.name);
        std::string listed;
        for (std::size_t i = 0; i < names.size(); ++i) listed += (i == 0 ? "" : ", ") + names[i];
        refuse(request, "lists " + std::to_string(request.amplitudes.size()) + " amplitude" + (request.amplitudes.size() == 1 ? "" : "s") +
                            " for " + std::to_string(n) + " coordinates (" + listed + "): one mode per coordinate");
    }
    check_expansions(spec);
    const matrix S = stiffness(spec);
    std::vector<ex> parameters;
    for (const auto& p : spec.parameters) parameters.push_back(spec.symbols.at(p));
    Modes modes;
    try {
        modes = find_modes(S, parameters);
    } catch (const NoModes& e) {
        refuse(request, e.what());
    } catch (const std::exception& e) {  // GiNaC's, e.g. a pole of the stiffness at the sample values
        refuse(request, std::string("the normal modes cannot be computed: ") + e.what());
    }
    // The engine takes algebraic and symbolic frequencies (symbolic/algebra/frequencies.h) if they are
    // positive for every positive value of the parameters, as an oscillator's must be.
    for (auto& w : modes.frequencies) {
        if (auto why = positive_frequency(w, parameters)) refuse(request, "the frequency " + to_string(w) + " of a normal mode " + *why);
    }
    matrix Phi(static_cast<unsigned>(n), static_cast<unsigned>(n));
    for (unsigned i = 0; i < n; ++i)
        for (unsigned j = 0; j < n; ++j) Phi(i, j) = modes.shapes[j][i];
    const matrix inverse = Phi.inverse();

    NormalModes record;
    record.physical = spec.coordinates;
    record.where = request.where;
    const ex eps = spec.small();
    std::vector<ex> eta(n);
    std::vector<ex> eta_dot(n);
    for (std::size_t j = 0; j < n; ++j) {
        const std::string name = modal_coordinate(request.amplitudes[j]);
        eta[j] = spec.symbols.get(name, "\\eta_{" + request.amplitudes[j] + "}");
        eta_dot[j] = spec.symbols.get("diff(" + name + "," + spec.time_name + ")", "\\dot{\\eta}_{" + request.amplitudes[j] + "}");
    }
    GiNaC::exmap physical_of;
    for (std::size_t i = 0; i < n; ++i) {
        ex q = 0;
        ex q_dot = 0;
        for (std::size_t j = 0; j < n; ++j) {
            q += Phi(static_cast<unsigned>(i), static_cast<unsigned>(j)) * eta[j];
            q_dot += Phi(static_cast<unsigned>(i), static_cast<unsigned>(j)) * eta_dot[j];
        }
        physical_of[spec.symbols.at(spec.coordinates[i].name)] = q;
        physical_of[spec.symbols.at(spec.coordinates[i].derivative_name)] = q_dot;
    }
    std::vector<ex> rhs_physical(n);
    for (std::size_t i = 0; i < n; ++i) rhs_physical[i] = spec.coordinates[i].rhs.subs(physical_of, GiNaC::subs_options::no_pattern);

    std::vector<Coordinate> modal;
    std::vector<LeadingMode> leading;
    for (std::size_t j = 0; j < n; ++j) {
        const std::string& amplitude = request.amplitudes[j];
        Coordinate c;
        c.name = modal_coordinate(amplitude);
        c.derivative_name = "diff(" + c.name + "," + spec.time_name + ")";
        ex rhs = 0;
        std::optional<std::size_t> source;
        for (std::size_t i = 0; i < n; ++i) {
            const ex coefficient = inverse(static_cast<unsigned>(j), static_cast<unsigned>(i));
            if (coefficient.is_zero()) continue;
            if (!source) source = i;
            rhs += coefficient * rhs_physical[i];
        }
        c.rhs = rhs.expand();
        c.rhs_text = to_string(c.rhs);
        c.rhs_where = spec.coordinates[source.value_or(0)].rhs_where;
        ex expansion = 0;
        for (std::size_t k = 0; k < spec.coordinates.front().expansion.size(); ++k) {
            const numeric power = spec.coordinates.front().expansion[k].power;
            const std::string unknown = c.name + std::to_string(k);
            c.expansion.push_back({unknown, power});
            expansion += GiNaC::pow(eps, power) * GiNaC::realsymbol(unknown);
        }
        c.expansion_text = to_string(expansion);
        c.expansion_where = spec.coordinates[source.value_or(0)].expansion_where;
        LeadingMode mode;
        mode.unknown = c.expansion.front().unknown;
        mode.coordinate = c.name;
        mode.kind = ModeKind::oscillator;
        mode.frequency = modes.frequencies[j];
        mode.amplitude = amplitude;
        mode.where = j < request.amplitude_where.size() ? request.amplitude_where[j] : request.where;
        leading.push_back(mode);
        modal.push_back(std::move(c));
        record.modes.push_back({amplitude, modal.back().name, modes.frequencies[j], modes.shapes[j]});
        record.inverse.emplace_back();
        for (std::size_t i = 0; i < n; ++i) record.inverse.back().push_back(inverse(static_cast<unsigned>(j), static_cast<unsigned>(i)));
    }

    // Self-check: the modal equations' order-one linear part is diag(-w_j^2), undamped.
    GiNaC::exmap rest;
    for (std::size_t j = 0; j < n; ++j) {
        rest[eta[j]] = 0;
        rest[eta_dot[j]] = 0;
    }
    rest[eps] = 0;
    for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t k = 0; k < n; ++k) {
            const ex stiffness_jk = GiNaC::normal(-modal[j].rhs.diff(GiNaC::ex_to<GiNaC::symbol>(eta[k])).subs(rest, GiNaC::subs_options::no_pattern));
            const ex expected = j == k ? GiNaC::pow(modes.frequencies[j], 2) : ex(0);
            if (!GiNaC::normal(stiffness_jk - expected).is_zero())
                throw EngineError("normal modes: the modal equations are not diagonal at order one (the stiffness of " + modal[j].name +
                                  " in " + modal[k].name + " is " + to_string(stiffness_jk) + ", expected " + to_string(expected) + ")");
        }
    }

    // certify.initial stays physical: the numerics integrate the physical equations, and the
    // amplitudes' initial values are the projection eta(0) = Phi^-1 q(0) (codegen).
    spec.coordinates = std::move(modal);
    spec.leading = std::move(leading);
    spec.normal_modes = std::move(record);
    return spec;
}

}  // namespace secular::normal_modes
