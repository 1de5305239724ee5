#include "study/figures.h"

#include <optional>

namespace secular {

std::vector<figures::FigureRecord> certification_figures(const Study& study, const figures::FiguresOptions& options,
                                                         const CertifyOutcome* done) {
    std::optional<CertifyOutcome> own;
    if (done == nullptr) {
        own = certify(study);
        done = &*own;
    }
    const auto& result = done->result;
    std::vector<figures::EnvelopeSeries> runs;
    figures::ErrorSeries errors;
    errors.system = study.name();
    errors.expected_order = result.expected_order;
    errors.lower_bound = result.expected_is_lower_bound;
    errors.fitted_order = result.fitted_order;
    errors.verdict = result.verdict;
    for (const auto& run : result.runs) {
        runs.push_back({run.eps, done->predicted.flow_timescale, run.t, run.r_full, run.r_slow});
        errors.eps.push_back(run.eps);
        errors.error.push_back(run.error);
    }
    std::vector<figures::FigureRecord> out;
    out.push_back(figures::envelope_figure(study.name(), runs, options));
    out.push_back(figures::certification_figure({errors}, options, "errors_" + study.name()));
    return out;
}

}  // namespace secular
