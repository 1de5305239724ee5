// `secular compare SPEC [--format text|json]`: the code generated (and compiled at run time) for SPEC's
// system against the functions typed by hand from the paper (numeric/compare.h). Sampling
// ranges come from the spec's `certify` section (parameters around its values, eps over its
// list), and so does the side-by-side integration (the largest eps, the whole horizon).
// With --handwritten FILE.cpp: the user's own functions instead (study/handwritten_compare.h).
#include "cli/commands.h"
#include "cli/options.h"

#include "numeric/compare.h"
#include "paper/paper.h"
#include "study/handwritten_compare.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/spec/spec.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>

namespace secular::cli {

namespace fs = std::filesystem;

namespace {

int run_handwritten(const CompareCommand& c, const Study& study, std::ostream& out, std::ostream& err) {
    HandwrittenRequest request;
    request.file = c.handwritten;
    request.set = c.set;
    request.eps = c.eps;
    const HandwrittenOutcome outcome = compare_handwritten(study, request);
    for (const auto& note : outcome.notes) err << "secular compare: " << note << "\n";
    write_json_file(c.json, outcome.json);
    if (c.format == "json") {
        out << outcome.json.dump(2) << '\n';
    } else {
        out << outcome.text;
    }
    out.flush();
    return c.strict && !outcome.agree() ? findings : ok;
}

}  // namespace

CLI::App* add_compare_command(CLI::App& app, CompareCommand& c) {
    CLI::App* sub = app.add_subcommand("compare", "Generated against hand-written right-hand sides");
    sub->add_option("spec", c.spec, "Spec file (YAML)")->required();
    OutputOptions output;
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.json = &c.json;
    add_output_options(*sub, output);
    sub->add_option("--handwritten", c.handwritten,
                    "A C++ file of your own defining, with C linkage, secular_full_rhs and/or secular_slow_rhs (layouts in docs/codegen.md)");
    sub->add_option("--set", c.set, "With --handwritten: hold a parameter at P=V, V a number or an expression in eps (repeatable)");
    sub->add_option("--eps", c.eps, "With --handwritten: hold the small parameter at this value (default: over certify.eps)");
    sub->add_flag("--strict", c.strict, "Exit 1 when a function does not agree with the generated code");
    return sub;
}

int run_compare(const CompareCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        if (c.handwritten.empty() && (!c.set.empty() || c.eps)) {
            throw InputError({"--set", 0, 0}, "--set and --eps choose the values for --handwritten FILE.cpp; the paper's comparison takes "
                                              "its ranges from the spec's certify section");
        }
        const Study study = load_study(c.spec, study_options);
        if (!c.handwritten.empty()) return run_handwritten(c, study, out, err);
        const paper::CompareOutcome outcome = paper::compare_with_paper(study);
        for (const auto& note : study.compiled().notes()) err << "secular compare: " << note << "\n";
        write_json_file(c.json, outcome.json);
        if (c.format == "json") {
            out << outcome.json.dump(2) << '\n';
        } else {
            out << numeric::format_text(outcome.comparison);
        }
        out.flush();
        return c.strict && !outcome.comparison.all_agree() ? findings : ok;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec, err);
    }
}

}  // namespace secular::cli
