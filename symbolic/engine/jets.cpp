#include "symbolic/engine/jets.h"

#include "symbolic/engine/derivation.h"
#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <sstream>

namespace secular {

using GiNaC::ex;

Jets::Jets(const Scales& scales, MixedDerivatives mixed)
    : scales_(scales), mixed_(mixed), along_(scales.T.size()) {}

namespace {

// The slow positions of a multi-index as a sorted word (alpha[0], the fast time, left out).
std::vector<int> slow_word(const std::vector<int>& alpha) {
    std::vector<int> word;
    for (std::size_t p = 1; p < alpha.size(); ++p) word.insert(word.end(), static_cast<std::size_t>(alpha[p]), static_cast<int>(p));
    return word;
}

}  // namespace

int Jets::add_amplitude(const std::string& name, bool real, int rotor) {
    amps_.push_back({name, real, rotor});
    const int amp = static_cast<int>(amps_.size()) - 1;
    jet(amp, false, zero_alpha());
    if (!real) jet(amp, true, zero_alpha());
    return amp;
}

ex Jets::jet(int amp, bool conj, const std::vector<int>& alpha) {
    if (is_real(amp)) conj = false;
    Key key{amp, conj, alpha};
    if (auto it = index_.find(key); it != index_.end()) return entries_[it->second].symbol;
    std::string label = name(amp) + (conj ? "b" : "");
    std::string tex = conj ? "\\bar{" + name(amp) + "}" : name(amp);
    bool any = false;
    std::string tex_scales;
    for (std::size_t p = 1; p < alpha.size(); ++p) {
        for (int n = 0; n < alpha[p]; ++n) {
            label += (any ? "" : "_") + std::string("T") + std::to_string(scales_.timescales[p]);
            tex_scales += (any ? " " : "") + std::string("T_{") + std::to_string(scales_.timescales[p]) + "}";
            any = true;
        }
    }
    if (any) {
        // A derivative that is printed (a slow phase's rate, Theta_T2): the base as GiNaC
        // writes it (Theta -> \Theta), subscripted with its scales.
        std::ostringstream base;
        base << GiNaC::latex << GiNaC::realsymbol(name(amp));
        tex = (conj ? "\\bar{" + base.str() + "}" : base.str()) + "_{" + tex_scales + "}";
    }
    // A rotor's rate is the very symbol the harmonics use (P drifts with it).
    const int rotor = amps_[static_cast<std::size_t>(amp)].rotor;
    const bool base_rate = rotor >= 0 && !any;
    GiNaC::realsymbol symbol(label, tex);
    if (base_rate) {
        const auto& rot = scales_.rotors[static_cast<std::size_t>(rotor)];
        symbol = rot.slow_phase ? rot.phase : rot.rate;
    }
    entries_.push_back({amp, conj, alpha, symbol});
    index_.emplace(std::move(key), entries_.size() - 1);
    by_symbol_.emplace(symbol, entries_.size() - 1);
    return entries_.back().symbol;
}

std::vector<std::size_t> Jets::entries_in(const ex& e) const { return indices_in(e, by_symbol_); }

ex Jets::base(int amp, bool conj) { return jet(amp, conj, zero_alpha()); }

ex Jets::first(int amp, bool conj, int position) {
    auto alpha = zero_alpha();
    alpha[static_cast<std::size_t>(position)] = 1;
    return jet(amp, conj, alpha);
}

ex Jets::d0(const ex& e) const {
    ex r = e.diff(scales_.T0());
    for (std::size_t j = 0; j < scales_.z.size(); ++j) r += e.diff(scales_.z[j]) * GiNaC::I * scales_.wb[j] * scales_.z[j];
    for (const auto& rot : scales_.rotors) {
        r += e.diff(rot.drift) * GiNaC::I * (rot.rate - rot.r0) * rot.drift;
    }
    return r.expand();
}

ex Jets::d(int position, const ex& e) {
    if (mixed_ == MixedDerivatives::lowest_scale_first) return chain(position, e);
    return along(position, e);
}

ex Jets::along(int position, const ex& e) {
    auto& memo = along_[static_cast<std::size_t>(position)];
    if (auto it = memo.find(e); it != memo.end()) return it->second;
    ex value = reduce(chain(position, reduce(e)));
    memo.emplace(e, value);
    return value;
}

ex Jets::chain(int position, const ex& e) {
    const auto p = static_cast<std::size_t>(position);
    ex r = e.diff(scales_.T[p]);
    // A snapshot of the entries in e: jet() below may grow entries_.
    for (std::size_t i : entries_in(e)) {
        auto alpha = entries_[i].alpha;
        alpha[p] += 1;
        const ex next = jet(entries_[i].amp, entries_[i].conj, alpha);
        r += e.diff(entries_[i].symbol) * next;
    }
    // P = exp(I*(A0 - r0)*T0) drifts on slow scales only through A0.
    for (std::size_t k = 0; k < scales_.rotors.size(); ++k) {
        const auto& rot = scales_.rotors[k];
        if (!e.has(rot.drift)) continue;
        int amp = -1;
        for (std::size_t a = 0; a < amps_.size(); ++a) {
            if (amps_[a].rotor == static_cast<int>(k)) amp = static_cast<int>(a);
        }
        r += e.diff(rot.drift) * GiNaC::I * scales_.T0() * first(amp, false, position) * rot.drift;
    }
    return r.expand();
}

ex Jets::apply(const std::vector<int>& alpha, const ex& e) {
    ex r = e;
    for (int n = 0; n < alpha[0]; ++n) r = d0(r);  // d/dT0 commutes with every D_k
    std::vector<int> word = slow_word(alpha);
    if (mixed_ == MixedDerivatives::lowest_scale_first) {
        for (int p : word) r = d(p, r);
        return r;
    }
    return *mean_over_orders(std::move(word), [&](const std::vector<int>& order) -> std::optional<ex> {
        ex v = r;
        for (auto it = order.rbegin(); it != order.rend(); ++it) v = d(*it, v);
        return v;
    });
}

std::optional<ex> Jets::mean_over_orders(std::vector<int> word,
                                         const std::function<std::optional<ex>(const std::vector<int>&)>& compose) {
    // next_permutation visits each distinct order once from the sorted word.
    ex sum = 0;
    int count = 0;
    do {
        const auto v = compose(word);
        if (!v) return std::nullopt;
        sum += *v;
        ++count;
    } while (std::next_permutation(word.begin(), word.end()));
    return count == 1 ? sum : (sum / count).expand();
}

void Jets::set_equation(int amp, bool conj, int position, const ex& rhs) {
    if (is_real(amp)) conj = false;
    equations_[{amp, conj, position}] = rhs;
    reduced_.clear();
    for (auto& memo : along_) memo.clear();
}

void Jets::set_second_equation(int amp, int position, const ex& rhs) {
    second_equations_[{amp, position}] = rhs;
    reduced_.clear();
    for (auto& memo : along_) memo.clear();
}

std::optional<ex> Jets::second_equation(int amp, int position) const {
    if (auto it = second_equations_.find({amp, position}); it != second_equations_.end()) return it->second;
    return std::nullopt;
}

std::optional<ex> Jets::equation(int amp, bool conj, int position) const {
    if (is_real(amp)) conj = false;
    if (auto it = equations_.find({amp, conj, position}); it != equations_.end()) return it->second;
    return std::nullopt;
}

ex Jets::reduce_ordered(const Entry& entry) {
    const auto value = mean_over_orders(slow_word(entry.alpha), [&](const std::vector<int>& order) -> std::optional<ex> {
        // D_w1 ... D_wn A = D_w1 ... D_w(n-1) g_wn: the innermost derivative first.
        auto eq = equation(entry.amp, entry.conj, order.back());
        if (!eq) return std::nullopt;  // an order whose equation is not known yet
        ex v = *eq;
        for (auto it = order.rbegin() + 1; it != order.rend(); ++it) v = d(*it, v);
        return v;
    });
    return value ? *value : ex(entry.symbol);
}

ex Jets::reduce_entry(std::size_t index) {
    if (auto it = reduced_.find(index); it != reduced_.end()) return it->second;
    const Entry entry = entries_[index];  // copy: entries_ may grow
    if (mixed_ == MixedDerivatives::ordered && !rates_are_states(entry.amp)) {
        ex value = reduce_ordered(entry);
        reduced_[index] = value;
        return value;
    }
    for (std::size_t p = 1; p < entry.alpha.size(); ++p) {
        if (entry.alpha[p] == 0) continue;
        auto eq = equation(entry.amp, entry.conj, static_cast<int>(p));
        if (!eq) continue;
        auto rest = entry.alpha;
        rest[p] -= 1;
        ex value = reduce(apply(rest, *eq));
        reduced_[index] = value;
        return value;
    }
    for (std::size_t p = 1; p < entry.alpha.size(); ++p) {
        if (entry.alpha[p] < 2) continue;
        auto eq = second_equation(entry.amp, static_cast<int>(p));
        if (!eq) continue;
        auto rest = entry.alpha;
        rest[p] -= 2;
        ex value = reduce(apply(rest, *eq));
        reduced_[index] = value;
        return value;
    }
    return entry.symbol;
}

ex Jets::reduce(const ex& e) {
    GiNaC::exmap subs;
    for (std::size_t i : entries_in(e)) {
        bool derivative = false;
        for (int a : entries_[i].alpha) derivative = derivative || a != 0;
        if (!derivative) continue;
        const ex v = reduce_entry(i);
        if (!v.is_equal(entries_[i].symbol)) subs[entries_[i].symbol] = v;
    }
    if (subs.empty()) return e;
    return e.subs(subs, GiNaC::subs_options::no_pattern).expand();
}

std::vector<ex> Jets::unknown_jets(const ex& e) const {
    std::vector<ex> out;
    for (std::size_t i : entries_in(e)) {
        const auto& entry = entries_[i];
        int order = 0;
        for (int a : entry.alpha) order += a;
        if (order == 1 && rates_are_states(entry.amp)) continue;  // a state of the slow flow
        if (order > 0) out.push_back(entry.symbol);
    }
    return out;
}

ex Jets::conjugate(const ex& e) {
    GiNaC::exmap swap;
    for (std::size_t i : entries_in(e)) {  // a snapshot: jet() may grow entries_
        const Entry entry = entries_[i];
        if (is_real(entry.amp)) continue;
        const ex other = jet(entry.amp, !entry.conj, entry.alpha);
        swap[entry.symbol] = other;
        swap[other] = entry.symbol;
    }
    for (const auto& z : scales_.z) swap[z] = 1 / z;
    for (const auto& rot : scales_.rotors) swap[rot.drift] = 1 / rot.drift;
    return e.subs(swap, GiNaC::subs_options::no_pattern).conjugate().expand();
}

}  // namespace secular
