// integrate() with method "dop853": the header-only stepper of numeric/dop853.h instantiated
// on the OdeSystem's std::function (one indirect call per evaluation). Code that has its
// right-hand side as a concrete callable (a lambda, the build-time generated functions) can
// call integrate_dop853 directly and skip the type erasure; the numbers are the same.
#include "numeric/dop853.h"
#include "numeric/integrator_backends.h"

#include <stdexcept>

namespace secular::numeric {

namespace dop853_detail {

void check_arguments(int dim, double t0, double t_end, const std::vector<double>& y, const IntegratorOptions& options,
                     const std::vector<double>& times) {
    // The same checks, and messages, as integrate() (numeric/integrator.cpp).
    if (dim <= 0) throw std::invalid_argument("integrate: empty system");
    if (static_cast<int>(y.size()) != dim) throw std::invalid_argument("integrate: the initial state has the wrong size");
    if (!(t_end > t0) || !std::isfinite(t0) || !std::isfinite(t_end))
        throw std::invalid_argument("integrate: need finite t0 < t_end");
    if (!(options.rtol > 0) || !(options.atol > 0)) throw std::invalid_argument("integrate: rtol and atol must be positive");
    if (!detail::all_finite(y.data(), dim)) throw std::invalid_argument("integrate: the initial state is not finite");
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (times[i] < t0 || times[i] > t_end || (i > 0 && times[i] < times[i - 1]))
            throw std::invalid_argument("integrate: output times must be non-decreasing and within [t0, t_end]");
    }
}

}  // namespace dop853_detail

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
