#include "io/process.h"

#include "io/interrupt.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace secular::io {

namespace {

// How long a child has to end after SIGTERM before it gets SIGKILL.
constexpr auto grace = std::chrono::seconds(3);
// How often the flag is looked at while a child runs.
constexpr int poll_ms = 20;

struct Fd {
    int fd = -1;
    Fd() = default;
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() { reset(); }
    void reset() {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
};

struct SpawnActions {
    posix_spawn_file_actions_t actions{};
    posix_spawnattr_t attributes{};
    SpawnActions() {
        posix_spawn_file_actions_init(&actions);
        posix_spawnattr_init(&attributes);
    }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;
    ~SpawnActions() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attributes);
    }
};

void keep_tail(std::string& output, std::size_t max) {
    if (output.size() > max) output.erase(0, output.size() - max);
}

// Reads what the pipe holds now; false at its end.
bool drain(int fd, std::string& output, std::size_t max) {
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            output.append(buffer, static_cast<std::size_t>(n));
            keep_tail(output, max);
            continue;
        }
        if (n == 0) return false;
        if (errno == EINTR) continue;
        return errno == EAGAIN || errno == EWOULDBLOCK;
    }
}

// SIGTERM to the child's group, SIGKILL after the grace period; reaps the child.
void stop(pid_t pid) {
    ::kill(-pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    int status = 0;
    for (;;) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid || (r < 0 && errno != EINTR)) break;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(-pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
    }
    // No kill after the reaping: the group's id may then be reused by an unrelated process.
}

}  // namespace

std::string ProcessResult::describe() const {
    if (spawn_error != 0) return std::string("cannot be run: ") + std::strerror(spawn_error);
    if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    return "exit status " + std::to_string(exit_code);
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
    if (argv.empty()) throw std::invalid_argument("run_process: no program");
    check_interrupted();
    ProcessResult result;
    int ends[2];
    // O_CLOEXEC: a child started by another thread at the same time must not inherit this
    // pipe (it would hold it open); the dup2 below clears the flag on the child's copy.
    if (::pipe2(ends, O_CLOEXEC) != 0) {
        result.spawn_error = errno;
        return result;
    }
    Fd read_end, write_end;
    read_end.fd = ends[0];
    write_end.fd = ends[1];

    SpawnActions spawn;
    posix_spawn_file_actions_addopen(&spawn.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&spawn.actions, write_end.fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&spawn.actions, write_end.fd, STDERR_FILENO);
    if (!options.directory.empty()) posix_spawn_file_actions_addchdir_np(&spawn.actions, options.directory.c_str());
    // Its own process group (pgid = its pid), the default actions of the signals we catch or
    // that our parent may have set to ignored, and no signal blocked.
    sigset_t defaults, none;
    sigemptyset(&defaults);
    for (const int sig : {SIGINT, SIGTERM, SIGQUIT, SIGPIPE, SIGHUP}) sigaddset(&defaults, sig);
    sigemptyset(&none);
    posix_spawnattr_setpgroup(&spawn.attributes, 0);
    posix_spawnattr_setsigdefault(&spawn.attributes, &defaults);
    posix_spawnattr_setsigmask(&spawn.attributes, &none);
    posix_spawnattr_setflags(&spawn.attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    if (const int rc = posix_spawnp(&pid, args[0], &spawn.actions, &spawn.attributes, args.data(), environ); rc != 0) {
        result.spawn_error = rc;
        return result;
    }
    write_end.reset();
    ::fcntl(read_end.fd, F_SETFL, ::fcntl(read_end.fd, F_GETFL) | O_NONBLOCK);

    int status = 0;
    int waits_since_output_closed = 0;
    for (;;) {
        if (const int sig = interrupt_signal(); sig != 0) {
            stop(pid);
            throw Interrupted(sig);
        }
        if (read_end.fd >= 0) {
            pollfd p{read_end.fd, POLLIN, 0};
            if (::poll(&p, 1, poll_ms) > 0 && !drain(read_end.fd, result.output, options.max_output)) read_end.reset();
        } else {
            // A child that closed its output is most often exiting: looked at every millisecond
            // for a while (a short command, `c++ --version`, then ends 20 ms sooner).
            std::this_thread::sleep_for(std::chrono::milliseconds(waits_since_output_closed++ < 100 ? 1 : poll_ms));
        }
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) break;
        if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("waiting for ") + argv[0] + ": " + std::strerror(errno));
    }
    // What it wrote last (a grandchild holding the pipe open is not waited for).
    if (read_end.fd >= 0) drain(read_end.fd, result.output, options.max_output);
    if (WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
    } else if (WIFEXITED(status)) {
        result.exit_code = WEXITSTATUS(status);
    }
    return result;
}

}  // namespace secular::io
