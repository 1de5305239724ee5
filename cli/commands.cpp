#include "cli/commands.h"
#include "cli/options.h"

#include "symbolic/engine/derivation.h"
#include "symbolic/print/export_printers.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/print/printers.h"
#include "symbolic/spec/spec.h"
#include "numeric/jit/compiled_system.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

namespace secular::cli {

namespace fs = std::filesystem;

namespace {

Spec load(const std::string& path) {
    // Checked here too so that a missing file is a clear input error whatever the loader says.
    if (!fs::exists(path)) throw InputError({path, 0, 0}, "no such file");
    if (fs::is_directory(path)) throw InputError({path, 0, 0}, "is a directory, expected a spec file");
    return load_spec(path);
}

}  // namespace

Study load_study(const std::string& path, const StudyOptions& options) { return Study::from_spec(load(path), options); }

std::function<void(double, const std::string&)> progress_bar(const std::string& name, std::ostream& err) {
    return [&err, name](double fraction, const std::string& what) {
        const int width = 30;
        const int filled = static_cast<int>(fraction * width + 0.5);
        err << "\r" << name << " [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << std::setw(3)
            << static_cast<int>(fraction * 100 + 0.5) << "% " << what << "        " << std::flush;
    };
}

int report_failure(const std::exception_ptr& error, const std::string& context, std::ostream& err) {
    const Failure f = classify(error, context);
    err << f.message << '\n';
    return f.status;
}

const std::vector<std::string>& derive_formats() {
    static const std::vector<std::string> formats{"text", "latex", "json", "sympy", "mathematica", "maple"};
    return formats;
}

// derive and analyze read one spec and print their result in the same formats.
CLI::App* add_printing_command(CLI::App& app, const std::string& name, const std::string& description, PrintedResult printed) {
    CLI::App* sub = app.add_subcommand(name, description);
    sub->add_option("spec", *printed.spec, "Spec file (YAML)")->required();
    OutputOptions output;
    output.format = printed.format;
    output.formats = derive_formats();
    output.format_help = "Output format (sympy, mathematica, maple: a file that loads in that system)";
    output.json = printed.json;
    add_output_options(*sub, output);
    sub->add_flag("--standalone", *printed.standalone, "With --format latex: a complete document for pdflatex");
    return sub;
}

CLI::App* add_derive_command(CLI::App& app, DeriveCommand& c) {
    return add_printing_command(app, "derive", "Amplitude equations and corrections", {&c.spec, &c.format, &c.json, &c.standalone});
}

int run_derive(const DeriveCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const Study study = load_study(command.spec, study_options);
        const Derivation& d = study.derivation();
        // On stderr too: the LaTeX and export formats have no place for them.
        for (const auto& w : d.warnings) err << "secular derive: warning: " << w << '\n';
        if (!command.json.empty()) write_json_file(command.json, to_json(d));
        if (command.format == "json") {
            out << to_json(d).dump(2) << '\n';
        } else if (command.format == "latex") {
            out << (command.standalone ? latex_standalone(d.title.empty() ? d.name : d.title, format_latex(d)) : format_latex(d));
        } else if (const auto format = export_format_named(command.format)) {
            ExportDocument doc = export_document(d);
            doc.command = "secular derive " + command.spec + " --format " + command.format;
            out << format_export(doc, *format);
        } else {
            out << format_text(d);
        }
        out.flush();
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), command.spec, err);
    }
}

int no_command(std::ostream& err) {
    err << "secular: internal error: no command was run\n";
    return internal_failure;
}

}  // namespace secular::cli
