// Child processes of the tests: one that they signal while it runs (test_outputs,
// test_trust_faults), started in its own process group as a shell job is, so that a signal to
// the group reaches it and its own children (the compiler, gnuplot), and reaped exactly once;
// and the address randomisation the children start with (test_reproducible, test_trust_faults).
#pragma once

#include "shell.h"

#include <fcntl.h>
#include <sys/personality.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace secular::test {

// The exit code of a wait status: 128 + the signal for a child killed by one, as the shell says.
inline int exit_code(int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw); }

// `program ARGS` in `cwd`, stdout to /dev/null, stderr to the file `err`, the environment's
// variables with those of `env` ("NAME=value") put in their place.
class ChildProcess {
public:
    ChildProcess(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& cwd,
                 const std::filesystem::path& err, const std::vector<std::string>& env = {})
        : err_(err) {
        std::vector<std::string> argv{program};
        argv.insert(argv.end(), args.begin(), args.end());
        std::vector<std::string> env_text = env;
        for (char** e = environ; *e != nullptr; ++e) {
            const std::string v = *e;
            bool replaced = false;
            for (const auto& mine : env) replaced = replaced || v.substr(0, v.find('=') + 1) == mine.substr(0, mine.find('=') + 1);
            if (!replaced) env_text.push_back(v);
        }
        std::vector<char*> args_c, env_c;
        for (auto& a : argv) args_c.push_back(a.data());
        args_c.push_back(nullptr);
        for (auto& e : env_text) env_c.push_back(e.data());
        env_c.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
        posix_spawnattr_t attributes;
        posix_spawnattr_init(&attributes);
        posix_spawnattr_setpgroup(&attributes, 0);
        // The test runner may ignore these (a shell's background job): the child must not.
        sigset_t defaults;
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGINT);
        sigaddset(&defaults, SIGTERM);
        posix_spawnattr_setsigdefault(&attributes, &defaults);
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
        if (posix_spawn(&pid_, args_c[0], &actions, &attributes, args_c.data(), env_c.data()) != 0) pid_ = -1;
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attributes);
    }
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ~ChildProcess() {
        if (pid_ > 0 && !status_) {
            ::kill(-pid_, SIGKILL);
            (void)wait(std::chrono::seconds(5));
        }
    }

    [[nodiscard]] bool started() const { return pid_ > 0; }
    // Only while not reaped: a reaped child's group id may belong to another process by now.
    void signal_group(int sig) const {
        if (!status_) ::kill(-pid_, sig);
    }
    [[nodiscard]] bool running() {
        if (status_) return false;
        int raw = 0;
        if (::waitpid(pid_, &raw, WNOHANG) == pid_) status_ = raw;
        return !status_;
    }
    // Until stderr holds `mark` (true), or the run ends or `limit` (scaled) passes (false).
    bool wait_for(const std::string& mark, std::chrono::milliseconds limit) {
        const auto end = std::chrono::steady_clock::now() + scaled(limit);
        while (std::chrono::steady_clock::now() < end) {
            if (holds(mark)) return true;
            if (!running()) return holds(mark);
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return false;
    }
    // The raw wait status, or nothing after `limit` (scaled; then the group is killed).
    std::optional<int> wait(std::chrono::milliseconds limit) {
        const auto end = std::chrono::steady_clock::now() + scaled(limit);
        while (running()) {
            if (std::chrono::steady_clock::now() > end) {
                ::kill(-pid_, SIGKILL);
                int raw = 0;
                ::waitpid(pid_, &raw, 0);
                status_ = raw;
                return std::nullopt;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return status_;
    }
    // The exit code (exit_code), or nothing after `limit`.
    std::optional<int> wait_code(std::chrono::milliseconds limit) {
        const auto raw = wait(limit);
        return raw ? std::optional<int>(exit_code(*raw)) : std::nullopt;
    }
    [[nodiscard]] std::string err() const { return slurp(err_); }

private:
    [[nodiscard]] bool holds(const std::string& mark) const { return slurp(err_).find(mark) != std::string::npos; }

    std::filesystem::path err_;
    pid_t pid_ = -1;
    std::optional<int> status_;
};

// Address randomisation for the children while one lives (the personality is inherited), so
// that a test does not depend on how ctest itself was started.
class Randomisation {
public:
    explicit Randomisation(bool on) : saved_(personality(0xffffffff)) {
        if (saved_ == -1) return;
        const auto flags = static_cast<unsigned long>(saved_);
        personality(on ? flags & ~static_cast<unsigned long>(ADDR_NO_RANDOMIZE) : flags | ADDR_NO_RANDOMIZE);
    }
    ~Randomisation() {
        if (saved_ != -1) personality(static_cast<unsigned long>(saved_));
    }
    Randomisation(const Randomisation&) = delete;
    Randomisation& operator=(const Randomisation&) = delete;

private:
    int saved_;
};

}  // namespace secular::test
