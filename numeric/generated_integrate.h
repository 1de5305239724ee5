// Integrating a build-time generated flow (numeric/generated_registry.h) the fast way.
//
// Every generated flow carries its own DOP853 integrator (GeneratedFlow::integrate_dop853):
// the stepper of numeric/dop853.h instantiated in the flow's generated translation unit on its
// right-hand side, which is inlined there, without LTO. integrate_flow() takes it when the
// method is "dop853", or "auto" for a system that auto would integrate with dop853 (dim <= 64);
// any other method goes through integrate() on an OdeSystem around the flow's rhs, as before
// (and so does a flow whose rhs is not the one its entry was generated for, e.g. a copy with
// the rhs replaced: GeneratedFlow::has_compiled_integrator).
// Both give the same numbers for dop853 (the template is shared); the compiled-in entry is
// faster (docs/numerics.md: about 1.4 against 1.6 times the floor on the dimer).
#pragma once

#include "numeric/generated_registry.h"
#include "numeric/integrator.h"
#include "numeric/ode_system.h"

#include <string>
#include <vector>

namespace secular::numeric {

// The flow as an OdeSystem (rhs, and jacobian when there is one), the parameters copied.
OdeSystem ode_of(const generated::GeneratedFlow& flow, std::vector<double> parameters, const std::string& name = "");

// Why the flow cannot be integrated by Taylor's method: the operation without a recurrence that
// the generator named, or a right-hand side replaced after generation; empty when it can. The
// one rule every --method taylor refusal reads (integrate_flow's, and the commands' checks
// before any run).
std::string taylor_refusal(const generated::GeneratedFlow& flow);
// The same for its variational equations (floquet's monodromy).
std::string variational_taylor_refusal(const generated::GeneratedFlow& flow);

// A --method of none of method_names(), refused before any run as an InputError on --method:
// "unknown integration method 'M' (one of: auto, dop853, ...)".
void check_method(const std::string& method);

// --method taylor refused before any run, as an InputError on --method: "taylor cannot integrate
// the full equations of NAME: <why>; use --method dop853". Nothing when the flow can.
void check_taylor(const generated::GeneratedFlow& flow, const std::string& system_name);

// Whether integrate_flow() takes the flow's compiled-in DOP853 for these options.
bool uses_compiled_in(const generated::GeneratedFlow& flow, const IntegratorOptions& options);

// As integrate(ode_of(flow, parameters), t0, t_end, y, options, times, sampler).
IntegrationStats integrate_flow(const generated::GeneratedFlow& flow, const std::vector<double>& parameters, double t0,
                                double t_end, std::vector<double>& y, const IntegratorOptions& options,
                                const std::vector<double>& times = {}, const Sampler& sampler = {},
                                const std::string& name = "");

// As integrate_trajectory(ode_of(flow, parameters), t0, y0, times, options, stats).
Trajectory integrate_flow_trajectory(const generated::GeneratedFlow& flow, const std::vector<double>& parameters, double t0,
                                     const std::vector<double>& y0, const std::vector<double>& times,
                                     const IntegratorOptions& options, IntegrationStats* stats = nullptr,
                                     const std::string& name = "");

}  // namespace secular::numeric
