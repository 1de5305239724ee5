// `secular figures [SPEC|DIR] -o DIR`: the paper's figures drawn again from the tool's data
// (numeric/figures.h). Progress on `err`; a summary of the panels on `out`.
#include "cli/commands.h"

#include "numeric/figures.h"

#include <ostream>
#include <string>
#include <vector>

namespace secular::cli {

int run_figures(const std::string& spec, const std::string& output, bool no_render, const std::vector<std::string>& only,
                std::ostream& out, std::ostream& err) {
    try {
        const std::string source = spec.empty() ? std::string("derivations") : spec;
        figures::FiguresOptions options;
        options.output = output;
        options.render = !no_render;
        options.only = only;
        options.progress = [&err](const std::string& line) { err << line << '\n' << std::flush; };
        const auto files = figures::spec_files(source);
        const figures::FiguresResult result = figures::make_figures(files, options);
        for (const auto& f : result.figures) {
            out << f.name << ": " << f.shows << '\n';
            for (const auto& d : f.differences) out << "  differs from the paper: " << d << '\n';
        }
        for (const auto& s : result.skipped) out << "skipped " << s << '\n';
        out << result.figures.size() << " panels in " << output << "/ (figures.json); " << result.wall_s << " s (symbolic "
            << result.symbolic_s << " s, numerics " << result.compute_s << " s on " << result.threads << " threads, gnuplot "
            << result.render_s << " s)\n";
        out.flush();
        if (options.render && !result.rendered) {
            err << "secular figures: images were not produced";
            if (!result.missing.empty()) err << " (" << result.missing.size() << " missing, e.g. " << result.missing.front() << ")";
            err << ":\n" << result.render_message << '\n';
            return internal_failure;
        }
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), spec.empty() ? "figures" : spec, err);
    }
}

}  // namespace secular::cli
