// `secular analyze SPEC`: the analysis of the slow flow (symbolic/analysis/analysis.h).
#include "cli/commands.h"
#include "cli/options.h"

#include "symbolic/analysis/analysis.h"
#include "symbolic/print/analysis_printers.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/print/printers.h"

#include <CLI/CLI.hpp>

#include <ostream>

namespace secular::cli {

CLI::App* add_analyze_command(CLI::App& app, AnalyzeCommand& c) {
    return add_printing_command(app, "analyze", "Polar form, invariants, fixed points, stability, tongues",
                                {&c.spec, &c.format, &c.json, &c.standalone});
}

int run_analyze(const AnalyzeCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const Study study = load_study(command.spec, study_options);
        const Spec& spec = study.spec();
        const Analysis& analysis = study.analysis();
        const std::string title = spec.title.empty() ? spec.name : spec.title + " (" + spec.name + ")";
        const auto json = [&] {
            nlohmann::json j = to_json(analysis);
            j["name"] = spec.name;
            return j;
        };
        if (!command.json.empty()) write_json_file(command.json, json());
        if (command.format == "json") {
            out << json().dump(2) << '\n';
        } else if (command.format == "latex") {
            out << (command.standalone ? latex_standalone(title, format_latex(analysis, title)) : format_latex(analysis, title));
        } else if (const auto format = export_format_named(command.format)) {
            ExportDocument doc = export_document(analysis, title);
            doc.command = "secular analyze " + command.spec + " --format " + command.format;
            out << format_export(doc, *format);
        } else {
            out << format_text(analysis, title);
        }
        out.flush();
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), command.spec, err);
    }
}

}  // namespace secular::cli
