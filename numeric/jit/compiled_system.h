// The generated code of any spec, compiled at run time and loaded (dlopen), cached.
//
// symbolic/codegen/codegen.h writes the C++ of a spec's system (numeric/generated_registry.h's
// GeneratedSystem: full and slow flows, each with its DOP853 compiled against its inline
// right-hand side, the initial map, the reconstruction, the energy). CompiledSystem::load()
// compiles that source with the system's C++ compiler into a shared object and loads it.
//
// Cache. Libraries are kept under $XDG_CACHE_HOME/secular (or ~/.cache/secular), one folder
// per key: the SHA-256 of the spec's text, the tool's version, its build id (a hash of the
// generator's sources and of the headers the generated code includes), the compiler (the file
// PATH finds, and its `--version`) and its flags. So a second run reuses the library and an
// edited spec, a rebuilt tool or another compiler compiles anew. The folder must be the user's
// alone (io/private_folder.h: ours, writable by no one else, nor anything above it): one that
// another user could change is refused (CompileError), never used. A cache folder that cannot
// be created or written falls back to $TMPDIR/secular-cache-<uid>, with a note, under the same
// rule. Beside each library its record (size, SHA-256), written when it was compiled and
// checked before every dlopen: a library cut short or changed is compiled again (with a note),
// never loaded. The loaded library is checked against the spec (its stamp: the SHA-256 of the
// very text it was generated from, and the build id) before it is used; a mismatch is an
// error, never a result.
//
// The library needs nothing of the tool's: the headers it includes are header-only
// (the DOP853 stepper, its argument checks, IntegrationError), so it loads into any program
// linking secular_numeric.
#pragma once

#include "numeric/generated_registry.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/spec/spec.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace secular::numeric {

// The build's own cache (SECULAR_PREBUILT_CACHE, set by the build), or none.
std::vector<std::filesystem::path> default_read_only_caches();

struct CompileOptions {
    std::filesystem::path cache_dir;  // empty: default_cache_dir()
    std::string compiler;             // empty: $SECULAR_CXX, else the compiler that built the tool
    // Hidden visibility and no STB_GNU_UNIQUE: the generated inline variables (the descriptor,
    // its flows) stay the library's own, so two versions of one spec's code (the same names)
    // can be loaded side by side without one resolving to the other's.
    std::string flags = "-std=c++20 -O3 -fPIC -shared -fvisibility=hidden -fno-gnu-unique";
    // Searched first, never written: the build's cache of the specs it ships (derivations/,
    // compiled at build time by the same code, study/precompile.cpp), when it exists.
    std::vector<std::filesystem::path> read_only_caches = default_read_only_caches();
};

enum class CompiledOrigin { cache, compiled };

// A failure of the run-time compilation (no compiler, a compiler error): exit status 3 in
// the CLI, with the compiler's last lines.
class CompileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class CompiledSystem {
public:
    // The system of `spec`, from the cache or compiled now. `model` builds the code model
    // (codegen::build_model on the spec's derivation); it is called only when the cache has
    // no library for this spec. Throws CompileError, or whatever `model` throws.
    static CompiledSystem load(const Spec& spec, const std::function<codegen::Model()>& model,
                               const CompileOptions& options = {});

    [[nodiscard]] const generated::GeneratedSystem& system() const;
    [[nodiscard]] CompiledOrigin origin() const;
    [[nodiscard]] const std::filesystem::path& library() const;
    // Things the user should know: the cache fell back to the temporary directory, and
    // where the library came from ("compiled ... in 3.1 s", "from the cache ...").
    [[nodiscard]] const std::vector<std::string>& notes() const;
    [[nodiscard]] double compile_seconds() const;  // 0 when taken from the cache

    struct Impl;

private:
    std::shared_ptr<const Impl> impl_;  // keeps the library loaded while copies live
};

// A user's own right-hand sides (`secular compare --handwritten FILE.cpp`), compiled and cached
// as the generated code is: the same compiler and flags, the same private cache folder (one
// folder per key: the SHA-256 of the file's text, the tool's version and build id, the compiler
// and the flags), the same record checked before every dlopen, the same interruptible compiler.
// The file's text is read once and compiled from a copy, so that what is compiled is what the
// key names; the compiler's messages are given with the file's own path. A header forced in
// front of it (-include) declares the two entry points with C linkage and default visibility:
//   void secular_full_rhs(double t, const double* y, double* dydt, const double* p);
//   void secular_slow_rhs(double T, const double* z, double* dz, const double* p);
// so that a definition with another signature is a compiler error, not a crash, and a
// definition without `extern "C"` still takes C linkage. The file stands alone: it may include
// standard headers, not its own (they would not be part of the key, and a changed header would
// go unnoticed).
//
// Errors: a file that cannot be read, that the compiler refuses (its first errors quoted), or
// that defines neither function is an InputError (exit 2); no compiler, a cache folder others
// can change, a damaged library are CompileError (exit 3).
class CompiledHandwritten {
public:
    using Function = void (*)(double time, const double* state, double* rate, const double* p);
    static CompiledHandwritten load(const std::filesystem::path& source, const CompileOptions& options = {});

    [[nodiscard]] Function full_rhs() const;  // nullptr when the file does not define it
    [[nodiscard]] Function slow_rhs() const;
    [[nodiscard]] const std::filesystem::path& source() const;
    [[nodiscard]] const std::string& source_sha256() const;
    [[nodiscard]] const std::filesystem::path& library() const;
    [[nodiscard]] CompiledOrigin origin() const;
    [[nodiscard]] const std::vector<std::string>& notes() const;
    [[nodiscard]] double compile_seconds() const;

    struct Impl;

private:
    std::shared_ptr<const Impl> impl_;  // keeps the library loaded while copies live
};

// $XDG_CACHE_HOME/secular, or $HOME/.cache/secular, or "" when neither is set.
std::filesystem::path default_cache_dir();

// The cache key of a spec under these options (SHA-256, 64 hex digits).
std::string cache_key(const Spec& spec, const CompileOptions& options);

// Writes the record of a library beside it (the key it was compiled for, its size and SHA-256;
// the SHA-256 of the source it was compiled from, for the curious), atomically.
void record_library(const std::filesystem::path& library, const std::string& key, const std::string& source_sha256 = "");

// "" when the library matches the record beside it and the record is for `key`, else what is
// wrong (no record, another key, its size, its hash).
std::string library_mismatch(const std::filesystem::path& library, const std::string& key);

}  // namespace secular::numeric
