// The full equations of any spec in first-order form, evaluated at run time without the
// build-time code generation.
//
// The state is y = (q1, diff(q1,t), q2, diff(q2,t), ...) in the order of the spec's
// coordinates; f = (diff(q1,t), rhs1, ...). Epsilon and the parameters are substituted as
// numbers first; the result is compiled as GiNaC's compile_ex would (GiNaC's C printing, the
// FUNCP_CUBA signature, gcc at -O2, in a temporary folder removed at once; an interruption
// stops gcc, io/process.h) or, when that is not available (no compiler, no writable temporary
// folder, a C source over 64 MiB, or SECULAR_NO_EXCOMPILER=1 in the environment), evaluated
// with GiNaC's evalf (about 1000 times slower; backend() says which).
#pragma once

#include "numeric/ode_system.h"
#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace secular::numeric {

enum class RhsBackend { compiled, evalf };

struct RuntimeRhsOptions {
    bool allow_compile = true;  // false: always evalf (tests of the fallback)
    bool jacobian = true;       // also build d f / d y (used by cvode-bdf)
};

class RuntimeRhs {
public:
    // `parameters` must give every parameter of the spec (and nothing else); throws
    // InputError otherwise, or when a value leaves a right-hand side non-numeric.
    RuntimeRhs(const Spec& spec, double eps, const std::map<std::string, double>& parameters,
               const RuntimeRhsOptions& options = {});

    [[nodiscard]] int dim() const;
    // "u", "diff(u,t)", ... (the names of the spec; the JSON keys of `simulate`).
    [[nodiscard]] const std::vector<std::string>& state_names() const;
    [[nodiscard]] const std::vector<std::string>& coordinate_names() const;

    void rhs(double t, const double* y, double* dydt) const;
    void jacobian(double t, const double* y, double* jac) const;  // row-major dim x dim
    // The system for numeric/integrator.h; it shares this object's compiled code (cheap to copy,
    // valid after this object is gone).
    [[nodiscard]] OdeSystem system() const;

    [[nodiscard]] RhsBackend backend() const;
    [[nodiscard]] std::string backend_name() const;     // "compiled" or "evalf"
    [[nodiscard]] const std::string& fallback_reason() const;  // why evalf, empty when compiled

    // The first-order right-hand side with the numbers substituted, in the symbols of
    // variables() = {t, q1, diff(q1,t), ...}.
    [[nodiscard]] const std::vector<GiNaC::ex>& expressions() const;
    [[nodiscard]] const GiNaC::lst& variables() const;
    // Whether the equations depend on time explicitly.
    [[nodiscard]] bool autonomous() const;

    struct Impl;

private:
    std::shared_ptr<const Impl> impl_;
};

}  // namespace secular::numeric
