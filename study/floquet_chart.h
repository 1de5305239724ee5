// `secular floquet`: the Floquet chart of any spec's full equations, linearised about a state
// (the trivial state by default), over two parameters (numeric/floquet_system.h), on the
// spec's code compiled at run time, with the instability tongues of `analyze` drawn over it.
//
// The period is that of the equations' explicit time dependence: every function of t must be
// sin, cos or exp of an argument linear in t; the frequencies (numbers at each cell, they may
// depend on eps and the parameters) must be commensurate, and the period is 2 pi over their
// greatest common divisor. An autonomous system is charted over 2 pi / w, w its lowest
// leading frequency (the multipliers are then exp(2 pi lambda / w), lambda the eigenvalues).
#pragma once

#include "study/study.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace secular {

struct FloquetAxis {
    std::string name;  // a parameter of the spec, or its small parameter
    double lo = 0, hi = 1;
};

struct FloquetRequest {
    FloquetAxis x, y;
    int grid = 100;                          // n x n cells
    // The monodromy's integration (numeric/floquet_system.h): rk4 | taylor | auto. auto is rk4
    // when `steps` is given (> 0), else taylor where the full flow has the generated variational
    // recurrences (faster and more accurate on every chart measured, docs/taylor.md), else rk4.
    std::string method = "auto";
    int steps = 0;                           // rk4: Runge-Kutta steps per period; 0: 256
    double tolerance = 1e-12;                // taylor: rtol = atol
    std::map<std::string, double> set;       // parameter values (default: the certify section)
    double eps = std::numeric_limits<double>::quiet_NaN();  // when eps is not an axis (default: certify's first)
    std::map<std::string, double> about;     // "u" or "diff(u,t)" -> value at t = 0 (default 0)
    std::filesystem::path output;            // created if missing
    bool render = true;
    int threads = 0;
    std::function<void(const std::string&)> message;  // progress lines (may be empty)
};

struct FloquetOutcome {
    nlohmann::json json;             // what floquet_<name>.json holds
    std::vector<std::string> files;  // written, relative to the output folder
    bool rendered = false;
    std::string render_message;
};

// Throws InputError for a bad request (an unknown parameter, a missing value, a time
// dependence that is not periodic, taylor on a spec whose variational equations have no
// generated Taylor recurrences), numeric::CompileError when the code does not compile.
FloquetOutcome floquet_chart(const Study& study, const FloquetRequest& request);

}  // namespace secular
