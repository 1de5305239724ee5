#include "numeric/compare.h"

#include "io/text.h"
#include "numeric/integrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

namespace secular::numeric {

namespace {

using generated::GeneratedSystem;
using generated::StateKind;
using handwritten::HandwrittenFunction;
using Function = std::function<void(double, const double*, double*, const double*)>;

// The generated function a hand-written one stands for, with the same calling convention.
struct Side {
    std::vector<std::string> inputs;
    std::vector<StateKind> kinds;
    std::vector<std::string> outputs;
    Function f;
};

std::vector<std::string> names(std::span<const std::string_view> v) { return {v.begin(), v.end()}; }

std::optional<Side> generated_side(const GeneratedSystem& s, const std::string& name, std::string& problem) {
    Side side;
    const GeneratedSystem* sys = &s;
    auto state_of = [&](const generated::GeneratedFlow& f) {
        side.inputs = names(f.state);
        side.kinds.assign(f.kinds.begin(), f.kinds.end());
    };
    if (name.size() > 4 && name.ends_with("_rhs")) {
        const auto* flow = s.flow(name.substr(0, name.size() - 4));
        if (flow == nullptr) {
            problem = "the generated code has no " + name;
            return std::nullopt;
        }
        state_of(*flow);
        for (const auto& x : flow->state) side.outputs.push_back("d" + std::string(x) + "/d" + std::string(flow->time));
        side.f = flow->rhs;
        return side;
    }
    if (name == "initial_amplitudes") {
        state_of(s.full());
        side.outputs = names(s.slow().state);
        side.f = [sys](double, const double* y, double* a, const double* p) { sys->initial_amplitudes(y, a, p); };
        return side;
    }
    if (name == "reconstruct") {
        state_of(s.slow());
        side.outputs = names(s.full().state);
        side.f = [sys](double t, const double* a, double* y, const double* p) { sys->reconstruct(t, a, y, p); };
        return side;
    }
    if (name == "rotor_rates") {
        if (s.rotor_rates == nullptr) {
            problem = "the generated code has no constant rotor rate";
            return std::nullopt;
        }
        side.outputs = names(s.rotor_rate_names);
        side.f = [sys](double, const double*, double* r, const double* p) { sys->rotor_rates(p, r); };
        return side;
    }
    if (name == "energy") {
        if (s.energy == nullptr) {
            problem = "the generated code has no energy (the system is not conservative)";
            return std::nullopt;
        }
        state_of(s.full());
        side.outputs = {"energy"};
        side.f = [sys](double, const double* y, double* e, const double* p) { e[0] = sys->energy(y, p); };
        return side;
    }
    problem = "unknown generated function " + name;
    return std::nullopt;
}

Range range_of(StateKind k) {
    switch (k) {
        case StateKind::coordinate:
        case StateKind::velocity:
        case StateKind::amplitude_re:
        case StateKind::amplitude_im: return {-1, 1};
        case StateKind::rate: return {0.5, 1.5};
        case StateKind::radius: return {0.05, 1};
        case StateKind::angle: return {-std::numbers::pi, std::numbers::pi};
        case StateKind::fraction: return {0, 1};
        case StateKind::norm: return {0.5, 2};
    }
    return {-1, 1};
}

using text::join;

// max_i |g_i - h_i| / max(max_i |g_i|, max_i |h_i|); 0 where both vanish; inf where only one is finite.
double difference(const std::vector<double>& g, const std::vector<double>& h, double floor = 0) {
    double num = 0, den = floor;
    for (std::size_t i = 0; i < g.size(); ++i) {
        if (!std::isfinite(g[i]) || !std::isfinite(h[i])) {
            if ((std::isnan(g[i]) && std::isnan(h[i])) || g[i] == h[i]) continue;
            return std::numeric_limits<double>::infinity();
        }
        num = std::max(num, std::abs(g[i] - h[i]));
        den = std::max({den, std::abs(g[i]), std::abs(h[i])});
    }
    return den == 0 ? 0 : num / den;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Range> parameter_ranges(const GeneratedSystem& s, const CompareOptions& o) {
    if (o.parameter_ranges.size() == s.parameters.size()) return o.parameter_ranges;
    std::vector<Range> r;
    for (std::size_t i = 0; i < s.parameters.size(); ++i) r.push_back(i == 0 ? Range{0.01, 0.2} : Range{-1, 1});
    return r;
}

constexpr const char* integration_method = "dop853 through integrate() (OdeSystem), the same path on both sides";

IntegrationComparison integrate_side_by_side(const std::string& name, const std::string& label, const std::vector<std::string>& state,
                                             const Function& g, const Function& h, const std::vector<double>& parameters,
                                             const std::vector<double>& initial, const CompareOptions& o) {
    using State = std::vector<double>;
    IntegrationComparison r;
    r.name = name;
    r.label = label;
    r.state = state;
    r.t_end = o.t_end;
    r.initial = initial;
    // Both sides the same way (integration_method): the tool's DOP853 through integrate() on
    // an OdeSystem, i.e. one out-of-line call per evaluation on either side. (The generated
    // flow's compiled-in DOP853, the tool's default path, inlines its rhs; the hand-written
    // side has no such entry, so using it here would time the two unfairly.)
    auto run = [&](const Function& f, State& x, long& steps, double& wall) {
        OdeSystem system;
        system.dim = static_cast<int>(x.size());
        system.name = name;
        system.rhs = [&f, &parameters](double t, const double* y, double* dydt) { f(t, y, dydt, parameters.data()); };
        IntegratorOptions options;
        options.method = "dop853";
        options.rtol = o.rtol;
        options.atol = o.atol;
        const auto start = std::chrono::steady_clock::now();
        steps = integrate(system, 0.0, o.t_end, x, options).steps;
        wall = seconds_since(start);
    };
    try {
        State xg = initial, xh = initial;
        run(g, xg, r.steps_generated, r.wall_generated_s);
        run(h, xh, r.steps_handwritten, r.wall_handwritten_s);
        r.final_generated = xg;
        r.final_handwritten = xh;
        double scale = 0;
        for (std::size_t i = 0; i < xg.size(); ++i) {
            r.max_abs_diff = std::max(r.max_abs_diff, std::abs(xg[i] - xh[i]));
            scale = std::max(scale, std::abs(xg[i]));
        }
        r.max_rel_diff = scale == 0 ? r.max_abs_diff : r.max_abs_diff / scale;
        if (!std::isfinite(r.max_abs_diff)) r.problem = "a non-finite state";
    } catch (const std::exception& e) {
        r.problem = e.what();
    }
    return r;
}

}  // namespace

bool Comparison::all_agree() const {
    return std::all_of(functions.begin(), functions.end(), [](const auto& f) { return f.agree; });
}

HandSide hand_side(const HandwrittenFunction& hand) {
    HandSide h;
    h.system = std::string(hand.system);
    h.function = std::string(hand.function);
    h.label = std::string(hand.label);
    h.printed = std::string(hand.printed);
    h.mapping = std::string(hand.mapping);
    h.parameters = names(hand.parameters);
    h.inputs = names(hand.inputs);
    h.fixed.assign(hand.fixed.begin(), hand.fixed.end());
    h.evaluate = hand.evaluate;
    h.tolerance = hand.tolerance;
    h.tolerance_reason = std::string(hand.tolerance_reason);
    return h;
}

FunctionComparison compare_function(const GeneratedSystem& s, const HandwrittenFunction& hand, const CompareOptions& o) {
    return compare_function(s, hand_side(hand), o);
}

FunctionComparison compare_function(const GeneratedSystem& s, const HandSide& hand, const CompareOptions& o) {
    FunctionComparison r;
    r.name = hand.function;
    r.label = hand.label;
    r.printed = hand.printed;
    r.mapping = hand.mapping;
    const auto generated_parameters = names(s.parameters);
    if (hand.parameters != generated_parameters) {
        r.problem = "the hand-written function expects the parameters (" + join(hand.parameters) +
                    "), the generated code has (" + join(generated_parameters) + ")";
        return r;
    }
    const auto side = generated_side(s, r.name, r.problem);
    if (!side) return r;
    r.inputs = side->inputs;
    r.outputs = side->outputs;
    if (hand.inputs != side->inputs) {
        r.problem = "the hand-written function expects the inputs (" + join(hand.inputs) + "), the generated " + r.name +
                    " takes (" + join(side->inputs) + ")";
        return r;
    }
    const std::size_t n_in = side->inputs.size(), n_out = side->outputs.size(), n_p = s.parameters.size();
    std::vector<std::optional<double>> fixed(n_in);
    for (const auto& f : hand.fixed) {
        auto it = std::find(side->inputs.begin(), side->inputs.end(), std::string(f.input));
        if (it == side->inputs.end()) {
            r.problem = "the fixed input " + std::string(f.input) + " is not an input of " + r.name;
            return r;
        }
        fixed[static_cast<std::size_t>(it - side->inputs.begin())] = f.value;
        std::ostringstream os;
        os << f.input << " = " << f.value;
        r.fixed.push_back(os.str());
    }

    // The points, drawn once, so that both sides see the same ones (and the timing too).
    std::mt19937_64 rng(o.seed);
    auto uniform = [&](Range range) { return std::uniform_real_distribution<double>(range.lo, range.hi)(rng); };
    const auto pr = parameter_ranges(s, o);
    const std::size_t n = std::max<std::size_t>(o.points, 1);
    std::vector<double> times(n), inputs(n * n_in), params(n * n_p);
    for (std::size_t i = 0; i < n; ++i) {
        times[i] = uniform(o.time);
        for (std::size_t j = 0; j < n_in; ++j) inputs[i * n_in + j] = fixed[j] ? *fixed[j] : uniform(range_of(side->kinds[j]));
        for (std::size_t j = 0; j < n_p; ++j) {
            const double drawn = uniform(pr[j]);  // drawn even when held: the other points stay those of the seed
            const auto held = o.held_parameters.find(j);
            params[i * n_p + j] = held != o.held_parameters.end() ? held->second : drawn;
        }
    }

    std::vector<double> g(n_out), h(n_out);
    // The floor of the denominator (CompareOptions::relative_floor): a fraction of the median
    // size of the generated values over the random points.
    double floor = 0;
    if (o.relative_floor > 0) {
        std::vector<double> sizes;
        sizes.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            side->f(times[i], inputs.data() + i * n_in, g.data(), params.data() + i * n_p);
            double size = 0;
            for (const double x : g) size = std::isfinite(x) ? std::max(size, std::abs(x)) : size;
            sizes.push_back(size);
        }
        std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(n / 2), sizes.end());
        floor = o.relative_floor * sizes[n / 2];
    }
    r.difference_floor = floor;
    double worst = -1;
    // The largest difference over points [0, count) of (t, x, p); the worst point kept.
    auto scan = [&](std::size_t count, const double* t, const double* x_all, const double* p_all) {
        double largest = -1;
        for (std::size_t i = 0; i < count; ++i) {
            const double* x = x_all + i * n_in;
            const double* p = p_all + i * n_p;
            std::fill(g.begin(), g.end(), std::numeric_limits<double>::quiet_NaN());
            std::fill(h.begin(), h.end(), std::numeric_limits<double>::quiet_NaN());
            side->f(t[i], x, g.data(), p);
            hand.evaluate(t[i], x, h.data(), p);
            const double d = difference(g, h, floor);
            largest = std::max(largest, d);
            if (d > worst) {
                worst = d;
                r.worst_time = t[i];
                r.worst_input.assign(x, x + n_in);
                r.worst_parameters.assign(p, p + n_p);
                r.worst_generated = g;
                r.worst_handwritten = h;
            }
        }
        return largest;
    };
    scan(n, times.data(), inputs.data(), params.data());
    if (const auto along = o.trajectory_points.find(r.name); along != o.trajectory_points.end()) {
        const PointSet& ps = along->second;
        const std::size_t m = ps.times.size();
        if (ps.inputs.size() != m * n_in || ps.parameters.size() != m * n_p) {
            r.problem = "the trajectory's points do not have the layout of " + r.name;
            return r;
        }
        r.trajectory_points = m;
        r.trajectory_max_rel_diff = m > 0 ? scan(m, ps.times.data(), ps.inputs.data(), ps.parameters.data()) : 0;
    }
    r.points = n;
    r.max_rel_diff = worst;
    r.tolerance = hand.tolerance > 0 ? hand.tolerance : o.tolerance;
    r.tolerance_reason = hand.tolerance_reason;
    r.agree = worst <= r.tolerance;

    // Time per evaluation, side by side: the best of a few rounds over all points.
    volatile double sink = 0;
    auto time_side = [&](const Function& f) {
        const auto start = std::chrono::steady_clock::now();
        double acc = 0;
        for (std::size_t i = 0; i < n; ++i) {
            f(times[i], inputs.data() + i * n_in, g.data(), params.data() + i * n_p);
            acc += n_out ? g[0] : 0.0;
        }
        sink = sink + acc;
        return seconds_since(start) * 1e9 / static_cast<double>(n);
    };
    const Function hf = hand.evaluate;
    r.ns_generated = r.ns_handwritten = std::numeric_limits<double>::infinity();
    for (int round = 0; round < std::max(o.timing_rounds, 1); ++round) {
        r.ns_generated = std::min(r.ns_generated, time_side(side->f));
        r.ns_handwritten = std::min(r.ns_handwritten, time_side(hf));
    }
    return r;
}

Comparison compare(const GeneratedSystem& s, std::span<const HandwrittenFunction> hands, const CompareOptions& o) {
    std::vector<HandSide> sides;
    sides.reserve(hands.size());
    for (const auto& hand : hands) sides.push_back(hand_side(hand));
    return compare(s, std::span<const HandSide>(sides), o);
}

Comparison compare(const GeneratedSystem& s, std::span<const HandSide> hands, const CompareOptions& o) {
    Comparison c;
    c.system = std::string(s.name);
    c.parameter_names = names(s.parameters);
    c.parameter_ranges = parameter_ranges(s, o);
    c.points = std::max<std::size_t>(o.points, 1);
    c.seed = o.seed;
    c.tolerance = o.tolerance;
    for (const auto& hand : hands) {
        if (hand.system == s.name) c.functions.push_back(compare_function(s, hand, o));
    }
    if (c.functions.empty()) c.notes.push_back("no hand-written function for " + c.system);
    if (o.initial.empty()) {
        c.notes.push_back("no initial condition: the side-by-side integration is skipped");
        return c;
    }
    c.integration_parameters = o.parameters;
    for (const auto& hand : hands) {
        if (hand.system != s.name || (hand.function != "full_rhs" && hand.function != "slow_rhs")) continue;
        const bool full = hand.function == "full_rhs";
        const auto& flow = full ? s.full() : s.slow();
        if (hand.inputs != names(flow.state) || hand.parameters != c.parameter_names) continue;
        std::vector<double> x0 = o.initial;
        if (!full) {
            x0.assign(s.slow().dimension(), 0);
            s.initial_amplitudes(o.initial.data(), x0.data(), o.parameters.data());
        }
        c.integrations.push_back(integrate_side_by_side(hand.function, hand.label, names(flow.state), flow.rhs, hand.evaluate,
                                                        o.parameters, x0, o));
    }
    return c;
}

namespace {

std::string vector_text(const std::vector<double>& v, int digits = 6) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + text::number(x, digits);
    return "(" + s + ")";
}

constexpr const char* difference_definition = "max_i |g_i - h_i| / max(max_i |g_i|, max_i |h_i|) at each point";

}  // namespace

nlohmann::json to_json(const Comparison& c) {
    nlohmann::json j;
    j["system"] = c.system;
    j["points"] = c.points;
    j["seed"] = c.seed;
    j["tolerance"] = c.tolerance;
    j["relative_difference"] = difference_definition;
    j["parameters"] = nlohmann::json::array();
    for (std::size_t i = 0; i < c.parameter_names.size(); ++i) {
        j["parameters"].push_back({{"name", c.parameter_names[i]}, {"lo", c.parameter_ranges[i].lo}, {"hi", c.parameter_ranges[i].hi}});
    }
    j["functions"] = nlohmann::json::array();
    j["findings"] = nlohmann::json::array();
    for (const auto& f : c.functions) {
        nlohmann::json e{{"name", f.name},
                         {"agree", f.agree},
                         {"max_rel_diff", f.max_rel_diff},
                         {"points", f.points},
                         {"ns_generated", f.ns_generated},
                         {"ns_handwritten", f.ns_handwritten},
                         {"label", f.label},
                         {"printed", f.printed},
                         {"mapping", f.mapping},
                         {"inputs", f.inputs},
                         {"outputs", f.outputs},
                         {"fixed", f.fixed},
                         {"tolerance", f.tolerance}};
        if (!f.tolerance_reason.empty()) e["tolerance_reason"] = f.tolerance_reason;
        if (f.trajectory_points > 0) {
            e["trajectory_points"] = f.trajectory_points;
            e["trajectory_max_rel_diff"] = f.trajectory_max_rel_diff;
        }
        if (!f.problem.empty()) e["problem"] = f.problem;
        if (!f.worst_input.empty() || !f.worst_generated.empty()) {
            e["worst"] = {{"time", f.worst_time},
                          {"input", f.worst_input},
                          {"parameters", f.worst_parameters},
                          {"generated", f.worst_generated},
                          {"handwritten", f.worst_handwritten}};
        }
        if (!f.agree) j["findings"].push_back({{"name", f.name}, {"label", f.label}, {"max_rel_diff", f.max_rel_diff}, {"problem", f.problem}});
        j["functions"].push_back(std::move(e));
    }
    j["integrations"] = nlohmann::json::array();
    for (const auto& r : c.integrations) {
        nlohmann::json e{{"name", r.name},
                         {"label", r.label},
                         {"method", integration_method},
                         {"state", r.state},
                         {"t_end", r.t_end},
                         {"initial", r.initial},
                         {"final_generated", r.final_generated},
                         {"final_handwritten", r.final_handwritten},
                         {"max_abs_diff", r.max_abs_diff},
                         {"max_rel_diff", r.max_rel_diff},
                         {"steps_generated", r.steps_generated},
                         {"steps_handwritten", r.steps_handwritten},
                         {"wall_generated_s", r.wall_generated_s},
                         {"wall_handwritten_s", r.wall_handwritten_s}};
        if (!r.problem.empty()) e["problem"] = r.problem;
        j["integrations"].push_back(std::move(e));
    }
    j["integration_parameters"] = c.integration_parameters;
    j["notes"] = c.notes;
    return j;
}

std::string format_text(const Comparison& c) {
    std::ostringstream os;
    os << "Generated code against the functions typed by hand from the printed equations: " << c.system << "\n"
       << c.points << " random points per function (seed " << c.seed << "); difference = " << difference_definition
       << "; agree when <= " << text::number(c.tolerance, 3) << ".\nSampled: ";
    for (std::size_t i = 0; i < c.parameter_names.size(); ++i) {
        os << c.parameter_names[i] << " in [" << text::number(c.parameter_ranges[i].lo, 3) << ", " << text::number(c.parameter_ranges[i].hi, 3) << "], ";
    }
    os << "amplitudes and coordinates in [-1, 1], radii in [0.05, 1], angles in [-pi, pi], chi in [0, 1], time in [0, 1000].\n\n";
    os << std::left << std::setw(22) << "function" << std::setw(27) << "label" << std::setw(7) << "agree" << std::right << std::setw(13)
       << "max rel diff" << std::setw(10) << "ns gen" << std::setw(10) << "ns hand" << "\n";
    for (const auto& f : c.functions) {
        os << std::left << std::setw(22) << f.name << std::setw(27) << f.label << std::setw(7) << (f.agree ? "yes" : "NO") << std::right
           << std::setw(13) << text::number(f.max_rel_diff, 3) << std::setw(10) << std::fixed << std::setprecision(1) << f.ns_generated
           << std::setw(10) << f.ns_handwritten << std::defaultfloat << "\n";
        os << "    printed:   " << f.printed << "\n    variables: " << f.mapping;
        if (!f.fixed.empty()) os << "; held fixed: " << join(f.fixed);
        os << "\n";
        if (!f.tolerance_reason.empty()) os << "    tolerance: " << text::number(f.tolerance, 3) << ", since " << f.tolerance_reason << "\n";
        if (f.trajectory_points > 0)
            os << "    along a trajectory: " << f.trajectory_points << " points more, max rel diff " << text::number(f.trajectory_max_rel_diff, 3) << "\n";
        if (!f.problem.empty()) os << "    NOT COMPARED: " << f.problem << "\n";
    }
    if (!c.integrations.empty()) {
        os << "\nIntegrated side by side (" << integration_method << "), parameters "
           << vector_text(c.integration_parameters) << ":\n";
    }
    for (const auto& r : c.integrations) {
        os << "  " << r.name << " (" << r.label << ") over [0, " << text::number(r.t_end, 6) << "], state (" << join(r.state) << ")\n";
        if (!r.problem.empty()) {
            os << "    FAILED: " << r.problem << "\n";
            continue;
        }
        os << "    initial      " << vector_text(r.initial, 8) << "\n    generated    " << vector_text(r.final_generated, 12)
           << "\n    hand-written " << vector_text(r.final_handwritten, 12) << "\n    max |difference| " << text::number(r.max_abs_diff, 3)
           << " (relative " << text::number(r.max_rel_diff, 3) << "); steps " << r.steps_generated << " / " << r.steps_handwritten << "; wall "
           << text::number(r.wall_generated_s, 3) << " s / " << text::number(r.wall_handwritten_s, 3) << " s\n";
    }
    std::vector<const FunctionComparison*> findings;
    for (const auto& f : c.functions) {
        if (!f.agree) findings.push_back(&f);
    }
    os << "\nFindings: ";
    if (findings.empty()) os << (c.functions.empty() ? "nothing compared.\n" : "none; every printed equation compared agrees with the generated code.\n");
    for (const auto* f : findings) {
        os << "\n  " << f->label << " (" << f->name << ") does not agree with the generated code";
        if (!f->problem.empty()) {
            os << ": " << f->problem << "\n";
            continue;
        }
        os << ": largest relative difference " << text::number(f->max_rel_diff, 3) << " at time " << text::number(f->worst_time, 6) << ", input "
           << vector_text(f->worst_input) << ", parameters " << vector_text(f->worst_parameters) << ":\n    generated    "
           << vector_text(f->worst_generated, 12) << "\n    hand-written " << vector_text(f->worst_handwritten, 12) << "\n";
    }
    for (const auto& note : c.notes) os << "note: " << note << "\n";
    return os.str();
}

}  // namespace secular::numeric
