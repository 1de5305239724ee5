// Integrating the full equations of a study (`secular simulate`), on the spec's generated code
// compiled at run time (numeric/jit/; numeric/runtime_rhs.h when the spec cannot be derived or
// compiled), with the energy monitored when the system is conservative.
#pragma once

#include "numeric/integrator.h"
#include "study/study.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace secular {

struct SimulationRequest {
    std::optional<double> eps;                                 // none: the first of certify.eps
    std::vector<std::string> set;                              // P=V, V a number or an expression in eps
    std::vector<std::string> initial;                          // Q=V or diff(Q,t)=V
    std::optional<double> seed_amplitude;                      // a seed perturbation of that size (study/seed.h) added
    std::optional<std::uint64_t> seed;                         // its direction (default: default_seed)
    std::optional<double> t_end;                               // none: certify.horizon in t
    double rtol = 1e-10;
    double atol = 1e-12;
    std::string method = "auto";
    std::string format = "json";  // json | csv (the trajectory)
    std::size_t samples = 0;      // output points (csv) / energy checks (json); 0: about 20 per fast period
    std::function<void(const std::string&)> message;  // notes and progress lines; may be empty
};

struct SimulationResult {
    nlohmann::ordered_json json;  // what `secular simulate` prints with format json (built for csv too: --json FILE)
    std::string csv;              // format csv: the trajectory (header: t and the csv_name of each state)
    std::vector<std::string> names;  // the state's names (u, diff(u,t), ...), as in the JSON
    numeric::IntegrationStats stats;
    std::optional<double> energy_drift;  // max relative drift, conservative systems
};

// Throws InputError for bad options, numeric::IntegrationError when the integration fails.
SimulationResult simulate(const Study& study, const SimulationRequest& request);

// The seed of the perturbations when none is given (simulate and response say which they used).
inline constexpr std::uint64_t default_seed = 1;

// The CSV name of a state variable: `diff(u,t)` becomes `du_dt` (a name without commas or
// parentheses, which every CSV reader, numpy.genfromtxt(names=True) included, takes as is).
std::string csv_name(const std::string& state_name);

}  // namespace secular
