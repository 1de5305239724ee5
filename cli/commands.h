// The bodies of the `secular` subcommands; cli/main.cpp holds only the command-line
// grammar. The library does the work; these functions load, call and print.
#pragma once

#include "numeric/certify.h"
#include "study/study.h"
#include "numeric/compare.h"
#include "symbolic/error_order.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace secular::cli {

// SECULAR_VERSION may be given by the build; the fallback keeps the source buildable alone.
#ifdef SECULAR_VERSION
inline constexpr const char* version = SECULAR_VERSION;
#else
inline constexpr const char* version = "0.1.0";
#endif

// Exit statuses of design.md.
enum ExitStatus : int { ok = 0, findings = 1, bad_input = 2, internal_failure = 3 };

struct DeriveCommand {
    std::string spec;
    std::string format = "text";  // text | latex | json
};

struct AnalyzeCommand {
    std::string spec;
    std::string format = "text";  // text | latex | json
};

// `secular analyze SPEC`: polar form, frames, invariants, fixed points, tongues.
int run_analyze(const AnalyzeCommand& command, std::ostream& out, std::ostream& err);

struct CertifyCommand {
    std::string spec;
    std::string eps;   // comma-separated override of the spec's list
    std::string json;  // write the JSON here
    bool strict = false;
};

// The spec at `path` loaded as a study (a missing file or a folder is an InputError).
Study load_study(const std::string& path);

// A progress bar on `err` for long runs: "NAME [#####     ]  50% what".
std::function<void(double fraction, const std::string& what)> progress_bar(const std::string& name, std::ostream& err);
int run_certify(const CertifyCommand& command, std::ostream& out, std::ostream& err);

// The generated code of one spec's system against the hand-written paper functions, with
// sampling ranges and the side-by-side integration from the spec's `certify` section.
// Throws InputError when there is no generated or no hand-written code for the system.
struct CompareOutcome {
    numeric::Comparison comparison;
    nlohmann::json json;
};
CompareOutcome compare_spec(const Study& study);

struct PaperCommand {
    std::string output = "out/paper";
    std::string derivations = "derivations";  // relative to the current directory
};

// `secular derive SPEC`: the derivation printed to `out`.
int run_derive(const DeriveCommand& command, std::ostream& out, std::ostream& err);

// `secular paper`: derive, analyze, certify and compare the paper's systems (and the
// consistent sliding dimer), verify the claims, draw the figures; report.md/report.json and
// every stage's files in the output folder, progress on `err` (cli/cmd_paper.cpp).
int run_paper(const PaperCommand& command, std::ostream& err);

// No subcommand was parsed (CLI11's require_subcommand prevents it): a message and status 3.
int no_command(std::ostream& err);

// An exception as a message and an exit status: 2 for input the user must change
// (InputError, ExpansionError), 3 otherwise ("internal error: ...").
struct Failure {
    int status = internal_failure;
    std::string message;
};
Failure classify(const std::exception_ptr& error, const std::string& context);

// classify(), print the message on `err`, return the status.
int report_failure(const std::exception_ptr& error, const std::string& context, std::ostream& err);

}  // namespace secular::cli
