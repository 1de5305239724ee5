// integrate() with method "dop853": the header-only stepper of numeric/dop853.h instantiated
// on the OdeSystem's std::function (one indirect call per evaluation). Code that has its
// right-hand side as a concrete callable (a lambda, the build-time generated functions) can
// call integrate_dop853 directly and skip the type erasure; the numbers are the same.
#include "numeric/dop853.h"
#include "numeric/integrator_backends.h"

#include <stdexcept>

namespace secular::numeric {

namespace detail {

// Arguments already checked by integrate().
void integrate_explicit(const std::string& /*method: dop853*/, Run& run) {
    const RhsFunction& f = run.system.rhs;
    if (run.sampler) {
        const Sampler& sampler = run.sampler;
        dop853_detail::run_any(f, run.system.dim, run.t0, run.t_end, run.y.data(), run.options, run.times, sampler, run.stats);
    } else {
        dop853_detail::NoSample none;
        dop853_detail::run_any(f, run.system.dim, run.t0, run.t_end, run.y.data(), run.options, run.times, none, run.stats);
    }
}

}  // namespace detail

}  // namespace secular::numeric
