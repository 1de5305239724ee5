#include "symbolic/reconstitution.h"

#include <algorithm>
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
        std::vector<const AmplitudeEquation*> summed;
        for (const auto& eq : d.equations) {
            if (eq.amplitude == info.name && !eq.rhs.is_zero() && (upto < 0 || eq.timescale <= upto)) summed.push_back(&eq);
        }
        if (summed.empty()) continue;
        ReconstitutedEquation r{info.name, summed.front()->timescale, 0, static_cast<int>(summed.size())};
        for (const auto* eq : summed) r.timescale = std::min(r.timescale, eq->timescale);
        GiNaC::exmap slow;
        for (const auto& [k, T] : scale) {
            if (k > r.timescale) slow[T] = pow(d.small, k - r.timescale) * scale.at(r.timescale);
        }
        for (const auto* eq : summed) {
            r.rhs += pow(d.small, eq->timescale - r.timescale) * eq->rhs.subs(slow, GiNaC::subs_options::no_pattern);
        }
        r.rhs = r.rhs.expand();
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace secular
