#include "numeric/integrator.h"

#include "numeric/integrator_backends.h"

#include "io/interrupt.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace secular::numeric {



std::vector<double> Trajectory::component(int index) const {
    std::vector<double> out(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) out[i] = at(i, index);
    return out;
}

const std::vector<std::string>& method_names() {
    static const std::vector<std::string> names{
        "auto",          "dop853",     "rkf78",    "dopri5",   "bulirsch-stoer",           "cvode-adams",
        "cvode-bdf",     "arkode-rkf78", "arkode-dp5", "arkode-fehlberg78-builtin", "arkode-verner65-builtin",
        "taylor"};
    return names;
}

// Measured on the paper's dimer (bench/bench_integrate.cpp, docs/numerics.md): dop853 is the
// fastest at equal end-state error among the methods whose error falls smoothly with the
// tolerance; CVODE's per-step overhead only pays off for large (or stiff: cvode-bdf) systems.
std::string default_method(const OdeSystem& system) { return system.dim <= 64 ? "dop853" : "cvode-adams"; }

std::vector<double> uniform_times(double t0, double t1, std::size_t n) {
    if (n < 2) throw std::invalid_argument("uniform_times: need at least two times");
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n - 1);
    out.back() = t1;
    return out;
}

IntegrationStats integrate(const OdeSystem& system, double t0, double t_end, std::vector<double>& y,
                           const IntegratorOptions& options, const std::vector<double>& times, const Sampler& sampler) {
    const auto& names = method_names();
    if (std::find(names.begin(), names.end(), options.method) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown integration method '" + options.method + "' (one of: " + list + ")");
    }
    if (options.method == "taylor") {
        // Its recurrences are generated from the expressions (numeric/taylor.h): a flow of a
        // spec has them (numeric/generated_integrate.h), a bare right-hand side does not.
        throw std::invalid_argument("integrate: taylor integrates the flows generated from a spec (integrate_flow), not a bare right-hand side");
    }
    if (system.dim <= 0 || !system.rhs) throw std::invalid_argument("integrate: empty system");
    if (static_cast<int>(y.size()) != system.dim) throw std::invalid_argument("integrate: the initial state has the wrong size");
    if (!(t_end > t0) || !std::isfinite(t0) || !std::isfinite(t_end))
        throw std::invalid_argument("integrate: need finite t0 < t_end");
    if (!(options.rtol > 0) || !(options.atol > 0)) throw std::invalid_argument("integrate: rtol and atol must be positive");
    if (!detail::all_finite(y.data(), system.dim)) throw std::invalid_argument("integrate: the initial state is not finite");
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (times[i] < t0 || times[i] > t_end || (i > 0 && times[i] < times[i - 1]))
            throw std::invalid_argument("integrate: output times must be non-decreasing and within [t0, t_end]");
    }

    IntegrationStats stats;
    stats.method = options.method == "auto" ? default_method(system) : options.method;
    stats.t_reached = t0;
    // A Ctrl-C is acted on at the next output time (io/interrupt.h): Interrupted is no
    // std::exception, so no method turns it into an IntegrationError.
    const Sampler polled = [&sampler](double t, const double* state) {
        io::check_interrupted();
        if (sampler) sampler(t, state);
    };
    detail::Run run{system, t0, t_end, y, options, times, times.empty() ? sampler : polled, stats};
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    const std::string& m = stats.method;
    if (m == "dop853") {
        detail::integrate_explicit(m, run);
    } else if (m == "rkf78" || m == "dopri5" || m == "bulirsch-stoer") {
        detail::integrate_odeint(m, run);
    } else if (m == "cvode-adams" || m == "cvode-bdf") {
        detail::integrate_cvode(m == "cvode-bdf", run);
    } else {
        detail::integrate_arkode(m, run);
    }
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.cpu_s = process_cpu_seconds() - cpu_start;
    return stats;
}

Trajectory integrate_trajectory(const OdeSystem& system, double t0, const std::vector<double>& y0,
                                const std::vector<double>& times, const IntegratorOptions& options,
                                IntegrationStats* stats) {
    if (times.size() < 2) throw std::invalid_argument("integrate_trajectory: need at least two output times");
    Trajectory out;
    out.dim = system.dim;
    out.t.reserve(times.size());
    out.y.reserve(times.size() * static_cast<std::size_t>(system.dim));
    std::vector<double> y = y0;
    std::vector<double> rest;
    // A time equal to t0 is the initial state, exactly.
    std::size_t first = 0;
    while (first < times.size() && times[first] == t0) {
        out.t.push_back(t0);
        out.y.insert(out.y.end(), y0.begin(), y0.end());
        ++first;
    }
    rest.assign(times.begin() + static_cast<std::ptrdiff_t>(first), times.end());
    const IntegrationStats s = integrate(system, t0, times.back(), y, options, rest, [&](double t, const double* state) {
        out.t.push_back(t);
        out.y.insert(out.y.end(), state, state + system.dim);
    });
    if (stats) *stats = s;
    return out;
}

}  // namespace secular::numeric
