// What study/atlas.cpp and study/basins.cpp share (not installed: no part of the interface).
#pragma once

#include "io/text.h"
#include "parallel/grid.h"
#include "study/atlas.h"
#include "symbolic/spec/spec.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace secular::map_detail {

// design.md's `workers`: {"kind": "serial" | "threads", "count": N}.
nlohmann::ordered_json workers_json(const parallel::GridRun& run);
// A name as gnuplot enhanced text, from the spec's tex: names (sigma -> σ).
std::string label(const Spec& spec, const std::string& name);
using text::join;  // io/text.h
// --set P=V items by name (V as text: a number or an expression in eps); a parameter that is
// one of the axes is refused.
std::map<std::string, std::string> set_values(const Spec& spec, const std::vector<std::string>& set, const std::vector<const MapAxis*>& axes);

// The last files of a map in dir: its figure (the gnuplot script NAME.gp, rendered where the
// request asks, into out.files) and NAME.json (out.json, with the files listed).
void write_map_figure_and_json(const std::filesystem::path& dir, const std::string& name, int width, int height, const std::string& script,
                               const MapFigure& figure, MapOutcome& out);

// run_grid, with a point's failure named by its place on the axes as well as its index:
// "grid point 7: at sigma = 1, eps = 0.05: <why>"; and a long map's progress to `message`
// ("the atlas: 1200 of 40000 points (3%), 6 s, ..."), unless the options have their own.
parallel::GridRun run_map(std::size_t count, const parallel::PointFunction& point, const parallel::GridOptions& options, const MapAxis& x,
                          const std::vector<double>& xs, const MapAxis& y, const std::vector<double>& ys,
                          const std::function<void(const std::string&)>& message, const std::string& map_name);

}  // namespace secular::map_detail
