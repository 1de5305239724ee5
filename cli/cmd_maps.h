// `secular atlas` and `secular basins` (cli/cmd_maps.cpp): the grammar and the bodies.
#pragma once

#include "study/study.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace secular::cli {

struct MapCommand {
    std::string spec, x, y, eps, output, tolerance;
    std::vector<std::string> set, initial;
    std::string format = "text";      // text | json
    std::string json;                 // also the JSON to this file
    std::string size = "screen";      // screen | single | double
    std::string images = "png,svg,pdf";
    std::string method = "auto";      // the integration method, as certify's
    std::string match;                // basins: A:PHASE, how near an attractor counts (empty: 0.1:0.3)
    int threads = 0;                  // 0: every core
    bool no_render = false;
};

CLI::App* add_atlas_command(CLI::App& app, MapCommand& command);
CLI::App* add_basins_command(CLI::App& app, MapCommand& command);
int run_atlas(const MapCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);
int run_basins(const MapCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

}  // namespace secular::cli
