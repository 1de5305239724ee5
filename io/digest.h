// SHA-256 (OpenSSL's libcrypto, EVP): the cache key of compiled code, the stamp of the spec
// text it was generated from, and the check of a cached library before it is loaded.
// A cryptographic hash, so that two texts never share a key or a stamp (a 64-bit FNV-1a,
// used before, was collided on purpose in half a minute: two specs then shared a library).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace secular::io {

// 64 lower-case hex digits.
std::string sha256_hex(std::string_view data);

struct FileDigest {
    std::uintmax_t size = 0;
    std::string sha256;  // 64 hex digits
};

// The size and SHA-256 of a file's content; throws std::runtime_error (naming the file) when
// it cannot be read.
FileDigest digest_file(const std::filesystem::path& path);

}  // namespace secular::io
