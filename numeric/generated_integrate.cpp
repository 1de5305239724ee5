#include "numeric/generated_integrate.h"

#include "io/interrupt.h"
#include "io/text.h"
#include "symbolic/spec/spec.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace secular::numeric {

namespace {

// Calls into the compiled-in entry of a flow whose code may live in a library loaded at run
// time (numeric/jit/). An IntegrationError thrown there is an object of that library: its
// vtable and destructor are the library's own (hidden visibility), so if the library is
// unloaded while the exception propagates (the Study owning it goes out of scope before the
// handler ends) the handler's end crashes. It is rethrown as a copy made here.
template <class Call>
auto from_compiled(Call&& call) -> decltype(call()) {
    try {
        return call();
    } catch (const IntegrationError& e) {
        throw IntegrationError(e.method(), e.t(), e.reason());
    }
}

}  // namespace

OdeSystem ode_of(const generated::GeneratedFlow& flow, std::vector<double> parameters, const std::string& name) {
    OdeSystem s;
    s.dim = static_cast<int>(flow.dimension());
    s.name = name;
    if (flow.jacobian) {
        s.jacobian = [jac = flow.jacobian, parameters](double t, const double* y, double* j) { jac(t, y, j, parameters.data()); };
    }
    s.rhs = [rhs = flow.rhs, p = std::move(parameters)](double t, const double* y, double* dy) { rhs(t, y, dy, p.data()); };
    return s;
}

namespace {

// The generated entry that integrates the flow for these options: its DOP853 (dop853, or auto
// where auto means dop853), its Taylor method (taylor), or null (integrate() then). A flow
// without a Taylor entry is refused for taylor, with the operation that has no recurrence.
generated::IntegrateFunction compiled_entry(const generated::GeneratedFlow& flow, const IntegratorOptions& options,
                                            const std::string& name) {
    if (options.method == "taylor") {
        if (flow.has_taylor()) return flow.integrate_taylor;
        const std::string why = taylor_refusal(flow);
        throw std::invalid_argument("--method taylor: the " + std::string(flow.name) + " equations" + (name.empty() ? "" : " of " + name) +
                                    " cannot be integrated by Taylor's method: " + why + " (use --method dop853)");
    }
    return uses_compiled_in(flow, options) ? flow.integrate_dop853 : nullptr;
}

}  // namespace

std::string taylor_refusal(const generated::GeneratedFlow& flow) {
    if (flow.has_taylor()) return "";
    if (flow.integrate_taylor != nullptr) return "its right-hand side was replaced";
    return flow.taylor_refusal.empty() ? "the flow has no generated Taylor recurrences" : std::string(flow.taylor_refusal);
}

std::string variational_taylor_refusal(const generated::GeneratedFlow& flow) {
    if (flow.has_variational_taylor()) return "";
    if (flow.integrate_variational_taylor != nullptr) return "its right-hand side was replaced";
    return flow.variational_refusal.empty() ? "the flow has no generated Taylor recurrences of its variational equations" : std::string(flow.variational_refusal);
}

void check_method(const std::string& method) {
    const auto& names = method_names();
    if (std::find(names.begin(), names.end(), method) != names.end()) return;
    throw InputError({"--method", 0, 0}, "unknown integration method '" + method + "' (one of: " + text::join(names) + ")");
}

void check_taylor(const generated::GeneratedFlow& flow, const std::string& system_name) {
    if (const std::string why = taylor_refusal(flow); !why.empty())
        throw InputError({"--method", 0, 0}, "taylor cannot integrate the " + std::string(flow.name) + " equations of " + system_name + ": " + why + "; use --method dop853");
}

bool uses_compiled_in(const generated::GeneratedFlow& flow, const IntegratorOptions& options) {
    if (!flow.has_compiled_integrator()) return false;  // none, or the rhs was replaced
    if (options.method == "dop853") return true;
    // What integrate() resolves "auto" to, for a system of this dimension.
    if (options.method != "auto") return false;
    OdeSystem probe;
    probe.dim = static_cast<int>(flow.dimension());
    return default_method(probe) == "dop853";
}

IntegrationStats integrate_flow(const generated::GeneratedFlow& flow, const std::vector<double>& parameters, double t0,
                                double t_end, std::vector<double>& y, const IntegratorOptions& options,
                                const std::vector<double>& times, const Sampler& sampler, const std::string& name) {
    if (const generated::IntegrateFunction entry = compiled_entry(flow, options, name)) {
        // As integrate(): a Ctrl-C acted on at the next output time.
        const Sampler polled = [&sampler](double t, const double* state) {
            io::check_interrupted();
            if (sampler) sampler(t, state);
        };
        return from_compiled([&] { return entry(parameters.data(), t0, t_end, y, options, times, times.empty() ? sampler : polled); });
    }
    return integrate(ode_of(flow, parameters, name), t0, t_end, y, options, times, sampler);
}

Trajectory integrate_flow_trajectory(const generated::GeneratedFlow& flow, const std::vector<double>& parameters, double t0,
                                     const std::vector<double>& y0, const std::vector<double>& times,
                                     const IntegratorOptions& options, IntegrationStats* stats, const std::string& name) {
    const generated::IntegrateFunction entry = compiled_entry(flow, options, name);
    if (!entry) return integrate_trajectory(ode_of(flow, parameters, name), t0, y0, times, options, stats);
    // As integrate_trajectory (numeric/integrator.cpp), on the compiled-in entry.
    if (times.size() < 2) throw std::invalid_argument("integrate_trajectory: need at least two output times");
    const int dim = static_cast<int>(flow.dimension());
    Trajectory out;
    out.dim = dim;
    out.t.reserve(times.size());
    out.y.reserve(times.size() * static_cast<std::size_t>(dim));
    std::vector<double> y = y0;
    // A time equal to t0 is the initial state, exactly.
    std::size_t first = 0;
    while (first < times.size() && times[first] == t0) {
        out.t.push_back(t0);
        out.y.insert(out.y.end(), y0.begin(), y0.end());
        ++first;
    }
    const std::vector<double> rest(times.begin() + static_cast<std::ptrdiff_t>(first), times.end());
    const IntegrationStats s = from_compiled([&] {
        return entry(parameters.data(), t0, times.back(), y, options, rest, [&](double t, const double* state) {
            io::check_interrupted();
            out.t.push_back(t);
            out.y.insert(out.y.end(), state, state + dim);
        });
    });
    if (stats) *stats = s;
    return out;
}

}  // namespace secular::numeric
