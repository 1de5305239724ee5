#include "study/handwritten_compare.h"
#include "study/numbers.h"

#include "io/text.h"
#include "numeric/generated_integrate.h"
#include "numeric/integrator.h"
#include "numeric/jit/compiled_system.h"
#include "study/simulation.h"
#include "symbolic/spec/spec.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

namespace secular {

namespace {

namespace fs = std::filesystem;
using generated::GeneratedSystem;
using Function = numeric::CompiledHandwritten::Function;

std::vector<std::string> names(std::span<const std::string_view> v) { return {v.begin(), v.end()}; }

using text::join;

// position[j]: where the j-th generated name sits in `user`; throws when the two differ as sets.
std::vector<std::size_t> positions(const std::vector<std::string>& generated_names, const std::vector<std::string>& user, const std::string& what) {
    std::vector<std::size_t> out;
    for (const auto& g : generated_names) {
        const auto it = std::find(user.begin(), user.end(), g);
        if (it == user.end() || user.size() != generated_names.size())
            throw std::runtime_error("the generated " + what + " (" + join(generated_names) + ") is not a reordering of design.md's layout (" +
                                     join(user) + ")");
        out.push_back(static_cast<std::size_t>(it - user.begin()));
    }
    return out;
}

bool identity(const std::vector<std::size_t>& p) {
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p[i] != i) return false;
    return true;
}

// The user's function in the generated layout: inputs and parameters permuted into the user's
// order, the outputs back; for the slow flow, the generated flow's time t and d/dt from the
// user's T = eps^k t and d/dT (dz/dt = eps^k dz/dT). The buffers are the adapter's own (the
// comparison is serial); without a reordering or a change of time the user's function is
// called directly, so that its time per evaluation is its own.
std::function<void(double, const double*, double*, const double*)> adapter(Function f, std::vector<std::size_t> in, std::vector<std::size_t> par,
                                                                            int slow_power) {
    if (identity(in) && identity(par) && slow_power == 0) return f;
    struct Buffers {
        std::vector<double> x, dx, p;
    };
    auto b = std::make_shared<Buffers>(Buffers{std::vector<double>(in.size()), std::vector<double>(in.size()), std::vector<double>(par.size())});
    return [f, in = std::move(in), par = std::move(par), slow_power, b](double t, const double* x, double* out, const double* p) {
        for (std::size_t j = 0; j < in.size(); ++j) b->x[in[j]] = x[j];
        for (std::size_t j = 0; j < par.size(); ++j) b->p[par[j]] = p[j];
        const double scale = slow_power == 0 ? 1.0 : slow_power == 1 ? p[0] : std::pow(p[0], slow_power);
        f(scale * t, b->x.data(), b->dx.data(), b->p.data());
        for (std::size_t j = 0; j < in.size(); ++j) out[j] = scale * b->dx[in[j]];
    };
}

// The resolved values: eps and the parameters, each held or drawn, and the values of the
// trajectory and the side-by-side integration.
struct Values {
    std::vector<numeric::Range> ranges;        // in the generated order
    std::map<std::size_t, double> held;        // index -> value
    std::vector<std::optional<double>> at;     // the trajectory's values (none: unknown)
    std::vector<std::string> sources;          // "--set", "--eps", "certify", "default"
};

Values resolve(const Study& study, const GeneratedSystem& system, const HandwrittenRequest& r) {
    const Spec& spec = study.spec();
    Values v;
    const std::size_t n = system.parameters.size();
    v.ranges.resize(n);
    v.at.resize(n);
    v.sources.resize(n);
    std::vector<double> eps_list = spec.certify ? spec.certify->eps : std::vector<double>{};
    if (eps_list.empty()) eps_list = {0.01, 0.1};
    if (r.eps) {
        if (!std::isfinite(*r.eps) || !(*r.eps > 0))
            throw InputError({"--eps", 0, 0}, spec.small_name + " must be a finite positive number, got " + text::number(*r.eps, 17));
        eps_list = {*r.eps};
    }
    const double eps_lo = *std::min_element(eps_list.begin(), eps_list.end());
    const double eps_hi = *std::max_element(eps_list.begin(), eps_list.end());
    const double eps_mid = (eps_lo + eps_hi) / 2;
    // eps as the paper's comparison draws it (paper/paper_compare.cpp): over the certify list.
    v.ranges[0] = {eps_lo == eps_hi && !r.eps ? eps_lo / 2 : eps_lo, eps_hi};
    if (r.eps) v.held[0] = *r.eps;
    v.at[0] = eps_hi;
    v.sources[0] = r.eps ? "--eps" : spec.certify ? "certify.eps" : "default";
    std::map<std::string, std::string> set;
    for (const auto& text : r.set) {
        const auto [name, value] = parameter_assignment(text, spec);
        set[name] = value;
    }
    for (std::size_t i = 1; i < n; ++i) {
        const std::string name(system.parameters[i]);
        if (const auto it = set.find(name); it != set.end()) {
            const double value = study.at(eps_hi).option_value(it->second, "--set " + name);
            v.ranges[i] = {value, value};
            v.held[i] = value;
            v.at[i] = value;
            v.sources[i] = "--set";
            continue;
        }
        // Around the certify value as the paper's comparison does: c +- max(|c|, 1)/2.
        double c = 0;
        if (spec.certify && spec.certify->parameters.count(name)) {
            c = study.at(eps_mid).value(spec.certify->parameters.at(name), "the parameter " + name);
            v.at[i] = study.at(eps_hi).value(spec.certify->parameters.at(name), "the parameter " + name);
            v.sources[i] = "certify";
        } else {
            v.sources[i] = "default";
        }
        const double w = std::max(std::abs(c), 1.0) / 2;
        v.ranges[i] = {c - w, c + w};
    }
    return v;
}

// n states along the generated `flow` from x0 over [0, t_end], as points of the comparison.
numeric::PointSet along(const generated::GeneratedFlow& flow, const std::vector<double>& parameters, std::vector<double> x0, double t_end,
                        std::size_t n, const std::string& name) {
    numeric::PointSet ps;
    numeric::IntegratorOptions options;
    options.rtol = 1e-10;
    options.atol = 1e-12;
    const auto times = numeric::uniform_times(0, t_end, std::max<std::size_t>(n, 2));
    numeric::integrate_flow(flow, parameters, 0, t_end, x0, options, times,
                            [&](double t, const double* y) {
                                ps.times.push_back(t);
                                ps.inputs.insert(ps.inputs.end(), y, y + flow.dimension());
                                ps.parameters.insert(ps.parameters.end(), parameters.begin(), parameters.end());
                            },
                            name);
    return ps;
}

nlohmann::ordered_json named(const std::vector<std::string>& keys, const std::vector<double>& values) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) j[keys[i]] = values[i];
    return j;
}

// The denominator's floor, as a fraction of the median size of the generated values
// (numeric::CompareOptions::relative_floor): a near-cancellation amplifies rounding by at most
// 1e3, so a correct function in another order stays below 1e-12 (about 1e-13 at worst).
constexpr double relative_floor = 1e-3;

}  // namespace

HandwrittenOutcome compare_handwritten(const Study& study, const HandwrittenRequest& request) {
    const Spec& spec = study.spec();
    // The user's file first: a file that does not compile is said before any derivation.
    const numeric::CompiledHandwritten user = numeric::CompiledHandwritten::load(request.file, study.options().compile);
    const GeneratedSystem& system = study.compiled().system();
    HandwrittenOutcome outcome;
    outcome.notes = user.notes();
    for (const auto& note : study.compiled().notes()) outcome.notes.push_back(note);

    const Values values = resolve(study, system, request);
    const auto generated_parameters = names(system.parameters);
    std::vector<std::string> user_parameters{spec.small_name};
    user_parameters.insert(user_parameters.end(), spec.parameters.begin(), spec.parameters.end());
    const auto par = positions(generated_parameters, user_parameters, "parameters");

    std::vector<std::string> user_full;
    for (const auto& c : spec.coordinates) user_full.push_back(c.name);
    for (const auto& c : spec.coordinates) user_full.push_back(c.derivative_name);
    const auto full_state = names(system.full().state);
    const auto slow_state = names(system.slow().state);

    const std::string file = request.file.string();
    std::vector<numeric::HandSide> sides;
    std::vector<std::string> user_layout;  // per side: the file's input order
    auto add = [&](Function f, const std::string& function, const std::vector<std::string>& inputs, const std::vector<std::string>& layout,
                   std::vector<std::size_t> in, int slow_power, const std::string& mapping) {
        numeric::HandSide h;
        h.system = std::string(system.name);
        h.function = function;
        h.label = "secular_" + function;
        h.printed = "secular_" + function + " of " + file;
        h.mapping = mapping;
        h.parameters = generated_parameters;
        h.inputs = inputs;
        h.evaluate = adapter(f, std::move(in), par, slow_power);
        sides.push_back(std::move(h));
        user_layout.push_back(join(layout));
    };
    const std::string p_text = "p = (" + join(user_parameters) + ")";
    if (user.full_rhs() != nullptr)
        add(user.full_rhs(), "full_rhs", full_state, user_full, positions(full_state, user_full, "full state"), 0,
            "y = (" + join(user_full) + "), " + p_text);
    if (user.slow_rhs() != nullptr) {
        const std::string T = "T" + std::to_string(system.slow_timescale);
        add(user.slow_rhs(), "slow_rhs", slow_state, slow_state, positions(slow_state, slow_state, "slow state"), system.slow_timescale,
            "z = (" + join(slow_state) + ") at " + T + " = eps^" + std::to_string(system.slow_timescale) + " t, dz/d" + T + ", " + p_text);
    }

    numeric::CompareOptions options;
    options.points = request.points;
    options.seed = request.seed;
    options.parameter_ranges = values.ranges;
    options.held_parameters = values.held;
    options.relative_floor = relative_floor;

    // The trajectory: the certify initial state at the trajectory's values, over the certify
    // horizon (one that needs a value nobody gave is skipped, with a note).
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < values.at.size(); ++i)
        if (!values.at[i]) missing.push_back(generated_parameters[i]);
    std::vector<std::string> notes;
    if (!spec.certify || spec.certify->initial.empty()) {
        notes.push_back("the spec has no certify.initial: no trajectory and no side-by-side integration, only random points");
    } else if (!missing.empty()) {
        notes.push_back("no value for " + join(missing) +
                        " (give --set, or certify.parameters): no trajectory and no side-by-side integration, only random points");
    } else {
        std::vector<double> p;
        for (const auto& x : values.at) p.push_back(*x);
        const double eps = p[0];
        std::vector<double> y0(system.full().dimension(), 0.0);
        const StudyNumbers at = study.at(eps);
        for (const auto& [coordinate, ic] : spec.certify->initial) {
            for (std::size_t i = 0; i + 1 < full_state.size(); ++i) {
                if (full_state[i] == coordinate) {
                    y0[i] = at.value(ic.value, "the initial value of " + coordinate);
                    y0[i + 1] = at.value(ic.rate, "the initial rate of " + coordinate);
                }
            }
        }
        const double horizon = spec.certify->horizon > 0 ? spec.certify->horizon : 1.0;
        const double t_end = horizon / std::pow(eps, system.slow_timescale);
        options.parameters = p;
        options.initial = y0;
        options.t_end = t_end;
        if (user.full_rhs() != nullptr)
            options.trajectory_points["full_rhs"] = along(system.full(), p, y0, t_end, request.trajectory_points, spec.name + " full");
        if (user.slow_rhs() != nullptr) {
            std::vector<double> a0(system.slow().dimension(), 0.0);
            system.initial_amplitudes(y0.data(), a0.data(), p.data());
            options.trajectory_points["slow_rhs"] = along(system.slow(), p, a0, t_end, request.trajectory_points, spec.name + " slow");
        }
    }

    outcome.comparison = numeric::compare(system, std::span<const numeric::HandSide>(sides), options);
    numeric::Comparison& c = outcome.comparison;
    if (!notes.empty()) c.notes.clear();  // compare()'s only note then is ours, said less precisely
    c.notes.insert(c.notes.end(), notes.begin(), notes.end());

    // JSON: design.md's keys (agree, functions with name, agree, max_rel_diff, points, and the
    // time per evaluation of each side), and where the largest difference is.
    const nlohmann::json base = numeric::to_json(c);
    const std::string difference_text = "max_i |g_i - h_i| / max(max_i |g_i|, max_i |h_i|, " + text::number(relative_floor, 3) +
                                        " * the median of max_i |g_i| over the random points) at each point";
    nlohmann::ordered_json j;
    j["spec"] = spec.file;
    j["handwritten"] = file;
    j["handwritten_sha256"] = user.source_sha256();
    j["system"] = c.system;
    j["agree"] = outcome.agree();
    j["points"] = c.points;
    j["seed"] = c.seed;
    j["tolerance"] = c.tolerance;
    j["relative_difference"] = difference_text;
    j["relative_floor"] = relative_floor;
    j["parameters"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < generated_parameters.size(); ++i) {
        nlohmann::ordered_json e{{"name", generated_parameters[i]}, {"lo", values.ranges[i].lo}, {"hi", values.ranges[i].hi},
                                 {"held", values.held.count(i) > 0}, {"from", values.sources[i]}};
        if (values.at[i]) e["trajectory"] = *values.at[i];
        j["parameters"].push_back(std::move(e));
    }
    j["functions"] = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < c.functions.size(); ++k) {
        const auto& f = c.functions[k];
        nlohmann::ordered_json e{{"name", "secular_" + f.name},
                                 {"generated", f.name},
                                 {"agree", f.agree},
                                 {"max_rel_diff", f.max_rel_diff},
                                 {"tolerance", f.tolerance},
                                 {"difference_floor", f.difference_floor},
                                 {"points", f.points + f.trajectory_points},
                                 {"random_points", f.points},
                                 {"trajectory_points", f.trajectory_points},
                                 {"trajectory_max_rel_diff", f.trajectory_max_rel_diff},
                                 {"ns_generated", f.ns_generated},
                                 {"ns_handwritten", f.ns_handwritten},
                                 {"layout", user_layout[k]},
                                 {"mapping", f.mapping}};
        if (!f.problem.empty()) e["problem"] = f.problem;
        if (!f.worst_input.empty()) {
            nlohmann::ordered_json w{{"t", f.worst_time}};
            if (f.name == "slow_rhs" && !f.worst_parameters.empty())
                w["T" + std::to_string(system.slow_timescale)] = f.worst_time * std::pow(f.worst_parameters[0], system.slow_timescale);
            w["state"] = named(f.inputs, f.worst_input);
            w["parameters"] = named(generated_parameters, f.worst_parameters);
            w["generated"] = named(f.outputs, f.worst_generated);
            w["handwritten"] = named(f.outputs, f.worst_handwritten);
            e["where"] = std::move(w);
        }
        j["functions"].push_back(std::move(e));
    }
    j["integrations"] = base.at("integrations");
    j["compiled_code"] = {{"generated", study.compiled().library().string()}, {"handwritten", user.library().string()}};
    j["notes"] = c.notes;
    outcome.json = std::move(j);

    // Text.
    std::ostringstream os;
    os << "The hand-written " << file << " against the code generated from " << spec.file << " (" << c.system << ")\n"
       << c.points << " random points per function (seed " << c.seed << ")";
    if (!options.trajectory_points.empty()) os << " and " << request.trajectory_points << " along a trajectory of the generated flow";
    os << "; difference = " << difference_text << "; agree when <= " << text::number(c.tolerance, 3) << ".\n";
    os << "Parameters: ";
    for (std::size_t i = 0; i < generated_parameters.size(); ++i) {
        os << (i ? ", " : "") << generated_parameters[i];
        if (values.held.count(i)) os << " = " << text::number(values.held.at(i), 6) << " (" << values.sources[i] << ")";
        else os << " in [" << text::number(values.ranges[i].lo, 3) << ", " << text::number(values.ranges[i].hi, 3) << "] (" << values.sources[i] << ")";
    }
    os << "\n\n"
       << std::left << std::setw(20) << "function" << std::setw(7) << "agree" << std::right << std::setw(14) << "max rel diff" << std::setw(9)
       << "points" << std::setw(11) << "ns gen" << std::setw(11) << "ns hand" << "\n";
    for (std::size_t k = 0; k < c.functions.size(); ++k) {
        const auto& f = c.functions[k];
        os << std::left << std::setw(20) << ("secular_" + f.name) << std::setw(7) << (f.agree ? "yes" : "NO") << std::right << std::setw(14)
           << text::number(f.max_rel_diff, 3) << std::setw(9) << (f.points + f.trajectory_points) << std::setw(11) << std::fixed << std::setprecision(1)
           << f.ns_generated << std::setw(11) << f.ns_handwritten << std::defaultfloat << "\n";
        os << "    layout: " << f.mapping << "\n";
        if (f.trajectory_points > 0)
            os << "    along the trajectory (" << f.trajectory_points << " points): max rel diff " << text::number(f.trajectory_max_rel_diff, 3) << "\n";
        if (!f.problem.empty()) os << "    NOT COMPARED: " << f.problem << "\n";
        if (!f.agree && f.problem.empty() && !f.worst_input.empty()) {
            os << "    worst at t = " << text::number(f.worst_time, 6);
            for (std::size_t i = 0; i < f.inputs.size(); ++i) os << ", " << f.inputs[i] << " = " << text::number(f.worst_input[i], 6);
            for (std::size_t i = 0; i < generated_parameters.size(); ++i) os << ", " << generated_parameters[i] << " = " << text::number(f.worst_parameters[i], 6);
            os << "\n      generated   ";
            for (std::size_t i = 0; i < f.outputs.size(); ++i) os << (i ? ", " : "") << f.outputs[i] << " = " << text::number(f.worst_generated[i], 12);
            os << "\n      hand-written";
            for (std::size_t i = 0; i < f.outputs.size(); ++i) os << (i ? ", " : " ") << f.outputs[i] << " = " << text::number(f.worst_handwritten[i], 12);
            os << "\n";
        }
    }
    if (!c.integrations.empty()) os << "\nIntegrated side by side (the same integrator on both sides, from certify.initial):\n";
    for (const auto& r : c.integrations) {
        os << "  " << std::left << std::setw(18) << ("secular_" + r.name) << std::right << " over [0, " << text::number(r.t_end, 6)
           << "]: final states differ by " << text::number(r.max_abs_diff, 3) << " (relative " << text::number(r.max_rel_diff, 3) << ")";
        if (!r.problem.empty()) os << "; FAILED: " << r.problem;
        os << "\n";
    }
    os << "\n" << (outcome.agree() ? "Agree: every function compared agrees with the generated code.\n"
                                   : "DISAGREE: a function above does not agree with the generated code.\n");
    for (const auto& note : c.notes) os << "note: " << note << "\n";
    outcome.text = os.str();
    return outcome;
}

}  // namespace secular
