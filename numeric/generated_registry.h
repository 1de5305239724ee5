// The interface the generated code implements (symbolic/codegen/codegen.h writes it, CMake compiles
// it from derivations/*.yaml at build time, numeric/generated.cmake).
//
// Each system is described by a constant GeneratedSystem: its parameters (the small
// parameter first), its real flows with state names and kinds, and plain function pointers.
// Every function is pure: all inputs are arguments, outputs go to the arrays given (which
// must not alias the inputs). Parameters are passed as an array in the order of
// GeneratedSystem::parameters; the typed versions in generated_<name>.h take a Parameters
// struct instead.
//
// Each flow also carries its own DOP853 integrator (integrate_dop853): the stepper of
// numeric/dop853.h instantiated, in the generated translation unit, on that flow's right-hand
// side, which the compiler sees there and inlines. It is what the tool integrates generated
// flows with by default (numeric/generated_integrate.h); it gives the same numbers as
// integrate() with "dop853" on an OdeSystem around `rhs`, faster.
#pragma once

#include "numeric/integrator.h"

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace secular::generated {

// dx/dT = f(T, x; p)
using RhsFunction = void (*)(double time, const double* x, double* dxdt, const double* p);
// J[i*dim + j] = d f_i / d x_j (row-major)
using JacobianFunction = void (*)(double time, const double* x, double* jacobian, const double* p);

// DOP853 on this flow, as numeric::integrate_dop853 (numeric/dop853.h) with the flow's rhs
// and the parameter array p: the same arguments, checks, counts and IntegrationErrors
// (options.method is ignored; sampler may be empty).
using IntegrateFunction = numeric::IntegrationStats (*)(const double* p, double t0, double t_end, std::vector<double>& y,
                                                       const numeric::IntegratorOptions& options,
                                                       const std::vector<double>& times, const numeric::Sampler& sampler);

enum class StateKind {
    coordinate,    // q
    velocity,      // dq/dt
    amplitude_re,  // Re(A) of a complex amplitude
    amplitude_im,  // Im(A)
    rate,          // a rotor rate A0 (real)
    radius,        // R of A = R exp(I phi)
    angle,         // phi, theta (radians)
    fraction,      // chi in [0, 1]
    norm,          // a conserved norm N (dN/dT = 0)
};

struct GeneratedFlow {
    std::string_view name;         // full, slow, slow_autonomous, slow_polar, slow_reduced, slow_chi
    std::string_view time;         // the independent variable: t or a slow time T_k
    std::string_view description;  // one line
    std::span<const std::string_view> state;
    std::span<const StateKind> kinds;
    RhsFunction rhs = nullptr;
    JacobianFunction jacobian = nullptr;
    // DOP853 on `rhs` with the rhs inlined (never null in generated code). It integrates the
    // function it was generated with, integrated_rhs: a copy of the flow whose rhs was
    // replaced (a test's wrong coefficient) has rhs != integrated_rhs, and
    // numeric::integrate_flow then integrates rhs through integrate() instead.
    IntegrateFunction integrate_dop853 = nullptr;
    RhsFunction integrated_rhs = nullptr;
    // Taylor's method (numeric/taylor.h) on the recurrences of the flow's Taylor coefficients,
    // generated beside its rhs; null when an operation of the flow has no recurrence there
    // (tan, a power with a variable exponent, ...), and taylor_refusal then says which.
    IntegrateFunction integrate_taylor = nullptr;
    std::string_view taylor_refusal;
    // Taylor's method on the variational equations of the full flow (numeric/floquet_system.h):
    // the state is y and then Phi, row-major (n + n^2 numbers), y' = f(t, y), Phi' = J(t, y) Phi
    // with J the flow's Jacobian (the recurrences of its entries generated beside f's). Null for
    // the other flows or when an operation of f or J has no recurrence; variational_refusal says why.
    IntegrateFunction integrate_variational_taylor = nullptr;
    std::string_view variational_refusal;
    [[nodiscard]] constexpr bool has_compiled_integrator() const {
        return integrate_dop853 != nullptr && rhs != nullptr && rhs == integrated_rhs;
    }
    [[nodiscard]] constexpr bool has_taylor() const {
        return integrate_taylor != nullptr && rhs != nullptr && rhs == integrated_rhs;
    }
    [[nodiscard]] constexpr bool has_variational_taylor() const {
        return integrate_variational_taylor != nullptr && rhs != nullptr && rhs == integrated_rhs;
    }

    [[nodiscard]] constexpr std::size_t dimension() const { return state.size(); }
};

struct GeneratedSystem {
    std::string_view name;       // the spec's name
    std::string_view title;
    std::string_view spec_file;  // as given to the generator
    std::string_view spec_hash;  // SHA-256 of the spec text (hex)
    int slow_timescale = 1;      // k of T_k, the slow time of the slow_* flows

    std::span<const std::string_view> parameters;  // parameters[0] is the small parameter
    // flows[0] is "full" (q1, dq1/dt, q2, ...) in t, flows[1] "slow" (the amplitudes, real
    // Cartesian form) in t; then the analysis' forms in the slow time.
    std::span<const GeneratedFlow> flows;

    // Constant rotor rates from their epsilon expansion (A0 = 1 - eps^2 at the given eps).
    std::span<const std::string_view> rotor_rate_names;
    void (*rotor_rates)(const double* p, double* rates) = nullptr;

    // Slow state at t = 0 from the full state (leading order, the paper's App. B).
    void (*initial_amplitudes)(const double* y0, double* a, const double* p) = nullptr;
    // Full state from the slow state at time t (leading order plus corrections).
    void (*reconstruct)(double t, const double* a, double* y, const double* p) = nullptr;
    // Kinetic plus potential energy; nullptr when the system is not conservative.
    double (*energy)(const double* y, const double* p) = nullptr;

    [[nodiscard]] constexpr const GeneratedFlow* flow(std::string_view flow_name) const {
        for (const auto& f : flows) {
            if (f.name == flow_name) return &f;
        }
        return nullptr;
    }
    [[nodiscard]] constexpr const GeneratedFlow& full() const { return flows[0]; }
    [[nodiscard]] constexpr const GeneratedFlow& slow() const { return flows[1]; }
};

// All systems generated from derivations/*.yaml, sorted by name.
std::span<const GeneratedSystem> generated_systems();
// nullptr when there is none of that name.
const GeneratedSystem* find_generated_system(std::string_view name);

[[nodiscard]] constexpr std::string_view kind_name(StateKind k) {
    switch (k) {
        case StateKind::coordinate: return "coordinate";
        case StateKind::velocity: return "velocity";
        case StateKind::amplitude_re: return "amplitude_re";
        case StateKind::amplitude_im: return "amplitude_im";
        case StateKind::rate: return "rate";
        case StateKind::radius: return "radius";
        case StateKind::angle: return "angle";
        case StateKind::fraction: return "fraction";
        case StateKind::norm: return "norm";
    }
    return "?";
}

}  // namespace secular::generated
