// `secular codegen SPEC -o DIR`: the generated C++ of one spec (symbolic/codegen/codegen.h), the same
// files the build generates from derivations/*.yaml (numeric/generated.cmake).
#include "cli/commands.h"
#include "cli/options.h"

#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <ostream>

namespace secular::cli {

namespace fs = std::filesystem;

CLI::App* add_codegen_command(CLI::App& app, CodegenCommand& c) {
    CLI::App* sub = app.add_subcommand("codegen", "Generated C++ right-hand sides, Jacobians, maps");
    sub->add_option("spec", c.spec, "Spec file (YAML)")->required();
    OutputOptions output;
    output.folder = &c.output;
    output.folder_required = true;
    add_output_options(*sub, output);
    return sub;
}

int run_codegen(const CodegenCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    const std::string& spec_path = command.spec;
    const std::string& output = command.output;
    try {
        const Study study = load_study(spec_path, study_options);  // a missing spec, or a folder, is refused there
        if (fs::exists(output) && !fs::is_directory(output)) throw InputError({output, 0, 0}, "exists and is not a directory");
        const codegen::Model& model = study.model();
        const codegen::Files files = codegen::emit(model);
        fs::create_directories(output);
        codegen::write_if_changed(fs::path(output) / files.header_name, files.header);
        codegen::write_if_changed(fs::path(output) / files.source_name, files.source);
        out << "wrote " << (fs::path(output) / files.header_name).string() << " and " << (fs::path(output) / files.source_name).string()
            << " (namespace secular::generated::" << model.name << "; compile with -I <repository root> for "
            << "numeric/generated_registry.h and numeric/dop853.h, and link with the secular_numeric library for the "
            << "compiled-in integrators)\n";
        for (const auto& f : model.flows) {
            out << "  " << f.name << "_rhs, " << f.name << "_jacobian: d/d" << f.time_name << " of (";
            for (std::size_t i = 0; i < f.state_names.size(); ++i) out << (i ? ", " : "") << f.state_names[i];
            out << ")\n";
        }
        for (const auto& r : model.rate_names) out << "  rotor_rate_" << r << "\n";
        out << "  initial_amplitudes, reconstruct" << (model.force ? ", energy" : "") << "\n";
        for (const auto& note : model.notes) out << "  note: " << note << "\n";
        out.flush();
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), spec_path, err);
    }
}

}  // namespace secular::cli
