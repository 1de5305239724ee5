#include "io/private_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>

namespace secular::io {

namespace fs = std::filesystem;

namespace {

std::string octal_mode(mode_t mode) {
    std::ostringstream os;
    os << '0' << std::oct << (mode & 07777);
    return os.str();
}

bool owned_by_us_or_root(const struct stat& st) { return st.st_uid == ::geteuid() || st.st_uid == 0; }

// Checks every component of an absolute path; `had_link` is set when a symbolic link was met.
std::string check_components(const fs::path& path, bool owner_may_be_root, bool& had_link) {
    fs::path prefix;
    for (const auto& part : path) {
        prefix /= part;
        struct stat st {};
        if (::lstat(prefix.c_str(), &st) != 0) return prefix.string() + ": " + std::strerror(errno);
        const bool is_last = prefix == path;
        if (S_ISLNK(st.st_mode)) {
            if (!owned_by_us_or_root(st))
                return prefix.string() + " is a symbolic link owned by another user (uid " + std::to_string(st.st_uid) + ")";
            had_link = true;
            continue;
        }
        if (!S_ISDIR(st.st_mode)) return prefix.string() + " is not a folder";
        const bool others_write = (st.st_mode & (S_IWGRP | S_IWOTH)) != 0;
        if (is_last) {
            if (st.st_uid != ::geteuid() && !(owner_may_be_root && st.st_uid == 0))
                return prefix.string() + " is owned by another user (uid " + std::to_string(st.st_uid) + ", mode " + octal_mode(st.st_mode) + ")";
            if (others_write) return prefix.string() + " is writable by other users (mode " + octal_mode(st.st_mode) + ")";
        } else {
            if (!owned_by_us_or_root(st))
                return prefix.string() + " (above it) is owned by another user (uid " + std::to_string(st.st_uid) + ", mode " +
                       octal_mode(st.st_mode) + ")";
            if (others_write && (st.st_mode & S_ISVTX) == 0)
                return prefix.string() + " (above it) is writable by other users (mode " + octal_mode(st.st_mode) + ", no sticky bit)";
        }
    }
    return {};
}

fs::path normal(const fs::path& dir) {
    fs::path path = fs::absolute(dir).lexically_normal();
    if (path.filename().empty() && path.has_parent_path() && path != path.root_path()) path = path.parent_path();  // "a/b/"
    return path;
}

}  // namespace

std::string unsafe_reason(const fs::path& dir, bool owner_may_be_root) {
    const fs::path path = normal(dir);
    bool had_link = false;
    if (std::string why = check_components(path, owner_may_be_root, had_link); !why.empty()) return why;
    if (!had_link) return {};
    // Through a link (ours or root's): the folder it leads to, by the same rule.
    std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr), &std::free);
    if (!real) return path.string() + ": " + std::strerror(errno);
    bool again = false;
    return check_components(fs::path(real.get()), owner_may_be_root, again);
}

std::string make_private_folder(const fs::path& dir) {
    const fs::path path = normal(dir);
    fs::path prefix;
    for (const auto& part : path) {
        prefix /= part;
        // 0700: a folder we create is ours alone from the start (no window with the umask's mode).
        if (::mkdir(prefix.c_str(), 0700) != 0 && errno != EEXIST) return "cannot create " + prefix.string() + ": " + std::strerror(errno);
    }
    if (std::string why = unsafe_reason(path); !why.empty()) throw UnsafeFolder(why);
    if (::access(path.c_str(), W_OK | X_OK) != 0) return "cannot write in " + path.string() + ": " + std::strerror(errno);
    return {};
}

}  // namespace secular::io
