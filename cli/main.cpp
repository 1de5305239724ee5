// `secular`: the command-line grammar of design.md. The command bodies are in
// cli/commands.cpp; exit statuses: 0 ok, 1 findings with --strict, 2 bad input or
// usage, 3 internal or numerical failure (or an output that cannot be written), 130 / 143
// interrupted by SIGINT / SIGTERM (io/interrupt.h).
#include "cli/cmd_maps.h"
#include "cli/cmd_simulate.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "io/interrupt.h"
#include "io/standard_output.h"
#include "numeric/integrator.h"
#include "parallel/cluster.h"
#include "symbolic/algebra/canonical_order.h"
#include "symbolic/engine/multiple_scales.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

// Bodies in cli/cmd_codegen.cpp and cli/cmd_compare.cpp.
namespace secular::cli {
int run_codegen(const std::string& spec, const std::string& output, const StudyOptions& study_options, std::ostream& out, std::ostream& err);
// Body in cli/cmd_floquet.cpp.
CLI::App* add_floquet_command(CLI::App& app, FloquetCommand& command);
// Body in cli/cmd_response.cpp.
CLI::App* add_response_command(CLI::App& app, ResponseCommand& command);
// Body in cli/cmd_figures.cpp.
int run_figures(const std::string& spec, const std::string& output, const std::string& tex, bool no_render, const std::vector<std::string>& only,
                const FigureLook& look, const StudyOptions& study_options, std::ostream& out, std::ostream& err);
// Body in cli/cmd_verify.cpp.
int run_verify(const std::vector<std::string>& inputs, const std::string& report, const std::string& json, bool strict, const std::string& tex,
               const std::string& labels, bool certify_expansions, const StudyOptions& study_options, std::ostream& out, std::ostream& err);
}  // namespace secular::cli

namespace {

using secular::cli::ExitStatus;

int run(int argc, char** argv, const secular::parallel::Cluster* cluster) {
    CLI::App app{"secular: the method of multiple scales for weakly nonlinear oscillators, "
                 "checked symbolically and numerically"};
    app.set_version_flag("--version", std::string("secular ") + secular::cli::version);
    app.require_subcommand(1);
    app.footer("Exit status: 0 ok; 1 with --strict when a claim fails; 2 bad input or usage (a limit such as "
               "--max-order-seconds and --max-analysis-seconds included); 3 internal or numerical failure, or an output file that cannot be written; "
               "130 / 143 interrupted by SIGINT / SIGTERM.");
    // Given before or after the command: the subcommands below inherit fallthrough.
    app.fallthrough();
    std::string max_order_seconds;
    app.add_option("--max-order-seconds", max_order_seconds,
                   "Stop a derivation whose order takes longer than this (0: no limit; default " +
                       std::to_string(static_cast<int>(secular::default_max_order_seconds)) + ")");
    std::string max_analysis_seconds;
    app.add_option("--max-analysis-seconds", max_analysis_seconds,
                   "Stop an analysis (analyze, and what analyses: response, verify, figures, paper) that takes longer than this "
                   "(0: no limit; default " + std::to_string(static_cast<int>(secular::default_max_analysis_seconds)) + ")");

    secular::cli::DeriveCommand derive;
    CLI::App* derive_app = app.add_subcommand("derive", "Amplitude equations and corrections");
    derive_app->add_option("spec", derive.spec, "Spec file (YAML)")->required();
    derive_app->add_option("--format", derive.format, "Output format (sympy, mathematica, maple: a file that loads in that system)")
        ->capture_default_str()
        ->check(CLI::IsMember({"text", "latex", "json", "sympy", "mathematica", "maple"}));
    derive_app->add_flag("--standalone", derive.standalone, "With --format latex: a complete document for pdflatex");

    secular::cli::AnalyzeCommand analyze;
    CLI::App* analyze_app = app.add_subcommand("analyze", "Polar form, invariants, fixed points, stability, tongues");
    analyze_app->add_option("spec", analyze.spec, "Spec file (YAML)")->required();
    analyze_app->add_option("--format", analyze.format, "Output format (sympy, mathematica, maple: a file that loads in that system)")
        ->capture_default_str()
        ->check(CLI::IsMember({"text", "latex", "json", "sympy", "mathematica", "maple"}));
    analyze_app->add_flag("--standalone", analyze.standalone, "With --format latex: a complete document for pdflatex");

    std::string codegen_spec, codegen_output;
    CLI::App* codegen_app = app.add_subcommand("codegen", "Generated C++ right-hand sides, Jacobians, maps");
    codegen_app->add_option("spec", codegen_spec, "Spec file (YAML)")->required();
    codegen_app->add_option("-o,--output", codegen_output, "Output folder")->required();

    secular::cli::CompareCommand compare;
    CLI::App* compare_app = app.add_subcommand("compare", "Generated against hand-written right-hand sides");
    compare_app->add_option("spec", compare.spec, "Spec file (YAML)")->required();
    compare_app->add_option("--format", compare.format, "Output format")->capture_default_str()->check(CLI::IsMember({"text", "json"}));
    compare_app->add_option("--handwritten", compare.handwritten,
                            "A C++ file of your own defining, with C linkage, secular_full_rhs and/or secular_slow_rhs (layouts in docs/codegen.md)");
    compare_app->add_option("--set", compare.set, "With --handwritten: hold a parameter at P=V, V a number or an expression in eps (repeatable)");
    compare_app->add_option("--eps", compare.eps, "With --handwritten: hold the small parameter at this value (default: over certify.eps)");
    compare_app->add_flag("--strict", compare.strict, "Exit 1 when a function does not agree with the generated code");

    secular::cli::CertifyCommand certify;
    CLI::App* certify_app = app.add_subcommand("certify", "Numerical certification of the amplitude equations");
    certify_app->add_option("spec", certify.spec, "Spec file (YAML) with a `certify` section")->required();
    certify_app->add_option("--eps", certify.eps, "Comma-separated list of epsilon (default: the spec's)");
    certify_app->add_option("--json", certify.json, "Write the certification as JSON to this file");
    certify_app->add_option("--tolerance", certify.tolerance,
                            "The largest error with the phase (relative to the slow amplitude) a certified run may have (default: the spec's "
                            "certify.tolerance, else 0.1)");
    certify_app->add_option("--amplitude-equations", certify.amplitude_equations,
                            "Certify the amplitude equations stated in this YAML file (amplitude_equations: [\"diff(A,T1) = ...\"]) in place "
                            "of the derived ones");
    certify_app->add_flag("--strict", certify.strict, "Exit 1 when the certification does not hold");
    certify_app->add_option("--threads", certify.threads, "Threads computing the runs, one per eps (per rank under mpirun -n N, which spreads "
                                                          "the runs over the ranks); 0: every core. The output is the same whatever the workers")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024));
    certify_app->add_option("--method", certify.method, "Integration method of the full and amplitude equations (auto: dop853; taylor: "
                                                        "Taylor's method on recurrences generated from the spec; docs/numerics.md)")
        ->capture_default_str()
        ->check(CLI::IsMember(secular::numeric::method_names()));

    std::vector<std::string> verify_inputs;
    std::string verify_report, verify_json;
    bool verify_strict = false;
    CLI::App* verify_app = app.add_subcommand("verify", "A computed verdict on every claim of the paper");
    verify_app->add_option("specs", verify_inputs, "Spec files, claims files or folders (default: derivations/)");
    verify_app->add_option("--report", verify_report, "Write the verdicts as Markdown to this file");
    verify_app->add_option("--json", verify_json, "Write the verdicts as JSON to this file");
    verify_app->add_flag("--strict", verify_strict, "Exit 1 when a claim fails");
    bool verify_no_certify = false;
    verify_app->add_flag("--no-certify", verify_no_certify,
                         "Do not certify the systems against their full equations first (by default a claim resting on an expansion that "
                         "does not certify is holds_uncertified, not holds: docs/claims.md)");
    std::string verify_tex, verify_labels;
    verify_app->add_option("--tex", verify_tex, "The paper's LaTeX source: account for every \\label (checked, input, not_checkable)")
        ->check(CLI::ExistingFile);
    verify_app->add_option("--labels", verify_labels, "The reasons for labels no claim checks (default: the *.labels.yaml beside the claims)")
        ->check(CLI::ExistingFile);

    secular::cli::SimulateCommand simulate;  // body in cli/cmd_simulate.cpp
    CLI::App* simulate_app = secular::cli::add_simulate_command(app, simulate);

    std::string figures_spec, figures_output, figures_tex, figures_size = "screen", figures_images = "png,svg";
    bool figures_no_render = false;
    std::vector<std::string> figures_only;
    CLI::App* figures_app = app.add_subcommand("figures", "Figures from the tool's data (PNG, SVG, JSON): the paper's for its specs, envelope and error for any spec with a certify section");
    figures_app->add_option("spec", figures_spec, "Spec file or folder (default: derivations/)");
    figures_app->add_option("-o,--output", figures_output, "Output folder")->required();
    figures_app->add_flag("--no-render", figures_no_render, "Write the data, gnuplot scripts and sidecars only");
    figures_app->add_option("--tex", figures_tex, "The paper's LaTeX source: quote its figure captions")->check(CLI::ExistingFile);
    figures_app->add_option("--size", figures_size, "Figure size: screen, single (8.6 cm, one journal column) or double (17.8 cm)")->capture_default_str();
    figures_app->add_option("--images", figures_images, "Image formats, of png,svg,pdf")->capture_default_str();
    figures_app->add_option("--only", figures_only, "Only the panels whose name starts with these (e.g. portraitmathieu,compaMathieu)")->delimiter(',');

    secular::cli::FloquetCommand floquet;
    CLI::App* floquet_app = secular::cli::add_floquet_command(app, floquet);

    secular::cli::ResponseCommand response;
    CLI::App* response_app = secular::cli::add_response_command(app, response);

    secular::cli::MapCommand atlas;  // body in cli/cmd_maps.cpp
    CLI::App* atlas_app = secular::cli::add_atlas_command(app, atlas);
    secular::cli::MapCommand basins;  // body in cli/cmd_maps.cpp
    CLI::App* basins_app = secular::cli::add_basins_command(app, basins);

    secular::cli::PaperCommand paper;
    CLI::App* paper_app = app.add_subcommand("paper", "The whole paper: derive, analyze, verify, certify, compare and figures for its systems; report in out/paper/report.md");
    paper_app->add_option("-o,--output", paper.output, "Output folder")->capture_default_str();
    paper_app->add_option("--derivations", paper.derivations, "Folder of the specs")->capture_default_str();
    paper_app->add_option("--tex", paper.tex, "The paper's LaTeX source: its figure captions are quoted in the report")->check(CLI::ExistingFile);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints help, version or the usage error
        return code == 0 ? ExitStatus::ok : ExitStatus::bad_input;
    }
    // The global options, handed to every command (no process-wide state).
    secular::StudyOptions study_options;
    secular::DeriveLimits& limits = study_options.derive.limits;
    if (!max_order_seconds.empty()) {
        limits.max_order_seconds = secular::cli::finite_number(max_order_seconds, "--max-order-seconds");
        if (limits.max_order_seconds < 0) {
            throw secular::InputError({"--max-order-seconds", 0, 0}, "must be 0 (no limit) or a positive number of seconds, got " + max_order_seconds);
        }
    }
    if (!max_analysis_seconds.empty()) {
        double& seconds = study_options.analyze.max_seconds;
        seconds = secular::cli::finite_number(max_analysis_seconds, "--max-analysis-seconds");
        if (seconds < 0) {
            throw secular::InputError({"--max-analysis-seconds", 0, 0}, "must be 0 (no limit) or a positive number of seconds, got " + max_analysis_seconds);
        }
    }
    limits.progress = [](const std::string& line) { std::cerr << "secular: " << line << std::endl; };
    // Under mpirun the ranks other than 0 take part in the grid commands only (their grids
    // are spread over the ranks); any other command is rank 0's alone, on its own cores.
    const std::vector<const CLI::App*> grid_commands{floquet_app, certify_app, atlas_app, basins_app};
    const bool grid_command = std::any_of(grid_commands.begin(), grid_commands.end(), [](const CLI::App* a) { return a->parsed(); });
    if (grid_command) study_options.cluster = cluster;
    if (cluster != nullptr && !cluster->root() && !grid_command) return ExitStatus::ok;

    if (derive_app->parsed()) return secular::cli::run_derive(derive, study_options, std::cout, std::cerr);
    if (certify_app->parsed()) return secular::cli::run_certify(certify, study_options, std::cout, std::cerr);
    if (analyze_app->parsed()) return secular::cli::run_analyze(analyze, study_options, std::cout, std::cerr);
    if (paper_app->parsed()) return secular::cli::run_paper(paper, study_options, std::cerr);
    if (codegen_app->parsed()) return secular::cli::run_codegen(codegen_spec, codegen_output, study_options, std::cout, std::cerr);
    if (compare_app->parsed()) return secular::cli::run_compare(compare, study_options, std::cout, std::cerr);
    if (verify_app->parsed()) return secular::cli::run_verify(verify_inputs, verify_report, verify_json, verify_strict, verify_tex, verify_labels, !verify_no_certify, study_options, std::cout, std::cerr);
    if (simulate_app->parsed()) return secular::cli::run_simulate(simulate, study_options, std::cout, std::cerr);
    if (floquet_app->parsed()) return secular::cli::run_floquet(floquet, study_options, std::cout, std::cerr);
    if (response_app->parsed()) return secular::cli::run_response(response, study_options, std::cout, std::cerr);
    if (atlas_app->parsed()) return secular::cli::run_atlas(atlas, study_options, std::cout, std::cerr);
    if (basins_app->parsed()) return secular::cli::run_basins(basins, study_options, std::cout, std::cerr);
    if (figures_app->parsed()) {
        secular::cli::FigureLook look;
        try {
            look = secular::cli::figure_look(figures_size, figures_images);
        } catch (...) {
            return secular::cli::report_failure(std::current_exception(), "figures", std::cerr);
        }
        return secular::cli::run_figures(figures_spec, figures_output, figures_tex, figures_no_render, figures_only, look, study_options, std::cout, std::cerr);
    }
    return secular::cli::no_command(std::cerr);  // require_subcommand prevents this
}

// On an MPI rank other than 0: what the command prints goes nowhere (stdout) or is kept
// (stderr: a rank that fails on its own sends it to rank 0), while the object lives.
class Silence {
public:
    Silence() : out_(std::cout.rdbuf(&sink_)), err_(std::cerr.rdbuf(kept_.rdbuf())) {}
    Silence(const Silence&) = delete;
    Silence& operator=(const Silence&) = delete;
    ~Silence() {
        std::cout.rdbuf(out_);
        std::cerr.rdbuf(err_);
    }
    // The last line kept: the failure's message (report_failure prints it last).
    [[nodiscard]] std::string last_line() const {
        std::string text = kept_.str();
        while (!text.empty() && text.back() == '\n') text.pop_back();
        const auto cut = text.rfind('\n');
        return cut == std::string::npos ? text : text.substr(cut + 1);
    }

private:
    class Sink : public std::streambuf {
    protected:
        int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    };
    Sink sink_;
    std::ostringstream kept_;
    std::streambuf* out_;
    std::streambuf* err_;
};

}  // namespace

int main(int argc, char** argv) {
    secular::install_canonical_printing();  // the same text on every run and build (symbolic/algebra/canonical_order.h)
    // Under mpirun: the ranks (MPI_Init_thread here, MPI_Finalize when it goes), before our
    // signal handlers so that ours are the ones installed.
    std::unique_ptr<secular::parallel::Cluster> cluster;
    try {
        cluster = secular::parallel::Cluster::join(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "secular: " << e.what() << '\n';
        return ExitStatus::bad_input;
    }
    // SIGINT and SIGTERM stop the children, remove the partial files and give 130 / 143.
    secular::io::install_interrupt_handlers();
    // std::cout checked: a full disk or a closed pipe is an error, not a cut output (io/standard_output.h).
    secular::io::CheckedStdout standard_output;
    // Only rank 0 prints.
    std::optional<Silence> silence;
    if (cluster && !cluster->root()) silence.emplace();
    // Nothing escapes: every failure becomes a message and an exit status.
    int status = ExitStatus::ok;
    try {
        status = run(argc, argv, cluster.get());
        // A signal after the command's last check point: the run was still interrupted.
        // (Not when the command stopped at one and said so: the message would come twice.)
        const int signal = secular::io::interrupt_signal();
        if (signal != 0 && status != 128 + signal) secular::io::check_interrupted();
    } catch (...) {
        status = secular::cli::report_failure(std::current_exception(), "", std::cerr);
    }
    // Last, for every command: what it printed is all written, or exit 3 naming stdout (a
    // failure of its own, or an interruption, keeps its status).
    try {
        standard_output.close();
    } catch (...) {
        const int failed = secular::cli::report_failure(std::current_exception(), "", std::cerr);
        if (status == ExitStatus::ok || status == ExitStatus::findings) status = failed;
    }
    // Every rank exits with rank 0's status (a rank that stopped on its own tells rank 0 why).
    if (cluster) {
        try {
            status = cluster->finish(status, silence ? silence->last_line() : std::string());
        } catch (...) {
            status = secular::cli::report_failure(std::current_exception(), "", std::cerr);
        }
    }
    return status;
}
