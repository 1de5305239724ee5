#include "numeric/jit/compiled_system.h"

#include "numeric/jit/embedded.h"

#include "io/output_file.h"
#include "io/process.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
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

// A folder we can write in: the cache, or else a private folder in the temporary directory.
fs::path writable_root(const CompileOptions& options, std::vector<std::string>& notes) {
    const fs::path wanted = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
    std::string why;
    if (!wanted.empty()) {
        std::error_code ec;
        fs::create_directories(wanted, ec);
        if (!ec && access(wanted.c_str(), W_OK | X_OK) == 0) return wanted;
        why = ec ? ec.message() : std::string(std::strerror(errno));
    } else {
        why = "neither XDG_CACHE_HOME nor HOME is set";
    }
    const fs::path fallback = fs::temp_directory_path() / ("secular-cache-" + std::to_string(getuid()));
    std::error_code ec;
    fs::create_directories(fallback, ec);
    if (ec) throw CompileError("no folder for the compiled code: " + wanted.string() + " (" + why + ") nor " + fallback.string() + " (" + ec.message() + ")");
    notes.push_back("the cache folder " + (wanted.empty() ? std::string("(none)") : wanted.string()) + " is not usable (" + why +
                    "); compiled code is kept in " + fallback.string());
    return fallback;
}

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
    std::string text = spec.text;
    text += '\0';
    text += SECULAR_VERSION;
    text += '\0';
    text += jit::build_id;
    text += '\0';
    text += compiler_of(options);
    text += '\0';
    text += options.flags;
    return codegen::hash_text(text);
}

CompiledSystem CompiledSystem::load(const Spec& spec, const std::function<codegen::Model()>& model, const CompileOptions& options) {
    auto impl = std::make_shared<Impl>();
    const std::string key = cache_key(spec, options);
    const std::string stem = codegen::identifier(spec.name);
    const std::string folder = stem + "-" + key;
    const std::string library_name = "lib" + stem + ".so";
    // The read-only caches first (the build's own, for the specs it ships), then the user's.
    fs::path prebuilt;
    for (const auto& ro : options.read_only_caches) {
        std::error_code ec;
        if (!ro.empty() && fs::exists(ro / folder / library_name, ec)) {
            prebuilt = ro / folder / library_name;
            break;
        }
    }
    const fs::path root = prebuilt.empty() ? writable_root(options, impl->notes) : prebuilt.parent_path().parent_path();
    const fs::path dir = root / folder;
    const fs::path library = dir / library_name;
    impl->path = library;

    if (!prebuilt.empty()) {
        impl->notes.push_back("generated code of " + spec.name + " from the build's cache (" + library.string() + ")");
    } else if (!fs::exists(library)) {
        const auto start = std::chrono::steady_clock::now();
        codegen::Model m = model();
        m.spec_hash = codegen::hash_text(spec.text);
        codegen::Files files = codegen::emit(m);
        files.source += "\n// The entry points of a run-time compiled library (numeric/jit/compiled_system.h).\n"
                        "extern \"C\" __attribute__((visibility(\"default\"))) const secular::generated::GeneratedSystem* " +
                        std::string(entry_symbol) + "() { return &secular::generated::" + stem +
                        "::descriptor; }\n"
                        "extern \"C\" __attribute__((visibility(\"default\"))) const char* " +
                        std::string(build_id_symbol) + "() { return \"" + jit::build_id + "\"; }\n";
        // A private folder per attempt, renamed into place when complete: two runs compiling
        // the same spec at once, or an interrupted one, never leave a half-written library.
        std::error_code ec;
        std::string work_template = (root / (stem + "-" + key + ".tmp-XXXXXX")).string();
        if (mkdtemp(work_template.data()) == nullptr)
            throw CompileError("cannot create a folder in " + root.string() + ": " + std::strerror(errno));
        const fs::path work = work_template;
        struct Cleanup {
            fs::path path;
            ~Cleanup() {
                std::error_code ignored;
                if (!path.empty()) fs::remove_all(path, ignored);
            }
        } cleanup{work};
        for (std::size_t i = 0; i < jit::embedded_header_count; ++i)
            io::write_file(work / "include" / jit::embedded_headers[i].path, jit::embedded_headers[i].text);
        io::write_file(work / files.header_name, files.header);
        io::write_file(work / files.source_name, files.source);
        io::write_file(work / "spec.yaml", spec.text);
        std::vector<std::string> argv{compiler_of(options)};
        for (auto& w : split_words(options.flags)) argv.push_back(std::move(w));
        argv.insert(argv.end(), {"-I" + (work / "include").string(), "-I" + work.string(), "-o",
                                 (work / library.filename()).string(), (work / files.source_name).string()});
        run_compiler(argv);
        fs::rename(work, dir, ec);
        if (ec && !fs::exists(library)) throw CompileError("cannot move the compiled code into " + dir.string() + ": " + ec.message());
        impl->compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        impl->origin = CompiledOrigin::compiled;
        impl->notes.push_back("compiled the generated code of " + spec.name + " in " + format_seconds(impl->compile_seconds) + " (" +
                              library.string() + ")");
    } else {
        impl->notes.push_back("generated code of " + spec.name + " from the cache (" + library.string() + ")");
    }

    impl->library = std::make_unique<Library>();
    impl->library->handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (impl->library->handle == nullptr) {
        const char* why = dlerror();
        throw CompileError("cannot load " + library.string() + ": " + (why ? why : "unknown error") +
                           " (remove the folder to compile it again)");
    }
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

}  // namespace secular::numeric
