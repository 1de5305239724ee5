#include "study/certification.h"

#include "io/digest.h"
#include "io/text.h"
#include "parallel/cluster.h"
#include "study/simulation.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/frequencies.h"
#include "symbolic/engine/harmonics.h"
#include "symbolic/print/printers.h"
#include "symbolic/engine/stated_equations.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace secular {

namespace {

double evaluate(const GiNaC::ex& e, const Spec& spec, double eps, const std::string& what) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(spec.small() == eps));
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
        throw InputError(spec.certify->where, what + " does not evaluate to a real number: " + to_string(e));
    }
    const double x = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    // 1e309 or 1e308*10 is a CLN float but no double: the integrator would fail at t = 0.
    if (!std::isfinite(x)) {
        std::ostringstream os;
        os << what << " is " << to_string(v) << " at eps = " << eps << ", beyond the range of a double";
        throw InputError(spec.certify->where, os.str());
    }
    return x;
}

// The eps given and the horizon, against the run-time limit of numeric::certify (about 1e6
// samples a run), before any code is compiled or integrated: a horizon of 1e9 allocated until
// std::bad_alloc, 1e20 or eps = 1e-300 overflowed the sample count. Named at the entry that
// the user can change: certify.horizon, or --eps / certify.eps when an eps is the cause.
void check_run_lengths(const Spec& spec, const std::vector<double>& eps, const std::optional<SourceLocation>& eps_option, int slow_timescale,
                       double period) {
    const auto& c = *spec.certify;
    const double smallest = *std::min_element(eps.begin(), eps.end());
    const double periods = numeric::certify_periods(c.horizon, slow_timescale, smallest, period);
    if (periods <= numeric::certify_max_periods) return;
    std::ostringstream os;
    os << std::setprecision(6) << "certify.horizon " << c.horizon << " (in T" << slow_timescale << ") at eps = " << smallest << " is t = "
       << c.horizon / std::pow(smallest, slow_timescale) << ", " << periods << " base periods of " << period
       << "; at most " << numeric::certify_max_periods << " periods (" << numeric::certify_max_periods * numeric::certify_samples_per_period
       << " samples, kept in memory) are integrated per eps: lower the horizon to at most "
       << c.horizon * numeric::certify_max_periods / periods << " or raise the smallest eps";
    if (eps_option) throw InputError(*eps_option, os.str());
    throw InputError(c.horizon_where, os.str());
}

std::string format_drift(double drift) {
    std::ostringstream os;
    os << std::scientific << std::setprecision(2) << drift;
    return os.str();
}

// The averaged slow amplitude of both solutions, at most 400 points (for reports, figures).
nlohmann::json series_json(const numeric::CertifyRun& run) {
    nlohmann::json s = {{"t", nlohmann::json::array()}, {"r_full", nlohmann::json::array()}, {"r_slow", nlohmann::json::array()}};
    const std::size_t stride = std::max<std::size_t>(1, run.t.size() / 400);
    for (std::size_t i = 0; i < run.t.size(); i += stride) {
        s["t"].push_back(run.t[i]);
        s["r_full"].push_back(run.r_full[i]);
        s["r_slow"].push_back(run.r_slow[i]);
    }
    return s;
}

nlohmann::json to_json(const numeric::CertifyResult& r, const PredictedOrder& predicted) {
    nlohmann::json j;
    j["runs"] = nlohmann::json::array();
    for (const auto& run : r.runs) {
        j["runs"].push_back({{"eps", run.eps},
                             {"error", run.error},
                             {"phase_error", run.phase_error},
                             {"t_end", run.t_end},
                             {"amplitude_max", run.amplitude_max},
                             {"t_peak", run.t_peak},
                             {"energy_drift", run.conservative ? nlohmann::json(run.energy_drift) : nlohmann::json(nullptr)},
                             {"conservative", run.conservative},
                             {"initial_residual", run.initial_residual},
                             {"peak_ratio", run.peak_ratio},
                             {"full", {{"method", run.full.method}, {"rhs_evals", run.full.rhs_evals}, {"steps", run.full.steps}, {"wall_s", run.full.wall_s}}},
                             {"slow", {{"method", run.slow.method}, {"rhs_evals", run.slow.rhs_evals}, {"steps", run.slow.steps}, {"wall_s", run.slow.wall_s}}},
                             {"series", series_json(run)}});
    }
    j["expected_order"] = r.expected_order;
    j["expected_order_is_lower_bound"] = r.expected_is_lower_bound;
    j["expected_order_reason"] = predicted.reason;
    j["fitted_order"] = r.fitted_order;
    j["phase_fitted_order"] = r.phase_fitted_order;
    j["phase_local_orders"] = r.phase_local_orders;
    j["order_tolerance"] = r.tolerance;
    j["tolerance"] = r.max_error;
    j["max_error"] = r.largest_error;
    j["errors_small"] = r.errors_small;
    j["errors_decrease"] = r.errors_decrease;
    j["scalings"] = {{"amplitude", {{"expected", r.amplitude.expected}, {"fitted", r.amplitude.fitted}, {"holds", r.amplitude.holds}}},
                     {"time", {{"expected", r.time.expected}, {"fitted", r.time.fitted}, {"holds", r.time.holds}}}};
    j["verdict"] = to_string(r.verdict);
    j["notes"] = r.notes;
    return j;
}

}  // namespace

void check_certify_eps(const std::vector<double>& eps, const SourceLocation& where) {
    for (std::size_t i = 0; i < eps.size(); ++i) {
        // NaN fails the comparison too.
        if (!(eps[i] > 0 && eps[i] <= numeric::certify_max_eps)) {
            std::ostringstream os;
            os << "eps must be a number in (0, " << numeric::certify_max_eps << "], got " << text::number(eps[i])
               << ": the expansion is asymptotic in a small eps, and above " << numeric::certify_max_eps
               << " its next term is no longer small against the last (docs/numerics.md, The verdict)";
            throw InputError(where, os.str());
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (eps[j] == eps[i]) throw InputError(where, "eps " + text::number(eps[i]) + " is given twice: the order is fitted on distinct values");
        }
    }
    if (eps.size() < 2) throw InputError(where, "give at least two values of eps: an order is fitted on them");
}

void check_certify_tolerance(double tolerance, const SourceLocation& where) {
    if (!(tolerance > 0 && tolerance <= 1)) {
        throw InputError(where, "the tolerance on the largest error with the phase (relative to the slow amplitude) must be a number in (0, 1], got " +
                                    text::number(tolerance));
    }
}

namespace {

// The parameter array of `sys` (eps, then the spec's parameters in its order) at eps: the
// certify section's values, with `over` (numbers) over them.
std::vector<double> parameters_of(const Spec& spec, const generated::GeneratedSystem& sys, double eps, const std::map<std::string, double>& over = {}) {
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: no parameter values");
    const auto& certify = *spec.certify;
    std::vector<double> p;
    for (std::size_t i = 0; i < sys.parameters.size(); ++i) {
        const std::string name(sys.parameters[i]);
        if (i == 0) {
            p.push_back(eps);
            continue;
        }
        if (const auto o = over.find(name); o != over.end()) {
            p.push_back(o->second);
            continue;
        }
        auto it = certify.parameters.find(name);
        if (it == certify.parameters.end()) throw InputError(certify.where, "no value for the parameter " + name);
        p.push_back(evaluate(it->second, spec, eps, "the parameter " + name));
    }
    return p;
}

}  // namespace

std::vector<double> certify_parameters(const Study& study, double eps) { return parameters_of(study.spec(), study.compiled().system(), eps); }

std::vector<double> certify_initial_state(const Study& study, double eps) {
    const Spec& spec = study.spec();
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: no initial state");
    const auto& certify = *spec.certify;
    std::vector<double> y;
    for (const auto& c : spec.physical_coordinates()) {  // the physical state also with normal modes
        auto it = certify.initial.find(c.name);
        if (it == certify.initial.end()) throw InputError(certify.where, "no initial condition for " + c.name);
        y.push_back(evaluate(it->second.value, spec, eps, "the initial value of " + c.name));
        y.push_back(evaluate(it->second.rate, spec, eps, "the initial rate of " + c.name));
    }
    return y;
}

CertifySetup certify_setup(const Study& study, const CertifyOptions& options) {
    const Spec& spec = study.spec();
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: nothing to certify");
    for (const auto& [name, value] : options.parameters) {
        if (std::find(spec.parameters.begin(), spec.parameters.end(), name) == spec.parameters.end())
            throw InputError({spec.file, 0, 0}, "'" + name + "' is not a parameter of " + spec.name);
    }
    const Derivation& d = study.derivation();
    CertifySetup outcome;
    outcome.predicted = study.predicted_order();
    // The base period (the averaging window), from the derivation alone: the run lengths are
    // checked before the code is compiled.
    const std::vector<double> eps = options.eps.empty() ? spec.certify->eps : options.eps;
    // Checked first: the frequencies are evaluated at each eps below.
    const std::optional<SourceLocation> eps_option = options.eps.empty() ? std::nullopt : std::optional(options.eps_where);
    if (options.single_eps && eps.size() == 1) {
        check_certify_eps({eps.front(), eps.front() / 2}, eps_option.value_or(spec.certify->eps_where));
    } else {
        check_certify_eps(eps, eps_option.value_or(spec.certify->eps_where));
    }
    // Frequencies with parameters take the certify values (parameters in them must not depend on
    // eps: one demodulation frequency serves every run).
    std::vector<std::map<std::string, double>> values_at;
    for (const double e : eps) {
        std::map<std::string, double> values{{spec.small_name, e}};
        for (const auto& [name, value] : spec.certify->parameters) {
            if (options.parameters.count(name) != 0) continue;
            if (const auto x = frequency_value(value.subs(spec.small() == e), values)) values[name] = *x;
        }
        for (const auto& [name, value] : options.parameters) values[name] = value;
        values_at.push_back(std::move(values));
    }
    std::vector<double> frequency_values;  // per amplitude (0 for a rotor)
    std::vector<GiNaC::numeric> freqs;
    bool rational = true;
    for (const auto& info : d.amplitudes) {
        const GiNaC::ex f = info.rotor ? spec.leading_of(info.unknown)->initial ? spec.leading_of(info.unknown)->initial->rate : GiNaC::ex(0) : info.frequency;
        rational = rational && GiNaC::is_a<GiNaC::numeric>(f) && GiNaC::ex_to<GiNaC::numeric>(f).is_rational();
        if (rational) freqs.push_back(GiNaC::ex_to<GiNaC::numeric>(f));
        std::optional<double> value;
        for (const auto& values : values_at) {
            const auto v = frequency_value(f, values);
            if (!v || !(*v >= 0)) throw InputError(spec.certify->where, "the frequency " + to_string(f) + " of " + info.name + " does not evaluate to a positive number with the certify parameters");
            if (value && std::abs(*v - *value) > 1e-12 * std::abs(*value))
                throw InputError(spec.certify->where, "the frequency " + to_string(f) + " of " + info.name + " changes with eps through the certify parameters; give its parameters values free of eps");
            value = v;
        }
        frequency_values.push_back(value.value_or(0));
    }
    // A hard forcing's response is part of the leading order: the window spans its period too.
    std::vector<double> forced_values;
    for (const auto& f : d.forced) {
        const auto value = values_at.empty() ? std::optional<double>() : frequency_value(f.frequency, values_at.front());
        if (!value || !(*value > 0)) throw InputError(spec.certify->where, "the forcing frequency " + to_string(f.frequency) + " of " + f.unknown + " does not evaluate to a positive number with the certify parameters");
        rational = rational && GiNaC::is_a<GiNaC::numeric>(f.frequency) && GiNaC::ex_to<GiNaC::numeric>(f.frequency).is_rational();
        if (rational) freqs.push_back(GiNaC::ex_to<GiNaC::numeric>(f.frequency));
        forced_values.push_back(*value);
    }
    // The averaging window: the base period; with irrational or symbolic frequencies there is no
    // common period, and the window of the slowest oscillator serves (the full and the
    // asymptotic solutions are demodulated alike, so its bias cancels in their difference).
    double period = 0;
    if (rational) {
        period = 2 * M_PI / rational_gcd(freqs).to_double();
    } else {
        double slowest = 0;
        for (const std::vector<double>* values : {&frequency_values, &forced_values})
            for (const double w : *values)
                if (w > 0) slowest = slowest > 0 ? std::min(slowest, w) : w;
        period = 2 * M_PI / (slowest > 0 ? slowest : 1.0);
    }
    // Divisors with parameters (a symbolic frequency, leading or forcing) at the values of each eps.
    for (const auto& values : values_at)
        for (auto& w : near_resonances(d.divisors, values))
            if (std::find(outcome.warnings.begin(), outcome.warnings.end(), w) == outcome.warnings.end()) outcome.warnings.push_back(std::move(w));
    check_run_lengths(spec, eps, eps_option, outcome.predicted.flow_timescale, period);
    double max_error = spec.certify->tolerance.value_or(numeric::certify_default_max_error);
    if (options.tolerance) {
        check_certify_tolerance(*options.tolerance, options.tolerance_where);
        max_error = *options.tolerance;
    }
    // The values of the certify section at every eps, also before compiling: one that is no
    // finite real number is the spec's error, not the integrator's.
    const auto initial_at = [&study, initial = options.initial](double e) {
        return initial.empty() ? certify_initial_state(study, e) : initial_state(study.spec(), e, initial);
    };
    for (const double e : eps) {
        for (const auto& [name, value] : spec.certify->parameters)
            if (options.parameters.count(name) == 0) evaluate(value, spec, e, "the parameter " + name);
        initial_at(e);
    }
    // Stated amplitude equations: the derivation with its equations replaced, generated and
    // compiled as the derived one is, under a text of its own (the spec's and the stated
    // equations) that keys its cache folder and stamps its code.
    std::optional<StatedEquations> stated;
    std::optional<numeric::CompiledSystem> stated_code;
    Spec stated_spec;
    if (!options.amplitude_equations.empty()) {
        stated = load_stated_equations(options.amplitude_equations, spec, d);
        stated_spec = spec;
        stated_spec.text = spec.text + stated->key_text();
        // Built now, so that stated equations the generator cannot print as real code are the
        // file's error (exit 2), not an engine failure at compile time.
        std::optional<codegen::Model> model;
        try {
            model = codegen::build_model(stated_spec, stated->derivation);
        } catch (const EngineError& e) {
            throw InputError(stated->where, std::string("the stated amplitude equations cannot be generated as code: ") + e.what());
        }
        const auto load = [&] { stated_code = numeric::CompiledSystem::load(stated_spec, [&model] { return *model; }, study.options().compile); };
        // Under MPI compiled once, as Study::compiled_once() does.
        if (const parallel::Cluster* cluster = study.options().cluster; cluster != nullptr && cluster->size() > 1)
            cluster->root_first(load, io::sha256_hex(stated_spec.text));
        else
            load();
    }
    outcome.stated_code = stated_code;
    const numeric::CompiledSystem& compiled = stated_code ? *stated_code : study.compiled_once();
    outcome.code_notes = compiled.notes();
    const Spec& code_spec = stated ? stated_spec : spec;
    // The code of this very text, compiled at run time or from the cache (numeric/jit/, keyed
    // by the text): the loader checks its stamp, so the equations integrated are the spec's.
    // Checked again here, where a verdict is made: stale code never certifies a spec.
    const auto* sys = &compiled.system();
    if (sys->spec_hash != codegen::hash_text(code_spec.text)) {
        throw EngineError("certify: the compiled code of " + spec.name + " (" + compiled.library().string() +
                          ") was generated from another text than " + spec.file);
    }

    numeric::CertifyInput& in = outcome.input;
    in.name = spec.name;
    in.system = sys;
    in.eps = eps;
    in.horizon = spec.certify->horizon;
    in.expected_order = GiNaC::ex_to<GiNaC::numeric>(outcome.predicted.order).to_double();
    in.expected_is_lower_bound = outcome.predicted.lower_bound;
    in.slow_timescale = outcome.predicted.flow_timescale;
    in.full_options.rtol = 1e-11;
    in.full_options.atol = 1e-13;
    in.slow_options.rtol = 1e-11;
    in.slow_options.atol = 1e-13;
    in.full_options.method = options.method;
    in.slow_options.method = options.method;
    if (options.method == "taylor") {
        for (const auto* flow : {&sys->full(), &sys->slow()}) {
            if (!flow->has_taylor()) {
                throw InputError({"--method", 0, 0}, "taylor cannot integrate the " + std::string(flow->name) + " equations of " + spec.name + ": " +
                                                         std::string(flow->taylor_refusal) + "; use --method dop853");
            }
        }
    }
    in.max_error = max_error;

    in.parameters = [&spec, sys, over = options.parameters](double e) { return parameters_of(spec, *sys, e, over); };
    in.initial_state = initial_at;
    if (spec.normal_modes) {
        // The amplitudes are the modes': measured on eta = Phi^-1 q of the physical states.
        in.projection = [&spec, over = options.parameters](double e) {
            GiNaC::exmap values;
            for (const auto& [name, value] : spec.certify->parameters) values[spec.symbols.at(name)] = value;
            for (const auto& [name, value] : over) values[spec.symbols.at(name)] = value;
            std::vector<double> out;
            for (const auto& row : spec.normal_modes->inverse)
                for (const auto& entry : row) out.push_back(evaluate(entry.subs(values, GiNaC::subs_options::no_pattern), spec, e, "the modal projection Phi^-1"));
            return out;
        };
    }

    // The oscillator amplitudes, their coordinates and their place in the slow state.
    std::vector<int> re_slots;
    std::vector<int> im_slots;
    const auto& slow = sys->slow();
    for (std::size_t i = 0; i < slow.dimension(); ++i) {
        if (slow.kinds[i] == generated::StateKind::amplitude_re) re_slots.push_back(static_cast<int>(i));
        if (slow.kinds[i] == generated::StateKind::amplitude_im) im_slots.push_back(static_cast<int>(i));
    }
    std::size_t k = 0;
    for (const auto& info : d.amplitudes) {
        if (info.rotor) continue;
        if (k >= re_slots.size() || k >= im_slots.size()) throw EngineError("certify: the slow state of " + spec.name + " has fewer amplitudes than the derivation");
        numeric::CertifiedAmplitude amp;
        amp.name = info.name;
        for (std::size_t c = 0; c < spec.coordinates.size(); ++c) {
            if (spec.coordinates[c].name == info.coordinate) {
                amp.coordinate = static_cast<int>(c);
                amp.power = GiNaC::ex_to<GiNaC::numeric>(spec.coordinates[c].expansion.front().power).to_double();
            }
        }
        amp.frequency = frequency_values[static_cast<std::size_t>(&info - d.amplitudes.data())];
        amp.slow_re = re_slots[k];
        amp.slow_im = im_slots[k];
        ++k;
        in.amplitudes.push_back(amp);
    }
    in.period = period;
    in.progress = options.progress;
    in.threads = options.threads;
    in.cluster = study.options().cluster;
    if (stated) {
        nlohmann::json eqs = nlohmann::json::array();
        for (const auto& eq : stated->stated) eqs.push_back({{"amplitude", eq.amplitude}, {"timescale", "T" + std::to_string(eq.timescale)}, {"rhs", to_string(eq.rhs)}});
        outcome.amplitude_equations = {{"source", "stated"}, {"file", stated->file}, {"equations", eqs}};
    } else {
        outcome.amplitude_equations = {{"source", "derived"}};
    }
    for (const double e : eps) {
        outcome.parameters.push_back(in.parameters(e));
        outcome.initial.push_back(in.initial_state(e));
        outcome.projection.push_back(in.projection ? in.projection(e) : std::vector<double>{});
    }
    return outcome;
}

CertifyOutcome certify(const Study& study, const CertifyOptions& options) {
    const CertifySetup setup = certify_setup(study, options);
    const numeric::CertifyInput& in = setup.input;
    CertifyOutcome outcome;
    outcome.predicted = setup.predicted;
    outcome.code_notes = setup.code_notes;
    outcome.warnings = setup.warnings;
    outcome.result = numeric::certify(in);
    outcome.json = to_json(outcome.result, outcome.predicted);
    outcome.json["workers"] = {{"kind", outcome.result.workers.kind}, {"count", outcome.result.workers.count}};
    outcome.json["name"] = study.spec().name;
    outcome.json["horizon"] = in.horizon;
    outcome.json["slow_timescale"] = "T" + std::to_string(in.slow_timescale);
    outcome.json["amplitude_equations"] = setup.amplitude_equations;
    const numeric::CompiledSystem& compiled = setup.stated_code ? *setup.stated_code : study.compiled_once();
    outcome.json["compiled_code"] = {{"library", compiled.library().string()},
                                     {"from_cache", compiled.origin() == numeric::CompiledOrigin::cache},
                                     {"spec_hash", std::string(in.system->spec_hash)},
                                     {"compile_s", compiled.compile_seconds()}};
    return outcome;
}

std::string format_certification(const std::string& name, const CertifyOutcome& o) {
    std::ostringstream os;
    const auto& r = o.result;
    os << name << ": certification of the amplitude equations\n";
    if (const auto it = o.json.find("amplitude_equations"); it != o.json.end() && it->value("source", "") == "stated") {
        os << "  the amplitude equations stated in " << it->value("file", "") << ", in place of the derived ones:\n";
        for (const auto& eq : it->at("equations")) {
            os << "    d" << eq.value("amplitude", "") << "/d" << eq.value("timescale", "") << " = " << eq.value("rhs", "") << "\n";
        }
    }
    os << "  expected order " << (r.expected_is_lower_bound ? ">= " : "") << r.expected_order << " (" << o.predicted.reason
       << ")\n\n";
    os << "  " << std::setw(8) << "eps" << std::setw(14) << "error" << std::setw(14) << "with phase" << std::setw(12) << "t_end"
       << std::setw(12) << "max|q|" << std::setw(12) << "t_peak" << std::setw(12) << "energy" << std::setw(8) << "peaks" << std::setw(10) << "wall s\n";
    for (const auto& run : r.runs) {
        os << "  " << std::setw(8) << run.eps << std::setw(14) << std::setprecision(4) << std::scientific << run.error
           << std::setw(14) << run.phase_error << std::defaultfloat << std::setprecision(6) << std::setw(12) << run.t_end
           << std::setw(12) << run.amplitude_max << std::setw(12) << run.t_peak << std::setw(12) << std::setprecision(2)
           << std::scientific << (run.conservative ? format_drift(run.energy_drift) : std::string("n/a")) << std::defaultfloat << std::setprecision(3) << std::setw(8) << run.peak_ratio << std::setw(9)
           << run.full.wall_s + run.slow.wall_s << "\n";
    }
    os << std::setprecision(3) << "\n  fitted order " << r.fitted_order << ", with the phase " << r.phase_fitted_order << " (expected " << (r.expected_is_lower_bound ? ">= " : "")
       << r.expected_order << "), errors " << (r.errors_decrease ? "decrease" : "do NOT decrease") << "\n";
    os << "  largest error with the phase " << r.largest_error << " (tolerance " << r.max_error << ")" << (r.errors_small ? "" : "  FAILS") << "\n";
    os << "  amplitude ~ eps^" << r.amplitude.fitted << " (expected " << r.amplitude.expected << ")"
       << (r.amplitude.holds ? "" : "  FAILS") << "\n";
    os << "  slow time ~ eps^" << r.time.fitted << " (expected " << r.time.expected << ")" << (r.time.holds ? "" : "  FAILS") << "\n";
    for (const auto& n : r.notes) os << "  note: " << n << "\n";
    os << "  verdict: " << to_string(r.verdict) << "\n";
    return os.str();
}

CertificationSummary certification_summary(const CertifyOutcome& outcome, const std::string& record) {
    const auto& r = outcome.result;
    std::ostringstream d;
    d << "expected order " << std::fixed << std::setprecision(0) << r.expected_order << ", fitted " << std::setprecision(2) << r.fitted_order
      << " over eps";
    d.unsetf(std::ios::floatfield);
    d << std::setprecision(6);
    for (const auto& run : r.runs) d << " " << run.eps;
    d << " (" << to_string(r.verdict) << "; " << record << ").";
    return {r.verdict == numeric::Certification::certified, d.str()};
}

}  // namespace secular
