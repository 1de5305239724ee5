// `secular compare SPEC [--format text|json]`: the code generated (and compiled at run time) for SPEC's
// system against the functions typed by hand from the paper (numeric/compare.h). Sampling
// ranges come from the spec's `certify` section (parameters around its values, eps over its
// list), and so does the side-by-side integration (the largest eps, the whole horizon).
#include "cli/commands.h"

#include "numeric/compare.h"
#include "paper/paper.h"
#include "symbolic/codegen.h"
#include "symbolic/spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>

namespace secular::cli {

namespace fs = std::filesystem;

int run_compare(const std::string& spec_path, const std::string& format, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const Study study = load_study(spec_path, study_options);
        const paper::CompareOutcome outcome = paper::compare_with_paper(study);
        for (const auto& note : study.compiled().notes()) err << "secular compare: " << note << "\n";
        if (format == "json") {
            out << outcome.json.dump(2) << '\n';
        } else {
            out << numeric::format_text(outcome.comparison);
        }
        out.flush();
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), spec_path, err);
    }
}

}  // namespace secular::cli
