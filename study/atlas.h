// `secular atlas` and `secular basins`: maps over a grid of two axes, each point computed
// through the grid runner (parallel/grid.h) as a pure function of its index, every output
// written in one place once the grid has returned.
//
// atlas: the validity map of the asymptotics. At each point (two of the parameters and eps)
// the full equations and the reconstruction of the amplitude equations are integrated from
// the same physical initial state over the certify horizon, and the error is measured exactly
// as `certify` measures it (numeric::certify_run): the largest error of the whole
// reconstruction, modulus and phase, relative to the slow amplitude (CertifyRun::phase_error),
// the quantity certify's tolerance bounds. Where eps is an axis, the order of that error is
// fitted along it (numeric::assess, as certify fits it) for each value of the other axis.
//
// basins: which attractor each initial state of the full equations reaches. The attractors are
// the slow flow's stable fixed points (continued by `response` at the parameters given) and its
// stable limit cycles (analyze's), each with the physical amplitude `response` gives it and, for
// a fixed point, its phase in the rotating frame; a settled state is given the attractor whose
// amplitude and phase it has, or "other" when none is near.
#pragma once

#include "plot/gnuplot.h"
#include "parallel/grid.h"
#include "study/study.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace secular {

// NAME:LO:HI:N, N values from LO to HI, evenly spaced, both ends included.
struct MapAxis {
    std::string name;
    double lo = 0, hi = 1;
    int n = 2;
    std::string option = "--x";  // what messages name
    [[nodiscard]] std::vector<double> values() const;
};
// "NAME:LO:HI:N" parsed (the name may hold colons only inside parentheses: diff(u,t) has none).
// Throws InputError naming `option` for a bad form, N < 2, LO >= HI or a value that is not a
// finite number.
MapAxis parse_map_axis(const std::string& text, const std::string& option);

struct MapFigure {
    std::filesystem::path output;  // created if missing; empty: no files
    bool render = true;
    figures::FigureSize size = figures::FigureSize::screen;
    std::vector<std::string> formats{"png", "svg", "pdf"};
};

struct AtlasRequest {
    MapAxis x, y;                      // parameters of the spec, or its small parameter
    std::vector<std::string> set;      // P=V over certify.parameters, V a number or an expression in eps
    std::vector<std::string> initial;  // Q=V or diff(Q,t)=V over certify.initial
    std::optional<double> tolerance;   // none: certify.tolerance, else numeric::certify_default_max_error
    std::optional<double> eps;         // when eps is no axis; none: the first of certify.eps
    // The integration method of the full and the amplitude equations at each point, as
    // certify's (CertifyOptions::method): auto (dop853), taylor, or any of numeric::method_names().
    std::string method = "auto";
    MapFigure figure;
    parallel::GridOptions grid;
    std::function<void(const std::string&)> message;  // progress lines; may be empty
};

struct MapOutcome {
    nlohmann::ordered_json json;     // atlas.json / basins.json
    std::vector<std::string> files;  // written, relative to the output folder
    bool rendered = false;
    std::string render_message;
};

// Throws InputError for a bad request (an axis that is no parameter, the spec without a
// certify section), PointFailed naming the first point that failed.
MapOutcome atlas(const Study& study, const AtlasRequest& request);

struct BasinsRequest {
    MapAxis x, y;                      // coordinates or diff(q,t) of the spec
    std::vector<std::string> set;      // P=V over certify.parameters
    std::vector<std::string> initial;  // the other state components, over certify.initial (0 where neither gives one)
    std::optional<double> eps;         // none: the first of certify.eps
    // The full equations' integration method, as certify's: auto (dop853, as before), taylor, ...
    std::string method = "auto";
    // How near a settled state must be to an attractor to count as reaching it: in amplitude, a
    // fraction of the largest attractor's; in phase (a fixed point's, against the forcing), radians.
    double match_amplitude = 0.1;
    double match_phase = 0.3;
    MapFigure figure;
    parallel::GridOptions grid;
    std::function<void(const std::string&)> message;
};

// Throws InputError for a bad request (an axis that is no state component, a slow flow without
// fixed points to trace), PointFailed naming the first point that failed.
MapOutcome basins(const Study& study, const BasinsRequest& request);

}  // namespace secular
