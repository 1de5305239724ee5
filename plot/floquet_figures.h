// Floquet stability charts of the full equations linearised about a basic state
// (numeric/floquet.h), with the amplitude equations' tongue overlaid and the gap between the
// asymptotic and the exact edges as eps grows: the charts beyond the paper of its drivers.
#pragma once

#include "numeric/floquet.h"
#include "plot/toolkit.h"

#include <functional>
#include <string>
#include <vector>

namespace secular::figures::detail {

// Floquet charts (numeric/floquet.h), with the derived tongue of the amplitude equations
// overlaid: tongue_lower/upper in the row parameter as functions of eps.
struct FloquetPlot {
    std::string system;
    floquet::Family family;  // the linearised equation (its asymptotic tongue is replaced by the one below)
    std::string name;    // file stem
    std::string parameter_label;  // gnuplot text for the row axis
    std::string tongue_text;      // how the asymptotic tongue was obtained (for the key)
    std::function<double(double)> tongue_lower, tongue_upper;
    double p_min = -1, p_max = 1, eps_min = 0, eps_max = 1;
    int grid = 200;
    std::string reference_text;   // a known next-order correction of the edges, if any
    std::function<double(double)> reference_lower, reference_upper;  // the edges' gap, predicted
    double centre = 0;                 // the derived tongue's centre (its parameter at eps -> 0)
    double growth_centre = 0;          // the amplitude equation's growth rate there, sqrt(-det)
    double time_power = 1;             // the slow time T_k of the amplitude equation
    std::string display;               // the linearised equation, for the title (gnuplot text)
    std::string eps_label = "forcing ε (dimensionless)";
    std::string extra_text;            // another boundary to draw, p = extra_line(eps)
    std::function<double(double)> extra_line;
};
std::vector<FigureRecord> floquet_figures(Context& ctx, const FloquetPlot& plot);

}  // namespace secular::figures::detail
