#include "study/certification.h"

#include "numeric/generated_integrate.h"

#include "io/digest.h"
#include "io/text.h"
#include "parallel/cluster.h"
#include "study/numbers.h"
#include "study/simulation.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/algebra/frequencies.h"
#include "symbolic/engine/resonances.h"
#include "symbolic/engine/harmonics.h"
#include "symbolic/print/printers.h"
#include "symbolic/engine/stated_equations.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace secular {

namespace {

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

// The frequency of each amplitude at every eps (StudyNumbers::frequencies), the same at all of
// them: parameters in a frequency must not depend on eps, one demodulation frequency serves
// every run. The values at the last eps; InputError at the certify section where one moves.
std::vector<double> frequencies_free_of_eps(const Study& study, const std::vector<double>& eps, const std::map<std::string, double>& over) {
    const Spec& spec = study.spec();
    const Derivation& d = study.derivation();
    std::vector<double> frequencies;
    for (const double e : eps) {
        const std::vector<double> here = study.at(e).frequencies(over);
        for (std::size_t a = 0; a < here.size() && !frequencies.empty(); ++a) {
            if (std::abs(here[a] - frequencies[a]) > 1e-12 * std::abs(frequencies[a]))
                throw InputError(spec.certify->where, "the frequency " + to_string(amplitude_frequency(spec, d.amplitudes[a])) + " of " + d.amplitudes[a].name +
                                                          " changes with eps through the certify parameters; give its parameters values free of eps");
        }
        frequencies = here;
    }
    return frequencies;
}

// The code of stated amplitude equations (`stated_spec`: the spec under the text that keys its
// cache folder and stamps its code), generated and compiled as the study's is.
numeric::CompiledSystem compile_stated(const Study& study, const StatedEquations& stated, const Spec& stated_spec) {
    // Built now, so that stated equations the generator cannot print as real code are the
    // file's error (exit 2), not an engine failure at compile time.
    std::optional<codegen::Model> model;
    try {
        model = codegen::build_model(stated_spec, stated.derivation);
    } catch (const EngineError& e) {
        throw InputError(stated.where, std::string("the stated amplitude equations cannot be generated as code: ") + e.what());
    }
    std::optional<numeric::CompiledSystem> code;
    const auto load = [&] { code = numeric::CompiledSystem::load(stated_spec, [&model] { return *model; }, study.options().compile); };
    // Under MPI compiled once, as Study::compiled_once() does.
    if (const parallel::Cluster* cluster = study.options().cluster; cluster != nullptr && cluster->size() > 1)
        cluster->root_first(load, io::sha256_hex(stated_spec.text));
    else
        load();
    return std::move(*code);
}

}  // namespace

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
    const std::vector<double> frequency_values = frequencies_free_of_eps(study, eps, options.parameters);
    // The averaging window (a hard forcing's response is part of the leading order: the window
    // spans its period too).
    const double period = study.at(eps.front()).period(options.parameters);
    // Divisors with parameters (a symbolic frequency, leading or forcing) at the values of each eps.
    for (const double e : eps)
        for (auto& w : near_resonances(d.divisors, study.at(e).known_values(options.parameters)))
            if (std::find(outcome.warnings.begin(), outcome.warnings.end(), w) == outcome.warnings.end()) outcome.warnings.push_back(std::move(w));
    check_run_lengths(spec, eps, eps_option, outcome.predicted.flow_timescale, period);
    double max_error = spec.certify->tolerance.value_or(numeric::certify_default_max_error);
    if (options.tolerance) {
        check_certify_tolerance(*options.tolerance, options.tolerance_where);
        max_error = *options.tolerance;
    }
    // The values of the certify section at every eps, also before compiling: one that is no
    // finite real number is the spec's error, not the integrator's.
    const auto initial_at = [&study, initial = options.initial](double e) { return study.at(e).initial_state(initial); };
    for (const double e : eps) {
        const StudyNumbers at = study.at(e);
        for (const auto& [name, value] : spec.certify->parameters)
            if (options.parameters.count(name) == 0) (void)at.value(value, "the parameter " + name);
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
        stated_code = compile_stated(study, *stated, stated_spec);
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
        for (const auto* flow : {&sys->full(), &sys->slow()}) numeric::check_taylor(*flow, spec.name);
    }
    in.max_error = max_error;

    in.parameters = [&study, over = options.parameters](double e) { return study.at(e).parameters(over); };
    in.initial_state = initial_at;
    if (spec.normal_modes) {
        // The amplitudes are the modes': measured on eta = Phi^-1 q of the physical states.
        in.projection = [&study, over = options.parameters](double e) { return study.at(e).projection(over); };
    }

    // The oscillator amplitudes, their coordinates and their place in the slow state.
    in.amplitudes = study.at(eps.back()).amplitudes(*sys, frequency_values);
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
