#include "symbolic/engine/order_equations.h"

#include "symbolic/engine/derivation.h"
#include "symbolic/algebra/frequencies.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/harmonics.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <sstream>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// The coefficients of mu^0 .. mu^top of an expression polynomial in mu (sums, products and
// non-negative integer powers of sums with mu in them), each expanded: a truncated product
// at every step, so that nothing above mu^top is ever formed. GiNaC's series() on the same
// polynomial expanded every intermediate coefficient again and again: the free Duffing
// oscillator to eps^25 spent most of its minute there, before the first order (issue 13).
// Returns nullopt for anything else (the caller falls back to series()).
std::optional<std::vector<ex>> truncated_coefficients(const ex& e, const ex& mu, int top, const GiNaC::lst& order_one);

// The Taylor coefficients f^(k)(a0)/k!, k = 0, 1, 2, ... in turn, of f = sinh, cosh, tanh, log
// or x^n (n rational, not a natural number) about a0 (not 0 for log and x^n), for the call or
// power `f`.
class TaylorCoefficients {
public:
    TaylorCoefficients(const ex& f, const ex& a0) : f_(f), a0_(a0) {}

    ex operator()(int k) {
        const numeric kf = numeric(k);
        if (k > 0) factorial_ *= kf;
        if (GiNaC::is_a<GiNaC::power>(f_)) {  // binomial(n, k) a0^(n-k)
            const numeric n = GiNaC::ex_to<numeric>(f_.op(1));
            if (k > 0) binomial_ = binomial_ * (n - kf + 1) / kf;
            return binomial_ * pow(a0_, n - kf);
        }
        if (is_function(f_, "sinh")) return (k % 2 == 0 ? sinh(a0_) : cosh(a0_)) / factorial_;
        if (is_function(f_, "cosh")) return (k % 2 == 0 ? cosh(a0_) : sinh(a0_)) / factorial_;
        if (is_function(f_, "log")) return k == 0 ? log(a0_) : ex(numeric(k % 2 == 0 ? -1 : 1) / kf) / pow(a0_, k);
        // tanh: its k-th derivative is a polynomial p_k(tanh), p_0 = T, p_(k+1) = p_k'(T) (1 - T^2).
        if (k > 0) tanh_derivative_ = (tanh_derivative_.diff(tanh_symbol_) * (1 - pow(tanh_symbol_, 2))).expand();
        return tanh_derivative_.subs(tanh_symbol_ == tanh(a0_)) / factorial_;
    }

    static bool handles(const ex& e) {
        if (GiNaC::is_a<GiNaC::power>(e)) {
            if (!GiNaC::is_a<numeric>(e.op(1))) return false;
            const numeric n = GiNaC::ex_to<numeric>(e.op(1));
            return n.is_rational() && !n.is_nonneg_integer();
        }
        return is_function(e, "sinh") || is_function(e, "cosh") || is_function(e, "tanh") || is_function(e, "log");
    }

private:
    ex f_;
    ex a0_;
    numeric factorial_ = 1;
    numeric binomial_ = 1;
    GiNaC::symbol tanh_symbol_{"T"};
    ex tanh_derivative_ = tanh_symbol_;
};

// The product of two coefficient lists, truncated and expanded.
std::vector<ex> truncated_product(const std::vector<ex>& a, const std::vector<ex>& b) {
    const std::size_t size = a.size();
    std::vector<ex> c(size, ex(0));
    for (std::size_t i = 0; i < size; ++i) {
        if (a[i].is_zero()) continue;
        for (std::size_t j = 0; i + j < size; ++j) {
            if (!b[j].is_zero()) c[i + j] += a[i] * b[j];
        }
    }
    for (auto& x : c) x = x.expand();
    return c;
}

std::optional<std::vector<ex>> truncated_coefficients(const ex& e, const ex& mu, int top, const GiNaC::lst& order_one) {
    const auto size = static_cast<std::size_t>(top + 1);
    std::vector<ex> out(size, ex(0));
    if (!e.has(mu)) {
        out[0] = e.expand();
        return out;
    }
    if (e.is_equal(mu)) {
        if (top >= 1) out[1] = 1;
        return out;
    }
    const auto times = truncated_product;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        for (std::size_t k = 0; k < e.nops(); ++k) {
            const auto part = truncated_coefficients(e.op(k), mu, top, order_one);
            if (!part) return std::nullopt;
            for (std::size_t i = 0; i < size; ++i) out[i] += (*part)[i];
        }
        for (auto& x : out) x = x.expand();
        return out;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        out[0] = 1;
        for (std::size_t k = 0; k < e.nops(); ++k) {
            const auto part = truncated_coefficients(e.op(k), mu, top, order_one);
            if (!part) return std::nullopt;
            out = times(out, *part);
        }
        return out;
    }
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) && !TaylorCoefficients::handles(e)) {
        const numeric n = GiNaC::ex_to<numeric>(e.op(1));
        if (!n.is_pos_integer() || !n.is_integer() || n > 1000) return std::nullopt;
        if (e.op(0).is_equal(mu)) {
            if (n.to_int() <= top) out[static_cast<std::size_t>(n.to_int())] = 1;
            return out;
        }
        auto base = truncated_coefficients(e.op(0), mu, top, order_one);
        if (!base) return std::nullopt;
        // Powering by squaring, each product truncated.
        out[0] = 1;
        for (int k = n.to_int(); k > 0; k >>= 1) {
            if ((k & 1) != 0) out = times(out, *base);
            if (k > 1) *base = times(*base, *base);
        }
        return out;
    }
    // sin, cos, exp of a0 + r(mu), r(0) = 0: through the powers of r, which vanish beyond
    // mu^top after at most top products (the sliding dimer's sin(x) to eps^40 did not end).
    const bool is_sin = GiNaC::is_the_function<GiNaC::sin_SERIAL>(e);
    const bool is_cos = GiNaC::is_the_function<GiNaC::cos_SERIAL>(e);
    const bool is_exp = GiNaC::is_the_function<GiNaC::exp_SERIAL>(e);
    if (is_sin || is_cos || is_exp) {
        const auto arg = truncated_coefficients(e.op(0), mu, top, order_one);
        if (!arg) return std::nullopt;
        const ex a0 = (*arg)[0];
        std::vector<ex> r = *arg;
        r[0] = 0;
        std::vector<ex> even(size, ex(0));  // sum of (-1)^k r^2k/(2k)! (exp: of r^k/k!, in `even` alone)
        std::vector<ex> odd(size, ex(0));   // sum of (-1)^k r^(2k+1)/(2k+1)!
        std::vector<ex> power(size, ex(0));
        power[0] = 1;
        numeric factorial = 1;
        for (int k = 0; k <= top; ++k) {
            if (k > 0) {
                power = times(power, r);
                factorial *= k;
            }
            if (std::all_of(power.begin(), power.end(), [](const ex& x) { return x.is_zero(); })) break;
            const int sign = is_exp ? 1 : (k / 2) % 2 == 0 ? 1 : -1;
            auto& target = is_exp || k % 2 == 0 ? even : odd;
            for (std::size_t i = 0; i < size; ++i) target[i] += sign * power[i] / factorial;
        }
        for (std::size_t i = 0; i < size; ++i) {
            if (is_sin) out[i] = (sin(a0) * even[i] + cos(a0) * odd[i]).expand();
            if (is_cos) out[i] = (cos(a0) * even[i] - sin(a0) * odd[i]).expand();
            if (is_exp) out[i] = (exp(a0) * even[i]).expand();
        }
        return out;
    }
    // sinh, cosh, tanh, log and the other powers (1/(1+u), sqrt(1+u^2)) of a0 + r(mu): their
    // Taylor series about a0, through the powers of r as above. Where a0 is 0 (log(u), 1/u of a
    // small u: no series) or has an order-one coordinate in it, series() judges, as before.
    if (TaylorCoefficients::handles(e)) {
        if (GiNaC::is_a<GiNaC::power>(e) && e.op(0).is_equal(mu)) return std::nullopt;  // eps^(-1): a pure power, the series' own
        const auto arg = truncated_coefficients(e.op(0), mu, top, order_one);
        if (!arg) return std::nullopt;
        const ex a0 = (*arg)[0];
        const bool singular_at_zero = GiNaC::is_a<GiNaC::power>(e) || is_function(e, "log");
        if ((singular_at_zero && a0.is_zero()) || std::any_of(order_one.begin(), order_one.end(), [&](const ex& s) { return a0.has(s); }))
            return std::nullopt;
        std::vector<ex> r = *arg;
        r[0] = 0;
        TaylorCoefficients coefficient(e, a0);
        std::vector<ex> power(size, ex(0));
        power[0] = 1;
        for (int k = 0; k <= top; ++k) {
            if (k > 0) power = times(power, r);
            if (std::all_of(power.begin(), power.end(), [](const ex& x) { return x.is_zero(); })) break;
            const ex c = coefficient(k);
            for (std::size_t i = 0; i < size; ++i) out[i] += c * power[i];
        }
        for (auto& x : out) x = x.expand();
        return out;
    }
    return std::nullopt;
}

// A negative power of a quantity that vanishes with mu (y^(-100) with y = eps*Y1), if any: a
// term of negative order, found before the series that GiNaC would compute first, whose cost
// grows with the exponent (minutes at -100, where -10 took a moment).
std::optional<ex> negative_power_of_small(const ex& e, const ex& mu) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::power>(*it) || !GiNaC::is_a<numeric>(it->op(1))) continue;
        // Pure powers of mu are the series' to judge: u^3/eps is of order sqrt(eps) for u = sqrt(eps)*u0.
        if (!GiNaC::ex_to<numeric>(it->op(1)).is_negative() || it->op(0).is_equal(mu)) continue;
        try {
            if (it->op(0).subs(mu == 0).normal().is_zero()) return *it;
        } catch (const std::exception&) {  // the base itself has a pole at mu = 0: the series judges
        }
    }
    return std::nullopt;
}

// A log in the spec's right-hand side whose argument vanishes with mu once the expansion is
// substituted (log(u) with u = eps*u1): log has no Taylor series about 0.
std::optional<ex> log_of_small(const ex& rhs, const GiNaC::exmap& coordinate_subs, const ex& mu) {
    for (auto it = rhs.preorder_begin(); it != rhs.preorder_end(); ++it) {
        if (!is_function(*it, "log")) continue;
        try {
            if (it->op(0).subs(coordinate_subs, GiNaC::subs_options::no_pattern).subs(mu == 0).normal().is_zero()) return *it;
        } catch (const std::exception&) {  // a pole at mu = 0 (log(1/u)): the negative power is reported
        }
    }
    return std::nullopt;
}

bool is_trig(const ex& e) { return is_function(e, "sin") || is_function(e, "cos"); }

// exp(I*phase) as a harmonic: cos and sin through it.
ex trig_from_phase(const ex& trig, const ex& phasor) {
    if (is_function(trig, "sin")) return (phasor - 1 / phasor) / (2 * GiNaC::I);
    return (phasor + 1 / phasor) / 2;
}

// Collects the order-one frequencies of the explicit forcing (sin/cos of c*t + b), with the
// place of each: numbers or expressions of the parameters.
void forcing_frequencies(const Coordinate& coord, const Spec& spec, std::vector<ex>& out, std::vector<SourceLocation>& where) {
    const auto t = spec.time();
    const auto eps = spec.small();
    for (GiNaC::const_preorder_iterator it = coord.rhs.preorder_begin(); it != coord.rhs.preorder_end(); ++it) {
        if (!is_trig(*it) || !it->op(0).has(t)) continue;
        ex c;
        ex b;
        if (!linear_in(it->op(0), t, c, b)) {
            throw InputError(coord.rhs_where, "the forcing " + to_string(*it) + " in the equation for " + coord.name +
                                                  " is not periodic in " + spec.time_name +
                                                  " (its argument must be linear in " + spec.time_name + ")");
        }
        const ex c0 = c.subs(eps == 0);
        bool parameters_only = !c0.has(eps);
        for (const auto& q : spec.coordinates) {
            parameters_only = parameters_only && !c0.has(spec.symbols.at(q.name)) && !c0.has(spec.symbols.at(q.derivative_name));
        }
        if (!parameters_only) {
            throw InputError(coord.rhs_where, "the forcing frequency " + to_string(c0) + " of " + to_string(*it) +
                                                  " in the equation for " + coord.name +
                                                  " must be a number or an expression of the parameters at order one");
        }
        out.push_back(c0.expand());
        where.push_back(coord.rhs_where);
    }
}

// Rewrites sin/cos of the explicit time as harmonics in z with slow phase factors:
// cos((w0 + eps*w1)*t) -> (prod z_j^n_j exp(I*w1*T1) + c.c.)/2, w0 = sum n_j wb_j.
class TimeToHarmonics : public GiNaC::map_function {
public:
    TimeToHarmonics(const Spec& spec, const Coordinate& coord, const Scales& scales)
        : spec_(spec), coord_(coord), scales_(scales) {}

    ex operator()(const ex& e) override {
        const auto t = spec_.time();
        if (!e.has(t)) return e;
        if (!is_trig(e)) return e.map(*this);
        ex c;
        ex b;
        linear_in(e.op(0), t, c, b);  // checked by forcing_frequencies
        for (const auto& q : spec_.coordinates) {
            if (b.has(spec_.symbols.at(q.name)) || b.has(spec_.symbols.at(q.derivative_name))) {
                throw InputError(coord_.rhs_where, "the forcing " + to_string(e) + " in the equation for " + coord_.name +
                                                       " mixes the time with a coordinate; write it as a product");
            }
        }
        const auto eps = spec_.small();
        const ex cc = c.expand();
        const ex c0 = cc.subs(eps == 0);
        ex slow = b;
        ex remainder = cc - c0;
        const int degree = remainder.degree(eps);
        for (int k = 1; k <= degree; ++k) {
            const ex ck = remainder.coeff(eps, k);
            if (ck.is_zero()) continue;
            const int pos = scales_.position_of(k);
            if (pos < 0) {
                throw InputError(coord_.rhs_where, "the forcing " + to_string(e) + " is detuned at order " + spec_.small_name +
                                                       "^" + std::to_string(k) + ", which needs the time scale T" +
                                                       std::to_string(k) + " in `timescales`");
            }
            slow += ck * scales_.T[static_cast<std::size_t>(pos)];
        }
        remainder = (remainder - [&] {
                        ex s = 0;
                        for (int k = 1; k <= degree; ++k) s += remainder.coeff(eps, k) * pow(eps, k);
                        return s;
                    }())
                        .expand();
        if (!remainder.is_zero() || slow.has(eps)) {
            throw InputError(coord_.rhs_where, "the forcing frequency of " + to_string(e) +
                                                   " must be a polynomial in " + spec_.small_name);
        }
        const auto* n = scales_.exponents_of(c0);
        if (n == nullptr) throw EngineError("the forcing frequency " + to_string(c0) + " was not met by make_scales");
        ex phasor = exp(GiNaC::I * slow);
        for (std::size_t j = 0; j < n->size(); ++j) {
            // The forcing's own harmonic may go past the millionth (a forcing at 1.000001 times the
            // frequency: a warning, not a refusal); only a machine integer is required.
            const numeric& nj = (*n)[j];
            const int k = nj.is_integer() && GiNaC::abs(nj) <= 1000000000 ? nj.to_int()
                                                                          : harmonic_number(nj, "the forcing frequency " + to_string(c0), coord_.rhs_where);
            phasor *= pow(scales_.z[j], k);
        }
        return trig_from_phase(e, phasor);
    }

private:
    const Spec& spec_;
    const Coordinate& coord_;
    const Scales& scales_;
};

// Rewrites sin/cos of integer multiples of a rotor phase X0 = A0*T0 + v as harmonics:
// exp(I*m*X0) = exp(I*m*v) prod z_j^(m*z_power_j) P^m.
class RotorToHarmonics : public GiNaC::map_function {
public:
    RotorToHarmonics(const std::vector<std::pair<ex, const RotorSymbols*>>& rotors, const Scales& scales,
                     const Coordinate& coord)
        : rotors_(rotors), scales_(scales), coord_(coord) {}

    ex operator()(const ex& e) override {
        bool any = false;
        for (const auto& [x0, rot] : rotors_) any = any || e.has(x0);
        if (!any) return e;
        if (!is_trig(e)) {
            if (GiNaC::is_a<GiNaC::function>(e)) {
                throw InputError(coord_.rhs_where, "a rotor coordinate enters " + to_string(e) + " in the equation for " +
                                                       coord_.name + "; only sin and cos of integer multiples of a "
                                                       "rotor phase are periodic");
            }
            return e.map(*this);
        }
        ex phasor = 1;
        ex rest = e.op(0).expand();
        for (const auto& [x0, rot] : rotors_) {
            ex m;
            ex b;
            if (!linear_in(rest, GiNaC::ex_to<GiNaC::symbol>(x0), m, b) || !GiNaC::is_a<numeric>(m) ||
                !GiNaC::ex_to<numeric>(m).is_integer()) {
                throw InputError(coord_.rhs_where, "in the equation for " + coord_.name + ", " + to_string(e) +
                                                       " is not a sin or cos of an integer multiple of the rotor phase");
            }
            const int mi = GiNaC::ex_to<numeric>(m).to_int();
            const ex slow = rot->slow_phase ? exp(GiNaC::I * mi * rot->phase) : pow(rot->drift, mi);
            phasor *= exp(GiNaC::I * mi * rot->offset) * slow;
            for (std::size_t j = 0; j < scales_.z.size(); ++j) phasor *= pow(scales_.z[j], mi * rot->z_power[j]);
            rest = b;
        }
        phasor *= exp(GiNaC::I * rest);
        return trig_from_phase(e, phasor);
    }

private:
    const std::vector<std::pair<ex, const RotorSymbols*>>& rotors_;
    const Scales& scales_;
    const Coordinate& coord_;
};

}  // namespace

void Placeholders::set_names(std::vector<std::string> names, std::vector<int> timescales) {
    names_ = std::move(names);
    timescales_ = std::move(timescales);
}

ex Placeholders::get(std::size_t unknown, const std::vector<int>& alpha) {
    auto key = std::make_pair(unknown, alpha);
    if (auto it = index_.find(key); it != index_.end()) return entries_[it->second].symbol;
    std::string label = names_[unknown];
    std::string sep = "_";
    for (std::size_t p = 0; p < alpha.size(); ++p) {
        for (int n = 0; n < alpha[p]; ++n) {
            label += sep + "T" + std::to_string(timescales_[p]);
            sep = "";
        }
    }
    entries_.push_back({unknown, alpha, GiNaC::realsymbol(label)});
    index_.emplace(std::move(key), entries_.size() - 1);
    by_symbol_.emplace(entries_.back().symbol, entries_.size() - 1);
    return entries_.back().symbol;
}

std::vector<std::size_t> Placeholders::entries_in(const ex& e) const { return indices_in(e, by_symbol_); }

ex Placeholders::find(std::size_t unknown, const std::vector<int>& alpha) const {
    auto it = index_.find(std::make_pair(unknown, alpha));
    return it == index_.end() ? ex(0) : ex(entries_[it->second].symbol);
}

int harmonic_number(const GiNaC::numeric& ratio, const std::string& what, const SourceLocation& where) {
    // Harmonics are exponents of z = exp(I w_b T0) in machine integers; a ratio beyond a
    // million is no weakly nonlinear oscillator the engine can expand (and would overflow).
    if (!ratio.is_integer() || GiNaC::abs(ratio) > 1000000) {
        throw ExpansionError(where, what + " is " + to_string(ratio) + " times the base frequency " +
                                        "(the greatest common divisor of the spec's frequencies, forcing frequencies included): "
                                        "harmonics beyond the millionth are not supported");
    }
    return ratio.to_int();
}

Scales make_scales(const Spec& spec) {
    Scales scales;
    numeric d = 1;
    for (const auto& c : spec.coordinates) {
        for (const auto& term : c.expansion) d = lcm(d, term.power.denom());
    }
    scales.d = d.to_int();
    scales.timescales = spec.timescales;
    for (int k : spec.timescales) {
        scales.T.emplace_back("T" + std::to_string(k), "T_{" + std::to_string(k) + "}");
    }
    // Every frequency with the place a refusal names: leading oscillators, rotor rates, forcing.
    std::vector<ex> freqs;
    std::vector<SourceLocation> freq_where;
    std::vector<SourceLocation> rotor_where;
    for (const auto& mode : spec.leading) {
        if (mode.kind == ModeKind::oscillator) {
            freqs.push_back(mode.frequency);
            freq_where.push_back(mode.where);
            continue;
        }
        RotorSymbols rot;
        rot.amplitude = mode.amplitude;
        rot.rate = GiNaC::realsymbol(mode.amplitude);
        rot.drift = GiNaC::realsymbol("P_" + mode.amplitude);
        rot.offset = 0;
        if (!mode.phase.empty()) {
            rot.slow_phase = true;
            rot.phase = GiNaC::realsymbol(mode.phase);
        }
        if (mode.initial) {
            rot.has_rate = true;
            rot.r0 = GiNaC::ex_to<numeric>(mode.initial->rate);
            rot.offset = mode.initial->value;
            freqs.push_back(rot.r0);
            freq_where.push_back(mode.where);
        }
        scales.rotors.push_back(rot);
        rotor_where.push_back(mode.where);
    }
    for (const auto& c : spec.coordinates) forcing_frequencies(c, spec, freqs, freq_where);
    // The parameters as the frequencies hold them (the engine may hold positive ones: derive()).
    std::vector<ex> parameters;
    for (const auto& f : freqs) {
        for (auto it = f.preorder_begin(); it != f.preorder_end(); ++it) {
            if (GiNaC::is_a<GiNaC::symbol>(*it) && std::none_of(parameters.begin(), parameters.end(), [&](const ex& q) { return q.is_equal(*it); }))
                parameters.push_back(*it);
        }
    }
    FrequencyBasis basis;
    try {
        basis = frequency_basis(freqs, parameters);
    } catch (const FrequencyError& e) {
        throw InputError(freq_where.at(e.index()), e.what());
    }
    scales.wb = basis.generators;
    for (std::size_t j = 0; j < scales.wb.size(); ++j) scales.z.emplace_back(j == 0 ? std::string("z") : "z" + std::to_string(j));
    for (std::size_t i = 0; i < freqs.size(); ++i) scales.exponents.emplace_back(freqs[i], basis.exponents[i]);
    for (std::size_t r = 0; r < scales.rotors.size(); ++r) {
        auto& rot = scales.rotors[r];
        const auto* n = rot.has_rate ? scales.exponents_of(rot.r0) : nullptr;
        for (std::size_t j = 0; j < scales.wb.size(); ++j) {
            rot.z_power.push_back(n == nullptr ? 0 : harmonic_number((*n)[j], "the rotor rate " + to_string(rot.r0), rotor_where[r]));
        }
    }
    return scales;
}

OrderEquations expand_orders(const Spec& spec, const Scales& scales) {
    OrderEquations out;
    std::vector<std::string> names;
    for (std::size_t c = 0; c < spec.coordinates.size(); ++c) {
        const auto& coord = spec.coordinates[c];
        for (std::size_t j = 0; j < coord.expansion.size(); ++j) {
            const numeric m = coord.expansion[j].power * scales.d;
            out.unknowns.push_back({coord.expansion[j].unknown, c, m.to_int(), j == 0});
            names.push_back(coord.expansion[j].unknown);
            out.max_order = std::max(out.max_order, m.to_int());
        }
    }
    out.placeholders.set_names(names, scales.timescales);

    const std::size_t npos = scales.timescales.size();
    const int top = out.max_order;
    auto unit = [&](std::size_t p) {
        std::vector<int> a(npos, 0);
        a[p] = 1;
        return a;
    };

    // The expansion of each coordinate and of its time derivative, truncated at mu^top.
    GiNaC::exmap coordinate_subs;
    std::vector<ex> second_derivative(spec.coordinates.size(), 0);
    for (std::size_t i = 0; i < out.unknowns.size(); ++i) {
        const auto& u = out.unknowns[i];
        const auto& coord = spec.coordinates[u.coordinate];
        ex& q = coordinate_subs[spec.symbols.at(coord.name)];
        ex& qdot = coordinate_subs[spec.symbols.at(coord.derivative_name)];
        q += pow(scales.mu, u.order) * out.placeholders.get(i, std::vector<int>(npos, 0));
        for (std::size_t p = 0; p < npos; ++p) {
            const int mp = u.order + scales.d * scales.timescales[p];
            if (mp <= top) qdot += pow(scales.mu, mp) * out.placeholders.get(i, unit(p));
            for (std::size_t p2 = 0; p2 < npos; ++p2) {
                const int mpp = mp + scales.d * scales.timescales[p2];
                if (mpp > top) continue;
                auto alpha = unit(p);
                alpha[p2] += 1;
                second_derivative[u.coordinate] += pow(scales.mu, mpp) * out.placeholders.get(i, alpha);
            }
        }
    }
    coordinate_subs[spec.small()] = pow(scales.mu, scales.d);
    // The placeholders at mu^0 (order-one coordinates, rotor phases): a function of them has no
    // expansion that the truncated Taylor series of truncated_coefficients could give.
    GiNaC::lst order_one;
    for (const auto& [symbol, value] : coordinate_subs) {
        for (const std::size_t k : out.placeholders.entries_in(value.subs(scales.mu == 0))) order_one.append(out.placeholders.entries()[k].symbol);
    }

    std::vector<std::pair<ex, const RotorSymbols*>> rotors;
    for (std::size_t i = 0, r = 0; i < out.unknowns.size(); ++i) {
        const auto* mode = spec.leading_of(out.unknowns[i].name);
        if (mode && mode->kind == ModeKind::rotor) {
            rotors.emplace_back(out.placeholders.get(i, std::vector<int>(npos, 0)), &scales.rotors[r++]);
        }
    }

    out.residual.resize(spec.coordinates.size());
    for (std::size_t c = 0; c < spec.coordinates.size(); ++c) {
        const auto& coord = spec.coordinates[c];
        TimeToHarmonics to_harmonics(spec, coord, scales);
        const ex rhs = to_harmonics(coord.rhs);
        if (rhs.has(spec.time())) {
            throw InputError(coord.rhs_where, "the time " + spec.time_name + " appears in the equation for " +
                                                  coord.name + " outside sin/cos: " + to_string(rhs) +
                                                  " (only periodic forcing is allowed)");
        }
        const ex residual = second_derivative[c] - rhs.subs(coordinate_subs, GiNaC::subs_options::no_pattern);
        if (const auto term = log_of_small(coord.rhs, coordinate_subs, scales.mu)) {
            throw InputError(coord.rhs_where, "the equation for " + coord.name + " has " + to_string(*term) + ", whose argument vanishes with " +
                                                  spec.small_name + " once the expansion is substituted: "
                                                  "log has no Taylor series about 0, so no expansion in powers of " + spec.small_name);
        }
        if (negative_power_of_small(residual, scales.mu)) {
            throw InputError(coord.rhs_where, "the equation for " + coord.name + " has a negative power of a coordinate that is small " +
                                                  "(it vanishes with " + spec.small_name + " once expanded): no expansion in powers of " +
                                                  spec.small_name + " (terms of negative order, or a negative power of the leading-order solution)");
        }
        ex poly;
        try {
            if (const auto coefficients = truncated_coefficients(residual, scales.mu, top, order_one)) {
                for (int m = 0; m <= top; ++m) poly += (*coefficients)[static_cast<std::size_t>(m)] * pow(scales.mu, m);
            } else {
                poly = GiNaC::series_to_poly(residual.series(scales.mu == 0, top + 1));
                // GiNaC's series of a nested power can leave an order term inside a coefficient
                // (sqrt(1+Order(1)^2) for sqrt(1+u^2)): never an answer.
                if (poly.has(GiNaC::Order(GiNaC::wild()))) throw std::runtime_error("GiNaC's series kept an order term in a coefficient");
            }
        } catch (const std::exception& err) {
            throw InputError(coord.rhs_where, "cannot Taylor-expand the equation for " + coord.name + " in " +
                                                  spec.small_name + ": " + err.what());
        }
        poly = poly.expand();
        if (poly.ldegree(scales.mu) < 0) {
            throw InputError(coord.rhs_where, "the equation for " + coord.name + " has terms of negative order in " +
                                                  spec.small_name + " once expanded");
        }
        RotorToHarmonics rotor_harmonics(rotors, scales, coord);
        for (int m = 0; m <= top; ++m) {
            ex coeff = poly.coeff(scales.mu, m);
            if (!rotors.empty()) coeff = rotor_harmonics(coeff);
            out.residual[c][m] = coeff.expand();
        }
        for (int m = 0; m <= top; ++m) {
            if (out.residual[c][m].has(scales.mu)) {
                throw InputError(coord.rhs_where, "the equation for " + coord.name + " has a non-integral power of " +
                                                      spec.small_name + " once the expansion is substituted");
            }
        }
    }
    return out;
}

}  // namespace secular
