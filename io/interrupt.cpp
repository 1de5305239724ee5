#include "io/interrupt.h"

#include <csignal>
#include <cstring>
#include <exception>

namespace secular::io {

namespace {

// The one global: see interrupt.h.
volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int sig) { received = sig; }

}  // namespace

std::string Interrupted::what() const {
    const char* name = signal_ == SIGINT ? "SIGINT" : signal_ == SIGTERM ? "SIGTERM" : nullptr;
    return "interrupted by " + (name != nullptr ? std::string(name) : "signal " + std::to_string(signal_));
}

namespace {

struct sigaction our_action() {
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: the work's own reads and writes go on as if nothing happened; the flag is
    // looked at by the code, not discovered through EINTR.
    action.sa_flags = SA_RESTART | SA_RESETHAND;
    return action;
}

}  // namespace

void install_interrupt_handlers() {
    const struct sigaction action = our_action();
    for (const int sig : {SIGINT, SIGTERM}) sigaction(sig, &action, nullptr);
}

ScopedInterruptHandler::ScopedInterruptHandler(int sig) : signal_(sig) {
    if (sigaction(signal_, nullptr, &previous_) != 0 || previous_.sa_handler == SIG_IGN) return;
    const struct sigaction action = our_action();
    installed_ = sigaction(signal_, &action, nullptr) == 0;
}

ScopedInterruptHandler::~ScopedInterruptHandler() {
    if (installed_) sigaction(signal_, &previous_, nullptr);
}

int interrupt_signal() { return received; }

void check_interrupted() {
    if (const int sig = received; sig != 0) throw Interrupted(sig);
}

void rethrow_if_interrupted() {
    try {
        throw;
    } catch (const Interrupted&) {
        throw;
    } catch (...) {
        // not an interruption: the caller handles it
    }
}

void clear_interrupt() { received = 0; }

}  // namespace secular::io
