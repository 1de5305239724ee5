// The table of `secular`'s subcommands: each one's options and body, in the order --help
// lists them. cli/main.cpp parses the command line against it and runs the one given, so a
// command is added here and in its own cli/cmd_*.cpp, not in a list of prototypes in main.
#include "cli/cmd_maps.h"
#include "cli/cmd_simulate.h"
#include "cli/commands.h"

#include <memory>
#include <ostream>

namespace secular::cli {

namespace {

// One entry: the command's options struct, owned by the entry (the parser writes into it),
// registered by `add` and handed to `run`.
template <class Command>
CommandEntry entry(CLI::App& app, CLI::App* (*add)(CLI::App&, Command&),
                   int (*run)(const Command&, const StudyOptions&, std::ostream&, std::ostream&), bool grid = false) {
    auto command = std::make_shared<Command>();
    CommandEntry e;
    e.app = add(app, *command);
    e.grid = grid;
    e.run = [command, run](const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
        return run(*command, study_options, out, err);
    };
    return e;
}

// `secular paper` prints nothing on stdout: progress and the report's place on stderr.
int run_paper_command(const PaperCommand& command, const StudyOptions& study_options, std::ostream&, std::ostream& err) {
    return run_paper(command, study_options, err);
}

}  // namespace

std::vector<CommandEntry> add_commands(CLI::App& app) {
    // The grid commands (grid = true) spread their grids over the ranks of mpirun.
    std::vector<CommandEntry> table;
    table.push_back(entry<DeriveCommand>(app, add_derive_command, run_derive));
    table.push_back(entry<AnalyzeCommand>(app, add_analyze_command, run_analyze));
    table.push_back(entry<CodegenCommand>(app, add_codegen_command, run_codegen));
    table.push_back(entry<CompareCommand>(app, add_compare_command, run_compare));
    table.push_back(entry<CertifyCommand>(app, add_certify_command, run_certify, true));
    table.push_back(entry<VerifyCommand>(app, add_verify_command, run_verify));
    table.push_back(entry<SimulateCommand>(app, add_simulate_command, run_simulate));
    table.push_back(entry<FiguresCommand>(app, add_figures_command, run_figures));
    table.push_back(entry<FloquetCommand>(app, add_floquet_command, run_floquet, true));
    table.push_back(entry<ResponseCommand>(app, add_response_command, run_response, true));  // --over only
    table.push_back(entry<MapCommand>(app, add_atlas_command, run_atlas, true));
    table.push_back(entry<MapCommand>(app, add_basins_command, run_basins, true));
    table.push_back(entry<PaperCommand>(app, add_paper_command, run_paper_command));
    return table;
}

}  // namespace secular::cli
