#include "io/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace secular::io {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int error) { return std::strerror(error); }

// The file a write to `target` replaces: the end of its chain of symbolic links.
fs::path resolve(const fs::path& target) {
    std::error_code ec;
    const fs::file_status link = fs::symlink_status(target, ec);
    if (ec || !fs::is_symlink(link)) return target;
    const fs::path resolved = fs::weakly_canonical(target, ec);
    return ec ? target : resolved;
}

std::atomic<unsigned> counter{0};

}  // namespace

WriteError::WriteError(const fs::path& path, const std::string& reason)
    : std::runtime_error("cannot write " + path.string() + ": " + reason), path_(path) {}

WriteError::WriteError(Message message, fs::path path) : std::runtime_error(message.text), path_(std::move(path)) {}

WriteError WriteError::to_stdout(const std::string& reason) { return {Message{"cannot write to stdout: " + reason}, "/dev/stdout"}; }

OutputFile::OutputFile(fs::path target) : target_(std::move(target)), final_(resolve(target_)) {
    std::error_code ec;
    const fs::file_status status = fs::status(final_, ec);
    if (!ec && fs::exists(status) && !fs::is_regular_file(status)) {
        if (fs::is_directory(status)) throw WriteError(target_, "it is a folder");
        // A device or a FIFO: written in place, there is nothing to rename onto it.
        fd_ = ::open(final_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (fd_ < 0) throw WriteError(target_, errno_text(errno));
        return;
    }
    const fs::path folder = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
    fs::create_directories(folder, ec);
    if (ec) throw WriteError(target_, "cannot create the folder " + folder.string() + ": " + ec.message());
    // 0666 and the umask, as a plain open would give (mkstemp's 0600 would not).
    for (int attempt = 0; fd_ < 0; ++attempt) {
        temporary_ = temporary_path(final_);
        fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ < 0 && (errno != EEXIST || attempt > 100)) {
            const int error = errno;
            temporary_.clear();
            throw WriteError(target_, errno_text(error));
        }
    }
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void OutputFile::append(std::string_view text) {
    if (fd_ < 0) throw WriteError(target_, "already closed");
    while (!text.empty()) {
        const ssize_t n = ::write(fd_, text.data(), text.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            throw WriteError(target_, errno_text(errno));
        }
        if (n == 0) throw WriteError(target_, "nothing written");
        text.remove_prefix(static_cast<std::size_t>(n));
    }
}

void OutputFile::commit() {
    if (fd_ < 0) throw WriteError(target_, "already closed");
    const int fd = fd_;
    fd_ = -1;
    // close() reports the errors that NFS and quotas defer to it; it is not retried on EINTR
    // (on Linux the descriptor is gone either way).
    if (::close(fd) != 0) throw WriteError(target_, errno_text(errno));
    if (temporary_.empty()) return;
    if (::rename(temporary_.c_str(), final_.c_str()) != 0) throw WriteError(target_, errno_text(errno));
    temporary_.clear();
}

fs::path temporary_path(const fs::path& target) {
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    return folder / ("." + target.filename().string() + std::string(temporary_marker) + std::to_string(::getpid()) + "." + std::to_string(counter++));
}

void write_file(const fs::path& path, std::string_view content) {
    OutputFile file(path);
    file.append(content);
    file.commit();
}

void remove_stale_temporaries(const fs::path& dir) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() > 1 && name[0] == '.' && name.find(temporary_marker) != std::string::npos && it->is_regular_file(ec)) {
            std::error_code ignored;
            fs::remove(it->path(), ignored);
        }
    }
}

}  // namespace secular::io
