// Claims about the order-by-order equations of an expansion (kind order_equation): the printed
// equation at one power of eps, or the printed equations with the expansion substituted, against
// the spec's equations expanded here, independently of the engine: each unknown of the expansion
// and its derivatives in the time scales are plain symbols, d/dt = sum eps^k d/dTk, and the
// residual q'' - rhs is a series in eps.
#include "verify/internal.h"

#include <algorithm>
#include <numeric>

namespace secular::verify_detail {

using GiNaC::ex;

namespace {

// One unknown's derivative: the unknown and the positions (in the spec's time scales) of the
// times it is differentiated by, sorted: {} is the unknown itself, {0, 2} d^2/dT0 dT2.
struct Derivative {
    std::string unknown;
    std::vector<std::size_t> alpha;
    ex symbol;
};

class Unknowns {
public:
    explicit Unknowns(Context& c) : c_(c) {
        for (const auto& T : c.derivation.timescales) times_.push_back(GiNaC::ex_to<GiNaC::symbol>(T).get_name());
        for (const auto& q : c.spec.coordinates) {
            for (const auto& term : q.expansion) {
                add(term.unknown, {});
                for (std::size_t k = 0; k < times_.size(); ++k) {
                    add(term.unknown, {k});
                    for (std::size_t l = k; l < times_.size(); ++l) add(term.unknown, {k, l});
                }
            }
        }
    }

    // The symbol of d^alpha Q, named as the claim parser names it (DIFF2__Y1__T0__T2).
    [[nodiscard]] ex get(const std::string& unknown, std::vector<std::size_t> alpha) const {
        std::sort(alpha.begin(), alpha.end());
        for (const auto& d : all_) {
            if (d.unknown == unknown && d.alpha == alpha) return d.symbol;
        }
        throw std::logic_error("no derivative symbol for " + unknown);
    }
    [[nodiscard]] const std::vector<Derivative>& all() const { return all_; }
    [[nodiscard]] const std::vector<std::string>& times() const { return times_; }
    [[nodiscard]] std::optional<std::size_t> time_position(const std::string& name) const {
        const auto it = std::find(times_.begin(), times_.end(), name);
        if (it == times_.end()) return std::nullopt;
        return static_cast<std::size_t>(it - times_.begin());
    }

private:
    void add(const std::string& unknown, const std::vector<std::size_t>& alpha) {
        std::string name = unknown;
        const std::string q = c_.pool.tex(unknown);
        if (alpha.size() == 1) {
            name = "DIFF1__" + unknown + "__" + times_[alpha[0]];
            c_.pool.set_display(name, "diff(" + unknown + "," + times_[alpha[0]] + ")", "\\frac{\\partial " + q + "}{\\partial " + c_.pool.tex(times_[alpha[0]]) + "}");
        }
        if (alpha.size() == 2 && alpha[1] == alpha[0]) {
            name = "DIFF2__" + unknown + "__" + times_[alpha[0]];
            c_.pool.set_display(name, "diff(" + unknown + "," + times_[alpha[0]] + ",2)",
                                "\\frac{\\partial^2 " + q + "}{\\partial " + c_.pool.tex(times_[alpha[0]]) + "^2}");
        }
        if (alpha.size() == 2 && alpha[1] != alpha[0]) {
            name = "DIFF2__" + unknown + "__" + times_[alpha[0]] + "__" + times_[alpha[1]];
            c_.pool.set_display(name, "diff(" + unknown + "," + times_[alpha[0]] + "," + times_[alpha[1]] + ")",
                                "\\frac{\\partial^2 " + q + "}{\\partial " + c_.pool.tex(times_[alpha[0]]) + "\\partial " + c_.pool.tex(times_[alpha[1]]) + "}");
        }
        all_.push_back({unknown, alpha, c_.pool.real(name)});
    }

    Context& c_;
    std::vector<std::string> times_;
    std::vector<Derivative> all_;
};

// A claim's derivative of an unknown with its times in the other order (diff(Y1, T2, T0)) is
// the same symbol as the one in time-scale order.
ex normalise_mixed(Context& c, const Unknowns& u, const std::vector<ClaimDerivative>& derivatives, const ex& e) {
    GiNaC::exmap m;
    for (const auto& d : derivatives) {
        if (d.second_time.empty()) continue;
        const auto i = u.time_position(d.time);
        const auto j = u.time_position(d.second_time);
        if (!i || !j) c.bad(c.claim.location, "diff(" + d.variable + ", " + d.time + ", " + d.second_time + "): both must be time scales of the spec");
        m[c.pool.real(d.placeholder)] = u.get(d.variable, {*i, *j});
    }
    return m.empty() ? e : e.subs(m, GiNaC::subs_options::no_pattern);
}

// The residual q'' - rhs of one coordinate with its expansion substituted, in mu (eps = mu^d).
ex residual(Context& c, const Unknowns& u, const Coordinate& coord, const ex& mu, int d) {
    const ex eps = GiNaC::pow(mu, d);
    const std::size_t n = u.times().size();
    auto series_of = [&](const Coordinate& q, int derivative) {
        ex sum = 0;
        for (const auto& term : q.expansion) {
            const ex scale = GiNaC::pow(eps, term.power);
            if (derivative == 0) sum += scale * u.get(term.unknown, {});
            for (std::size_t k = 0; k < n && derivative == 1; ++k) sum += scale * GiNaC::pow(eps, c.spec.timescales[k]) * u.get(term.unknown, {k});
            for (std::size_t k = 0; k < n && derivative == 2; ++k) {
                for (std::size_t l = 0; l < n; ++l) {
                    sum += scale * GiNaC::pow(eps, c.spec.timescales[k] + c.spec.timescales[l]) * u.get(term.unknown, {k, l});
                }
            }
        }
        return sum;
    };
    GiNaC::exmap m;
    for (const auto& q : c.spec.coordinates) {
        m[c.pool.real(q.name)] = series_of(q, 0);
        m[c.pool.canon(c.spec.symbols.at(q.derivative_name))] = series_of(q, 1);
    }
    m[c.pool.real(c.spec.time_name)] = c.pool.real(u.times().front());  // the explicit time is T0
    m[c.pool.real(c.spec.small_name)] = eps;
    const ex rhs = c.pool.canon(coord.rhs).subs(m, GiNaC::subs_options::no_pattern);
    return series_of(coord, 2) - rhs;
}

// The coefficients of mu^0 .. mu^top of e (a polynomial or a function of mu regular at 0).
std::vector<ex> coefficients(const ex& e, const ex& mu, int top) {
    const GiNaC::symbol& m = GiNaC::ex_to<GiNaC::symbol>(mu);
    const ex poly = e.has(mu) ? GiNaC::series_to_poly(e.series(m == 0, top + 1)).expand() : e.expand();
    std::vector<ex> out;
    for (int k = 0; k <= top; ++k) out.push_back(poly.coeff(m, k));
    if (poly.ldegree(m) < 0) throw ClaimMismatch("the expansion has negative powers of the small parameter");
    return out;
}

}  // namespace

ClaimVerdict check_order_equation(Context& c) {
    const bool single = c.claim.has("power");
    if (single == c.claim.has("through")) c.bad(c.claim.location, "order_equation: give either power (one order) or through (every order up to it)");
    const ClaimText& power_text = c.claim.text(single ? "power" : "through");
    const ex power_ex = c.parse(power_text);
    if (!GiNaC::is_a<GiNaC::numeric>(power_ex) || !GiNaC::ex_to<GiNaC::numeric>(power_ex).is_rational() ||
        GiNaC::ex_to<GiNaC::numeric>(power_ex).is_negative() || GiNaC::ex_to<GiNaC::numeric>(power_ex) > 20) {
        c.bad(power_text.where, "order_equation: the power of eps must be a rational number from 0 to 20, got '" + power_text.text + "'");
    }
    const GiNaC::numeric power = GiNaC::ex_to<GiNaC::numeric>(power_ex);
    const ClaimText& coord_text = c.claim.text("coordinate");
    const auto coord = std::find_if(c.spec.coordinates.begin(), c.spec.coordinates.end(), [&](const Coordinate& q) { return q.name == coord_text.text; });
    if (coord == c.spec.coordinates.end()) c.bad(coord_text.where, "order_equation: '" + coord_text.text + "' is not a coordinate of the spec");

    // eps = mu^d with every power of the expansion, and the claim's, integral in mu.
    int d = power.denom().to_int();
    for (const auto& q : c.spec.coordinates) {
        for (const auto& term : q.expansion) d = std::lcm(d, term.power.denom().to_int());
    }
    const GiNaC::possymbol mu("mu__order");
    const int top = (power * d).to_int();
    const Unknowns u(c);

    // What the earlier orders make vanish (X1 = 0, dB/dT1 = 0 so diff(Y1,T1) = 0): the
    // derivative and all its further derivatives.
    GiNaC::exmap vanish;
    std::vector<std::string> vanishing_text;
    if (const ClaimField* f = c.claim.field("vanishing")) {
        const auto items = f->shape == ClaimField::Shape::list ? f->list : std::vector<ClaimText>{f->scalar};
        for (const auto& item : items) {
            std::vector<ClaimDerivative> ds;
            const ex e = normalise_mixed(c, u, ds, c.parse(item, &ds));
            const auto hit = std::find_if(u.all().begin(), u.all().end(), [&](const Derivative& x) { return x.symbol.is_equal(e); });
            if (hit == u.all().end()) c.bad(item.where, "vanishing: '" + item.text + "' is not an unknown of the expansion or its derivative in a time scale");
            for (const auto& x : u.all()) {
                if (x.unknown == hit->unknown && std::includes(x.alpha.begin(), x.alpha.end(), hit->alpha.begin(), hit->alpha.end())) vanish[x.symbol] = 0;
            }
            vanishing_text.push_back(item.text + " = 0");
        }
    }
    auto reduced = [&](const ex& e) { return vanish.empty() ? e : e.subs(vanish, GiNaC::subs_options::no_pattern); };

    const std::vector<ex> derived = coefficients(reduced(residual(c, u, *coord, mu, d)), mu, top);
    // The printed equation(s): lhs - rhs, eps = mu^d.
    if (c.claim.statement.size() != 1) c.bad(c.claim.location, "order_equation: one equation per claim");
    const ClaimText& st = c.claim.statement.front();
    const auto rel = c.relation(st);
    if (rel.parts.size() != 2 || rel.ops.front() != "=") c.bad(st.where, "order_equation: a statement reads 'lhs = rhs'");
    ex printed = normalise_mixed(c, u, rel.derivatives, c.with_definitions(rel.parts[0] - rel.parts[1]));
    printed = reduced(printed.subs(c.pool.real(c.spec.small_name) == GiNaC::pow(mu, d), GiNaC::subs_options::no_pattern));
    const bool printed_has_eps = printed.has(mu);
    if (single && printed_has_eps) c.bad(c.claim.location, "order_equation: the equation at one power of eps cannot contain eps (use through: for a series)");
    const std::vector<ex> stated = single ? std::vector<ex>{} : coefficients(printed, mu, top);

    auto eps_power = [&](int k) { return c.text(GiNaC::numeric(k, d)); };
    auto same_equation = [&](const ex& a, const ex& b) {
        // The same equation, whichever side is written first.
        return test_equal(a, b, c.pool, c.sampler).zero || test_equal(a, -b, c.pool, c.sampler).zero;
    };
    std::vector<std::string> diffs;
    std::string shown, shown_latex;
    const std::string under = vanishing_text.empty() ? "" : ", with " + join(vanishing_text, ", ") + " from the earlier orders";
    if (single) {
        const ex& e = derived.back();
        shown = "eps^" + eps_power(top) + ": " + c.text(tidy(e)) + " = 0";
        shown_latex = c.latex(tidy(e)) + " = 0";
        if (!same_equation(printed, e)) diffs.push_back("printed - derived = " + c.text(tidy((printed - e).expand())) + " (or, sides exchanged, " + c.text(tidy((printed + e).expand())) + ")");
    } else {
        std::vector<std::string> parts, parts_latex, opposite;
        for (int k = 0; k <= top; ++k) {
            if (derived[k].is_zero() && stated[k].is_zero()) continue;
            parts.push_back("eps^" + eps_power(k) + ": " + c.text(tidy(derived[k])) + " = 0");
            parts_latex.push_back("\\varepsilon^{" + c.latex(GiNaC::numeric(k, d)) + "}: " + c.latex(tidy(derived[k])) + " = 0");
            if (!test_equal(stated[k], derived[k], c.pool, c.sampler).zero) {
                diffs.push_back("at eps^" + eps_power(k) + ": printed - derived = " + c.text(tidy((stated[k] - derived[k]).expand())));
            }
            if (!test_equal(stated[k], -derived[k], c.pool, c.sampler).zero) opposite.push_back(eps_power(k));
        }
        if (opposite.empty()) diffs.clear();  // the same equations with the sides exchanged
        shown = join(parts, "; ");
        shown_latex = join(parts_latex, " \\\\ ");
    }
    const std::string how = "the spec's equation for " + coord->name + " with its expansion substituted and d/d" + c.spec.time_name +
                            " = sum eps^k d/dTk, " + (single ? "at eps^" + eps_power(top) : "through eps^" + eps_power(top)) + under;
    if (diffs.empty()) return make_verdict(c, Verdict::holds, shown, shown_latex, how + ".");
    return make_verdict(c, Verdict::fails, shown, shown_latex, join(diffs, "; ") + " (" + how + ").");
}

}  // namespace secular::verify_detail
