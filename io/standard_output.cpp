#include "io/standard_output.h"

#include "io/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

namespace secular::io {

namespace {

constexpr std::size_t block_size = 64 * 1024;

}  // namespace

CheckedStdout::Buffer::Buffer(bool unbuffered) : space_(unbuffered ? 0 : block_size) {
    // No put area on a terminal: every character and string goes to overflow() and
    // xsputn(), which write it at once.
    if (!space_.empty()) setp(space_.data(), space_.data() + space_.size());
}

bool CheckedStdout::Buffer::write_all(const char* data, std::size_t size) {
    if (failure) return false;
    while (size > 0) {
        const ssize_t n = ::write(STDOUT_FILENO, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            failure = std::strerror(errno);
            return false;
        }
        if (n == 0) {
            failure = "nothing written";
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

bool CheckedStdout::Buffer::drain() {
    const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    // After a failure what was buffered is dropped: the output has a hole, and is reported.
    if (!space_.empty()) setp(space_.data(), space_.data() + space_.size());
    return ok;
}

CheckedStdout::Buffer::int_type CheckedStdout::Buffer::overflow(int_type c) {
    if (!drain()) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    if (space_.empty()) {
        const char ch = traits_type::to_char_type(c);
        return write_all(&ch, 1) ? c : traits_type::eof();
    }
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    return c;
}

std::streamsize CheckedStdout::Buffer::xsputn(const char* s, std::streamsize n) {
    if (failure || n <= 0) return failure ? 0 : n;
    const auto size = static_cast<std::size_t>(n);
    if (size > static_cast<std::size_t>(epptr() - pptr())) {
        if (!drain()) return 0;
        // Larger than the buffer: written straight from the caller's memory.
        if (size >= space_.size()) return write_all(s, size) ? n : 0;
    }
    std::memcpy(pptr(), s, size);
    pbump(static_cast<int>(size));
    return n;
}

int CheckedStdout::Buffer::sync() { return drain() ? 0 : -1; }

CheckedStdout::CheckedStdout() : buffer_(::isatty(STDOUT_FILENO) != 0), saved_(std::cout.rdbuf(&buffer_)) {}

CheckedStdout::~CheckedStdout() {
    if (!closed_) buffer_.drain();
    std::cout.rdbuf(saved_);
}

void CheckedStdout::close() {
    if (closed_) return;
    std::cout.flush();
    buffer_.drain();
    closed_ = true;
    // close() as fclose(stdout) would, for the errors deferred to it. EBADF: there was no
    // standard output (`>&-`) and nothing was written to it.
    if (!buffer_.failure && ::close(STDOUT_FILENO) != 0 && errno != EBADF && errno != EINTR) buffer_.failure = std::strerror(errno);
    if (buffer_.failure) throw WriteError::to_stdout(*buffer_.failure);
}

}  // namespace secular::io
