// One run at a time in an output folder.
//
// flock(2) on DIR/.secular.lock, held while the object lives. The kernel releases it when the
// process ends however it ends (SIGKILL included), so a lock left by a killed run never blocks
// the next one; the file itself is removed when the holder finishes. The lock file holds the
// holder's pid, for the message of a run that is refused.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace secular::io {

// Another process holds the folder: exit status 2 in the CLI (study/failure.h).
class FolderBusy : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class FolderLock {
public:
    // Takes the lock at once or throws FolderBusy (or WriteError when the lock file cannot be
    // created, as in a folder we may not write in).
    explicit FolderLock(const std::filesystem::path& dir);
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;
    ~FolderLock();

    static constexpr const char* file_name = ".secular.lock";

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

}  // namespace secular::io
