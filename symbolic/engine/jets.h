// Slow amplitudes, their derivatives ("jets") and the time-derivative operators.
//
// An amplitude A(T1, T2, ...) and its conjugate are independent real symbols A, Ab; a
// derivative such as d2A/dT1^2 is a symbol of its own. Once dA/dTk = g_k is known, every
// jet containing a Tk derivative is reduced with it (this is how second slow
// derivatives are eliminated with lower-order equations).
//
// The slow derivatives are derivations along the flows, D_k F = dF/dTk + g_k . grad F,
// and do not commute when the flows do not: D_j D_k A = D_j g_k differs from D_k g_j.
// d/dt = sum eps^k D_k, so d^2/dt^2 holds both orders of each mixed pair; a symmetric
// jet such as A_T1T2 (and apply() with a multi-index) stands for the mean over the
// distinct orders of its derivatives (docs/higher-orders.md).
#pragma once

#include "symbolic/engine/multiple_scales.h"
#include "symbolic/engine/scales.h"

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace secular {

class Jets {
public:
    explicit Jets(const Scales& scales, MixedDerivatives mixed = MixedDerivatives::ordered);

    // Registers an amplitude; a rotor rate is real (its conjugate is itself).
    int add_amplitude(const std::string& name, bool real, int rotor = -1);
    // A slow phase: its first derivatives (the rates) are states of the slow flow, with
    // second-order equations, not unknowns to eliminate.
    void mark_rates_as_states(int amp) { amps_[static_cast<std::size_t>(amp)].rates_are_states = true; }
    [[nodiscard]] bool rates_are_states(int amp) const { return amps_[static_cast<std::size_t>(amp)].rates_are_states; }
    [[nodiscard]] std::size_t amplitude_count() const { return amps_.size(); }
    [[nodiscard]] const std::string& name(int amp) const { return amps_[static_cast<std::size_t>(amp)].name; }
    [[nodiscard]] bool is_real(int amp) const { return amps_[static_cast<std::size_t>(amp)].real; }

    // d^alpha A (alpha over the slow time scales, positions 1..n-1 of Scales::T; alpha[0] unused).
    GiNaC::ex jet(int amp, bool conj, const std::vector<int>& alpha);
    GiNaC::ex base(int amp, bool conj);                  // A or Ab
    GiNaC::ex first(int amp, bool conj, int position);   // dA/dT_position
    [[nodiscard]] std::vector<int> zero_alpha() const { return std::vector<int>(scales_.T.size(), 0); }

    // d/dT0 and D_position (position >= 1) of an expression in z, P, T0, slow symbols. With
    // ordered mixed derivatives, d() reduces e with the known equations first, so that D_p
    // acts on the flows themselves, and reduces its result.
    [[nodiscard]] GiNaC::ex d0(const GiNaC::ex& e) const;
    GiNaC::ex d(int position, const GiNaC::ex& e);
    // D_position along the flows whatever the reduction: e reduced, the chain rule, reduced
    // again (the engine's reconstitution check composes d/dt with it).
    GiNaC::ex along(int position, const GiNaC::ex& e);
    // prod_p D_p^alpha[p] of e, alpha over all positions including 0; with ordered mixed
    // derivatives, the mean over the distinct orders of the slow derivations.
    GiNaC::ex apply(const std::vector<int>& alpha, const GiNaC::ex& e);

    // Records dA/dT_position = rhs (rhs in base amplitudes, slow factors, parameters).
    void set_equation(int amp, bool conj, int position, const GiNaC::ex& rhs);
    [[nodiscard]] std::optional<GiNaC::ex> equation(int amp, bool conj, int position) const;
    // Records d2A/dT_position^2 = rhs for a real amplitude whose first derivative is a state
    // of its own (a rotor's slow phase).
    void set_second_equation(int amp, int position, const GiNaC::ex& rhs);
    [[nodiscard]] std::optional<GiNaC::ex> second_equation(int amp, int position) const;

    // Substitutes every jet that known equations determine.
    GiNaC::ex reduce(const GiNaC::ex& e);
    // Jets still present in e (the unknown slow derivatives).
    [[nodiscard]] std::vector<GiNaC::ex> unknown_jets(const GiNaC::ex& e) const;

    // Complex conjugate: A <-> Ab (and their jets), z -> 1/z, P -> 1/P, I -> -I.
    GiNaC::ex conjugate(const GiNaC::ex& e);

private:
    struct Amplitude {
        std::string name;
        bool real = false;
        int rotor = -1;
        bool rates_are_states = false;
    };
    struct Entry {
        int amp;
        bool conj;
        std::vector<int> alpha;
        GiNaC::realsymbol symbol;
    };
    using Key = std::tuple<int, bool, std::vector<int>>;

    GiNaC::ex reduce_entry(std::size_t index);
    // The entries whose symbols occur in e, in index order (one traversal of e).
    [[nodiscard]] std::vector<std::size_t> entries_in(const GiNaC::ex& e) const;
    GiNaC::ex reduce_ordered(const Entry& entry);
    // The mean of compose(order) over the distinct orders of a sorted word of slow positions;
    // nothing if compose gives nothing for one of them.
    static std::optional<GiNaC::ex> mean_over_orders(std::vector<int> word,
                                                     const std::function<std::optional<GiNaC::ex>(const std::vector<int>&)>& compose);
    // The chain rule for D_position, jets of jets left as symbols.
    GiNaC::ex chain(int position, const GiNaC::ex& e);

    const Scales& scales_;
    MixedDerivatives mixed_;
    std::vector<Amplitude> amps_;
    std::vector<Entry> entries_;
    std::map<Key, std::size_t> index_;
    std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> by_symbol_;
    std::map<std::tuple<int, bool, int>, GiNaC::ex> equations_;
    std::map<std::pair<int, int>, GiNaC::ex> second_equations_;
    std::map<std::size_t, GiNaC::ex> reduced_;  // memo, cleared when an equation is added
    // memo of along(), per position, cleared with reduced_ (the engine's placeholders and its
    // reconstitution check ask for the same derivatives)
    std::vector<std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>> along_;
};

}  // namespace secular
