// The figures of studies: figures::draw, the one entry point of `secular figures` and `secular
// paper` (the drivers' figures of every spec, plot/figures.h, then those of its certification),
// and the generic figures of any spec with a `certify` section, from the runs of its
// certification (study/certification.h): the slow amplitude of the full solution against the
// amplitude equations' (envelope_<name>), the error against eps with the predicted slope
// (errors_<name>), and the slow flow's phase portrait (slowportrait_<name>).
#pragma once

#include "plot/certification_plot.h"
#include "study/certification.h"
#include "study/study.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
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

namespace secular::figures {

// One certification's errors against eps, as the error figures draw them.
ErrorSeries error_series(const std::string& system, const CertifyOutcome& outcome);

// A spec to draw: its file, and its study when the caller has loaded it (null: make_figures
// loads it again, and a spec that fails says where).
struct StudyToDraw {
    std::filesystem::path file;
    const Study* study = nullptr;
};

// How the certifications are drawn beside the drivers' figures.
struct CertificationFigures {
    // false (`secular figures`): every study with a `certify` section is certified here and gets
    // its envelope, its errors and its slow portrait, listed in figures.json.
    // true (`secular paper`, whose certify stage ran them): one error figure of `runs`, in
    // their order (Drawing::combined; not listed in figures.json).
    bool combined = false;
    std::vector<std::pair<std::string, const CertifyOutcome*>> runs;  // system name, its certification
};

struct Drawing {
    FiguresResult result;                 // what figures.json lists
    std::optional<FigureRecord> combined;  // CertificationFigures::combined, when it had runs
};

// The figures of the specs into options.output, in their order: each one's drivers' figures
// (options.drivers, else the generic portrait), then the certification figures; figures.json
// at the end, "running" until then and "interrupted" or "failed" when the run stops on the way
// (options.final_index is not read). Throws what make_figures and certify throw.
Drawing draw(const std::vector<StudyToDraw>& specs, FiguresOptions options, const CertificationFigures& certification = {});

}  // namespace secular::figures
