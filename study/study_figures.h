// The generic figures of any spec with a `certify` section, from the runs of its
// certification (study/certification.h): the slow amplitude of the full solution against the
// amplitude equations' (envelope_<name>), and the error against eps with the predicted slope
// (errors_<name>).
#pragma once

#include "plot/certification_plot.h"
#include "study/certification.h"
#include "study/study.h"

#include <vector>

namespace secular {

// Certifies the study (or uses `done` when given) and draws its two figures into
// options.output. Throws what certify() throws.
std::vector<figures::FigureRecord> certification_figures(const Study& study, const figures::FiguresOptions& options,
                                                         const CertifyOutcome* done = nullptr);

// slowportrait_<name>: the phase portrait of a one-amplitude slow flow in its rotating frame
// (the generated slow_autonomous flow, (Re A, Im A) in the slow time), at the certify section's
// first eps and parameters: trajectories from a grid of starts with arrows, the trajectory
// from the certify initial state (thick), and every fixed point found (Newton from a grid of
// starts on the flow and its Jacobian), marked by its type (stable/unstable node or focus,
// saddle, centre) from the Jacobian's eigenvalues. The range holds every fixed point and the
// certify start. Returns nothing when the flow has more than one amplitude.
std::vector<figures::FigureRecord> slow_portrait_figures(const Study& study, const figures::FiguresOptions& options);

}  // namespace secular
