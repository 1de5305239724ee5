// Figures drawn from data the tool computes (`secular figures`).
//
// For each spec, the figure tasks come from the first driver (FiguresOptions::drivers) that
// knows the system: a paper's figure drivers (paper/figures/paper_figures.h) compute its
// figures from the DERIVED objects (the amplitude equations and their polar/reduced forms,
// the invariants and fixed points of symbolic/analysis/analysis.h) and the full equations integrated
// numerically. Each figure panel gets:
//   LABEL_PANEL.png, LABEL_PANEL.svg   the images (gnuplot, pngcairo 1000x700 and svg)
//   LABEL_PANEL.gp                     the gnuplot script (run from the output folder)
//   LABEL_PANEL.json                   the sidecar: what was measured, the paper's numbers,
//                                      where the tool's result differs from the paper's
//   data/LABEL_PANEL_*.dat             the plotted data
// and the folder gets figures.json, the list of all panels (label, panel, files, caption,
// measured, differences, notes).
//
// A spec no driver knows gets a generic phase portrait when its slow flow has one amplitude
// and a Hamiltonian (contours of H in the polar plane), and is otherwise listed as skipped;
// the envelope and error figures of any spec with a `certify` section are study/study_figures.h's
// (drawn by plot/certification_plot.h).
#pragma once

#include "numeric/certify.h"
#include "plot/gnuplot.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace secular {

struct Spec;
struct Derivation;
struct Analysis;

// A spec already loaded, derived and analysed by the caller (its study), handed to
// make_figures so that it is not loaded again: what it points to outlives the call.
struct PreparedSpec {
    const Spec* spec = nullptr;
    const Derivation* derivation = nullptr;
    const Analysis* analysis = nullptr;
};
// By the spec's path, lexically normal (std::filesystem::path::lexically_normal).
using PreparedSpecs = std::map<std::string, PreparedSpec>;

}  // namespace secular

namespace secular::figures {

// One number of a figure's caption or text set against the tool's measurement of it.
struct PaperComparison {
    std::string quantity;  // e.g. "y_max/y(0), eps = 0.2"
    std::string paper;     // as the paper prints it ("200", "node", "open"); "" when the paper gives none
    std::string measured;  // the tool's figure, with its precision
    bool agrees = false;   // within the paper's printed precision (or the same word)
};

struct FigureRecord {
    std::string label;    // the paper's label, e.g. "fig:portraitmathieu"; "floquet:mathieu" beyond the paper
    std::string panel;    // "a", "left", "top", ... ("" for a single panel)
    std::string name;     // the file stem, e.g. "portraitmathieu_a"
    std::string system;   // the spec's name
    std::string caption;  // the paper's caption (LaTeX source as printed), or ours beyond the paper
    std::string shows;    // one line: what the panel shows, as drawn by the tool
    std::vector<std::string> files;  // relative to the output folder
    nlohmann::json measured = nlohmann::json::object();  // the numbers quoted in the caption, measured
    std::vector<std::string> differences;  // where the tool's result differs from the paper's
    std::vector<std::string> notes;        // choices made (parameters, sampling, conventions)
    std::vector<PaperComparison> against_paper;  // the caption's and text's numbers, measured
    double compute_s = 0;
};

struct FiguresOptions;
namespace detail {
struct SystemModel;
struct Task;
}  // namespace detail

// Adds the figure tasks of a system it knows and returns true; otherwise leaves `tasks` alone
// and returns false. Called in the symbolic stage (one thread).
using FigureDriver = std::function<bool(const detail::SystemModel& model, std::vector<detail::Task>& tasks, const FiguresOptions& options)>;

struct FiguresOptions {
    std::filesystem::path output;           // created if missing
    bool render = true;                     // run gnuplot (false: data, scripts and sidecars only)
    std::string gnuplot = "gnuplot";
    int threads = 0;                        // 0: std::thread::hardware_concurrency()
    bool floquet = true;                    // the stability charts beyond the paper
    int floquet_grid = 200;                 // n x n
    // Only the panels whose file stem starts with one of these (e.g. "portraitmathieu",
    // "compaMathieu_left"); empty: all. A task drawing several panels draws them all.
    std::vector<std::string> only;
    // The drivers of a paper's systems, tried in order (empty: every spec gets the generic figures).
    std::vector<FigureDriver> drivers;
    // Specs the caller has loaded, derived and analysed already (by path): not loaded again.
    PreparedSpecs prepared;
    // make_figures() writes the complete figures.json at its end; false: the caller adds
    // panels of its own and writes it (write_figures_index), figures.json says "running" until then.
    bool final_index = true;
    // Figure captions by label, from a paper's LaTeX source (empty: none quoted).
    std::map<std::string, std::string> captions;
    // Progress lines ("figures: ..."), e.g. to stderr; may be empty.
    std::function<void(const std::string&)> progress;
    // Every panel's size (screen: its own pixel size; single, double: 8.6 and 17.8 cm wide)
    // and images (of png, svg, pdf).
    FigureSize size = FigureSize::screen;
    std::vector<std::string> formats{"png", "svg"};
};

struct FiguresResult {
    std::vector<FigureRecord> figures;
    std::vector<std::string> systems;  // the spec names drawn
    std::vector<std::string> skipped;  // "file: why"
    bool rendered = false;             // every image exists
    std::string render_message;        // gnuplot's complaints, if any
    std::vector<std::string> missing;  // images not produced
    double symbolic_s = 0;             // load, derive, analyze, compile
    double compute_s = 0;              // numerics and data files (wall, threads in parallel)
    double render_s = 0;               // gnuplot
    double wall_s = 0;
    int threads = 1;
    // What figures.json holds at the end of a run: the panels, and "complete": true, "state": "complete".
    [[nodiscard]] nlohmann::json to_json() const;
    [[nodiscard]] const FigureRecord* find(const std::string& name) const;
};

// The spec files of `spec_or_dir` (a file, or every *.yaml of a folder except *.claims.yaml,
// sorted). Throws InputError when it is neither.
std::vector<std::filesystem::path> spec_files(const std::filesystem::path& spec_or_dir);

// Computes, writes and renders everything; writes figures.json. Throws InputError for a bad
// spec, std::runtime_error for a numerical or file failure (the message says where).
// figures.json is an index that reads complete only at the end of a run that went through,
// as paper's report.json: from the start {"complete": false, "state": "running"}, after an
// interruption or a failure "interrupted" or "failed" with its "reason".
FiguresResult make_figures(const std::vector<std::filesystem::path>& specs, const FiguresOptions& options);

// DIR/figures.json for a run under way or ended early: {"complete": false, "state": STATE,
// "reason": REASON}. Throws io::WriteError.
void write_incomplete_index(const std::filesystem::path& dir, const std::string& state, const std::string& reason);
// In a `catch (...)` of a figures run: figures.json says "interrupted" (io::Interrupted) or
// "failed", with the reason; a failure to write it is ignored (the error in flight is the one
// to report).
void mark_index_incomplete(const std::filesystem::path& dir) noexcept;
// DIR/figures.json of a run that went through (result.to_json()).
void write_figures_index(const std::filesystem::path& dir, const FiguresResult& result);

}  // namespace secular::figures
