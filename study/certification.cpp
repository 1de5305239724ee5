#include "study/certification.h"

#include "symbolic/codegen.h"
#include "symbolic/harmonics.h"
#include "symbolic/printers.h"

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

std::string format_number(double x) {
    std::ostringstream os;
    os << std::setprecision(6) << x;
    return os.str();
}

// The eps given and the horizon, against the run-time limit of numeric::certify (about 1e6
// samples a run), before any code is compiled or integrated: a horizon of 1e9 allocated until
// std::bad_alloc, 1e20 or eps = 1e-300 overflowed the sample count. Named at the entry that
// the user can change: certify.horizon, or --eps / certify.eps when an eps is the cause.
void check_run_lengths(const Spec& spec, const std::vector<double>& eps, bool eps_from_options, int slow_timescale, double period) {
    const auto& c = *spec.certify;
    for (std::size_t i = 0; i < eps.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (eps[j] == eps[i]) {
                throw InputError(eps_from_options ? SourceLocation{"--eps", 0, 0} : c.eps_where,
                                 "eps " + format_number(eps[i]) + " is given twice: the order is fitted on distinct values");
            }
        }
    }
    const double smallest = *std::min_element(eps.begin(), eps.end());
    const double periods = numeric::certify_periods(c.horizon, slow_timescale, smallest, period);
    if (periods <= numeric::certify_max_periods) return;
    std::ostringstream os;
    os << std::setprecision(6) << "certify.horizon " << c.horizon << " (in T" << slow_timescale << ") at eps = " << smallest << " is t = "
       << c.horizon / std::pow(smallest, slow_timescale) << ", " << periods << " base periods of " << period
       << "; at most " << numeric::certify_max_periods << " periods (" << numeric::certify_max_periods * numeric::certify_samples_per_period
       << " samples, kept in memory) are integrated per eps: lower the horizon to at most "
       << c.horizon * numeric::certify_max_periods / periods << " or raise the smallest eps";
    if (eps_from_options) {
        throw InputError({"--eps", 0, 0}, os.str());
    }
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
    j["errors_decrease"] = r.errors_decrease;
    j["scalings"] = {{"amplitude", {{"expected", r.amplitude.expected}, {"fitted", r.amplitude.fitted}, {"holds", r.amplitude.holds}}},
                     {"time", {{"expected", r.time.expected}, {"fitted", r.time.fitted}, {"holds", r.time.holds}}}};
    j["verdict"] = to_string(r.verdict);
    j["notes"] = r.notes;
    return j;
}

}  // namespace

std::vector<double> certify_parameters(const Study& study, double eps) {
    const Spec& spec = study.spec();
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: no parameter values");
    const auto& certify = *spec.certify;
    const auto& sys = study.compiled().system();
    std::vector<double> p;
    for (std::size_t i = 0; i < sys.parameters.size(); ++i) {
        const std::string name(sys.parameters[i]);
        if (i == 0) {
            p.push_back(eps);
            continue;
        }
        auto it = certify.parameters.find(name);
        if (it == certify.parameters.end()) throw InputError(certify.where, "no value for the parameter " + name);
        p.push_back(evaluate(it->second, spec, eps, "the parameter " + name));
    }
    return p;
}

std::vector<double> certify_initial_state(const Study& study, double eps) {
    const Spec& spec = study.spec();
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: no initial state");
    const auto& certify = *spec.certify;
    std::vector<double> y;
    for (const auto& c : spec.coordinates) {
        auto it = certify.initial.find(c.name);
        if (it == certify.initial.end()) throw InputError(certify.where, "no initial condition for " + c.name);
        y.push_back(evaluate(it->second.value, spec, eps, "the initial value of " + c.name));
        y.push_back(evaluate(it->second.rate, spec, eps, "the initial rate of " + c.name));
    }
    return y;
}

CertifyOutcome certify(const Study& study, const CertifyOptions& options) {
    const Spec& spec = study.spec();
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: nothing to certify");
    const Derivation& d = study.derivation();
    CertifyOutcome outcome;
    outcome.predicted = study.predicted_order();
    // The base period (the averaging window), from the derivation alone: the run lengths are
    // checked before the code is compiled.
    std::vector<GiNaC::numeric> freqs;
    for (const auto& info : d.amplitudes) {
        freqs.push_back(info.rotor ? spec.leading_of(info.unknown)->initial ? GiNaC::ex_to<GiNaC::numeric>(spec.leading_of(info.unknown)->initial->rate) : GiNaC::numeric(0) : info.frequency);
    }
    const double period = 2 * M_PI / rational_gcd(freqs).to_double();
    const std::vector<double> eps = options.eps.empty() ? spec.certify->eps : options.eps;
    check_run_lengths(spec, eps, !options.eps.empty(), outcome.predicted.flow_timescale, period);
    // The values of the certify section at every eps, also before compiling: one that is no
    // finite real number is the spec's error, not the integrator's.
    for (const double e : eps) {
        for (const auto& [name, value] : spec.certify->parameters) evaluate(value, spec, e, "the parameter " + name);
        certify_initial_state(study, e);
    }
    // The code of this very text, compiled at run time or from the cache (numeric/jit/, keyed
    // by the text): the loader checks its stamp, so the equations integrated are the spec's.
    // Checked again here, where a verdict is made: stale code never certifies a spec.
    const auto* sys = &study.compiled().system();
    if (sys->spec_hash != codegen::hash_text(spec.text)) {
        throw EngineError("certify: the compiled code of " + spec.name + " (" + study.compiled().library().string() +
                          ") was generated from another text than " + spec.file);
    }

    numeric::CertifyInput in;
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

    in.parameters = [&study](double e) { return certify_parameters(study, e); };
    in.initial_state = [&study](double e) { return certify_initial_state(study, e); };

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
        amp.frequency = info.frequency.to_double();
        amp.slow_re = re_slots[k];
        amp.slow_im = im_slots[k];
        ++k;
        in.amplitudes.push_back(amp);
    }
    in.period = period;
    in.progress = options.progress;
    outcome.result = numeric::certify(in);
    outcome.json = to_json(outcome.result, outcome.predicted);
    outcome.json["name"] = spec.name;
    outcome.json["horizon"] = in.horizon;
    outcome.json["slow_timescale"] = "T" + std::to_string(in.slow_timescale);
    const auto& compiled = study.compiled();
    outcome.json["compiled_code"] = {{"library", compiled.library().string()},
                                     {"from_cache", compiled.origin() == numeric::CompiledOrigin::cache},
                                     {"spec_hash", std::string(sys->spec_hash)},
                                     {"compile_s", compiled.compile_seconds()}};
    return outcome;
}

std::string format_certification(const std::string& name, const CertifyOutcome& o) {
    std::ostringstream os;
    const auto& r = o.result;
    os << name << ": certification of the amplitude equations\n";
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
