#include "symbolic/reconstitution.h"

#include <map>

namespace secular {

std::vector<ReconstitutedEquation> reconstitute(const Derivation& d, int upto) {
    // The time-scale symbols by k, to rewrite T_k = eps^(k-j) T_j.
    std::map<int, GiNaC::ex> scale;
    for (const auto& T : d.timescales) {
        const std::string name = GiNaC::ex_to<GiNaC::symbol>(T).get_name();
        scale[std::stoi(name.substr(1))] = T;
    }
    std::vector<ReconstitutedEquation> out;
    for (const auto& info : d.amplitudes) {
        ReconstitutedEquation r{info.name, -1, 0, 0};
        for (const auto& eq : d.equations) {
            if (eq.amplitude != info.name || eq.rhs.is_zero() || (upto >= 0 && eq.timescale > upto)) continue;
            if (r.timescale < 0 || eq.timescale < r.timescale) r.timescale = eq.timescale;
        }
        if (r.timescale < 0) continue;
        GiNaC::exmap slow;
        for (const auto& [k, T] : scale) {
            if (k > r.timescale) slow[T] = pow(d.small, k - r.timescale) * scale.at(r.timescale);
        }
        for (const auto& eq : d.equations) {
            if (eq.amplitude != info.name || eq.rhs.is_zero() || (upto >= 0 && eq.timescale > upto)) continue;
            r.rhs += pow(d.small, eq.timescale - r.timescale) * eq.rhs.subs(slow, GiNaC::subs_options::no_pattern);
            ++r.orders;
        }
        r.rhs = r.rhs.expand();
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace secular
