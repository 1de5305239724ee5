// `secular`: the command-line grammar of design.md: the global options here, the
// subcommands from the table (cli/command_table.cpp), each one's options and body in its
// cli/cmd_*.cpp; exit statuses: 0 ok, 1 findings with --strict, 2 bad input or
// usage, 3 internal or numerical failure (or an output that cannot be written), 130 / 143
// interrupted by SIGINT / SIGTERM (io/interrupt.h).
#include "cli/commands.h"
#include "cli/options.h"
#include "io/interrupt.h"
#include "io/standard_output.h"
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

    // Every subcommand, its options and its body (cli/command_table.cpp).
    const std::vector<secular::cli::CommandEntry> commands = secular::cli::add_commands(app);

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
    const auto given = std::find_if(commands.begin(), commands.end(), [](const secular::cli::CommandEntry& c) { return c.app->parsed(); });
    if (given == commands.end()) return secular::cli::no_command(std::cerr);  // require_subcommand prevents this
    if (given->grid) study_options.cluster = cluster;
    if (cluster != nullptr && !cluster->root() && !given->grid) return ExitStatus::ok;
    return given->run(study_options, std::cout, std::cerr);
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
