// The generic figures of any spec with a `certify` section, from the runs of its
// certification (study/certification.h): the slow amplitude of the full solution against the
// amplitude equations' (envelope_<name>), and the error against eps with the predicted slope
// (errors_<name>).
#pragma once

#include "numeric/figures.h"
#include "study/certification.h"
#include "study/study.h"

#include <vector>

namespace secular {

// Certifies the study (or uses `done` when given) and draws its two figures into
// options.output. Throws what certify() throws.
std::vector<figures::FigureRecord> certification_figures(const Study& study, const figures::FiguresOptions& options,
                                                         const CertifyOutcome* done = nullptr);

}  // namespace secular
