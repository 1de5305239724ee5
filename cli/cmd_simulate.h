// `secular simulate SPEC`: integrate the full equations of a spec (cli/cmd_simulate.cpp).
#pragma once

#include "study/study.h"

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace secular::cli {

struct SimulateCommand {
    std::string spec;
    std::optional<double> eps;                                 // none: the first of certify.eps
    std::vector<std::string> set;                              // P=V
    std::vector<std::string> initial;                          // Q=V or diff(Q,t)=V
    std::string seed_amplitude, seed;                          // empty: not given
    std::optional<double> t_end;                               // none: certify.horizon in t
    double rtol = 1e-10;
    double atol = 1e-12;
    std::string method = "auto";
    std::string format = "json";  // json | csv
    std::string json;             // --json FILE: the JSON there, whatever --format
    std::size_t samples = 0;      // output points (csv) / energy checks (json); 0: automatic
};

// Registers the subcommand and its options on `app`, bound to `command`.
CLI::App* add_simulate_command(CLI::App& app, SimulateCommand& command);

// Runs it: JSON or CSV on `out`, messages on `err`; returns the exit status (0, 2 bad input,
// 3 numerical failure).
int run_simulate(const SimulateCommand& command, const secular::StudyOptions& study_options, std::ostream& out, std::ostream& err);

}  // namespace secular::cli
