// SIGINT and SIGTERM as an exception at the next check point.
//
// The handler only records the signal in a sig_atomic_t: that one flag is the only global
// state, and it has to be global because a signal handler can reach nothing else (and may do
// nothing else async-signal-safely). The work notices it where it is safe to stop: between
// stages (check_interrupted()), and while it waits for a child process (io/process.h), which
// it then stops. `Interrupted` unwinds the stack, so every RAII owner of a temporary file or
// folder removes it on the way out; main() turns it into exit status 128 + signal (130 for
// SIGINT, 143 for SIGTERM), as a shell reports a process killed by that signal.
//
// The handler is installed with SA_RESETHAND: a second Ctrl-C kills at once (the default
// action), for a computation that takes long to reach its next check point.
#pragma once

#include <csignal>
#include <string>

namespace secular::io {

// Not a std::exception: the many `catch (const std::exception&)` that turn a failure into a
// message or a fallback must let it through. `catch (...)` sites rethrow it
// (rethrow_if_interrupted).
class Interrupted {
public:
    explicit Interrupted(int signal) : signal_(signal) {}
    [[nodiscard]] int signal() const { return signal_; }
    [[nodiscard]] int exit_status() const { return 128 + signal_; }
    [[nodiscard]] std::string what() const;  // "interrupted by SIGINT"

private:
    int signal_;
};

// Installs the handler for SIGINT and SIGTERM (once, from main()).
void install_interrupt_handlers();

// For a host with handlers of its own (the Python module: the interpreter's handler only marks
// SIGINT for its own loop, which does not run while the engine works): the handler above for
// `sig` while the object lives, the previous action restored after. A signal whose action was
// to be ignored stays ignored. A signal received meanwhile stays in interrupt_signal(), for
// the host to act on.
class ScopedInterruptHandler {
public:
    explicit ScopedInterruptHandler(int sig);
    ScopedInterruptHandler(const ScopedInterruptHandler&) = delete;
    ScopedInterruptHandler& operator=(const ScopedInterruptHandler&) = delete;
    ~ScopedInterruptHandler();

private:
    int signal_;
    bool installed_ = false;
    struct sigaction previous_ {};
};

// The signal received (SIGINT, SIGTERM), or 0.
[[nodiscard]] int interrupt_signal();

// Throws Interrupted when a signal was received.
void check_interrupted();

// In a `catch (...)`: rethrows the current exception when it is Interrupted.
void rethrow_if_interrupted();

// For tests: forget a received signal.
void clear_interrupt();

}  // namespace secular::io
