#include "numeric/jit/compiled_system.h"

#include "numeric/jit/embedded.h"

#include "io/digest.h"
#include "io/output_file.h"
#include "io/private_folder.h"
#include "io/process.h"
#include "symbolic/codegen/codegen.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <system_error>

namespace secular::numeric {

namespace fs = std::filesystem;

#ifndef SECULAR_VERSION
#define SECULAR_VERSION "0.1.0"
#endif
#ifndef SECULAR_DEFAULT_CXX
#define SECULAR_DEFAULT_CXX "c++"
#endif

namespace {

// The entry point every run-time compiled library exports; `v1` is the layout of
// generated_registry.h at the time of writing (the build id covers later changes).
constexpr const char* entry_symbol = "secular_generated_system_v1";
constexpr const char* build_id_symbol = "secular_generated_build_id_v1";

struct Library {
    void* handle = nullptr;
    ~Library() {
        if (handle != nullptr) dlclose(handle);
    }
};

std::string compiler_of(const CompileOptions& options) {
    if (!options.compiler.empty()) return options.compiler;
    if (const char* env = std::getenv("SECULAR_CXX"); env != nullptr && *env != '\0') return env;
    return SECULAR_DEFAULT_CXX;
}

std::vector<std::string> split_words(const std::string& text) {
    std::vector<std::string> words;
    std::istringstream is(text);
    for (std::string w; is >> w;) words.push_back(w);
    return words;
}

// The spec's name as it appears in file names, cut to 40 characters: the folder
// <stem>-<64 hex digits> (and its ".tmp-XXXXXX" while compiled) and the library lib<stem>.so
// stay far below the 255 bytes of a file name whatever the name (the key tells specs apart).
constexpr std::size_t max_stem = 40;

std::string file_stem(const Spec& spec) {
    std::string stem = codegen::identifier(spec.name);
    if (stem.size() > max_stem) stem.resize(max_stem);
    return stem;
}

// A folder of ours alone that we can write in (io/private_folder.h): the cache, or else
// $TMPDIR/secular-cache-<uid>. Either one, when another user could change it, is refused
// (CompileError, exit 3) rather than used: a library there would run as us.
fs::path writable_root(const CompileOptions& options, std::vector<std::string>& notes) {
    const fs::path wanted = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
    const std::string fix = "set XDG_CACHE_HOME to a folder that is yours alone (mode 0700), or correct the folder's owner and mode";
    std::string why;
    if (!wanted.empty()) {
        try {
            why = io::make_private_folder(wanted);
        } catch (const io::UnsafeFolder& e) {
            throw CompileError("the cache folder " + wanted.string() + " is not yours alone: " + e.what() +
                               "; another user could put code there that secular would run as you. Not used: " + fix);
        }
        if (why.empty()) return wanted;
    } else {
        why = "neither XDG_CACHE_HOME nor HOME is set";
    }
    const fs::path fallback = fs::temp_directory_path() / ("secular-cache-" + std::to_string(::geteuid()));
    std::string fallback_why;
    try {
        fallback_why = io::make_private_folder(fallback);
    } catch (const io::UnsafeFolder& e) {
        throw CompileError("the cache folder " + (wanted.empty() ? std::string("(none)") : wanted.string()) + " is not usable (" + why +
                           ") and the fallback " + fallback.string() + " is not yours alone: " + e.what() +
                           "; another user may have made it to have you run their code. Not used: remove it, or " + fix);
    }
    if (!fallback_why.empty())
        throw CompileError("no folder for the compiled code: " + wanted.string() + " (" + why + ") nor " + fallback.string() + " (" +
                           fallback_why + ")");
    notes.push_back("the cache folder " + (wanted.empty() ? std::string("(none)") : wanted.string()) + " is not usable (" + why +
                    "); compiled code is kept in " + fallback.string());
    return fallback;
}

// Where PATH finds `program` (as posix_spawnp would), links resolved; `program` itself when
// it is not found (the compilation then says so).
std::string resolved_program(const std::string& program) {
    auto real = [](const fs::path& p) -> std::string {
        std::error_code ec;
        const fs::path r = fs::canonical(p, ec);
        return ec ? std::string() : r.string();
    };
    if (program.find('/') != std::string::npos) {
        const std::string r = real(program);
        return r.empty() ? program : r;
    }
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
        if (::access(candidate.c_str(), X_OK) == 0) {
            const std::string r = real(candidate);
            if (!r.empty()) return r;
        }
    }
    return program;
}

// The compiler as the key sees it: the file PATH finds and what it says of itself
// (`--version`), so that an upgraded or another compiler compiles anew. Asked once per process
// and compiler (a g++ driver takes some 10 ms to answer): a cache of facts that do not change
// while we run, behind a mutex for the threads of a grid command or of Python.
std::string compiler_identity(const std::string& compiler) {
    static std::mutex mutex;
    static std::map<std::string, std::string> known;
    const std::lock_guard lock(mutex);
    if (const auto it = known.find(compiler); it != known.end()) return it->second;
    std::string id = resolved_program(compiler);
    id += '\0';
    if (const io::ProcessResult r = io::run_process({compiler, "--version"}); r.succeeded()) id += r.output;
    known.emplace(compiler, id);
    return id;
}

// The record beside each library: its size and SHA-256, written when it was compiled and
// checked before every dlopen, so that a library cut short (a crash, a full disk, a copy cut
// short) or with bytes changed is compiled again instead of crashing the process (SIGBUS,
// SIGSEGV) or running changed code.
constexpr const char* manifest_name = "library.manifest";
constexpr const char* manifest_header = "secular compiled library 1";

}  // namespace

void record_library(const fs::path& library, const std::string& key, const std::string& source_sha256) {
    const io::FileDigest d = io::digest_file(library);
    std::ostringstream os;
    os << manifest_header << "\nkey " << key << "\nlibrary " << library.filename().string() << "\nsize " << d.size << "\nsha256 " << d.sha256 << "\n";
    if (!source_sha256.empty()) os << "source_sha256 " << source_sha256 << "\n";
    io::write_file(library.parent_path() / manifest_name, os.str());  // atomic: complete or absent
}

std::string library_mismatch(const fs::path& library, const std::string& key) {
    std::ifstream in(library.parent_path() / manifest_name);
    if (!in) return "no record of its size and SHA-256 beside it";
    std::string line;
    std::getline(in, line);
    if (line != manifest_header) return "its record beside it is not one this version writes";
    std::string recorded_key, name, hash;
    std::uintmax_t size = 0;
    bool has_size = false;
    for (std::string field; in >> field;) {
        if (field == "key") in >> recorded_key;
        else if (field == "library") in >> name;
        else if (field == "size") has_size = static_cast<bool>(in >> size);
        else if (field == "sha256") in >> hash;
        else std::getline(in, line);
    }
    if (name != library.filename().string() || !has_size || hash.size() != 64) return "its record beside it is incomplete";
    // A library (and its record) copied from another key's folder: another spec's code.
    if (recorded_key != key) return "it was compiled for another key (" + recorded_key + ")";
    std::error_code ec;
    const auto actual_size = fs::file_size(library, ec);
    if (ec) return "cannot read it: " + ec.message();
    if (actual_size != size) return std::to_string(actual_size) + " bytes where " + std::to_string(size) + " were written";
    io::FileDigest d;
    try {
        d = io::digest_file(library);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    if (d.sha256 != hash) return "its SHA-256 is not the one recorded when it was compiled (its bytes were changed)";
    return {};
}

namespace {

// The last `n` lines of a compiler's log, for the error message.
std::string tail_lines(const std::string& text, int n) {
    std::size_t pos = text.size();
    for (int i = 0; i <= n && pos > 0; ++i) {
        pos = text.rfind('\n', pos - 1);
        if (pos == std::string::npos) return text;
    }
    return text.substr(pos + 1);
}

// Runs the compiler (io/process.h: no shell, stopped on SIGINT or SIGTERM, which then
// unwinds through the Cleanup of the work folder).
void run_compiler(const std::vector<std::string>& argv) {
    const io::ProcessResult r = io::run_process(argv);
    if (r.spawn_error != 0) {
        throw CompileError("cannot run the C++ compiler '" + argv[0] + "': " + std::strerror(r.spawn_error) +
                           " (install g++, or name a compiler in SECULAR_CXX)");
    }
    if (!r.succeeded()) throw CompileError("the C++ compiler failed (" + r.describe() + "):\n" + tail_lines(r.output, 12));
}

std::string format_seconds(double s) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << s << " s";
    return os.str();
}

}  // namespace

struct CompiledSystem::Impl {
    std::unique_ptr<Library> library;
    const generated::GeneratedSystem* system = nullptr;
    CompiledOrigin origin = CompiledOrigin::cache;
    fs::path path;
    std::vector<std::string> notes;
    double compile_seconds = 0;
};

std::vector<fs::path> default_read_only_caches() {
#ifdef SECULAR_PREBUILT_CACHE
    return {fs::path(SECULAR_PREBUILT_CACHE)};
#else
    return {};
#endif
}

fs::path default_cache_dir() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/') return fs::path(xdg) / "secular";
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') return fs::path(home) / ".cache" / "secular";
    return {};
}

std::string cache_key(const Spec& spec, const CompileOptions& options) {
    // SHA-256 of everything the library depends on. The generated source is a function of the
    // spec's text and of the generator (the build id hashes its sources and the headers the code
    // includes), so the key names the source without deriving it: a cache hit derives nothing.
    std::string text = "secular compiled code key 2";
    for (const std::string& part : {spec.text, std::string(SECULAR_VERSION), std::string(jit::build_id),
                                    compiler_identity(compiler_of(options)), options.flags}) {
        text += '\0';
        text += std::to_string(part.size());  // lengths: no two sets of parts give one text
        text += ':';
        text += part;
    }
    return io::sha256_hex(text);
}

namespace {

// The name of a new folder beside `path` (mkdtemp): the work folder of a compilation.
fs::path make_work_folder(const fs::path& root, const std::string& name) {
    std::string work_template = (root / (name + ".tmp-XXXXXX")).string();
    if (mkdtemp(work_template.data()) == nullptr) throw CompileError("cannot create a folder in " + root.string() + ": " + std::strerror(errno));
    return work_template;
}

// The work folder of one compilation, removed unless it was renamed into place (release()).
class WorkFolder {
public:
    explicit WorkFolder(fs::path path) : path_(std::move(path)) {}
    WorkFolder(const WorkFolder&) = delete;
    WorkFolder& operator=(const WorkFolder&) = delete;
    ~WorkFolder() {
        std::error_code ignored;
        if (!path_.empty()) fs::remove_all(path_, ignored);
    }
    [[nodiscard]] const fs::path& path() const { return path_; }
    void release() { path_.clear(); }

private:
    fs::path path_;
};

// True when the cache folder `dir` holds a library that matches its record; a damaged one is
// noted (it is compiled again).
bool cached_library(const fs::path& dir, const fs::path& library, const std::string& key, std::vector<std::string>& notes) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) return false;
    if (const std::string why = library_mismatch(library, key); !why.empty()) {
        notes.push_back("the cached library " + library.string() + " is damaged (" + why + "): compiling it again");
        return false;
    }
    return true;
}

// Renames the complete work folder into place as `dir`, then checks the library there as a
// cached one is checked: what is loaded is what the record describes.
void publish_folder(WorkFolder& work, const fs::path& dir, const fs::path& library, const std::string& key) {
    if (::rename(work.path().c_str(), dir.c_str()) != 0) {
        const int error = errno;
        // Another run put a folder there first (ENOTEMPTY, EEXIST): theirs when it is sound,
        // else (the damaged one we found) exchanged with ours in one step, so that the folder is
        // never missing for a run that reads it meanwhile; what was there goes with the work folder.
        if (error != ENOTEMPTY && error != EEXIST)
            throw CompileError("cannot move the compiled code into " + dir.string() + ": " + std::strerror(error));
        if (!library_mismatch(library, key).empty() && ::renameat2(AT_FDCWD, work.path().c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) != 0)
            throw CompileError("cannot move the compiled code into " + dir.string() + ": " + std::strerror(errno));
    } else {
        work.release();
    }
    if (const std::string why = library_mismatch(library, key); !why.empty())
        throw CompileError("the library just compiled, " + library.string() + ", does not match its record: " + why);
}

// dlopen, with the reason when it fails.
std::unique_ptr<Library> open_library(const fs::path& library) {
    auto out = std::make_unique<Library>();
    out->handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (out->handle == nullptr) {
        const char* why = dlerror();
        throw CompileError("cannot load " + library.string() + ": " + (why ? why : "unknown error") + " (remove the folder to compile it again)");
    }
    return out;
}

}  // namespace

CompiledSystem CompiledSystem::load(const Spec& spec, const std::function<codegen::Model()>& model, const CompileOptions& options) {
    auto impl = std::make_shared<Impl>();
    const std::string key = cache_key(spec, options);
    const std::string stem = file_stem(spec);
    const std::string folder = stem + "-" + key;
    const std::string library_name = "lib" + stem + ".so";
    // The read-only caches first (the build's own, for the specs it ships), then the user's;
    // a read-only cache that others could change, or a library there that does not match its
    // record, is passed over (the code is then compiled into the user's cache).
    fs::path library;
    for (const auto& ro : options.read_only_caches) {
        std::error_code ec;
        const fs::path candidate = ro / folder / library_name;
        if (ro.empty() || !fs::exists(candidate, ec)) continue;
        if (const std::string why = io::unsafe_reason(ro, true); !why.empty()) {
            impl->notes.push_back("the build's cache " + ro.string() + " is not used: " + why);
            continue;
        }
        if (const std::string why = library_mismatch(candidate, key); !why.empty()) {
            impl->notes.push_back("the build's library " + candidate.string() + " is not used: " + why);
            continue;
        }
        library = candidate;
        impl->notes.push_back("generated code of " + spec.name + " from the build's cache (" + library.string() + ")");
        break;
    }

    if (library.empty()) {
        const fs::path root = writable_root(options, impl->notes);
        const fs::path dir = root / folder;
        library = dir / library_name;
        if (cached_library(dir, library, key, impl->notes)) {
            impl->notes.push_back("generated code of " + spec.name + " from the cache (" + library.string() + ")");
        } else {
            const auto start = std::chrono::steady_clock::now();
            codegen::Model m = model();
            m.spec_hash = codegen::hash_text(spec.text);
            // The files keep a fixed short name: the spec's may be long (the namespace keeps it).
            codegen::Files files = codegen::emit(m, "system");
            files.source += "\n// The entry points of a run-time compiled library (numeric/jit/compiled_system.h).\n"
                            "extern \"C\" __attribute__((visibility(\"default\"))) const secular::generated::GeneratedSystem* " +
                            std::string(entry_symbol) + "() { return &secular::generated::" + codegen::identifier(spec.name) +
                            "::descriptor; }\n"
                            "extern \"C\" __attribute__((visibility(\"default\"))) const char* " +
                            std::string(build_id_symbol) + "() { return \"" + jit::build_id + "\"; }\n";
            // A private folder per attempt, renamed into place when complete (with the record of
            // the library inside): two runs compiling the same spec at once, or an interrupted
            // one, never leave a half-written library.
            WorkFolder work_folder(make_work_folder(root, folder));
            const fs::path& work = work_folder.path();
            for (std::size_t i = 0; i < jit::embedded_header_count; ++i)
                io::write_file(work / "include" / jit::embedded_headers[i].path, jit::embedded_headers[i].text);
            io::write_file(work / files.header_name, files.header);
            io::write_file(work / files.source_name, files.source);
            io::write_file(work / "spec.yaml", spec.text);
            std::vector<std::string> argv{compiler_of(options)};
            for (auto& w : split_words(options.flags)) argv.push_back(std::move(w));
            argv.insert(argv.end(), {"-I" + (work / "include").string(), "-I" + work.string(), "-o",
                                     (work / library_name).string(), (work / files.source_name).string()});
            run_compiler(argv);
            record_library(work / library_name, key, io::sha256_hex(files.header + '\0' + files.source));
            publish_folder(work_folder, dir, library, key);
            impl->compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            impl->origin = CompiledOrigin::compiled;
            impl->notes.push_back("compiled the generated code of " + spec.name + " in " + format_seconds(impl->compile_seconds) + " (" +
                                  library.string() + ")");
        }
    }
    impl->path = library;
    impl->library = open_library(library);
    using Entry = const generated::GeneratedSystem* (*)();
    using BuildId = const char* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(impl->library->handle, entry_symbol));
    auto id = reinterpret_cast<BuildId>(dlsym(impl->library->handle, build_id_symbol));
    if (entry == nullptr || id == nullptr) throw CompileError(library.string() + " is not a library compiled by secular");
    // The stamp: the library must have been generated by this build from this very text.
    if (std::string(id()) != jit::build_id)
        throw CompileError(library.string() + " was compiled by another build of secular (" + id() + ", this is " + jit::build_id + ")");
    impl->system = entry();
    if (impl->system == nullptr || impl->system->spec_hash != codegen::hash_text(spec.text))
        throw CompileError(library.string() + " was generated from another text of " + spec.file + "; remove it to compile again");
    CompiledSystem out;
    out.impl_ = std::move(impl);
    return out;
}

const generated::GeneratedSystem& CompiledSystem::system() const { return *impl_->system; }
CompiledOrigin CompiledSystem::origin() const { return impl_->origin; }
const fs::path& CompiledSystem::library() const { return impl_->path; }
const std::vector<std::string>& CompiledSystem::notes() const { return impl_->notes; }
double CompiledSystem::compile_seconds() const { return impl_->compile_seconds; }

// ---- A user's hand-written right-hand sides (compiled_system.h: CompiledHandwritten). ----

namespace {

constexpr const char* full_rhs_symbol = "secular_full_rhs";
constexpr const char* slow_rhs_symbol = "secular_slow_rhs";
constexpr const char* handwritten_stamp_symbol = "secular_handwritten_source_sha256_v1";

// Forced in front of the user's file: the signatures design.md fixes, with C linkage and
// default visibility (the flags hide everything else), and the stamp of the text compiled.
std::string entry_header(const std::string& source_sha256) {
    return "// secular compare --handwritten: the entry points of a user's file (numeric/jit/compiled_system.h).\n"
           "extern \"C\" {\n"
           "__attribute__((visibility(\"default\"))) void secular_full_rhs(double t, const double* y, double* dydt, const double* p);\n"
           "__attribute__((visibility(\"default\"))) void secular_slow_rhs(double T, const double* z, double* dz, const double* p);\n"
           "__attribute__((visibility(\"default\"))) const char* secular_handwritten_source_sha256_v1() { return \"" +
           source_sha256 + "\"; }\n}\n";
}

// The first `n` lines of a compiler's log (its first errors come first).
std::string head_lines(const std::string& text, int n) {
    std::size_t pos = 0;
    for (int i = 0; i < n; ++i) {
        pos = text.find('\n', pos);
        if (pos == std::string::npos) return text;
        ++pos;
    }
    return text.substr(0, pos) + "...\n";
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    if (from.empty()) return text;
    for (std::size_t pos = text.find(from); pos != std::string::npos; pos = text.find(from, pos + to.size())) text.replace(pos, from.size(), to);
    return text;
}

}  // namespace

struct CompiledHandwritten::Impl {
    std::unique_ptr<Library> library;
    Function full = nullptr;
    Function slow = nullptr;
    fs::path source, path;
    std::string source_sha256;
    CompiledOrigin origin = CompiledOrigin::cache;
    std::vector<std::string> notes;
    double compile_seconds = 0;
};

CompiledHandwritten CompiledHandwritten::load(const fs::path& source, const CompileOptions& options) {
    auto impl = std::make_shared<Impl>();
    impl->source = source;
    const SourceLocation where{source.string(), 0, 0};
    std::error_code ec;
    if (fs::is_directory(source, ec)) throw InputError(where, "is a folder, not a C++ file");
    std::string text;
    {
        std::ifstream in(source, std::ios::binary);
        if (!in) throw InputError(where, "cannot read the hand-written file: " + std::string(std::strerror(errno)));
        std::ostringstream os;
        os << in.rdbuf();
        if (in.bad()) throw InputError(where, "cannot read the hand-written file");
        text = os.str();
    }
    impl->source_sha256 = io::sha256_hex(text);

    std::string key_text = "secular handwritten code key 1";
    for (const std::string& part : {text, std::string(SECULAR_VERSION), std::string(jit::build_id), compiler_identity(compiler_of(options)),
                                    options.flags}) {
        key_text += '\0';
        key_text += std::to_string(part.size());
        key_text += ':';
        key_text += part;
    }
    const std::string key = io::sha256_hex(key_text);
    std::string stem = codegen::identifier(source.stem().string());
    if (stem.size() > max_stem) stem.resize(max_stem);
    const std::string folder = "handwritten-" + stem + "-" + key;
    const std::string library_name = "libhandwritten.so";

    const fs::path root = writable_root(options, impl->notes);
    const fs::path dir = root / folder;
    const fs::path library = dir / library_name;
    if (cached_library(dir, library, key, impl->notes)) {
        impl->notes.push_back("the hand-written code of " + source.string() + " from the cache (" + library.string() + ")");
    } else {
        const auto start = std::chrono::steady_clock::now();
        WorkFolder work_folder(make_work_folder(root, folder));
        const fs::path& work = work_folder.path();
        // A copy of the very text hashed, under the file's own name (its messages read alike).
        const std::string copy_name = source.filename().string();
        const fs::path copy = work / (copy_name.empty() ? std::string("handwritten.cpp") : copy_name);
        io::write_file(copy, text);
        io::write_file(work / "secular_handwritten_entry.h", entry_header(impl->source_sha256));
        std::vector<std::string> argv{compiler_of(options)};
        for (auto& w : split_words(options.flags)) argv.push_back(std::move(w));
        // Paths absolute: none begins with '-' (the compiler would read an option); no shell.
        argv.insert(argv.end(), {"-include", fs::absolute(work / "secular_handwritten_entry.h").string(), "-o",
                                 fs::absolute(work / library_name).string(), "-x", "c++", fs::absolute(copy).string()});
        const io::ProcessResult r = io::run_process(argv);
        if (r.spawn_error != 0) {
            throw CompileError("cannot run the C++ compiler '" + argv[0] + "': " + std::strerror(r.spawn_error) +
                               " (install g++, or name a compiler in SECULAR_CXX)");
        }
        if (!r.succeeded()) {
            const std::string log = replace_all(replace_all(r.output, fs::absolute(copy).string(), source.string()),
                                                fs::absolute(work / "secular_handwritten_entry.h").string(), "<secular's declarations>");
            throw InputError(where, "the C++ compiler refused the hand-written file (" + r.describe() + "); its first messages:\n" +
                                        head_lines(log, 20));
        }
        record_library(work / library_name, key, impl->source_sha256);
        publish_folder(work_folder, dir, library, key);
        impl->compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        impl->origin = CompiledOrigin::compiled;
        impl->notes.push_back("compiled the hand-written code of " + source.string() + " in " + format_seconds(impl->compile_seconds) + " (" +
                              library.string() + ")");
    }
    impl->path = library;
    impl->library = open_library(library);
    using Stamp = const char* (*)();
    auto stamp = reinterpret_cast<Stamp>(dlsym(impl->library->handle, handwritten_stamp_symbol));
    if (stamp == nullptr || std::string(stamp()) != impl->source_sha256)
        throw CompileError(library.string() + " was not compiled from this text of " + source.string() + "; remove it to compile again");
    impl->full = reinterpret_cast<Function>(dlsym(impl->library->handle, full_rhs_symbol));
    impl->slow = reinterpret_cast<Function>(dlsym(impl->library->handle, slow_rhs_symbol));
    if (impl->full == nullptr && impl->slow == nullptr)
        throw InputError(where, "defines neither secular_full_rhs nor secular_slow_rhs (the functions compared, with C linkage: "
                                "extern \"C\" void secular_full_rhs(double t, const double* y, double* dydt, const double* p) and/or "
                                "extern \"C\" void secular_slow_rhs(double T, const double* z, double* dz, const double* p))");
    CompiledHandwritten out;
    out.impl_ = std::move(impl);
    return out;
}

CompiledHandwritten::Function CompiledHandwritten::full_rhs() const { return impl_->full; }
CompiledHandwritten::Function CompiledHandwritten::slow_rhs() const { return impl_->slow; }
const fs::path& CompiledHandwritten::source() const { return impl_->source; }
const std::string& CompiledHandwritten::source_sha256() const { return impl_->source_sha256; }
const fs::path& CompiledHandwritten::library() const { return impl_->path; }
CompiledOrigin CompiledHandwritten::origin() const { return impl_->origin; }
const std::vector<std::string>& CompiledHandwritten::notes() const { return impl_->notes; }
double CompiledHandwritten::compile_seconds() const { return impl_->compile_seconds; }

}  // namespace secular::numeric
