#include "io/folder_lock.h"

#include "io/output_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <cstring>

namespace secular::io {

namespace {

std::string read_holder(int fd) {
    char buffer[32] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    std::string pid = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return pid;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) : path_(dir / file_name) {
    for (;;) {
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0) throw WriteError(path_, std::strerror(errno));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int error = errno;
            const std::string holder = read_holder(fd);
            ::close(fd);
            if (error != EWOULDBLOCK) throw WriteError(path_, std::string("cannot lock it: ") + std::strerror(error));
            throw FolderBusy(dir.string() + ": another run is writing into this folder (" +
                             (holder.empty() ? std::string("its lock ") : "pid " + holder + ", lock ") + path_.string() +
                             "); wait for it to finish, or choose another folder with -o");
        }
        // The holder before us may have removed the file between our open and our flock: then
        // we hold a lock on a file nobody else can see. Only the file at the path counts.
        struct stat held {}, current {};
        if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &current) == 0 && held.st_ino == current.st_ino && held.st_dev == current.st_dev) {
            fd_ = fd;
            break;
        }
        ::close(fd);
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) == 0) {
        [[maybe_unused]] const ssize_t n = ::pwrite(fd_, pid.data(), pid.size(), 0);  // for the message only
    }
}

FolderLock::~FolderLock() {
    // Removed while still held, so that no one locks the file we are about to give up.
    ::unlink(path_.c_str());
    ::close(fd_);
}

}  // namespace secular::io
