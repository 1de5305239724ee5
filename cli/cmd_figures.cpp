// `secular figures [SPEC|DIR] -o DIR [--format text|json] [--json F]`: the paper's figures drawn again from the tool's data
// (figures::draw, study/study_figures.h). Progress on `err`; a summary of the panels on `out`.
#include "cli/commands.h"
#include "cli/options.h"
#include "io/output_file.h"

#include "paper/figures/paper_figures.h"
#include "plot/figures.h"
#include "study/study_figures.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>

#include <ostream>
#include <string>
#include <vector>

namespace secular::cli {

namespace fs = std::filesystem;

CLI::App* add_figures_command(CLI::App& app, FiguresCommand& c) {
    CLI::App* sub = app.add_subcommand("figures", "Figures from the tool's data (PNG, SVG, JSON): the paper's for its specs, envelope and error for any spec with a certify section");
    sub->add_option("spec", c.spec, "Spec file or folder (default: derivations/)");
    OutputOptions output;
    output.format = &c.format;
    output.formats = {"text", "json"};
    output.format_help = "What is printed: a line a panel (text), or the index the folder gets (json, figures.json)";
    output.json = &c.json;
    output.folder = &c.output;
    output.folder_required = true;
    add_output_options(*sub, output);
    sub->add_flag("--no-render", c.no_render, "Write the data, gnuplot scripts and sidecars only");
    sub->add_option("--tex", c.tex, "The paper's LaTeX source: quote its figure captions")->check(CLI::ExistingFile);
    sub->add_option("--size", c.size, "Figure size: screen, single (8.6 cm, one journal column) or double (17.8 cm)")->capture_default_str();
    sub->add_option("--images", c.images, "Image formats, of png,svg,pdf")->capture_default_str();
    sub->add_option("--only", c.only, "Only the panels whose name starts with these (e.g. portraitmathieu,compaMathieu)")->delimiter(',');
    return sub;
}

int run_figures(const FiguresCommand& c, const StudyOptions& study_options, std::ostream& out, std::ostream& err) {
    try {
        const FigureLook look = figure_look(c.size, c.images);
        const std::string source = c.spec.empty() ? std::string("derivations") : c.spec;
        figures::FiguresOptions options;
        options.output = c.output;
        options.render = !c.no_render;
        options.only = c.only;
        options.size = look.size;
        options.formats = look.formats;
        // The paper's specs get its figures (paper/figures/), with its captions when its source is given.
        options.drivers = {paper::figure_driver()};
        if (!c.tex.empty()) options.captions = paper::read_captions(c.tex);
        options.progress = [&err](const std::string& line) { err << line << '\n' << std::flush; };
        const auto files = figures::spec_files(source);
        // Each spec loaded, derived and analysed once, for its figures and its certification's.
        std::vector<Study> studies;
        for (const auto& file : files) studies.push_back(load_study(file.string(), study_options));
        std::vector<figures::StudyToDraw> specs;
        for (std::size_t i = 0; i < files.size(); ++i) specs.push_back({files[i], &studies[i]});
        const figures::FiguresResult result = figures::draw(specs, options).result;

        write_json_file(c.json, result.to_json());
        if (c.format == "json") {
            out << result.to_json().dump(2) << '\n';
        } else {
            for (const auto& f : result.figures) {
                out << f.name << ": " << f.shows << '\n';
                for (const auto& d : f.differences) out << "  differs from the paper: " << d << '\n';
            }
            for (const auto& s : result.skipped) out << "skipped " << s << '\n';
            out << result.figures.size() << " panels in " << c.output << "/ (figures.json); " << result.wall_s << " s (symbolic "
                << result.symbolic_s << " s, numerics " << result.compute_s << " s on " << result.threads << " threads, gnuplot "
                << result.render_s << " s)\n";
        }
        out.flush();
        if (options.render && !result.rendered) {
            err << "secular figures: images were not produced";
            if (!result.missing.empty()) err << " (" << result.missing.size() << " missing, e.g. " << result.missing.front() << ")";
            err << ":\n" << result.render_message << '\n';
            return internal_failure;
        }
        return ok;
    } catch (...) {
        return report_failure(std::current_exception(), c.spec.empty() ? "figures" : c.spec, err);
    }
}

}  // namespace secular::cli
