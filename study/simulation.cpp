// Integrating the full equations of a study (`secular simulate`): on the spec's generated code
// compiled at run time (numeric/jit/), or on numeric/runtime_rhs.h when there is none; the energy
// monitored when the system is conservative (numeric/energy.h).
#include "study/simulation.h"

#include "io/text.h"
#include "symbolic/algebra/frequencies.h"

#include "numeric/energy.h"
#include "numeric/generated_integrate.h"
#include "numeric/generated_registry.h"
#include "numeric/integrator.h"
#include "numeric/jit/compiled_system.h"
#include "numeric/runtime_rhs.h"
#include "symbolic/spec/spec.h"
#include "study/numbers.h"
#include "study/seed.h"

#include <ginac/ginac.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace secular {

std::string csv_name(const std::string& state_name) {
    // diff(q,t) -> dq_dt; anything else as it is (coordinates are identifiers).
    if (state_name.starts_with("diff(") && state_name.ends_with(")")) {
        const std::string inside = state_name.substr(5, state_name.size() - 6);
        if (const auto comma = inside.find(','); comma != std::string::npos && inside.find(',', comma + 1) == std::string::npos)
            return "d" + inside.substr(0, comma) + "_d" + inside.substr(comma + 1);
    }
    return state_name;
}

namespace {

// The run, resolved from the spec and the options.
struct Setup {
    double eps = 0;
    std::map<std::string, double> parameters;
    std::vector<double> y0;  // in the order of RuntimeRhs::state_names(), the seed perturbation added
    std::vector<double> perturbation;  // the seed perturbation (none without --seed-amplitude)
    double t_end = 0;
};

// The frequencies of the leading order's oscillators (none when it has no oscillator).
// A frequency with parameters takes their values (an unknown value: 1, as no oscillator).
std::vector<double> oscillator_frequencies(const Spec& spec, const std::map<std::string, double>& values) {
    std::vector<double> out;
    for (const auto& m : spec.leading)
        if (m.kind == ModeKind::oscillator) out.push_back(frequency_value(m.frequency, values).value_or(1.0));
    return out;
}

// The fastest oscillation of the leading order (1 when it has no oscillator): what bounds an
// accurate step from above.
double fastest_frequency(const Spec& spec, const std::map<std::string, double>& values) {
    double fastest = 0;
    for (const double w : oscillator_frequencies(spec, values)) fastest = std::max(fastest, std::abs(w));
    return fastest > 0 ? fastest : 1;
}

// A final time that no integrator can reach within its step budget (IntegratorOptions::
// max_steps), refused before any code is compiled: an accurate step resolves the fastest
// oscillation, so it is at most a period long (at least one step a period; the explicit methods
// take ten or more). Without this, --t-end 1e300 ran until "too many steps" after a long wait.
void check_step_budget(const Spec& spec, double t_end, const SourceLocation& where, const std::map<std::string, double>& values) {
    const double period = 2 * M_PI / fastest_frequency(spec, values);
    const double periods = t_end / period;
    const long max_steps = numeric::IntegratorOptions{}.max_steps;
    const auto budget = static_cast<double>(max_steps);
    if (periods <= budget) return;
    std::ostringstream os;
    os << std::setprecision(6) << "t_end = " << t_end << " is " << periods << " periods (of " << period
       << ") of the fastest oscillation of the leading order; an integration takes at most " << max_steps
       << " steps, and at least one a period: give a final time of at most " << budget * period;
    throw InputError(where, os.str());
}

Setup resolve(const SimulationRequest& c, const Study& study) {
    const Spec& spec = study.spec();
    const SourceLocation where{spec.file, 0, 0};
    Setup s;
    // epsilon
    // A value given is used as given (NaN is not "not given"): checked below.
    if (c.eps) {
        s.eps = *c.eps;
    } else if (spec.certify && !spec.certify->eps.empty()) {
        s.eps = spec.certify->eps.front();
    } else {
        throw InputError(where, "no value of " + spec.small_name + ": give --eps (the spec has no certify.eps)");
    }
    if (!std::isfinite(s.eps) || !(s.eps > 0)) throw InputError({"--eps", 0, 0}, spec.small_name + " must be a finite positive number, got " + std::to_string(s.eps));

    // parameters
    const StudyNumbers at = study.at(s.eps);
    if (spec.certify)
        for (const auto& [name, value] : spec.certify->parameters) s.parameters[name] = at.value(value, "the parameter " + name);
    for (const auto& text : c.set) {
        const auto [name, value] = parameter_assignment(text, spec);
        s.parameters[name] = at.option_value(value, "--set " + name);
    }
    for (const auto& name : spec.parameters)
        if (s.parameters.count(name) == 0)
            throw InputError(where, "no value for the parameter '" + name + "': give --set " + name + "=V");

    s.y0 = at.initial_state(c.initial);
    if (c.seed && !c.seed_amplitude)
        throw InputError({"--seed", 0, 0}, "--seed chooses the direction of a seed perturbation: give its size with --seed-amplitude A");
    if (c.seed_amplitude) {
        if (!std::isfinite(*c.seed_amplitude) || *c.seed_amplitude < 0)
            throw InputError({"--seed-amplitude", 0, 0}, "the seed amplitude must be a finite number >= 0, got " + std::to_string(*c.seed_amplitude));
        s.perturbation = seed_perturbation(s.y0.size(), c.seed.value_or(default_seed), *c.seed_amplitude);
        for (std::size_t i = 0; i < s.y0.size(); ++i) s.y0[i] += s.perturbation[i];
    }

    // final time
    if (c.t_end) {
        s.t_end = *c.t_end;
    } else if (spec.certify) {
        const int k = spec.timescales.empty() ? 0 : spec.timescales.back();
        s.t_end = spec.certify->horizon / std::pow(s.eps, k);
    } else {
        throw InputError(where, "no final time: give --t-end (the spec has no certify.horizon)");
    }
    if (!(s.t_end > 0) || !std::isfinite(s.t_end)) throw InputError(where, "--t-end must be a positive number");
    check_step_budget(spec, s.t_end, c.t_end ? SourceLocation{"--t-end", 0, 0} : spec.certify->horizon_where, s.parameters);
    if (!(c.rtol > 0) || !(c.atol > 0) || !std::isfinite(c.rtol) || !std::isfinite(c.atol))
        throw InputError({"--rtol", 0, 0}, "--rtol and --atol must be finite positive numbers");
    return s;
}

// About 20 points per fast period (the slowest oscillator of `leading`), within [1001, 200001].
std::size_t automatic_samples(const Spec& spec, double t_end, const std::map<std::string, double>& values) {
    double slowest = 0;
    for (const double w : oscillator_frequencies(spec, values)) slowest = slowest == 0 ? w : std::min(slowest, w);
    const double period = slowest > 0 ? 2 * M_PI / slowest : 2 * M_PI;
    const double n = std::ceil(20 * t_end / period) + 1;
    return static_cast<std::size_t>(std::clamp(n, 1001.0, 200001.0));
}

}  // namespace


namespace {

// The spec's generated code, compiled at run time or from the cache (numeric/jit/), when its
// full state is laid out as the run-time one: then the run takes its full flow's compiled-in
// DOP853 (numeric/generated_integrate.h), the right-hand side inlined. When the spec cannot be
// derived (the code model needs the amplitude equations) or compiled, `why` says so and the
// caller integrates RuntimeRhs instead.
std::optional<numeric::CompiledSystem> compiled_system(const Study& study, const std::vector<std::string>& names, std::string& why) {
    try {
        numeric::CompiledSystem compiled = study.compiled();
        const auto& full = compiled.system().full();
        if (full.dimension() != names.size()) {
            why = "the generated full state differs from the spec's";
            return std::nullopt;
        }
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (full.state[i] != names[i]) {
                why = "the generated full state differs from the spec's";
                return std::nullopt;
            }
        }
        return compiled;
    } catch (const std::exception& e) {
        why = std::string("no generated code: ") + e.what();
        return std::nullopt;
    }
}

}  // namespace

SimulationResult simulate(const Study& study, const SimulationRequest& c) {
    const auto say = [&c](const std::string& line) {
        if (c.message) c.message(line);
    };
    const Spec& spec = study.spec();
    const Setup s = resolve(c, study);
    SimulationResult result;
    // The run-time rhs without its own compilation: it serves the energy check (and is
    // integrated only when the generated code is not available).
    numeric::RuntimeRhsOptions rhs_options;
    std::string not_compiled;
    const numeric::RuntimeRhs evaluated(spec, s.eps, s.parameters, {.allow_compile = false, .jacobian = false});
    const auto& names = evaluated.state_names();
    const std::optional<numeric::CompiledSystem> compiled_code = compiled_system(study, names, not_compiled);
    if (compiled_code) {
        for (const auto& note : compiled_code->notes()) say(note);
    } else {
        say(not_compiled + "; integrating the run-time right-hand side");
    }
    const generated::GeneratedSystem* generated_system = compiled_code ? &compiled_code->system() : nullptr;
    const generated::GeneratedFlow* compiled = generated_system != nullptr ? &generated_system->full() : nullptr;
    std::optional<numeric::RuntimeRhs> runtime;
    if (compiled == nullptr) runtime.emplace(spec, s.eps, s.parameters, rhs_options);
    const numeric::RuntimeRhs& rhs = runtime ? *runtime : evaluated;
    const numeric::OdeSystem system = rhs.system();
    std::vector<double> compiled_parameters;
    if (generated_system != nullptr) {
        for (const auto& p : generated_system->parameters) {
            compiled_parameters.push_back(p == spec.small_name ? s.eps : s.parameters.at(std::string(p)));
        }
    }

    const numeric::ConservativeCheck conservative = numeric::check_conservative(rhs);
    std::optional<numeric::EnergyMonitor> energy;
    if (conservative.conservative) {
        energy.emplace(compiled != nullptr ? numeric::EnergyFunction(rhs, numeric::ode_of(*compiled, compiled_parameters))
                                           : numeric::EnergyFunction(rhs),
                       s.y0.data());
    }

    const std::size_t samples = c.samples > 0 ? c.samples : automatic_samples(spec, s.t_end, s.parameters);
    const std::vector<double> times = numeric::uniform_times(0, s.t_end, samples);
    numeric::IntegratorOptions options;
    options.method = c.method;
    options.rtol = c.rtol;
    options.atol = c.atol;
    // dop853 reads the output times off its dense output instead of shortening a step to each
    // (at ~20 samples a period, a fifth of the steps were shortened ones; issue 26).
    options.dense_output = true;

    const bool csv = c.format == "csv";
    std::ostringstream table;  // the csv, written only when the run succeeded
    table << std::setprecision(17);
    if (csv) {
        // Names without commas (`du_dt` for diff(u,t)): a header every CSV reader takes.
        std::vector<std::string> header{"t"};
        for (const auto& n : names) {
            std::string column = csv_name(n);
            // Unique: a coordinate named du_dt beside u would meet diff(u,t)'s column.
            while (std::find(header.begin(), header.end(), column) != header.end()) column += '_';
            header.push_back(column);
        }
        for (std::size_t i = 0; i < header.size(); ++i) table << (i == 0 ? "" : ",") << header[i];
        table << '\n';
    }
    // The sampled states for the energy checks, computed after the integration (not timed).
    // Sized (so touched) before the clock starts: written at first touch in the sampler, its
    // pages cost a fault each, about 2 ms of the anchor's 64000 samples.
    std::vector<double> observed;
    std::size_t n_observed = 0;
    if (energy) observed.resize(times.size() * names.size());
    const auto start = std::chrono::steady_clock::now();
    auto last_report = start;
    unsigned sampled = 0;
    const numeric::Sampler sampler = [&](double t, const double* y) {
        if (csv) {
            table << t;
            for (std::size_t i = 0; i < names.size(); ++i) table << ',' << y[i];
            table << '\n';
        }
        if (energy && n_observed + names.size() <= observed.size()) {
            std::copy(y, y + names.size(), observed.begin() + static_cast<std::ptrdiff_t>(n_observed));
            n_observed += names.size();
        }
        // The clock every 256th sample: at 64000 samples a call each was a few percent of the run.
        if ((++sampled & 255U) != 0) return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_report > std::chrono::seconds(2)) {  // long runs show progress
            last_report = now;
            std::ostringstream os;
            os << "t = " << t << " of " << s.t_end << " (" << static_cast<int>(100 * t / s.t_end) << "%)";
            say(os.str());
        }
    };

    if (c.method == "taylor" && (compiled == nullptr || !compiled->has_taylor())) {
        // Taylor's method runs on recurrences generated from the spec (numeric/taylor.h).
        const std::string why = compiled == nullptr ? "the spec has no generated code here (" + not_compiled + ")"
                                                    : numeric::taylor_refusal(*compiled);
        throw InputError({"--method", 0, 0}, "taylor cannot integrate " + spec.name + ": " + why + "; use --method dop853");
    }
    std::vector<double> y = s.y0;
    numeric::IntegrationStats stats;
    if (compiled != nullptr) {
        stats = numeric::integrate_flow(*compiled, compiled_parameters, 0, s.t_end, y, options, times, sampler, spec.name);
    } else {
        stats = numeric::integrate(system, 0, s.t_end, y, options, times, sampler);
    }
    result.stats = stats;
    result.names = names;
    if (stats.stiff_from >= 0) {
        std::ostringstream os;
        os << stats.method << " took " << stats.steps << " steps: the problem seems stiff from t = " << stats.stiff_from
           << " on (its step is held down by stability, not accuracy); an implicit method takes far fewer: --method cvode-bdf";
        say(os.str());
    }

    if (energy) {
        for (std::size_t k = 0; k + names.size() <= n_observed; k += names.size()) energy->observe(&observed[k]);
        result.energy_drift = energy->max_relative_drift();
    }
    // The JSON also beside the CSV (simulate --format csv --json FILE).
    if (csv) result.csv = table.str();

    nlohmann::ordered_json j;
    j["spec"] = spec.file;
    j["name"] = spec.name;
    j["eps"] = s.eps;
    j["parameters"] = nlohmann::ordered_json::object();
    for (const auto& p : spec.parameters) j["parameters"][p] = s.parameters.at(p);
    j["initial"] = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < names.size(); ++i) j["initial"][names[i]] = s.y0[i];
    if (!s.perturbation.empty()) {  // the initial state above has it added
        nlohmann::ordered_json d = nlohmann::ordered_json::object();
        for (std::size_t i = 0; i < names.size(); ++i) d[names[i]] = s.perturbation[i];
        j["seed"] = {{"seed", c.seed.value_or(default_seed)}, {"amplitude", *c.seed_amplitude}, {"perturbation", d}};
    }
    j["t_end"] = s.t_end;
    j["method"] = stats.method;
    j["rtol"] = c.rtol;
    j["atol"] = c.atol;
    j["rhs_backend"] = compiled != nullptr ? std::string("compiled") : rhs.backend_name();
    if (compiled != nullptr) {
        j["compiled_code"] = {{"library", compiled_code->library().string()},
                {"from_cache", compiled_code->origin() == numeric::CompiledOrigin::cache},
                {"spec_hash", std::string(generated_system->spec_hash)},  // the text the code was generated from
                {"integrator", options.method == "taylor"                        ? "generated Taylor recurrences"
                               : numeric::uses_compiled_in(*compiled, options) ? "compiled-in dop853"
                                                                               : "through the generated rhs"}};
    } else {
        j["rhs_backend_note"] = not_compiled + (rhs.fallback_reason().empty() ? "" : "; " + rhs.fallback_reason());
    }
    j["final"] = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < names.size(); ++i) j["final"][names[i]] = y[i];
    j["rhs_evals"] = stats.rhs_evals;
    j["steps"] = stats.steps;
    j["failed_steps"] = stats.failed_steps;
    j["wall_s"] = stats.wall_s;
    j["cpu_s"] = stats.cpu_s;
    if (stats.stiff_from >= 0) j["stiff_from"] = stats.stiff_from;  // the stiffness test of dop853 fired
    j["conservative"] = conservative.conservative;
    if (energy) {
        j["energy"] = {{"initial", energy->initial()},
                {"final", energy->last()},
                {"max_relative_drift", energy->max_relative_drift()},
                {"checks", energy->observations()}};
    } else {
        j["energy_note"] = "not monitored: " + conservative.reason;
    }
    result.json = std::move(j);
    return result;
}

}  // namespace secular
