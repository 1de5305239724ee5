// Exceptions as a message and an exit status (design.md): what the CLI prints and returns, and
// how a report (secular paper) records a stage that failed.
#pragma once

#include <exception>
#include <string>

namespace secular {

enum ExitStatus : int { ok = 0, findings = 1, bad_input = 2, internal_failure = 3 };

// 2 for input the user must change (InputError, ExpansionError) or an output folder another
// run holds (io::FolderBusy), 3 otherwise ("internal error: ...", a failure of the run-time
// compilation with the compiler's message, or "cannot write FILE: reason"), 128 + the signal
// for an interruption (io::Interrupted: 130 for SIGINT, 143 for SIGTERM).
struct Failure {
    int status = internal_failure;
    std::string message;
};
Failure classify(const std::exception_ptr& error, const std::string& context);

}  // namespace secular
