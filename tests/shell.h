// Running a command from a test: its standard output and exit status, one helper for every
// test that starts `secular` or Python (the command line says where stderr goes).
#pragma once

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace secular::test {

// How many times longer than on a plain build the tests' time limits are: the environment's
// SECULAR_TEST_TIME_SCALE (scripts/sanitize sets 10: GiNaC-heavy code under AddressSanitizer
// at -O0 runs about ten times slower), else 1. Limits that catch a hang, and bounds such as
// "refused within seconds", scale alike.
inline double time_scale() {
    const char* text = std::getenv("SECULAR_TEST_TIME_SCALE");
    if (text == nullptr) return 1;
    char* end = nullptr;
    const double scale = std::strtod(text, &end);
    return end != text && scale >= 1 ? scale : 1;
}
inline int scaled_seconds(int seconds) { return static_cast<int>(seconds * time_scale() + 0.5); }
inline std::chrono::milliseconds scaled(std::chrono::milliseconds limit) {
    return std::chrono::milliseconds(static_cast<long long>(static_cast<double>(limit.count()) * time_scale()));
}

struct ShellRun {
    int status = -1;  // the exit status; -1 when killed by a signal or not started
    std::string out;  // standard output
};

// Runs `command` with /bin/sh, reading its standard output to the end.
inline ShellRun run_shell(const std::string& command) {
    ShellRun r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return r;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
    const int raw = ::pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return r;
}

// A file's whole content ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

// `s` as one word for /bin/sh.
inline std::string quoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct CliRun {
    int status = -1;
    std::string out;
    std::string err;
};

// Runs `exe ARGS` in `cwd`, standard output and error apart (stderr through `err_file`); with
// `seconds` > 0 killed after that long, scaled (status 137), so that a hang fails the test, not
// ctest. `environment` goes before the command (`XDG_CACHE_HOME=... `).
inline CliRun run_cli(const std::string& exe, const std::string& args, const std::filesystem::path& cwd, const std::filesystem::path& err_file,
                      int seconds = 0, const std::string& environment = "") {
    const std::string limit = seconds > 0 ? "timeout -s KILL " + std::to_string(scaled_seconds(seconds)) + " " : "";
    const ShellRun shell = run_shell("cd " + quoted(cwd.string()) + " && " + environment + limit + quoted(exe) + " " + args + " 2>" +
                                     quoted(err_file.string()));
    return {shell.status, shell.out, slurp(err_file)};
}

}  // namespace secular::test
