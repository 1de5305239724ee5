// `secular paper`: the paper's case study (paper/paper.h) run from the command line.
#include "cli/commands.h"
#include "cli/options.h"

#include "paper/paper.h"

#include <CLI/CLI.hpp>

namespace secular::cli {

CLI::App* add_paper_command(CLI::App& app, PaperCommand& c) {
    CLI::App* sub = app.add_subcommand("paper", "The whole paper: derive, analyze, verify, certify, compare and figures for its systems; report in out/paper/report.md");
    OutputOptions output;
    output.folder = &c.output;
    output.folder_default_shown = true;
    add_output_options(*sub, output);
    sub->add_option("--derivations", c.derivations, "Folder of the specs")->capture_default_str();
    sub->add_option("--tex", c.tex, "The paper's LaTeX source: its figure captions are quoted in the report")->check(CLI::ExistingFile);
    return sub;
}

int run_paper(const PaperCommand& command, const StudyOptions& study_options, std::ostream& err) {
    paper::PaperOptions options;
    options.output = command.output;
    options.derivations = command.derivations;
    options.tex = command.tex;
    options.study = study_options;
    return paper::run_paper(options, err);
}

}  // namespace secular::cli
