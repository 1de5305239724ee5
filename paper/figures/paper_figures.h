// The paper's figures (a wing of its own: the library, plot/figures.h, names no system of
// the paper). figure_driver() is the FigureDriver that draws the figures of the paper's three
// systems from their specs (derivations/parametric_duffing, dimer_well, dimer_sliding), and
// read_captions() reads the figure captions from the paper's LaTeX source (`--tex`): the
// project holds no copy of the paper's sentences.
#pragma once

#include "plot/figures.h"
#include "plot/toolkit.h"

#include <filesystem>
#include <map>
#include <string>

namespace secular::paper {

// The caption of each figure environment by its \label{fig:...}: the argument of \caption,
// braces balanced, as printed in the source. Throws InputError (file, line) on an unbalanced
// caption; a figure without label or caption is left out.
std::map<std::string, std::string> parse_captions(const std::string& tex, const std::string& file);
std::map<std::string, std::string> read_captions(const std::filesystem::path& tex);

// The paper's figures for the specs it recognises by name; false for any other spec.
figures::FigureDriver figure_driver();

}  // namespace secular::paper

namespace secular::figures::detail {

// The drivers of the three systems (paper/figures/duffing.cpp, well.cpp, sliding.cpp).
void duffing_tasks(const SystemModel& m, std::vector<Task>& tasks, bool floquet, int floquet_grid);
void well_tasks(const SystemModel& m, std::vector<Task>& tasks);
void sliding_tasks(const SystemModel& m, std::vector<Task>& tasks, bool floquet, int floquet_grid);

}  // namespace secular::figures::detail
