// `secular paper`: the paper's case study (paper/paper.h) run from the command line.
#include "cli/commands.h"

#include "paper/paper.h"

namespace secular::cli {

int run_paper(const PaperCommand& command, const StudyOptions& study_options, std::ostream& err) {
    paper::PaperOptions options;
    options.output = command.output;
    options.derivations = command.derivations;
    options.tex = command.tex;
    options.study = study_options;
    return paper::run_paper(options, err);
}

}  // namespace secular::cli
