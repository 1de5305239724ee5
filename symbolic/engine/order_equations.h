// The equations of motion, expanded in powers of mu (eps = mu^d) with the unknown
// functions u0, u1, ... and their derivatives in T0, T1, ... as placeholders.
//
// Built once per spec; the engine then substitutes known solutions order by order.
#pragma once

#include "symbolic/engine/scales.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace secular {

struct Unknown {
    std::string name;         // u1
    std::size_t coordinate;   // index into Spec::coordinates
    int order;                // power of mu at which it enters
    bool leading;             // the order-one unknown of its coordinate
};

// Placeholders d^alpha u for unknown functions (alpha over all time scales, T0 included).
class Placeholders {
public:
    GiNaC::ex get(std::size_t unknown, const std::vector<int>& alpha);
    // The placeholder if it was ever created, 0 otherwise (it then occurs nowhere).
    [[nodiscard]] GiNaC::ex find(std::size_t unknown, const std::vector<int>& alpha) const;
    struct Entry {
        std::size_t unknown;
        std::vector<int> alpha;
        GiNaC::realsymbol symbol;
    };
    [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
    // The entries whose placeholders occur in e, in index order (one traversal of e).
    [[nodiscard]] std::vector<std::size_t> entries_in(const GiNaC::ex& e) const;
    void set_names(std::vector<std::string> names, std::vector<int> timescales);

private:
    std::vector<std::string> names_;
    std::vector<int> timescales_;
    std::vector<Entry> entries_;
    std::map<std::pair<std::size_t, std::vector<int>>, std::size_t> index_;
    std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> by_symbol_;
};

struct OrderEquations {
    std::vector<Unknown> unknowns;
    Placeholders placeholders;
    // residual[c][m]: coefficient of mu^m of q_c'' - rhs_c, m from 0 to max_order.
    std::vector<std::map<int, GiNaC::ex>> residual;
    int max_order = 0;
};

// The generators of the frequencies (symbolic/algebra/frequencies.h), eps = mu^d, time-scale and rotor
// symbols. Throws InputError for frequencies whose independence cannot be decided, forcing
// frequencies that are not expressions of the parameters, or time scales missing for a
// detuned forcing.
Scales make_scales(const Spec& spec);

// ratio as the exponent of a harmonic z^n; ExpansionError naming `what`, at `where` (the spec
// entry the frequency comes from), when it is not an integer of at most a million in size.
int harmonic_number(const GiNaC::numeric& ratio, const std::string& what, const SourceLocation& where);

// Substitutes the expansion, d/dt = sum eps^k d/dTk, converts the explicit time
// dependence and the rotor phases into harmonics, and Taylor-expands.
OrderEquations expand_orders(const Spec& spec, const Scales& scales);

}  // namespace secular
