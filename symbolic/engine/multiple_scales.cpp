#include "symbolic/engine/multiple_scales.h"
#include "symbolic/algebra/radicals.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/algebra/trig_forms.h"
#include "symbolic/engine/hard_forcing.h"
#include "symbolic/engine/harmonics.h"
#include "symbolic/engine/jets.h"
#include "symbolic/engine/order_equations.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <optional>
#include <sstream>

namespace secular {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// The modes and the physical unknowns q_k = Phi eta_k, added to a derivation of a modal spec
// (symbolic/spec/normal_modes.h; nothing for other specs).
void add_physical(const Spec& spec, Derivation& d) {
    if (!spec.normal_modes) return;
    const NormalModes& nm = *spec.normal_modes;
    for (const auto& mode : nm.modes) {
        ModeSummary summary{mode.amplitude, mode.frequency, {}};
        for (std::size_t i = 0; i < nm.physical.size(); ++i) summary.shape.emplace_back(nm.physical[i].name, mode.shape[i]);
        d.modes.push_back(std::move(summary));
    }
    std::map<std::string, ex> modal;
    for (const auto& [unknown, value] : d.leading_solutions) modal[unknown] = value;
    for (const auto& c : d.corrections) modal[c.unknown] = c.value;
    for (std::size_t i = 0; i < nm.physical.size(); ++i) {
        const Coordinate& q = nm.physical[i];
        for (std::size_t k = 0; k < q.expansion.size(); ++k) {
            ex value = 0;
            bool known = true;
            for (std::size_t j = 0; j < nm.modes.size(); ++j) {
                const auto it = modal.find(nm.modes[j].coordinate + std::to_string(k));
                if (it == modal.end()) {
                    known = false;
                    break;
                }
                value += nm.modes[j].shape[i] * it->second;
            }
            if (known) d.physical.push_back({q.expansion[k].unknown, value.expand()});
        }
    }
}


std::string eps_order(const numeric& p, const std::string& eps) {
    if (p.is_zero()) return "order one";
    return "order " + eps + (p == 1 ? std::string() : "^" + to_string(p));
}

// 1/d with the square roots of d's terms moved to the numerator: d(s) d(-s) is free of s for
// each square root s (1/(-4 - 4*sqrt(2)) -> (1 - sqrt(2))/4), so that the corrections of
// irrational frequencies have polynomial denominators and their zero tests stay exact.
ex inverse(const ex& d) {
    std::vector<ex> roots;
    for (auto it = d.preorder_begin(); it != d.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::power>(*it) || !GiNaC::is_a<numeric>(it->op(1))) continue;
        const numeric e = GiNaC::ex_to<numeric>(it->op(1));
        if (e.is_rational() && e.denom() == 2) {
            const ex s = sqrt(it->op(0));
            if (std::none_of(roots.begin(), roots.end(), [&](const ex& r) { return r.is_equal(s); })) roots.push_back(s);
        }
    }
    ex num = 1;
    ex den = d;
    for (const auto& s : roots) {
        if (!den.has(s)) continue;
        const ex conj = den.subs(s == -s, GiNaC::subs_options::no_pattern);
        if (conj.is_equal(den)) continue;
        num = (num * conj).expand();
        den = (den * conj).expand();
    }
    return (num / den).expand();
}

// The leading mode of one coordinate, as the engine uses it.
struct Mode {
    const LeadingMode* spec = nullptr;
    int amp = -1;      // index in Jets
    int rotor = -1;    // index in Scales::rotors
    std::vector<int> n;  // frequency = sum_j n[j]*wb[j] (oscillator; zeros for a rotor)
    ex w = 0;            // frequency (0 for a rotor)
    std::size_t leading_unknown = 0;
};

// Orders the engine has left to see for one coordinate.
struct CoordinatePlan {
    Mode mode;
    int first = 0;  // mu order of the leading unknown
    int last = 0;   // mu order of the last unknown
    std::map<int, std::size_t> unknown_at;  // mu order -> unknown index
};

class Engine {
public:
    Engine(const Spec& spec, const DeriveOptions& options)
        : spec_(spec), options_(options), started_(std::chrono::steady_clock::now()), scales_(make_scales(spec)),
          eqs_(expand_orders(spec, scales_)), jets_(scales_, options.mixed) {}

    Derivation run();

private:
    // One solvability condition: the resonant part of one coordinate's forcing.
    struct Condition {
        std::size_t coordinate;
        int sign;            // +1: harmonic of A, -1: of conj(A), 0: mean of a rotor
        ex secular;          // the resonant forcing with its slow phase factors
        std::optional<ex> unknown;  // the slow derivative it determines
        std::string harmonic;       // for messages
        int position = -1;          // of the time scale whose (first or second) derivative it determines
        bool second = false;        // a slow phase: the unknown is its second derivative
    };

    void plan();
    ex placeholder_value(const Placeholders::Entry& entry, std::size_t current);
    // The equation of coordinate c at order m with every known unknown substituted, reduced;
    // `values` receives what each placeholder was given.
    ex forcing(std::size_t c, int m, std::optional<std::size_t> current, GiNaC::exmap& values);
    void check_operator(std::size_t c, int m, std::size_t unknown, const ex& residual) const;
    [[nodiscard]] std::pair<std::vector<std::string>, int> order_one_nonlinear_terms(std::size_t c) const;
    // Hard forcing (symbolic/engine/hard_forcing.h): the particular solution of an explicit forcing in
    // the order-one equation of the oscillator of coordinate c, recorded in forced_; refuses a
    // resonant one. Nothing when that equation has no such forcing (check_operator judges it).
    void solve_leading_forcing(std::size_t c, int m, std::size_t unknown, OrderReport& report);
    // The equation of coordinate c at order m, with its correction, and with each mixed
    // second derivative composed in both orders along the flows (d^2/dt^2 as
    // (sum_k eps^k D_k)^2); it must vanish. h: the reduced forcing, correction: what solves it.
    void check_reconstituted(std::size_t c, int m, const HarmonicSum& h, const ex& correction, const GiNaC::exmap& used);
    bool resonant(const Mode& mode, const HarmonicKey& key, int sign) const;
    // Resonant with the mode at either sign (a rotor: its mean), free of T0: removed by the
    // solvability conditions rather than solved for.
    bool secular(const Mode& mode, const HarmonicKey& key) const;
    // The slow phase sum_j c_j T_j (j <= k) of a rotor's drift away from its order-one
    // rate, from its initial condition; at order m only corrections below m are known.
    ex slow_factor(const HarmonicKey& key, int m, int k);
    ex rotor_phase(std::size_t r, int m, int k);
    // A slow-phase rotor: the initial values of its rates d(phase)/dTk from its initial
    // velocity, as "phase_Tk(0) = value".
    std::vector<RotorRate> phase_initial_rates(std::size_t r);
    std::vector<Condition> conditions(std::size_t c, int m, const HarmonicSum& h);
    void solve_order(int m, OrderReport& report);
    ex particular(std::size_t c, int m, const HarmonicSum& h);
    void warn_small_divisor(std::size_t c, int m, const HarmonicKey& key, const ex& w, const ex& omega, const ex& denom);
    void warn_unscaled_detuning(std::size_t c, int m, const Mode& mode, const ex& omega);
    Derivation result();
    // Internal form (A, Ab, z, P) to the printed one (A, conjugate(A), exp(I*k*T0)).
    ex publish(const ex& e) const;
    std::string show(const ex& e) const;
    std::string where(std::size_t c, int m) const {
        return "in the equation for " + spec_.coordinates[c].name + " at " + eps_order(numeric(m) / scales_.d, spec_.small_name);
    }
    // An expansion the equation of coordinate c cannot have at order m, at that equation's line.
    ExpansionError rejected(std::size_t c, int m, const std::string& what) const {
        return ExpansionError(spec_.coordinates[c].rhs_where, where(c, m) + ": " + what);
    }
    // Secular terms at order m that no time scale of the spec absorbs: the time scale they need
    // is named (T2 for the terms eps^2 above the leading order), the terms themselves only when
    // short (a system's terms at eps^2 run to hundreds of characters).
    ExpansionError missing_timescale(const Condition& cond, int m) const {
        const numeric k = numeric(m - plans_[cond.coordinate].first) / scales_.d;
        std::string have;
        for (const int t : scales_.timescales) have += (have.empty() ? "" : ", ") + ("T" + std::to_string(t));
        const std::string power = spec_.small_name + (k == 1 ? std::string() : "^" + to_string(k));
        const std::string terms = show(cond.secular);
        const std::string shown = terms.size() <= 80 ? " (" + terms + ")" : "";
        std::string what = "the secular terms at the harmonic " + cond.harmonic + shown + ", " + power + " above the leading order, ";
        if (k.is_integer()) {
            const std::string name = "T" + to_string(k);
            what += "need the slow time " + name + " = " + power + "*" + spec_.time_name +
                    " to absorb them; the time scales are " + have + ": add " + name + " to `timescales` ([" + have + ", " + name + "])";
        } else {
            what += "need a slow time at " + power + " that the integer time scales T0, T1, ... cannot give (" + have +
                    "): no time scale to absorb them";
        }
        return rejected(cond.coordinate, m, what);
    }
    // A rotor rate the expansion cannot fix, at the line of the rotor's leading entry.
    ExpansionError rejected_rotor(std::size_t c, const std::string& what) const {
        return ExpansionError(plans_[c].mode.spec->where, what);
    }

    // The time guard (DeriveLimits): throws once order m has run for longer than the limit,
    // at the expansion of coordinate c, the one whose step ran over.
    void check_time(std::size_t c, int m) const;
    [[nodiscard]] std::string order_name(int m) const { return eps_order(numeric(m) / scales_.d, spec_.small_name); }

    const Spec& spec_;
    DeriveOptions options_;
    std::chrono::steady_clock::time_point started_;      // of the derivation
    std::chrono::steady_clock::time_point order_start_;  // of the order being solved
    Scales scales_;
    OrderEquations eqs_;
    Jets jets_;
    std::vector<CoordinatePlan> plans_;
    std::map<std::size_t, ex> solutions_;   // unknown index -> correction (internal form)
    std::map<std::size_t, ex> forced_;      // leading unknown -> its forced part (internal form)
    std::map<std::pair<std::size_t, int>, ex> phase_;  // (rotor, k) -> slow phase sum c_j T_j, j <= k
    std::map<std::size_t, std::pair<int, ex>> rate_;   // rotor -> (k, expansion of its rate to eps^k)
    std::vector<std::pair<int, int>> equations_found_;  // (amp, position) in the order found
    GiNaC::exmap public_;                    // internal amplitude symbols -> printed ones
    std::map<int, ex> public_symbol_;        // amplitude -> its printed symbol
    std::vector<std::string> warnings_;      // Derivation::warnings
    std::vector<SmallDivisor> divisors_;     // Derivation::divisors
};

void Engine::plan() {
    plans_.resize(spec_.coordinates.size());
    int rotor = 0;
    std::map<std::string, int> amp_of;
    for (const auto& mode : spec_.leading) {
        const bool is_rotor = mode.kind == ModeKind::rotor;
        const bool phase = is_rotor && !mode.phase.empty();
        amp_of[mode.unknown] = jets_.add_amplitude(phase ? mode.phase : mode.amplitude, is_rotor, is_rotor ? rotor++ : -1);
        if (phase) jets_.mark_rates_as_states(amp_of[mode.unknown]);
    }
    rotor = 0;
    for (std::size_t i = 0; i < eqs_.unknowns.size(); ++i) {
        const auto& u = eqs_.unknowns[i];
        auto& p = plans_[u.coordinate];
        p.unknown_at[u.order] = i;
        p.last = std::max(p.last, u.order);
        if (!u.leading) continue;
        p.first = u.order;
        const LeadingMode* lead = spec_.leading_of(u.name);
        if (!lead) throw EngineError("no leading mode for " + u.name + " (the loader should have caught this)");
        p.mode.spec = lead;
        p.mode.amp = amp_of.at(u.name);
        p.mode.leading_unknown = i;
        if (lead->kind == ModeKind::rotor) {
            p.mode.rotor = rotor++;
            p.mode.w = 0;
            p.mode.n.assign(scales_.wb.size(), 0);
        } else {
            p.mode.w = lead->frequency;
            const auto* n = scales_.exponents_of(lead->frequency);
            if (n == nullptr) throw EngineError("the frequency of " + lead->unknown + " was not met by make_scales");
            for (const numeric& nj : *n) p.mode.n.push_back(harmonic_number(nj, "the frequency of " + lead->unknown, lead->where));
        }
    }
    // Printed symbols: a complex symbol per oscillator amplitude, conjugate() for its conjugate.
    for (std::size_t a = 0; a < jets_.amplitude_count(); ++a) {
        const int amp = static_cast<int>(a);
        if (jets_.is_real(amp)) {
            public_symbol_[amp] = jets_.base(amp, false);
            continue;
        }
        const GiNaC::symbol s(jets_.name(amp));
        public_symbol_[amp] = s;
        public_[jets_.base(amp, false)] = s;
        public_[jets_.base(amp, true)] = GiNaC::conjugate(s);
    }
}

ex Engine::publish(const ex& e) const {
    ex total = 0;
    for (const auto& [key, coeff] : split_harmonics(e, scales_)) {
        const ex freq = harmonic_frequency(key, scales_).expand();
        const ex fast = freq.is_zero() ? ex(1) : exp(GiNaC::I * (freq * scales_.T0()).expand());
        // The slow phase factors as one exponential (exp(a)*exp(b)^(-1) -> exp(a-b)), kept
        // apart from the fast harmonic exp(I*k*T0).
        total += combine_exponentials(coeff.subs(public_, GiNaC::subs_options::no_pattern)) * pow(scales_.T0(), key.t0) * fast;
    }
    return total;
}

std::string Engine::show(const ex& e) const {
    try {
        return to_string(publish(e));
    } catch (const std::exception&) {
        return to_string(e.subs(public_, GiNaC::subs_options::no_pattern));
    }
}

ex Engine::placeholder_value(const Placeholders::Entry& entry, std::size_t current) {
    const auto& u = eqs_.unknowns[entry.unknown];
    if (entry.unknown == current) return 0;
    auto slow = entry.alpha;
    const int a0 = slow[0];
    slow[0] = 0;
    if (u.leading) {
        const Mode& mode = plans_[u.coordinate].mode;
        if (mode.rotor >= 0) {  // X0 = A0*T0 + v, or r0*T0 + v + phase
            const auto& rot = scales_.rotors[static_cast<std::size_t>(mode.rotor)];
            bool derivative = false;
            for (int a : slow) derivative = derivative || a != 0;
            if (rot.slow_phase) {
                if (a0 == 0) return derivative ? jets_.jet(mode.amp, false, slow) : rot.r0 * scales_.T0() + rot.offset + rot.phase;
                if (a0 == 1 && !derivative) return rot.r0;
                return 0;
            }
            if (a0 == 0) return derivative ? scales_.T0() * jets_.jet(mode.amp, false, slow) : scales_.T0() * rot.rate + rot.offset;
            if (a0 == 1) return jets_.jet(mode.amp, false, slow);
            return 0;
        }
        const ex iw = GiNaC::I * mode.w;
        ex zn = 1;
        ex zm = 1;
        for (std::size_t j = 0; j < mode.n.size(); ++j) {
            zn *= pow(scales_.z[j], mode.n[j]);
            zm *= pow(scales_.z[j], -mode.n[j]);
        }
        const ex free = pow(iw, a0) * jets_.jet(mode.amp, false, slow) * zn + pow(-iw, a0) * jets_.jet(mode.amp, true, slow) * zm;
        if (auto f = forced_.find(entry.unknown); f != forced_.end()) return free + jets_.apply(entry.alpha, f->second);
        return free;
    }
    auto it = solutions_.find(entry.unknown);
    if (it == solutions_.end()) {
        throw ExpansionError("the unknown " + u.name + " is needed before the order at which it is solved");
    }
    return jets_.apply(entry.alpha, it->second);
}

void Engine::check_reconstituted(std::size_t c, int m, const HarmonicSum& h, const ex& correction, const GiNaC::exmap& used) {
    const std::size_t npos = scales_.T.size();
    const std::size_t none = eqs_.unknowns.size();
    const Mode& mode = plans_[c].mode;
    const ex residual = eqs_.residual[c].at(m);
    // The equation at this order: the forcing as the engine reduced it, plus the operator on
    // the correction just solved...
    ex total = correction.is_zero() ? ex(0) : (jets_.d0(jets_.d0(correction)) + mode.w * mode.w * correction).expand();
    for (const auto& [key, coeff] : h) total += coeff * harmonic_monomial(key, scales_);
    // ...with each mixed second derivative D_p D_q u (one placeholder for both orders) put back
    // as the two orders composed along the flows, in place of the value the engine used.
    for (std::size_t index : eqs_.placeholders.entries_in(residual)) {
        const auto& entry = eqs_.placeholders.entries()[index];
        int p = 0, q = 0, order = 0;
        for (std::size_t k = 1; k < npos; ++k) {
            order += entry.alpha[k];
            if (entry.alpha[k] == 0) continue;
            (p == 0 ? p : q) = static_cast<int>(k);
        }
        if (order != 2 || q == 0 || entry.alpha[0] != 0) continue;  // not D_p D_q with p != q
        const auto it = used.find(entry.symbol);
        if (it == used.end()) throw EngineError(where(c, m) + ": no value for the placeholder " + to_string(entry.symbol));
        const ex u = placeholder_value({entry.unknown, std::vector<int>(npos, 0), GiNaC::realsymbol()}, none);
        const ex composed = (jets_.along(p, jets_.along(q, u)) + jets_.along(q, jets_.along(p, u))) / 2;
        total += residual.coeff(entry.symbol, 1) * (composed - jets_.reduce(it->second));
    }
    // It must vanish harmonic by harmonic; the resonant ones with their slow phase factors, as
    // the solvability conditions see them (a rotor's drift P is slow there).
    const HarmonicSum split = split_harmonics(jets_.reduce(total.expand()), scales_);
    ex left = 0;
    for (const auto& [key, coeff] : split) {
        if (!secular(mode, key) && !vanishes(coeff)) left += coeff * harmonic_monomial(key, scales_);
    }
    for (const auto& cond : conditions(c, m, split)) {
        if (!vanishes(cond.secular)) left += cond.secular;
    }
    if (!left.is_zero()) {
        throw EngineError(where(c, m) + ": the equation of motion is not satisfied once d/dt is composed along the "
                          "slow flows (the reconstitution check); left over: " + show(left));
    }
}

void Engine::solve_leading_forcing(std::size_t c, int m, std::size_t unknown, OrderReport& report) {
    const Mode& mode = plans_[c].mode;
    if (mode.rotor >= 0 || forced_.count(unknown)) return;
    const auto& ph = eqs_.placeholders;
    std::vector<int> two(scales_.T.size(), 0);
    two[0] = 2;
    const ex residual = eqs_.residual[c].at(m);
    const ex rest = (residual - ph.find(unknown, two) - mode.w * mode.w * ph.find(unknown, std::vector<int>(scales_.T.size(), 0))).expand();
    const auto h = order_one_forcing(rest, !ph.entries_in(rest).empty(), scales_);
    if (!h) return;
    const auto& name = eqs_.unknowns[unknown].name;
    for (const auto& [key, coeff] : *h) {
        if (!secular(mode, key)) continue;
        // Its response would grow like T0 at the leading order: no expansion holds.
        const std::string term = resonant_forcing_term(spec_, spec_.coordinates[c], mode.w);
        const std::string& e = spec_.small_name;
        const std::string what = term.empty() ? show(coeff * harmonic_monomial(key, scales_)) : term;
        const std::string weak = term.empty() ? e + "*K*cos(...)" : term.front() == '-' ? "-" + e + "*" + term.substr(1) : e + "*" + term;
        throw rejected(c, m, "the forcing " + what + " is of order one and resonant with the frequency " + to_string(mode.w) + " of " +
                                 name + ": its response would grow without bound; a forcing at the natural frequency must be weak, " +
                                 "scaled by " + e + ": write " + weak);
    }
    // rest + d^2u/dT0^2 + w^2 u = 0 harmonic by harmonic, as a correction's forcing is solved.
    const ex part = particular(c, m, *h);
    if (options_.self_checks) {
        const ex left = (jets_.d0(jets_.d0(part)) + mode.w * mode.w * part + rest).expand();
        if (!vanishes(left)) throw EngineError(where(c, m) + ": the forced part of " + name + " does not solve its equation; left over: " + show(left));
        if (!vanishes((jets_.conjugate(part) - part).expand())) {
            throw EngineError(where(c, m) + ": the forced part of " + name + " is not real: " + show(part));
        }
        report.checks.push_back("order-one equation of " + name + ": d^2/dT0^2 + " + to_string(mode.w * mode.w) +
                                ", forced: its particular solution (the forced part of " + name + ") solves it and is real");
    }
    forced_[unknown] = part;
}

namespace {

std::string join_terms(const std::vector<std::string>& terms, std::size_t from) {
    std::string out;
    for (std::size_t i = from; i < terms.size(); ++i) out += (out.empty() ? "" : ", ") + terms[i];
    return out;
}

}  // namespace

// The terms of coordinate c's equation that are nonlinear in the coordinates and their
// velocities and of the same order in eps as the coordinate itself under the expansions
// (q = eps^p*(q0 + ...): a term of degree n in the coordinates is of order eps^(n*p) times its
// own eps), with the largest degree among them. Derivatives print as diff(q,t).
std::pair<std::vector<std::string>, int> Engine::order_one_nonlinear_terms(std::size_t c) const {
    const GiNaC::symbol lambda("lambda");
    const GiNaC::possymbol e("e");  // eps = e^den, every power integral in e
    int den = 1;
    for (const auto& q : spec_.coordinates) den = std::lcm(den, q.expansion.front().power.denom().to_int());
    GiNaC::exmap scaled, shown;
    for (const auto& q : spec_.coordinates) {
        const ex factor = lambda * GiNaC::pow(e, q.expansion.front().power * den);
        scaled[spec_.symbols.at(q.name)] = factor * spec_.symbols.at(q.name);
        scaled[spec_.symbols.at(q.derivative_name)] = factor * spec_.symbols.at(q.derivative_name);
        shown[spec_.symbols.at(q.derivative_name)] = GiNaC::realsymbol("diff(" + q.name + "," + spec_.time_name + ")");
    }
    const int own = spec_.coordinates[c].expansion.front().power.numer().to_int() * den / spec_.coordinates[c].expansion.front().power.denom().to_int();
    std::vector<std::string> terms;
    int degree = 0;
    const ex rhs = spec_.coordinates[c].rhs.expand();
    const auto consider = [&](const ex& term) {
        const ex t = term.subs(scaled, GiNaC::subs_options::no_pattern).subs(spec_.small() == GiNaC::pow(e, den)).expand();
        if (!t.is_polynomial(lambda) || !t.is_polynomial(e)) return;
        const int n = t.degree(lambda);
        if (n < 2 || t.ldegree(lambda) < 2) return;
        if (t.ldegree(e) > own) return;
        terms.push_back(to_string(term.subs(shown, GiNaC::subs_options::no_pattern)));
        degree = std::max(degree, n);
    };
    if (GiNaC::is_a<GiNaC::add>(rhs)) {
        for (const auto& term : rhs) consider(term);
    } else {
        consider(rhs);
    }
    return {terms, degree};
}

void Engine::check_operator(std::size_t c, int m, std::size_t unknown, const ex& residual) const {
    const auto& ph = eqs_.placeholders;
    const Mode& mode = plans_[c].mode;
    std::vector<int> two(scales_.T.size(), 0);
    two[0] = 2;
    const ex u = ph.find(unknown, std::vector<int>(scales_.T.size(), 0));
    const ex utt = ph.find(unknown, two);
    const ex rest = (residual - utt - mode.w * mode.w * u).expand();
    bool bad = false;
    const std::vector<std::size_t> in_rest = ph.entries_in(rest);
    for (std::size_t i : in_rest) bad = bad || ph.entries()[i].unknown == unknown;
    const auto& name = eqs_.unknowns[unknown].name;
    if (bad && eqs_.unknowns[unknown].leading) {
        // A term as large as the oscillator itself and nonlinear in it: the order-one equation
        // cannot be the linear oscillator of `leading`. Said of the spec's term, at its equation.
        const auto [terms, degree] = order_one_nonlinear_terms(c);
        if (!terms.empty()) {
            const std::string& q = spec_.coordinates[c].name;
            const std::string& e = spec_.small_name;
            const std::string scale = degree == 2 ? e : degree == 3 ? "sqrt(" + e + ")" : e + "^(1/" + std::to_string(degree - 1) + ")";
            const ex w2 = pow(mode.w, 2);
            const std::string oscillator = q + "'' + " + (w2 == 1 ? q : to_string(w2) + "*" + q);
            const std::string& term = terms.front();
            const std::string weak = term.front() == '-' ? "-" + e + "*" + term.substr(1) : e + "*" + term;
            throw InputError(spec_.coordinates[c].rhs_where,
                             "the term " + term + " is nonlinear and of order one, as large as the oscillator " + oscillator +
                                 " itself under the expansion " + q + " = " + spec_.coordinates[c].expansion_text +
                                 ": the order-one equation must be linear; a weak nonlinearity is scaled by " + e + ": write " + weak +
                                 (terms.size() > 1 ? " (and the same for " + join_terms(terms, 1) + ")" : "") + ", or make the amplitude small (" + q +
                                 " = " + scale + "*(" + spec_.coordinates[c].expansion.front().unknown + " + ...))");
        }
    }
    if (bad) {
        const ex k = residual.expand().coeff(u, 1);
        std::ostringstream os;
        os << where(c, m) << ": the linear operator acting on " << name << " is not d^2/dT0^2 + " << to_string(pow(mode.w, 2));
        if (eqs_.unknowns[unknown].leading) {
            os << "; the leading frequency " << to_string(mode.w) << " of " << name
               << " does not solve the order-one equation (" << name << "'' + (" << k << ")*" << name
               << " = 0 there)";
            throw InputError(mode.spec->where, os.str());
        }
        throw ExpansionError(spec_.coordinates[c].rhs_where, os.str() + " (damping or coupling at order one is not weak)");
    }
    for (std::size_t i : in_rest) {
        const auto& e = ph.entries()[i];
        const auto& other = eqs_.unknowns[e.unknown];
        if (e.unknown != unknown && other.order >= m) {
            throw rejected(c, m, other.name + " enters linearly at its own order; the modes are "
                                 "coupled at order one (use normal modes as coordinates)");
        }
    }
    if (eqs_.unknowns[unknown].leading && !rest.is_zero() && !forced_.count(unknown)) {
        throw rejected(c, m, "the order-one equation is not linear and homogeneous, extra terms " +
                             show(rest) + " (the expansion does not make the nonlinearity weak)");
    }
}

ex Engine::forcing(std::size_t c, int m, std::optional<std::size_t> current, GiNaC::exmap& values) {
    const ex residual = eqs_.residual[c].at(m);
    if (current) check_operator(c, m, *current, residual);
    values.clear();
    for (std::size_t index : eqs_.placeholders.entries_in(residual)) {
        const auto& entry = eqs_.placeholders.entries()[index];
        values[entry.symbol] = placeholder_value(entry, current.value_or(eqs_.unknowns.size()));
    }
    return jets_.reduce(residual.subs(values, GiNaC::subs_options::no_pattern).expand());
}

bool Engine::secular(const Mode& mode, const HarmonicKey& key) const {
    if (key.t0 != 0) return false;
    return mode.rotor >= 0 ? resonant(mode, key, 0) : (resonant(mode, key, 1) || resonant(mode, key, -1));
}

bool Engine::resonant(const Mode& mode, const HarmonicKey& key, int sign) const {
    for (std::size_t r = 0; r < key.drift.size(); ++r) {
        if (key.drift[r] != 0 && !scales_.rotors[r].has_rate) return false;  // frequency m*A0 is never resonant
    }
    if (key.z.size() != mode.n.size()) return false;
    for (std::size_t j = 0; j < key.z.size(); ++j) {
        if (key.z[j] != sign * mode.n[j]) return false;
    }
    return true;
}

ex Engine::rotor_phase(std::size_t r, int m, int k) {
    if (auto it = phase_.find({r, k}); it != phase_.end()) return it->second;
    const auto& rot = scales_.rotors[r];
    std::size_t c = 0;
    for (std::size_t i = 0; i < plans_.size(); ++i) {
        if (plans_[i].mode.rotor == static_cast<int>(r)) c = i;
    }
    const int kmax = k;
    const int needed = scales_.d * kmax;
    // The rate at T = 0: sum over orders of d/dt of the expansion, with known corrections.
    ex rate = 0;
    for (const auto& [order, index] : plans_[c].unknown_at) {
        if (order > needed + plans_[c].first) continue;
        if (order >= m && index != plans_[c].mode.leading_unknown) {
            throw rejected_rotor(c, "the rate of the rotor " + rot.amplitude + " is needed " + where(c, m) +
                                 " to the order " + spec_.small_name + "^" + std::to_string(kmax) + ", which needs " +
                                 eqs_.unknowns[index].name + ", solved only later");
        }
        for (std::size_t p = 0; p < scales_.T.size(); ++p) {
            std::vector<int> alpha(scales_.T.size(), 0);
            alpha[p] = 1;
            const int mp = order + scales_.d * scales_.timescales[p];
            Placeholders::Entry e{index, alpha, GiNaC::realsymbol()};
            rate += pow(scales_.mu, mp) * jets_.reduce(placeholder_value(e, eqs_.unknowns.size()));
        }
    }
    GiNaC::exmap at_zero{{rot.drift, 1}};
    for (const auto& z : scales_.z) at_zero[z] = 1;
    for (const auto& T : scales_.T) at_zero[T] = 0;
    for (const auto& other : scales_.rotors) at_zero[other.drift] = 1;
    rate = rate.subs(at_zero).expand();
    if (!jets_.unknown_jets(rate).empty() || std::any_of(scales_.z.begin(), scales_.z.end(), [&](const auto& z) { return rate.has(z); })) {
        throw rejected_rotor(c, "the initial rate of " + rot.amplitude + " depends on other amplitudes: " + show(rate));
    }
    for (std::size_t a = 0; a < jets_.amplitude_count(); ++a) {
        const int amp = static_cast<int>(a);
        if (jets_.name(amp) != rot.amplitude &&
            (rate.has(jets_.base(amp, false)) || rate.has(jets_.base(amp, true)))) {
            throw rejected_rotor(c, "the initial rate of the rotor " + rot.amplitude + " depends on the amplitude " +
                                 jets_.name(amp) + ": " + show(rate) + "; not supported");
        }
    }
    // Solve rate(A0 = r0 + sum c_i mu^i) = r0 order by order.
    ex a0 = rot.r0;
    for (int i = 1; i <= needed; ++i) {
        GiNaC::realsymbol ci("c");
        const ex trial = a0 + ci * pow(scales_.mu, i);
        const ex f = GiNaC::series_to_poly(
            (rate.subs(rot.rate == trial) - rot.r0).series(scales_.mu == 0, i + 1));
        const ex coeff = f.expand().coeff(scales_.mu, i);
        const ex lin = coeff.coeff(ci, 1);
        if (lin.is_zero() || coeff.degree(ci) > 1) {
            throw rejected_rotor(c, "cannot fix the rate of the rotor " + rot.amplitude + " at order mu^" +
                                 std::to_string(i) + " from its initial condition");
        }
        a0 += (-coeff.coeff(ci, 0) / lin).normal() * pow(scales_.mu, i);
    }
    a0 = a0.expand();
    ex phase = 0;
    for (int i = 1; i <= needed; ++i) {
        const ex ci = a0.coeff(scales_.mu, i);
        if (ci.is_zero()) continue;
        const int pos = (i % scales_.d == 0) ? scales_.position_of(i / scales_.d) : -1;
        if (pos < 0) {
            throw rejected_rotor(c, "the rate of the rotor " + rot.amplitude + " drifts at order mu^" + std::to_string(i) +
                                 " (eps = mu^" + std::to_string(scales_.d) + ") but there is no time scale for it");
        }
        phase += ci * scales_.T[static_cast<std::size_t>(pos)];
    }
    const GiNaC::realsymbol& eps = spec_.small();
    if (!rate_.count(r) || rate_[r].first < k) rate_[r] = {k, a0.subs(scales_.mu == pow(eps, numeric(1, scales_.d)))};
    phase_[{r, k}] = phase;
    return phase;
}

std::vector<RotorRate> Engine::phase_initial_rates(std::size_t r) {
    const auto& rot = scales_.rotors[r];
    std::size_t c = 0;
    for (std::size_t i = 0; i < plans_.size(); ++i) {
        if (plans_[i].mode.rotor == static_cast<int>(r)) c = i;
    }
    const int amp = plans_[c].mode.amp;
    ex rate = 0;
    for (const auto& [order, index] : plans_[c].unknown_at) {
        if (index != plans_[c].mode.leading_unknown && !solutions_.count(index)) continue;
        for (std::size_t p = 0; p < scales_.T.size(); ++p) {
            std::vector<int> alpha(scales_.T.size(), 0);
            alpha[p] = 1;
            Placeholders::Entry e{index, alpha, GiNaC::realsymbol()};
            rate += pow(scales_.mu, order + scales_.d * scales_.timescales[p]) * jets_.reduce(placeholder_value(e, eqs_.unknowns.size()));
        }
    }
    // At T = 0, with the phase itself zero there (the initial value is in the offset).
    GiNaC::exmap at_zero{{rot.phase, 0}};
    for (const auto& z : scales_.z) at_zero[z] = 1;
    for (const auto& T : scales_.T) at_zero[T] = 0;
    rate = rate.subs(at_zero).expand();
    std::vector<RotorRate> out;
    GiNaC::exmap known;
    const GiNaC::realsymbol& eps = spec_.small();
    ex total = rot.r0;
    for (std::size_t p = 1; p < scales_.T.size(); ++p) {
        const int mp = scales_.d * scales_.timescales[p];
        const ex omega = jets_.first(amp, false, static_cast<int>(p));
        const ex coeff = rate.subs(known).expand().coeff(scales_.mu, mp);
        const ex lin = coeff.coeff(omega, 1);
        if (lin.is_zero()) continue;
        const ex value = (-coeff.coeff(omega, 0) / lin).normal();
        known[omega] = value;
        out.push_back({GiNaC::ex_to<GiNaC::symbol>(omega).get_name() + "(0)", value});
        total += pow(eps, scales_.timescales[p]) * omega;
    }
    out.push_back({rot.amplitude, total});
    return out;
}

ex Engine::slow_factor(const HarmonicKey& key, int m, int k) {
    ex f = 1;
    for (std::size_t r = 0; r < key.drift.size(); ++r) {
        if (key.drift[r] != 0) f *= exp(GiNaC::I * key.drift[r] * rotor_phase(r, m, k));
    }
    return f;
}

std::vector<Engine::Condition> Engine::conditions(std::size_t c, int m, const HarmonicSum& h) {
    const auto& plan = plans_[c];
    const Mode& mode = plan.mode;
    std::vector<Condition> out;
    const numeric k = numeric(m - plan.first) / scales_.d;
    const int pos = k.is_integer() ? scales_.position_of(k.to_int()) : -1;
    const std::vector<int> signs = mode.rotor >= 0 ? std::vector<int>{0} : std::vector<int>{1, -1};
    for (int sign : signs) {
        Condition cond{c, sign, 0, std::nullopt, ""};
        const ex freq = sign * mode.w;
        cond.harmonic = "exp(" + (freq.is_zero() ? std::string("0") : to_string(GiNaC::I * freq) + "*T0") + ")";
        for (const auto& [key, coeff] : h) {
            if (key.t0 != 0 || !resonant(mode, key, sign)) continue;
            cond.secular += coeff * slow_factor(key, m, std::max(1, k.is_integer() ? k.to_int() : (k.numer() / k.denom()).to_int()));
        }
        cond.secular = cond.secular.expand();
        const bool phase = mode.rotor >= 0 && scales_.rotors[static_cast<std::size_t>(mode.rotor)].slow_phase;
        if (phase) {
            // The mean of a slow-phase rotor's equation gives d2(phase)/dTj^2 at k = 2j.
            const numeric half = k / 2;
            const int hpos = half.is_integer() ? scales_.position_of(half.to_int()) : -1;
            if (hpos > 0) {
                auto alpha = jets_.zero_alpha();
                alpha[static_cast<std::size_t>(hpos)] = 2;
                cond.unknown = jets_.jet(mode.amp, false, alpha);
                cond.position = hpos;
                cond.second = true;
            }
        } else if (pos > 0) {
            cond.unknown = jets_.first(mode.amp, sign < 0, pos);
            cond.position = pos;
        }
        out.push_back(cond);
    }
    return out;
}

void Engine::warn_small_divisor(std::size_t c, int m, const HarmonicKey& key, const ex& w_, const ex& omega, const ex& denom) {
    // The correction is the forcing over w^2 - omega^2: near resonance (omega = 1.000001 for
    // w = 1) that magnifies it 5e5 times, and the expansion holds only for eps well below the
    // divisor. Exact, but worth a word: detuning on a slow scale is what the method expects.
    // Once per pair of conjugate harmonics: the positive frequency. A divisor that depends on
    // the parameters is checked where they have values (near_resonances).
    const auto message = [&](const ex& divisor, double value) {
        std::ostringstream os;
        os << std::setprecision(3) << spec_.coordinates[c].rhs_where.str() << ": " << where(c, m) << ": the harmonic "
           << show(harmonic_monomial(key, scales_)) << " is near resonance with the frequency " << show(w_) << ": its small divisor w^2 - omega^2 = "
           << show(divisor) << " (" << value << ") magnifies it " << std::abs(1 / value)
           << " times in the correction, which is then valid only for eps well below the divisor; a forcing this close to resonance "
              "is better written with a detuning on a slow scale (frequency w + eps*sigma)";
        if (std::find(warnings_.begin(), warnings_.end(), os.str()) == warnings_.end()) warnings_.push_back(os.str());
    };
    if (!GiNaC::is_a<numeric>(w_) || !GiNaC::is_a<numeric>(denom) || !GiNaC::is_a<numeric>(omega)) {
        // Irrational numbers (sqrt(2) against a forcing at 1.414): judged now, by their values.
        const ex dv = GiNaC::evalf(denom);
        const ex ov = GiNaC::evalf(omega);
        const ex wv = GiNaC::evalf(w_ * w_);
        if (GiNaC::is_a<numeric>(dv) && GiNaC::is_a<numeric>(ov) && GiNaC::is_a<numeric>(wv)) {
            if (!GiNaC::ex_to<numeric>(ov).is_real() || !(GiNaC::ex_to<numeric>(ov) > 0)) return;
            const double value = GiNaC::ex_to<numeric>(dv).to_double();
            if (std::abs(value) < GiNaC::ex_to<numeric>(wv).to_double() / 100) message(denom, value);
            return;
        }
        if (!(GiNaC::is_a<numeric>(denom) && GiNaC::is_a<numeric>(omega))) {
            // Once per pair: the key whose first non-zero exponent is positive.
            int first = 0;
            for (int n : key.z) first = first != 0 ? first : n;
            for (int n : key.drift) first = first != 0 ? first : n;
            if (first > 0) {
                SmallDivisor d;
                d.where = spec_.coordinates[c].rhs_where.str() + ": " + where(c, m);
                d.harmonic = show(harmonic_monomial(key, scales_));
                d.w = w_;
                d.omega = publish(omega);
                divisors_.push_back(d);
            }
        }
        return;
    }
    const numeric w = GiNaC::ex_to<numeric>(w_);
    if (!GiNaC::is_a<numeric>(denom) || !GiNaC::is_a<numeric>(omega) || !(GiNaC::ex_to<numeric>(omega) > 0)) return;
    const numeric d = GiNaC::ex_to<numeric>(denom);
    if (!d.is_real() || abs(d) >= numeric(1, 100) * w * w) return;
    message(d, d.to_double());
}

namespace {

// A forcing of the spec's equations: a function of the time with a frequency free of eps.
struct ExplicitForcing {
    ex frequency;
    std::string term;
};

std::vector<ExplicitForcing> explicit_forcings(const Spec& spec) {
    std::vector<ExplicitForcing> out;
    const GiNaC::realsymbol t = spec.time();
    for (const auto& q : spec.coordinates) {
        for (auto it = q.rhs.preorder_begin(); it != q.rhs.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::function>(*it) || !it->has(t)) continue;
            ex w, phase;
            if (!linear_in(it->op(0), t, w, phase)) continue;
            if (GiNaC::ex_to<GiNaC::function>(*it).get_name() == "exp") w = (w / GiNaC::I).expand();
            if (w.has(spec.small()) || w.is_zero()) continue;
            bool seen = false;
            for (const auto& f : out) seen = seen || (f.frequency - w).expand().is_zero();
            if (!seen) out.push_back({w, to_string(*it)});
        }
    }
    return out;
}

std::string decimal(double v) {
    std::ostringstream os;
    os << std::setprecision(6) << v;
    return os.str();
}

}  // namespace

// A forcing frequency written as a number (cos(2.1*t)) or a free parameter (cos(Omega*t))
// near a resonance of the mode: the expansion treats it as non-resonant, with a divisor
// w^2 - omega^2 that is small there (or vanishes at a value of the parameter). The method's
// way to study that resonance is a detuning on a slow scale: said with the resonant form of
// this forcing, cos((2 + eps*sigma)*t). A warning: the derivation is right away from it.
void Engine::warn_unscaled_detuning(std::size_t c, int m, const Mode& mode, const ex& omega) {
    if (!GiNaC::is_a<numeric>(mode.w) || !GiNaC::ex_to<numeric>(mode.w).is_real()) return;
    const double w = GiNaC::ex_to<numeric>(mode.w).to_double();
    const std::string& e = spec_.small_name;
    const std::string& t = spec_.time_name;
    const auto warn = [&](const ExplicitForcing& f, const std::string& resonant, const std::string& why) {
        std::ostringstream os;
        os << spec_.coordinates[c].rhs_where.str() << ": " << where(c, m) << ": the forcing " << f.term << why
           << "; a detuning written without " << e << " is of order one for the expansion, which treats the forcing as non-resonant. "
           << "To follow the resonance, write its frequency as " << resonant << " + " << e << "*sigma: " << f.term.substr(0, f.term.find('('))
           << "((" << resonant << " + " << e << "*sigma)*" << t << "), with sigma a new parameter";
        if (std::find(warnings_.begin(), warnings_.end(), os.str()) == warnings_.end()) warnings_.push_back(os.str());
    };
    if (GiNaC::is_a<numeric>(omega) && GiNaC::ex_to<numeric>(omega).is_real()) {
        const double o = GiNaC::ex_to<numeric>(omega).to_double();
        const double off = std::abs(o - w);
        // Within 1 %, warn_small_divisor's warning has said it.
        if (o <= 0 || off == 0 || off > 0.2 * w || std::abs(w * w - o * o) < w * w / 100) return;
        const std::vector<ExplicitForcing> forcings = explicit_forcings(spec_);
        // The forcing whose distance to a resonant value r*w is the harmonic's: the primary
        // (W near w) and the principal parametric resonance (W near 2w), where a number off by
        // 5 % is a detuning more often than a choice (the super- and subharmonic, combination
        // and hard-forcing specs place theirs on purpose).
        static const std::pair<int, int> ratios[] = {{1, 1}, {2, 1}};
        const ExplicitForcing* best = nullptr;
        double best_rel = INFINITY;
        numeric best_res;
        for (const auto& f : forcings) {
            const ex fv = GiNaC::evalf(f.frequency);
            if (!GiNaC::is_a<numeric>(fv) || !GiNaC::ex_to<numeric>(fv).is_real()) continue;
            const double W = std::abs(GiNaC::ex_to<numeric>(fv).to_double());
            for (const auto& [p, q] : ratios) {
                const numeric res = GiNaC::ex_to<numeric>(mode.w) * numeric(p, q);
                const double delta = std::abs(W - res.to_double());
                if (delta == 0 || delta > 0.2 * res.to_double()) continue;
                if (std::abs(off - delta) > 1e-9 * (1 + off)) continue;
                if (delta / res.to_double() < best_rel) {
                    best_rel = delta / res.to_double();
                    best = &f;
                    best_res = res;
                }
            }
        }
        if (best == nullptr) return;
        const double W = std::abs(GiNaC::ex_to<numeric>(GiNaC::evalf(best->frequency)).to_double());
        const bool parametric = best_res != GiNaC::ex_to<numeric>(mode.w);
        warn(*best, to_string(best_res),
             " (frequency " + decimal(W) + ") is " + decimal(std::abs(W - best_res.to_double())) + " from the " +
                 (parametric ? "principal parametric resonance at " + to_string(best_res) + " (twice the frequency " : "primary resonance at " + to_string(best_res) + " (the frequency ") +
                 to_string(mode.w) + " of " + eqs_.unknowns[mode.leading_unknown].name + ")");
        return;
    }
    // A harmonic linear in one parameter: the divisor vanishes where it meets the mode.
    if (GiNaC::is_a<numeric>(omega)) return;
    for (const auto& f : explicit_forcings(spec_)) {
        for (const auto& name : spec_.parameters) {
            const ex p = spec_.symbols.at(name);
            if (!f.frequency.has(p) || !omega.has(p)) continue;
            ex a, b;
            if (!linear_in(omega, GiNaC::ex_to<GiNaC::symbol>(p), a, b) || !GiNaC::is_a<numeric>(a) || !GiNaC::is_a<numeric>(b) || a.is_zero()) continue;
            for (const ex& target : {mode.w, -mode.w}) {
                const ex at = ((target - b) / a).expand();
                if (!GiNaC::is_a<numeric>(at) || !(GiNaC::ex_to<numeric>(at) > 0)) continue;
                const ex resonant = f.frequency.subs(p == at).expand();
                if (!GiNaC::is_a<numeric>(resonant)) continue;
                warn(f, to_string(resonant),
                     " has a correction with the divisor w^2 - omega^2 = " + show((mode.w * mode.w - omega * omega).expand()) + ", zero at " + name +
                         " = " + to_string(at) + " (the resonance with the frequency " + to_string(mode.w) + " of " +
                         eqs_.unknowns[mode.leading_unknown].name + "): the derivation holds away from it only");
                return;
            }
        }
    }
}

ex Engine::particular(std::size_t c, int m, const HarmonicSum& h) {
    const Mode& mode = plans_[c].mode;
    ex u = 0;
    for (const auto& [key, coeff] : h) {
        if (key.t0 != 0) {
            throw rejected(c, m, "secular growth in T0 that no amplitude equation removes (" +
                                 show(coeff) + " * T0^" + std::to_string(key.t0) +
                                 "); a rotor rate that varies on the slow scales is not of the form X0 = A0*T0");
        }
        if (secular(mode, key)) continue;
        const ex omega = harmonic_frequency(key, scales_);
        const ex denom = (mode.w * mode.w - omega * omega).expand();
        if (denom.is_zero()) throw EngineError(where(c, m) + ": resonant harmonic missed by the classification");
        warn_small_divisor(c, m, key, mode.w, omega, denom);
        warn_unscaled_detuning(c, m, mode, omega);
        if (GiNaC::is_a<numeric>(denom)) {
            u += -coeff / denom * harmonic_monomial(key, scales_);
        } else {
            u += -coeff * inverse(denom) * harmonic_monomial(key, scales_);
        }
    }
    return u.expand();
}

void Engine::solve_order(int m, OrderReport& report) {
    std::vector<std::pair<std::size_t, std::optional<std::size_t>>> active;  // coordinate, unknown at m
    for (std::size_t c = 0; c < plans_.size(); ++c) {
        const auto& plan = plans_[c];
        if (m < plan.first) {
            const ex r = eqs_.residual[c].at(m);
            if (!r.is_zero()) {
                throw rejected(c, m, "terms " + show(r) + " below the order of the leading unknown " +
                                     eqs_.unknowns[plan.mode.leading_unknown].name);
            }
            continue;
        }
        if (m > plan.last) continue;
        std::optional<std::size_t> current;
        if (auto it = plan.unknown_at.find(m); it != plan.unknown_at.end()) current = it->second;
        active.emplace_back(c, current);
        if (current) report.solved.push_back(eqs_.unknowns[*current].name);
    }

    // Hard forcing first: its part of u0 enters this order's other equations.
    for (const auto& [c, current] : active) {
        if (current && eqs_.unknowns[*current].leading) solve_leading_forcing(c, m, *current, report);
    }
    // Forcing of every active coordinate, then the solvability conditions of this order.
    std::vector<HarmonicSum> forcings;
    std::vector<GiNaC::exmap> placeholder_values;  // per active coordinate, for the reconstitution check
    std::vector<Condition> conds;
    for (const auto& [c, current] : active) {
        check_time(c, m);
        const ex g = forcing(c, m, current, placeholder_values.emplace_back());
        try {
            forcings.push_back(split_harmonics(g, scales_));
        } catch (const ExpansionError& e) {  // a term with no expansion: the equation's own line
            if (!e.where().file.empty()) throw;
            throw rejected(c, m, e.what());
        }
        if (m == plans_[c].first) {  // order one: check_operator verified the linear operator
            if (options_.self_checks && !forced_.count(plans_[c].mode.leading_unknown)) {
                report.checks.push_back("order-one equation of " + eqs_.unknowns[plans_[c].mode.leading_unknown].name +
                                        ": d^2/dT0^2 + " + to_string(pow(plans_[c].mode.w, 2)) + ", no forcing");
            }
            continue;
        }
        for (auto& cond : conditions(c, m, forcings.back())) conds.push_back(std::move(cond));
    }
    GiNaC::lst equations;
    GiNaC::lst unknowns;
    for (const auto& cond : conds) {
        if (!cond.unknown) {
            if (!cond.secular.is_zero()) throw missing_timescale(cond, m);
            continue;
        }
        if (cond.secular.degree(*cond.unknown) != 1) {
            throw EngineError(where(cond.coordinate, m) + ": the solvability condition at " + cond.harmonic +
                              " is not linear in " + to_string(*cond.unknown) + ": " + show(cond.secular));
        }
        equations.append(cond.secular == 0);
        unknowns.append(*cond.unknown);
    }
    if (equations.nops() > 0) {
        const ex sol = GiNaC::lsolve(equations, unknowns);
        if (sol.nops() != unknowns.nops()) throw EngineError("the solvability conditions at " + eps_order(numeric(m) / scales_.d, spec_.small_name) + " have no solution");
        // Record the equations (the lsolve order follows `unknowns`).
        std::size_t i = 0;
        for (const auto& cond : conds) {
            if (!cond.unknown) continue;
            const ex value = sol.op(i++).rhs().expand();
            if (!jets_.unknown_jets(value).empty()) {
                throw EngineError(where(cond.coordinate, m) + ": slow derivative left unresolved in " + show(value));
            }
            const Mode& mode = plans_[cond.coordinate].mode;
            if (cond.second) {
                if (options_.self_checks && !vanishes((jets_.conjugate(value) - value).expand())) {
                    throw EngineError(where(cond.coordinate, m) + ": the equation of the slow phase is not real: " + show(value));
                }
                jets_.set_second_equation(mode.amp, cond.position, value);
                continue;
            }
            jets_.set_equation(mode.amp, cond.sign < 0, cond.position, value);
            if (cond.sign >= 0) equations_found_.emplace_back(mode.amp, cond.position);
        }
        if (options_.self_checks) {
            for (const auto& cond : conds) {
                if (!cond.unknown || cond.sign < 0 || cond.second) continue;
                const Mode& mode = plans_[cond.coordinate].mode;
                const numeric k = numeric(m - plans_[cond.coordinate].first) / scales_.d;
                const int pos = cond.position;
                const ex f = *jets_.equation(mode.amp, false, pos);
                const ex fb = jets_.is_real(mode.amp) ? f : *jets_.equation(mode.amp, true, pos);
                if (!vanishes((jets_.conjugate(f) - fb).expand())) {
                    throw EngineError(where(cond.coordinate, m) + ": conjugate symmetry fails for d" + jets_.name(mode.amp) +
                                      "/dT" + std::to_string(k.to_int()) + ": " + show(f) + " vs conjugate " + show(fb));
                }
            }
            report.checks.push_back("conjugate symmetry of the amplitude equations");
        }
    }

    // With the amplitude equations in, the secular terms must vanish; the rest is solved.
    bool corrections_real = false;
    bool reconstituted = false;
    for (std::size_t i = 0; i < active.size(); ++i) {
        const auto& [c, current] = active[i];
        HarmonicSum h = forcings[i];
        if (equations.nops() > 0) {
            HarmonicSum reduced;
            for (auto& [key, coeff] : h) {
                const ex v = jets_.reduce(coeff).expand();
                if (!v.is_zero()) reduced[key] = v;
            }
            h = std::move(reduced);
        }
        if (options_.self_checks && m > plans_[c].first) {
            for (const auto& cond : conditions(c, m, h)) {
                if (!vanishes(cond.secular)) {
                    throw EngineError(where(c, m) + ": secular terms remain at " + cond.harmonic +
                                      " after the amplitude equations: " + show(cond.secular));
                }
            }
        }
        check_time(c, m);
        const ex u = particular(c, m, h);
        // Before the reconstitution check: without an unknown to hold u, that check fails too,
        // and it would report the spec's omission as an internal error (issue 13's dsp_eps40).
        if (!current && !u.is_zero()) {
            throw rejected(c, m, "non-resonant forcing " + show(u) +
                                 " but the expansion of " + spec_.coordinates[c].name +
                                 " has no unknown at this order (add one to `expansion`)");
        }
        if (options_.self_checks && options_.reconstitution_check && m > plans_[c].first) {
            check_reconstituted(c, m, h, current && !eqs_.unknowns[*current].leading ? u : ex(0), placeholder_values[i]);
            reconstituted = true;
        }
        if (!current) continue;
        if (eqs_.unknowns[*current].leading) continue;
        if (options_.self_checks && !vanishes((jets_.conjugate(u) - u).expand())) {
            throw EngineError(where(c, m) + ": the correction " + eqs_.unknowns[*current].name + " is not real: " + show(u));
        }
        solutions_[*current] = u;
        corrections_real = options_.self_checks;
    }
    if (options_.self_checks && !conds.empty()) report.checks.push_back("secular terms vanish with the amplitude equations");
    if (reconstituted) report.checks.push_back("the equations of motion hold with d/dt composed along the slow flows");
    if (options_.self_checks && corrections_real) report.checks.push_back("corrections are real");
}

void Engine::check_time(std::size_t c, int m) const {
    const double limit = options_.limits.max_order_seconds;
    if (!(limit > 0)) return;
    const auto now = std::chrono::steady_clock::now();
    const double order = std::chrono::duration<double>(now - order_start_).count();
    if (order <= limit) return;
    const double total = std::chrono::duration<double>(now - started_).count();
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << "the derivation stopped at " << order_name(m) << " (in the equation for "
       << spec_.coordinates[c].name << "): that order has taken " << order << " s, more than the limit of " << std::defaultfloat << limit
       << " s per order (--max-order-seconds; " << std::fixed << total << " s in all): raise the limit, or carry the expansion to fewer orders";
    throw ExpansionError(spec_.coordinates[c].expansion_where, os.str());
}

Derivation Engine::run() {
    plan();
    Derivation out;
    for (int m = 0; m <= eqs_.max_order; ++m) {
        order_start_ = std::chrono::steady_clock::now();
        OrderReport report;
        report.eps_power = numeric(m) / scales_.d;
        solve_order(m, report);
        const auto end = std::chrono::steady_clock::now();
        report.seconds = std::chrono::duration<double>(end - order_start_).count();
        if (!plans_.empty()) check_time(plans_.size() - 1, m);
        const double total = std::chrono::duration<double>(end - started_).count();
        if (options_.limits.progress && total > 1) {
            std::ostringstream os;
            os << std::fixed << std::setprecision(1) << spec_.name << ": " << order_name(m) << " done in " << report.seconds << " s ("
               << total << " s in all; the expansion goes to " << order_name(eqs_.max_order) << ")";
            options_.limits.progress(os.str());
        }
        out.orders.push_back(std::move(report));
    }
    Derivation r = result();
    r.orders = std::move(out.orders);
    r.warnings = warnings_;
    r.divisors = divisors_;
    return r;
}

Derivation Engine::result() {
    Derivation out;
    out.name = spec_.name;
    out.title = spec_.title;
    out.small = spec_.small();
    for (const auto& T : scales_.T) out.timescales.push_back(T);

    for (const auto& p : plans_) {
        const Mode& mode = p.mode;
        AmplitudeInfo info;
        info.name = jets_.name(mode.amp);
        info.unknown = eqs_.unknowns[mode.leading_unknown].name;
        info.coordinate = spec_.coordinates[eqs_.unknowns[mode.leading_unknown].coordinate].name;
        info.rotor = mode.rotor >= 0;
        info.frequency = mode.w;
        info.symbol = public_symbol_.at(mode.amp);
        out.amplitudes.push_back(info);
        if (mode.rotor >= 0) {
            const auto& rot = scales_.rotors[static_cast<std::size_t>(mode.rotor)];
            out.leading_solutions[info.unknown] =
                rot.slow_phase ? rot.r0 * scales_.T0() + rot.offset + rot.phase : rot.rate * scales_.T0() + rot.offset;
        } else {
            out.leading_solutions[info.unknown] =
                info.symbol * exp(GiNaC::I * mode.w * scales_.T0()) + GiNaC::conjugate(info.symbol) * exp(-GiNaC::I * mode.w * scales_.T0());
            if (auto f = forced_.find(mode.leading_unknown); f != forced_.end()) {
                out.leading_solutions[info.unknown] += publish(f->second);
                std::vector<ex> slow(scales_.T.begin() + 1, scales_.T.end());
                for (const auto& [key, coeff] : split_harmonics(f->second, scales_)) {
                    // The conjugates: the keys whose first non-zero exponent is negative.
                    int first = 0;
                    for (int n : key.z) first = first != 0 ? first : n;
                    if (first <= 0) continue;
                    for (const auto& [lambda, phase] : split_slow_phases(publish(coeff), slow)) {
                        out.forced.push_back({info.unknown, info.coordinate, harmonic_frequency(key, scales_), lambda, phase});
                    }
                }
            }
        }
    }
    // A slow phase's rates are states of their own: one real "amplitude" each.
    const std::size_t listed = out.amplitudes.size();
    for (std::size_t i = 0; i < listed; ++i) {
        const AmplitudeInfo info = out.amplitudes[i];
        int amp = -1;
        for (std::size_t a = 0; a < jets_.amplitude_count(); ++a) {
            if (jets_.name(static_cast<int>(a)) == info.name) amp = static_cast<int>(a);
        }
        if (amp < 0 || !jets_.rates_are_states(amp)) continue;
        for (std::size_t p = 1; p < scales_.T.size(); ++p) {
            if (!jets_.second_equation(amp, static_cast<int>(p))) continue;
            AmplitudeInfo rate = info;
            rate.symbol = jets_.first(amp, false, static_cast<int>(p));
            rate.name = GiNaC::ex_to<GiNaC::symbol>(rate.symbol).get_name();
            out.amplitudes.push_back(rate);
        }
    }
    // Keep the order of `leading` in the spec.
    std::stable_sort(out.amplitudes.begin(), out.amplitudes.end(), [&](const AmplitudeInfo& a, const AmplitudeInfo& b) {
        auto rank = [&](const std::string& n) {
            for (std::size_t i = 0; i < spec_.leading.size(); ++i) {
                const auto& phase = spec_.leading[i].phase;
                if (spec_.leading[i].amplitude == n || (!phase.empty() && n.rfind(phase, 0) == 0)) return i;
            }
            return spec_.leading.size();
        };
        return rank(a.name) < rank(b.name);
    });
    for (const auto& info : out.amplitudes) {
        int amp = -1;
        for (std::size_t a = 0; a < jets_.amplitude_count(); ++a) {
            if (jets_.name(static_cast<int>(a)) == info.name) amp = static_cast<int>(a);
        }
        if (amp < 0) continue;  // a slow phase's rate: its equation is listed with the phase
        for (std::size_t p = 1; p < scales_.T.size(); ++p) {
            if (auto g = jets_.second_equation(amp, static_cast<int>(p))) {
                // A slow phase: d(phase)/dTk = its rate, a state; d(rate)/dTk = g.
                const ex rate = jets_.first(amp, false, static_cast<int>(p));
                const std::string k = std::to_string(scales_.timescales[p]);
                out.equations.push_back({info.name, scales_.timescales[p], rate, ex(1)});
                out.equations.push_back({info.name + "_T" + k, scales_.timescales[p], publish(*g), ex(1)});
                continue;
            }
            auto f = jets_.equation(amp, false, static_cast<int>(p));
            if (!f) continue;
            AmplitudeEquation eq;
            eq.amplitude = info.name;
            eq.timescale = scales_.timescales[p];
            eq.rhs = publish(*f);
            eq.natural_factor = info.rotor ? ex(1) : ex(2 * GiNaC::I * info.frequency);
            out.equations.push_back(eq);
        }
    }
    for (const auto& [index, value] : solutions_) {
        out.corrections.push_back({eqs_.unknowns[index].name, publish(value)});
    }
    // The rates to the last time scale, now that every correction is known.
    for (std::size_t r = 0; r < scales_.rotors.size(); ++r) {
        if (scales_.rotors[r].slow_phase) {
            for (auto& rate : phase_initial_rates(r)) out.rotor_rates.push_back(std::move(rate));
            continue;
        }
        if (!scales_.rotors[r].has_rate) continue;
        try {
            rotor_phase(r, eqs_.max_order + 1, scales_.timescales.back());
        } catch (const ExpansionError&) {
            // A rate that cannot be fixed is only an error where a near-resonance needs it.
        }
        if (rate_.count(r)) out.rotor_rates.push_back({scales_.rotors[r].amplitude, rate_.at(r).second});
    }
    return out;
}

}  // namespace

// The parameters under a non-integer power in an oscillator frequency (sqrt(k/m)), each with a
// positive symbol of its name: parameters inside a frequency are positive, and GiNaC simplifies
// conjugate((k/m)^(-1/2)) and 1/sqrt(k/m) - sqrt(m/k) only for positive symbols, which the
// engine's conjugate-symmetry and vanishing checks need. None for rational frequencies or
// polynomial ones (w0): the common path is unchanged.
GiNaC::exmap positive_parameters(const Spec& spec) {
    GiNaC::exmap to;
    for (const auto& mode : spec.leading) {
        if (mode.kind != ModeKind::oscillator) continue;
        bool radical = false;
        for (auto it = mode.frequency.preorder_begin(); it != mode.frequency.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::power>(*it) || !GiNaC::is_a<numeric>(it->op(1))) continue;
            const bool symbolic_base = !GiNaC::is_a<numeric>(it->op(0).evalf());
            radical = radical || (symbolic_base && !GiNaC::ex_to<numeric>(it->op(1)).is_integer());
        }
        if (!radical) continue;
        for (const auto& p : spec.parameters) {
            const ex s = spec.symbols.at(p);
            if (mode.frequency.has(s) && to.count(s) == 0) to[s] = GiNaC::possymbol(p);
        }
    }
    return to;
}

Derivation derive(const Spec& spec, const DeriveOptions& options) {
    const GiNaC::exmap to = positive_parameters(spec);
    if (to.empty()) {
        Engine engine(spec, options);
        Derivation d = engine.run();
        add_physical(spec, d);  // nothing unless leading: {modes: [...]}
        return d;
    }
    const PositiveParameters positive(to);
    Spec inner = spec;
    for (auto& c : inner.coordinates) c.rhs = positive.to(c.rhs);
    for (auto& mode : inner.leading) mode.frequency = positive.to(mode.frequency);
    Engine engine(inner, options);
    Derivation d = engine.run();
    // Back to the spec's symbols, which the printers and the generated code know.
    const auto back = [&](ex& e) { e = positive.back(e); };
    for (auto& eq : d.equations) {
        back(eq.rhs);
        back(eq.natural_factor);
    }
    for (auto& c : d.corrections) back(c.value);
    for (auto& r : d.rotor_rates) back(r.expansion);
    for (auto& [name, value] : d.leading_solutions) back(value);
    for (auto& a : d.amplitudes) back(a.frequency);
    for (auto& v : d.divisors) {
        back(v.w);
        back(v.omega);
    }
    for (auto& f : d.forced) {
        back(f.coefficient);
        back(f.slow_phase);
    }
    d.positive = positive;
    add_physical(spec, d);
    return d;
}

}  // namespace secular
