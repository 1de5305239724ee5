// A folder that is the user's alone: where code that this process will load (dlopen) is kept
// (numeric/jit/'s cache). Anyone who can write there, or replace a folder above it, could put
// a library there that runs as us.
//
// The rule (OpenSSH's StrictModes, for a folder): the folder is a directory owned by us and
// writable by no one else; every folder above it is owned by us or by root and writable by no
// one else unless it has the sticky bit (as /tmp: then no one can rename or remove what is
// ours in it); a symbolic link on the way is owned by us or by root, and its target is checked
// by the same rule.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace secular::io {

// The folder (or one above it) could be changed by another user. The message names it, says
// why (owner, mode) and what to do.
class UnsafeFolder : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Why `dir` is not the user's alone ("" when it is); `dir` must exist. `owner_may_be_root`: a
// folder of root's (that no one else may write) will do as well, for reading only (the build's
// cache of a tool installed by root).
std::string unsafe_reason(const std::filesystem::path& dir, bool owner_may_be_root = false);

// Creates `dir` where missing (every missing component with mode 0700) and checks it: returns
// "" when it is ours alone and we can write in it, or why it cannot be used (cannot be created,
// not writable: a reason for a fallback); throws UnsafeFolder when it exists but others could
// change it (not a reason for a fallback: the user must know).
std::string make_private_folder(const std::filesystem::path& dir);

}  // namespace secular::io
