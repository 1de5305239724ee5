// Running another program (gnuplot, the C++ compiler) without a shell, in the one way every
// command shares, so that an interruption stops it.
//
// std::system() would not do: it ignores SIGINT in the caller while the child runs, so a
// Ctrl-C killed only the child and the run went on with the next one. Here the child runs in
// a process group of its own (a terminal's Ctrl-C reaches only us; we decide), its stdin is
// /dev/null, its stdout and stderr are captured through a pipe (no log file to leave behind).
// While it runs we poll for its end and for the interrupt flag (io/interrupt.h); on a signal,
// the child's whole group (the compiler's cc1plus and as as well) gets SIGTERM, so that it
// removes its own temporary files, then SIGKILL after a grace period, is reaped, and
// Interrupted is thrown.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace secular::io {

struct ProcessOptions {
    std::filesystem::path directory;  // the child's working folder; empty: ours
    std::size_t max_output = 1 << 20;  // bytes of output kept (the last ones)
};

struct ProcessResult {
    int spawn_error = 0;  // errno when the program could not be started (then nothing ran)
    int exit_code = -1;   // when it exited
    int signal = 0;       // when a signal killed it
    std::string output;   // stdout and stderr, interleaved

    [[nodiscard]] bool succeeded() const { return spawn_error == 0 && signal == 0 && exit_code == 0; }
    // "exit status 2", "killed by signal 9", "cannot be run: No such file or directory".
    [[nodiscard]] std::string describe() const;
};

// Runs argv[0] (looked up in PATH) with argv. Throws Interrupted (after stopping the child)
// on SIGINT or SIGTERM; reports everything else in the result.
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace secular::io
