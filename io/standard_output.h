// The standard output, checked as the files of io/output_file.h are.
//
// std::cout on its own loses a failed write: on a full disk (or /dev/full) the command's
// output is cut short, mid-line, and it exits 0. While a CheckedStdout lives, std::cout writes
// through a buffer of its own straight to descriptor 1 (write(2), every call checked, EINTR
// retried). The first failure is kept and std::cout goes bad, so the rest of the output is not
// written at all (a stream such as simulate's CSV stops there); close(), at the end of the
// command, flushes and closes descriptor 1 (where NFS and quotas report what they deferred)
// and throws WriteError::to_stdout ("cannot write to stdout: No space left on device"), exit
// status 3 (study/failure.h).
//
// Unbuffered on a terminal (each piece shows as it is printed); elsewhere in blocks of 64 KiB.
#pragma once

#include <optional>
#include <streambuf>
#include <string>
#include <vector>

namespace secular::io {

class CheckedStdout {
public:
    CheckedStdout();  // installs its buffer into std::cout
    CheckedStdout(const CheckedStdout&) = delete;
    CheckedStdout& operator=(const CheckedStdout&) = delete;
    ~CheckedStdout();  // std::cout as it was (what is still buffered is written, unchecked)

    // Flush, then close(1). Throws WriteError::to_stdout when a write or the close failed.
    void close();
    // The reason of the first failure ("No space left on device"), if any so far.
    [[nodiscard]] const std::optional<std::string>& failure() const { return buffer_.failure; }

private:
    class Buffer : public std::streambuf {
    public:
        explicit Buffer(bool unbuffered);
        bool drain();  // everything buffered written out; false after a failure
        std::optional<std::string> failure;

    protected:
        int_type overflow(int_type c) override;
        std::streamsize xsputn(const char* s, std::streamsize n) override;
        int sync() override;

    private:
        bool write_all(const char* data, std::size_t size);
        std::vector<char> space_;  // empty: unbuffered
    };
    Buffer buffer_;
    std::streambuf* saved_;
    bool closed_ = false;
};

}  // namespace secular::io
