// The `secular` subcommands: each one's options (add_*_command, bound to its struct below)
// and its body (run_*); cli/command_table.cpp lists them, cli/main.cpp parses and runs the
// one given. The library does the work; these functions load, call and print. The output
// options are declared in one place for all (cli/options.h, add_output_options).
#pragma once

#include "numeric/certify.h"
#include "plot/gnuplot.h"
#include "study/failure.h"
#include "study/study.h"
#include "symbolic/analysis/error_order.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace secular::cli {

using secular::version;

// Exit statuses of design.md (study/failure.h).
using secular::ExitStatus;
using secular::ok;
using secular::findings;
using secular::bad_input;
using secular::internal_failure;

// One subcommand of the table: its options registered on the app (bound to state the
// entry owns) and its body, run on the global options main() made.
struct CommandEntry {
    CLI::App* app = nullptr;
    bool grid = false;  // a grid command: under mpirun every rank takes part (parallel/cluster.h)
    std::function<int(const StudyOptions& study_options, std::ostream& out, std::ostream& err)> run;
};

// Every subcommand on `app`, in the order --help lists them (cli/command_table.cpp).
std::vector<CommandEntry> add_commands(CLI::App& app);

struct DeriveCommand {
    std::string spec;
    std::string format = "text";  // text | latex | json | sympy | mathematica | maple
    std::string json;             // also the JSON to this file
    bool standalone = false;      // latex: a complete document
};
CLI::App* add_derive_command(CLI::App& app, DeriveCommand& command);
// --format of derive and analyze: text, latex, json and the export formats (sympy, mathematica, maple).
const std::vector<std::string>& derive_formats();
// The options of a command that prints one spec's result (derive, analyze): the spec, --format,
// --json FILE and --standalone, bound to these fields.
struct PrintedResult {
    std::string* spec;
    std::string* format;
    std::string* json;
    bool* standalone;
};
CLI::App* add_printing_command(CLI::App& app, const std::string& name, const std::string& description, PrintedResult printed);

struct AnalyzeCommand {
    std::string spec;
    std::string format = "text";  // text | latex | json | sympy | mathematica | maple
    std::string json;             // also the JSON to this file
    bool standalone = false;      // latex: a complete document
};
CLI::App* add_analyze_command(CLI::App& app, AnalyzeCommand& command);

// `secular analyze SPEC`: polar form, frames, invariants, fixed points, tongues.
int run_analyze(const AnalyzeCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

struct CertifyCommand {
    std::string spec;
    std::string eps;   // comma-separated override of the spec's list
    std::string format = "text";      // text | json, on stdout
    std::string json;  // write the JSON here
    std::string tolerance;            // the largest error allowed (CertifyOptions::tolerance); empty: the spec's
    std::string amplitude_equations;  // stated equations in place of the derived ones
    std::string method = "auto";      // numeric/integrator.h's names
    int threads = 0;                  // threads for the eps (per rank under mpirun); 0: every core
    bool strict = false;
};
CLI::App* add_certify_command(CLI::App& app, CertifyCommand& command);

// The spec at `path` loaded as a study (a missing file or a folder is an InputError). Every
// command's studies take the options main() made from the global options (--max-order-seconds).
Study load_study(const std::string& path, const StudyOptions& options);

struct FloquetCommand {
    std::string spec, x, y, eps, output;
    std::string format = "text";  // text | json, on stdout
    std::string json;             // also the JSON to this file
    std::vector<std::string> about, set;
    int grid = 100;
    int steps = 256;
    bool steps_given = false;     // --steps given (rk4's only)
    std::string method = "auto";  // auto | rk4 | taylor (the generated variational recurrences)
    std::string tolerance;        // taylor's rtol = atol; empty: 1e-12
    int threads = 0;  // the grid's threads (per rank under mpirun); 0: every core
    bool no_render = false;
};
CLI::App* add_floquet_command(CLI::App& app, FloquetCommand& command);
int run_floquet(const FloquetCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

struct ResponseCommand {
    std::string spec, parameter, range, eps, coordinate, output;
    std::vector<std::string> set;
    std::vector<std::string> initial;     // Q=V: the sweeps' first state
    std::string seed_amplitude, seed;     // empty: the defaults
    std::string method = "auto";          // of the sweeps' integrations
    std::string curve;                    // Q:LO:HI, the fold curves in (parameter, Q); empty: none
    std::string over;                     // Q:LO:HI:N, with --full: the hysteresis map in (parameter, Q); empty: none
    int threads = 0;                      // --over's threads (per rank under mpirun); 0: every core
    std::string format = "text";  // text | json
    std::string json;             // also the JSON to this file
    std::string size = "screen";      // screen | single | double
    std::string images = "png,svg";   // of png, svg, pdf
    int points = 40;
    int order = 0;  // slow scales of the flow continued: 0 every one the spec carries
    bool full = false;
    bool no_render = false;
    bool physical_axis = false;
};

// --size and --images of the commands that draw (response, figures): InputError for a bad one.
struct FigureLook {
    figures::FigureSize size = figures::FigureSize::screen;
    std::vector<std::string> formats;
};
FigureLook figure_look(const std::string& size, const std::string& images);
CLI::App* add_response_command(CLI::App& app, ResponseCommand& command);
int run_response(const ResponseCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

// A progress bar on `err` for long runs: "NAME [#####     ]  50% what".
std::function<void(double fraction, const std::string& what)> progress_bar(const std::string& name, std::ostream& err);
int run_certify(const CertifyCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

// `secular compare SPEC [--format text|json]` (the paper's hand-written functions), or with
// --handwritten FILE.cpp a user's own (study/handwritten_compare.h).
struct CompareCommand {
    std::string spec;
    std::string format = "text";  // text | json
    std::string json;             // also the JSON to this file
    std::string handwritten;      // the user's C++ file; empty: the paper's functions
    std::vector<std::string> set;  // P=V (with --handwritten)
    std::optional<double> eps;     // (with --handwritten)
    bool strict = false;           // exit 1 when a function does not agree
};
CLI::App* add_compare_command(CLI::App& app, CompareCommand& command);
int run_compare(const CompareCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

struct PaperCommand {
    std::string output = "out/paper";
    std::string derivations = "derivations";  // relative to the current directory
    std::string tex;                          // the paper's LaTeX source (--tex)
};
CLI::App* add_paper_command(CLI::App& app, PaperCommand& command);

// `secular codegen SPEC -o DIR` (cli/cmd_codegen.cpp).
struct CodegenCommand {
    std::string spec, output;
};
CLI::App* add_codegen_command(CLI::App& app, CodegenCommand& command);
int run_codegen(const CodegenCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

// `secular verify [SPEC|DIR ...]` (cli/cmd_verify.cpp).
struct VerifyCommand {
    std::vector<std::string> inputs;  // empty: derivations/
    std::string report, json, tex, labels;
    std::string format = "text";  // text | json (what stdout shows)
    bool strict = false;
    bool no_certify = false;
};
CLI::App* add_verify_command(CLI::App& app, VerifyCommand& command);
int run_verify(const VerifyCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

// `secular figures [SPEC|DIR] -o DIR` (cli/cmd_figures.cpp).
struct FiguresCommand {
    std::string spec, output, tex, json;
    std::string format = "text";     // text | json (the index, figures.json)
    std::string size = "screen";     // screen | single | double
    std::string images = "png,svg";  // of png, svg, pdf
    std::vector<std::string> only;
    bool no_render = false;
};
CLI::App* add_figures_command(CLI::App& app, FiguresCommand& command);
int run_figures(const FiguresCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

// `secular derive SPEC`: the derivation printed to `out`.
int run_derive(const DeriveCommand& command, const StudyOptions& study_options, std::ostream& out, std::ostream& err);

// `secular paper`: derive, analyze, certify and compare the paper's systems (and the
// consistent sliding dimer), verify the claims, draw the figures; report.md/report.json and
// every stage's files in the output folder, progress on `err` (cli/cmd_paper.cpp).
int run_paper(const PaperCommand& command, const StudyOptions& study_options, std::ostream& err);

// No subcommand was parsed (CLI11's require_subcommand prevents it): a message and status 3.
int no_command(std::ostream& err);

using secular::Failure;
using secular::classify;

// classify(), print the message on `err`, return the status.
int report_failure(const std::exception_ptr& error, const std::string& context, std::ostream& err);

}  // namespace secular::cli
