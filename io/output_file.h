// Output files that are either complete or absent.
//
// Every file a command writes goes through here (reports, JSON, derivations, generated code,
// figure data and scripts): the content goes to a temporary name in the target's own folder
// (".NAME.secular-tmp.PID.N", so the rename stays within one file system), every write is
// checked, then the flush and the close() (where ENOSPC, EIO or a quota show on some file
// systems), and only then is it renamed onto the target (rename(2), atomic). A reader sees the
// old file or the new one, never a half-written one, and an interrupted or failed write leaves
// the old file as it was and no temporary behind (the destructor removes it; only SIGKILL or a
// crash can leave one, which `secular paper` sweeps from its folder on its next run).
//
// A target that is a symbolic link is written through it (the file it points to is replaced,
// the link kept). A target that exists and is not a regular file (/dev/stdout, /dev/full, a
// FIFO) cannot be replaced: it is written directly, every write and the close checked.
//
// A failure throws WriteError, which names the file and the reason; the CLI reports it with
// exit status 3 (study/failure.h).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace secular::io {

class WriteError : public std::runtime_error {
public:
    WriteError(const std::filesystem::path& path, const std::string& reason);
    // The standard output, which has no name of its own: "cannot write to stdout: reason".
    static WriteError to_stdout(const std::string& reason);
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
    struct Message {
        std::string text;
    };
    WriteError(Message message, std::filesystem::path path);
    std::filesystem::path path_;
};

// The marker in the names of the temporaries (for a sweep after a killed run).
inline constexpr std::string_view temporary_marker = ".secular-tmp.";

// A file being written: append(), then commit(). Not committed when destroyed: the
// temporary is removed and the target is untouched.
class OutputFile {
public:
    // Creates the missing parent folders and opens the temporary. Throws WriteError.
    explicit OutputFile(std::filesystem::path target);
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    ~OutputFile();

    void append(std::string_view text);  // throws WriteError (a short or failed write)
    void commit();                       // close, checked, then rename onto the target

    [[nodiscard]] const std::filesystem::path& target() const { return target_; }

private:
    std::filesystem::path target_;     // as given (for messages)
    std::filesystem::path final_;      // the file replaced (a link resolved)
    std::filesystem::path temporary_;  // empty when written in place (a device, a FIFO)
    int fd_ = -1;
};

// A fresh temporary name for `target` in its own folder (".NAME.secular-tmp.PID.N"), for a
// file another program writes (gnuplot's images, plot/gnuplot.cpp) before it is renamed
// onto `target`. Nothing is created.
std::filesystem::path temporary_path(const std::filesystem::path& target);

// The whole of `content` into `path`, as above.
void write_file(const std::filesystem::path& path, std::string_view content);

// Removes the temporaries that a killed run left under `dir` (recursively). Only safe when
// no other process writes there (secular paper holds its folder's lock).
void remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace secular::io
