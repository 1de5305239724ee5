#include "symbolic/engine/reconstitution.h"

#include "symbolic/algebra/ginac_util.h"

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
        int last = 0;  // the highest scale carried, a vanishing equation included
        for (const auto& eq : d.equations) {
            if (eq.amplitude != info.name || (upto >= 0 && eq.timescale > upto)) continue;
            last = std::max(last, eq.timescale);
            if (!eq.rhs.is_zero()) summed.push_back(&eq);
        }
        if (summed.empty()) continue;
        ReconstitutedEquation r{info.name, summed.front()->timescale, 0, 0};
        for (const auto* eq : summed) r.timescale = std::min(r.timescale, eq->timescale);
        r.orders = last - r.timescale + 1;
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

GiNaC::ex implicit_series(const GiNaC::ex& F, const GiNaC::ex& x, const GiNaC::ex& eps, const GiNaC::ex& x0, int n) {
    GiNaC::ex root = x0;
    const GiNaC::symbol c("c");
    for (int k = 1; k < n; ++k) {
        const GiNaC::ex trial = root + c * pow(eps, k);
        const GiNaC::ex f = GiNaC::series_to_poly(F.subs(x == trial).series(eps == 0, k + 1));
        const GiNaC::ex coeff = f.expand().coeff(eps, k).expand();
        const GiNaC::ex lin = coeff.coeff(c, 1).normal();
        if (coeff.degree(c) != 1 || lin.is_zero()) {
            throw ExpansionError("the root " + to_string(x0) + " of " + to_string(F) + " = 0 is not simple at " + to_string(eps) + "^" +
                                 std::to_string(k));
        }
        root += (-coeff.coeff(c, 0) / lin).normal() * pow(eps, k);
    }
    return root;
}

}  // namespace secular
