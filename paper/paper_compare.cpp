// The generated code of a study (compiled at run time, numeric/jit/) against the functions typed
// by hand from the paper (paper/handwritten/), with sampling ranges and the side-by-side
// integration from the spec's `certify` section (numeric/compare.h).
#include "paper/paper.h"

#include "paper/handwritten/paper_adapters.h"
#include "study/numbers.h"
#include "symbolic/spec/spec.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace secular::paper {

CompareOutcome compare_with_paper(const Study& study) {
    const Spec& spec = study.spec();
    const std::string& spec_path = spec.file;
    bool any = false;
    for (const auto& h : handwritten::paper_functions()) any = any || h.system == spec.name;
    if (!any) {
        throw InputError({spec_path, 0, 0}, "no hand-written functions for the system `" + spec.name +
                                                "` (paper/handwritten/ types the paper's: parametric_duffing, dimer_well, dimer_sliding)");
    }
    // The spec's own generated code, compiled at run time or from the cache (numeric/jit/).
    const auto* system = &study.compiled().system();

    numeric::CompareOptions options;
    std::vector<double> eps_list = spec.certify ? spec.certify->eps : std::vector<double>{};
    if (eps_list.empty()) eps_list = {0.01, 0.1};
    const double eps_lo = *std::min_element(eps_list.begin(), eps_list.end());
    const double eps_hi = *std::max_element(eps_list.begin(), eps_list.end());
    const double eps_mid = (eps_lo + eps_hi) / 2;
    // Parameters around the certify values: c +- max(|c|, 1)/2; eps over the certify list.
    std::vector<double> centre;
    for (const auto& name : system->parameters) {
        if (name == system->parameters.front()) {
            options.parameter_ranges.push_back({eps_lo == eps_hi ? eps_lo / 2 : eps_lo, eps_hi});
            continue;
        }
        double c = 0;
        if (spec.certify && spec.certify->parameters.count(std::string(name))) {
            c = study.at(eps_mid).value(spec.certify->parameters.at(std::string(name)), "the parameter " + std::string(name));
        }
        const double w = std::max(std::abs(c), 1.0) / 2;
        options.parameter_ranges.push_back({c - w, c + w});
    }

    // The side-by-side integration: the largest eps, the certify initial conditions.
    std::vector<std::string> notes;
    if (spec.certify) {
        const StudyNumbers at = study.at(eps_hi);
        options.parameters.push_back(eps_hi);
        for (std::size_t i = 1; i < system->parameters.size(); ++i) {
            const std::string name(system->parameters[i]);
            options.parameters.push_back(spec.certify->parameters.count(name)
                                             ? at.value(spec.certify->parameters.at(name), "the parameter " + name)
                                             : 0.0);
        }
        const auto& full = system->full();
        options.initial.assign(full.dimension(), 0.0);
        for (const auto& [coordinate, ic] : spec.certify->initial) {
            for (std::size_t i = 0; i < full.dimension(); ++i) {
                if (full.state[i] == coordinate) {
                    options.initial[i] = at.value(ic.value, "the initial value of " + coordinate);
                    options.initial[i + 1] = at.value(ic.rate, "the initial rate of " + coordinate);
                }
            }
        }
        const double horizon = spec.certify->horizon > 0 ? spec.certify->horizon : 1.0;
        options.t_end = horizon / std::pow(eps_hi, system->slow_timescale);
    }

    CompareOutcome outcome;
    outcome.comparison = numeric::compare(*system, handwritten::paper_functions(), options);
    auto& c = outcome.comparison;
    outcome.json = numeric::to_json(c);
    outcome.json["spec"] = spec_path;
    outcome.json["generated_from"] = system->spec_file;
    outcome.json["compiled_code"] = study.compiled().library().string();
    return outcome;
}

}  // namespace secular::paper
