// `secular`: the command-line grammar of design.md. The command bodies are in
// cli/commands.cpp; exit statuses: 0 ok, 1 findings with --strict, 2 bad input or
// usage, 3 internal or numerical failure.
#include "cli/commands.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

namespace {

using secular::cli::ExitStatus;

// The contract's subcommands that are later work: registered with their options so that
// `--help` documents them, and answered with "not implemented yet".
struct LaterCommands {
    CLI::App* verify = nullptr;
    CLI::App* codegen = nullptr;
    CLI::App* simulate = nullptr;
    CLI::App* certify = nullptr;
    CLI::App* compare = nullptr;
    CLI::App* figures = nullptr;
};

LaterCommands add_later_commands(CLI::App& app) {
    LaterCommands c;
    c.verify = app.add_subcommand("verify", "A computed verdict on every claim of the paper");
    c.verify->add_option("specs", "Spec files or folders (default: derivations/)");
    c.verify->add_option("--report", "Write the verdicts as Markdown to this file");
    c.verify->add_option("--json", "Write the verdicts as JSON to this file");
    c.verify->add_flag("--strict")->description("Exit 1 when a claim fails");

    c.codegen = app.add_subcommand("codegen", "Generated C++ right-hand sides, Jacobians, maps");
    c.codegen->add_option("spec", "Spec file (YAML)")->required();
    c.codegen->add_option("-o,--output", "Output folder")->required();

    c.simulate = app.add_subcommand("simulate", "Integrate the full equations");
    c.simulate->add_option("spec", "Spec file (YAML)")->required();
    c.simulate->add_option("--eps", "The small parameter");
    c.simulate->add_option("--set", "Parameter value P=V (repeatable)");
    c.simulate->add_option("--initial", "Initial condition Q=V or diff(Q,t)=V (repeatable)");
    c.simulate->add_option("--t-end", "Final time");
    c.simulate->add_option("--rtol", "Relative tolerance");
    c.simulate->add_option("--atol", "Absolute tolerance");
    c.simulate->add_option("--format", "Output format")->check(CLI::IsMember({"json", "csv"}));

    c.certify = app.add_subcommand("certify", "Numerical certification of the amplitude equations");
    c.certify->add_option("spec", "Spec file (YAML)")->required();
    c.certify->add_option("--eps", "Comma-separated list of epsilon");
    c.certify->add_option("--json", "Write the certification as JSON to this file");
    c.certify->add_flag("--strict")->description("Exit 1 when the certification does not hold");

    c.compare = app.add_subcommand("compare", "Generated against hand-written right-hand sides");
    c.compare->add_option("spec", "Spec file (YAML)")->required();
    c.compare->add_option("--format", "Output format")->check(CLI::IsMember({"text", "json"}));

    c.figures = app.add_subcommand("figures", "Regenerate the paper's figures");
    c.figures->add_option("spec", "Spec file or folder (default: derivations/)");
    c.figures->add_option("-o,--output", "Output folder")->required();
    return c;
}

int run(int argc, char** argv) {
    CLI::App app{"secular: the method of multiple scales for weakly nonlinear oscillators, "
                 "checked symbolically and numerically"};
    app.set_version_flag("--version", std::string("secular ") + secular::cli::version);
    app.require_subcommand(1);
    app.footer("Exit status: 0 ok; 1 with --strict when a claim fails; 2 bad input or usage; "
               "3 internal or numerical failure.");

    secular::cli::DeriveCommand derive;
    CLI::App* derive_app = app.add_subcommand("derive", "Amplitude equations and corrections");
    derive_app->add_option("spec", derive.spec, "Spec file (YAML)")->required();
    derive_app->add_option("--format", derive.format, "Output format")
        ->capture_default_str()
        ->check(CLI::IsMember({"text", "latex", "json"}));

    secular::cli::AnalyzeCommand analyze;
    CLI::App* analyze_app = app.add_subcommand("analyze", "Polar form, invariants, fixed points, stability, tongues");
    analyze_app->add_option("spec", analyze.spec, "Spec file (YAML)")->required();
    analyze_app->add_option("--format", analyze.format, "Output format")
        ->capture_default_str()
        ->check(CLI::IsMember({"text", "latex", "json"}));

    const LaterCommands later = add_later_commands(app);

    secular::cli::PaperCommand paper;
    CLI::App* paper_app = app.add_subcommand("paper", "The paper's three systems, report in out/paper/ (for now: derive only)");
    paper_app->add_option("-o,--output", paper.output, "Output folder")->capture_default_str();
    paper_app->add_option("--derivations", paper.derivations, "Folder of the specs")->capture_default_str();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints help, version or the usage error
        return code == 0 ? ExitStatus::ok : ExitStatus::bad_input;
    }

    if (derive_app->parsed()) return secular::cli::run_derive(derive, std::cout, std::cerr);
    if (analyze_app->parsed()) return secular::cli::run_analyze(analyze, std::cout, std::cerr);
    if (paper_app->parsed()) return secular::cli::run_paper(paper, std::cerr);
    for (const CLI::App* sub : {later.verify, later.codegen, later.simulate, later.certify,
                                later.compare, later.figures}) {
        if (sub->parsed()) return secular::cli::not_implemented(sub->get_name(), std::cerr);
    }
    return secular::cli::not_implemented("(no command)", std::cerr);  // require_subcommand prevents this
}

}  // namespace

int main(int argc, char** argv) {
    // Nothing escapes: every failure becomes a message and an exit status.
    try {
        return run(argc, argv);
    } catch (...) {
        return secular::cli::report_failure(std::current_exception(), "", std::cerr);
    }
}
