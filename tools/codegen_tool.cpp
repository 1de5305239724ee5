// secular_codegen_tool: the build-time generator behind numeric/generated.cmake. It links only
// secular_symbolic, so that the numeric library (which compiles its output) and the `secular`
// executable (which links that library) do not depend on themselves.
//
//   secular_codegen_tool SPEC OUTDIR            -> OUTDIR/generated_<stem>.h, .cpp
//   secular_codegen_tool --registry OUT SPEC... -> OUT, the table of all systems
//
// <stem> is the spec file's name without .yaml (CMake knows it before reading any spec).
// Outputs are always written (their time stamp tells make they are up to date).
// Exit status: 0 ok, 2 bad spec, 3 internal.
#include "io/output_file.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/algebra/canonical_order.h"
#include "symbolic/spec/spec.h"

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int generate(const fs::path& spec_path, const fs::path& out_dir) {
    const secular::Spec spec = secular::load_spec(spec_path);
    const secular::Derivation d = secular::derive(spec);
    const auto model = secular::codegen::build_model(spec, d);
    const auto files = secular::codegen::emit(model, spec_path.stem().string());
    secular::io::write_file(out_dir / files.header_name, files.header);
    secular::io::write_file(out_dir / files.source_name, files.source);
    return 0;
}

int registry(const fs::path& out, const std::vector<fs::path>& specs) {
    std::vector<secular::codegen::RegistryEntry> entries;
    for (const auto& path : specs) entries.push_back({path.stem().string(), secular::load_spec(path).name});
    secular::io::write_file(fs::absolute(out), secular::codegen::emit_registry(entries));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    secular::install_canonical_printing();  // the same generated code on every build
    const std::vector<std::string> args(argv + 1, argv + argc);
    std::string context;
    try {
        if (args.size() >= 2 && args[0] == "--registry") {
            context = args[1];
            return registry(args[1], std::vector<fs::path>(args.begin() + 2, args.end()));
        }
        if (args.size() == 2) {
            context = args[0];
            return generate(args[0], args[1]);
        }
        std::cerr << "usage: secular_codegen_tool SPEC OUTDIR | --registry OUT SPEC...\n";
        return 2;
    } catch (const secular::InputError& e) {
        std::cerr << e.what() << '\n';
        return 2;
    } catch (const secular::ExpansionError& e) {
        std::cerr << context << ": cannot expand: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "internal error: " << context << ": " << e.what() << '\n';
        return 3;
    }
}
