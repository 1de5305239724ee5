// The figures of certifications (numeric/certify.h): the error of the slow amplitude against
// eps on log-log axes with the slope of the expected order (one series per system: `secular
// paper`'s certification figure, or one system's errors_NAME), and the slow amplitude of the
// full solution against the amplitude equations' (envelope_NAME).
#pragma once

#include "numeric/certify.h"
#include "plot/figures.h"

#include <string>
#include <vector>

namespace secular::figures {

// The error of the slow amplitude against eps of one certified system (`secular certify`),
// for the certification figure of `secular paper`.
struct ErrorSeries {
    std::string system;
    std::vector<double> eps;
    std::vector<double> error;
    double expected_order = 0;
    bool lower_bound = false;  // expected order is "at least"
    double fitted_order = 0;
    numeric::Certification verdict = numeric::Certification::not_certified;
    // The error with the phase (amplitude and phase of the reconstruction), per eps, or empty:
    // the verdict rests on it as on the modulus error, so the figure shows both.
    std::vector<double> phase_error;
};

// certification_errors.{png,svg,gp,json} and data/ in options.output: log-log error against
// eps, one series per system, with the slope of the expected order through the smallest eps
// drawn dashed beside each. Renders when options.render.
// `name` is the file stem (several specs in one folder each get their own).
FigureRecord certification_figure(const std::vector<ErrorSeries>& series, const FiguresOptions& options,
                                  const std::string& name = "certification_errors");

// envelope_<system>.{png,svg,gp,json}: the slow amplitude of the full solution (measured) and
// of the amplitude equations against the slow time, one pair of curves per eps of a
// certification (the same runs as `secular certify`). Renders when options.render.
struct EnvelopeSeries {
    double eps = 0;
    int slow_timescale = 1;  // t is drawn as eps^k t
    std::vector<double> t, r_full, r_slow;
};
FigureRecord envelope_figure(const std::string& system, const std::vector<EnvelopeSeries>& runs, const FiguresOptions& options);

}  // namespace secular::figures
