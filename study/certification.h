// The certification of one study: its amplitude equations against its full equations over the
// spec's sequence of epsilon (numeric/certify.h), on the spec's code compiled at run time
// (numeric/jit/), with the order predicted by carrying the expansion one order further
// (symbolic/analysis/error_order.h).
#pragma once

#include "numeric/certify.h"
#include "study/study.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace secular {

struct CertifyOptions {
    std::vector<double> eps;  // empty: the spec's certify.eps
    SourceLocation eps_where{"--eps", 0, 0};  // what messages about `eps` name (the CLI's option, Python's argument)
    // The largest error with the phase a certified run may have (numeric::CertifyInput::max_error);
    // none: the spec's certify.tolerance, else numeric::certify_default_max_error.
    std::optional<double> tolerance;
    SourceLocation tolerance_where{"--tolerance", 0, 0};
    // Stated amplitude equations (symbolic/engine/stated_equations.h) certified in place of the
    // derived ones; empty: the derived ones.
    std::filesystem::path amplitude_equations;
    // The integration method of both runs (numeric/integrator.h; "taylor": numeric/taylor.h,
    // refused when a flow has no generated Taylor recurrences).
    std::string method = "auto";
    // Progress of the integrations, fraction in [0, 1]; may be empty.
    std::function<void(double fraction, const std::string& what)> progress;
    // Over the spec's certify section (a map's points, study/atlas.h): parameter values by name,
    // each a parameter of the spec; initial conditions Q=V or diff(Q,t)=V, V a number or an
    // expression in eps (study/simulation.h initial_state), over certify.initial.
    std::map<std::string, double> parameters;
    std::vector<std::string> initial;
    // One eps is enough: a map's point, on which no order is fitted (else at least two).
    bool single_eps = false;
    // The runs (one per eps) on this many threads (0: every core); under mpirun over the ranks
    // (StudyOptions::cluster). The result is the same whatever the workers.
    int threads = 0;
};

// What certify() integrates, set up and checked but not run: the input of numeric::certify,
// and per eps of input.eps the parameter array, the initial state and the projection as
// numbers (numeric::certify_run takes them on any thread).
struct CertifySetup {
    PredictedOrder predicted;
    numeric::CertifyInput input;
    std::vector<std::vector<double>> parameters, initial, projection;  // one per input.eps
    std::vector<std::string> code_notes, warnings;  // as CertifyOutcome's
    nlohmann::json amplitude_equations;             // CertifyOutcome::json's entry
    // The code of stated amplitude equations, integrated in place of the study's (held here:
    // input.system points into it).
    std::optional<numeric::CompiledSystem> stated_code;
};
// Throws as certify() does, before any integration.
CertifySetup certify_setup(const Study& study, const CertifyOptions& options = {});

struct CertifyOutcome {
    PredictedOrder predicted;
    numeric::CertifyResult result;
    nlohmann::json json;  // what `secular certify --json` writes
    // Where the integrated code came from (numeric::CompiledSystem::notes(): compiled now, from
    // the cache): the spec's code, or that of the stated amplitude equations.
    std::vector<std::string> code_notes;
    // Near-resonances of the frequencies' values at the certify parameters (symbolic or
    // irrational frequencies: symbolic/engine/resonances.h), in the order found.
    std::vector<std::string> warnings;
};

// The rules on the eps of a certification, wherever they come from (the spec's certify.eps,
// the CLI's --eps, the Python module's eps=): at least two, distinct, each a number in
// (0, numeric::certify_max_eps]. Throws InputError at `where`.
void check_certify_eps(const std::vector<double>& eps, const SourceLocation& where);
// The tolerance on the largest error with the phase: a number in (0, 1]. Throws InputError at `where`.
void check_certify_tolerance(double tolerance, const SourceLocation& where);

// Throws InputError when the spec has no `certify` section or a value there does not
// evaluate, numeric::CompileError when its code does not compile, IntegrationError.
CertifyOutcome certify(const Study& study, const CertifyOptions& options = {});

// Text summary of a certification (the `secular certify` output).
std::string format_certification(const std::string& name, const CertifyOutcome& outcome);

// What a claim resting on the expansion is told of its certification (verify/verdict_report.h
// apply_certification): certified or not, and the numbers, naming `record` (the JSON written).
struct CertificationSummary {
    bool certified = false;
    std::string detail;  // the numbers: expected and fitted order, the eps, the errors
};
CertificationSummary certification_summary(const CertifyOutcome& outcome, const std::string& record);

}  // namespace secular
