// The cache of compiled code (numeric/jit/) as something we load and run: the user's alone,
// exactly keyed, checked before every dlopen (issue 21, part 4; reproducers N4, N5, N6, N9).
#include "numeric/jit/compiled_system.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include "shell.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using secular::numeric::CompiledOrigin;
using secular::numeric::CompiledSystem;
using secular::numeric::CompileError;
using secular::numeric::CompileOptions;
using secular::test::quoted;
using secular::test::slurp;

const fs::path source_dir = SECULAR_SOURCE_DIR;

fs::path scratch(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / ("secular_test_trust_cache_" + std::string(info->name()) + "_" + purpose);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Van der Pol with a certify section (tests/specs/textbook/van_der_pol.yaml), its title made
// unique so that no cache of another test holds its library.
std::string van_der_pol(const std::string& title) {
    return "name: van_der_pol\n"
           "title: " + title + "\n"
           "parameters: []\n"
           "equations:\n"
           "  u: \"-u + eps*(1 - u^2)*diff(u,t)\"\n"
           "expansion:\n"
           "  u: \"u0 + eps*u1\"\n"
           "timescales: [T0, T1]\n"
           "leading:\n"
           "  u0: {oscillator: 1, amplitude: A}\n"
           "certify:\n"
           "  parameters: {}\n"
           "  initial:\n"
           "    u: {value: 0.4, rate: 0}\n"
           "  eps: [0.1, 0.05, 0.025]\n"
           "  horizon: 6\n";
}

void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

struct CliRun {
    int status = -1;
    std::string out;
    std::string err;
};

// `env ENV secular ARGS`, stderr apart.
CliRun secular(const std::string& env, const std::string& args, const fs::path& work) {
    const fs::path err = work / "stderr.txt";
    const auto shell = secular::test::run_shell("cd " + quoted(work.string()) + " && env " + env + " " + quoted(SECULAR_EXE) + " " + args +
                                                " 2>" + quoted(err.string()));
    return {shell.status, shell.out, slurp(err)};
}

bool contains(const std::string& haystack, const std::string& needle) { return haystack.find(needle) != std::string::npos; }

CompiledSystem load(const secular::Spec& spec, const CompileOptions& options) {
    return CompiledSystem::load(spec, [&] { return secular::codegen::build_model(spec, secular::derive(spec)); }, options);
}

CompileOptions private_cache(const fs::path& dir) {
    CompileOptions options;
    options.cache_dir = dir;
    options.read_only_caches.clear();
    return options;
}

// u'' at (u, u') = (0.5, 0.3), eps = 0.1, from the loaded library's full flow.
double acceleration(const CompiledSystem& c) {
    const double x[2] = {0.5, 0.3};
    double dx[2] = {0, 0};
    const double p[1] = {0.1};
    c.system().full().rhs(0.0, x, dx, p);
    return dx[1];
}

// The stamp and cache key before issue 21: FNV-1a 64 of the text.
std::uint64_t fnv1a(const std::string& text) {
    std::uint64_t h = 14695981039346656037ULL;
    for (const unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

// N5. cache_fnv_collision_{a,b}.yaml: van der Pol with (1 - u^2) and with (1 - 4*u^2), each
// ending in a comment found by the reproducer's collision search (fnvcol.c, 10^10 evaluations)
// so that both texts have one FNV-1a 64 hash, 679bb406f0aaf176 (every byte counts, comments
// included). With that hash as key and stamp, the old build certified B on A's library after A
// ran (max|q| 1.95, A's limit cycle, in place of B's 0.99).
TEST(TrustCache, N5_TwoTextsWithOneOldHashGetTwoKeysTwoStampsAndTheirOwnCode) {
    const std::string text_a = slurp(source_dir / "tests/specs/trust/cache_fnv_collision_a.yaml");
    const std::string text_b = slurp(source_dir / "tests/specs/trust/cache_fnv_collision_b.yaml");
    ASSERT_NE(text_a, text_b);
    EXPECT_EQ(fnv1a(text_a), fnv1a(text_b)) << "the fixture's texts no longer collide under the old hash";

    const secular::Spec a = secular::parse_spec(text_a, "a.yaml");
    const secular::Spec b = secular::parse_spec(text_b, "b.yaml");
    const fs::path cache = scratch("cache") / "secular";
    const CompileOptions options = private_cache(cache);
    EXPECT_NE(secular::numeric::cache_key(a, options), secular::numeric::cache_key(b, options));
    EXPECT_NE(secular::codegen::hash_text(text_a), secular::codegen::hash_text(text_b));
    EXPECT_EQ(secular::numeric::cache_key(a, options).size(), 64U);

    // B after A in one cache: compiled for itself, its own equations.
    const CompiledSystem la = load(a, options);
    const CompiledSystem lb = load(b, options);
    EXPECT_EQ(lb.origin(), CompiledOrigin::compiled);
    EXPECT_NE(la.library(), lb.library());
    EXPECT_NEAR(acceleration(la), -0.5 + 0.1 * (1 - 0.25) * 0.3, 1e-15);
    EXPECT_NEAR(acceleration(lb), -0.5 + 0.1 * (1 - 4 * 0.25) * 0.3, 1e-15);
}

// A library with its record copied into another key's folder (a record that does not match
// the key) is not loaded but compiled again; one whose record is forged for the key is loaded
// and then refused by its stamp (the text it was generated from), never integrated.
TEST(TrustCache, N5_ALibraryRecordedForAnotherKeyIsCompiledAgainAForgedRecordIsRefusedByTheStamp) {
    const fs::path cache = scratch("cache") / "secular";
    const CompileOptions options = private_cache(cache);
    const secular::Spec original = secular::parse_spec(van_der_pol("trust N5 original"), "vdp.yaml");
    const secular::Spec edited = secular::parse_spec(van_der_pol("trust N5 edited"), "vdp.yaml");
    const fs::path library = load(original, options).library();
    const fs::path other = cache / ("van_der_pol-" + secular::numeric::cache_key(edited, options));
    fs::create_directories(other);
    fs::copy_file(library, other / library.filename());
    fs::copy_file(library.parent_path() / "library.manifest", other / "library.manifest");
    {
        const CompiledSystem rebuilt = load(edited, options);
        EXPECT_EQ(rebuilt.origin(), CompiledOrigin::compiled);
        EXPECT_EQ(rebuilt.library(), other / library.filename());
        EXPECT_EQ(rebuilt.system().spec_hash, secular::codegen::hash_text(edited.text));
    }  // unloaded before its file is written over (a loaded library changed in place faults)
    fs::copy_file(library, other / library.filename(), fs::copy_options::overwrite_existing);
    secular::numeric::record_library(other / library.filename(), secular::numeric::cache_key(edited, options));
    try {
        (void)load(edited, options);
        FAIL() << "a library generated from another text was loaded";
    } catch (const CompileError& e) {
        EXPECT_TRUE(contains(e.what(), "another text")) << e.what();
    }
}

// N6. A library in the cache cut short, or with 4 bytes changed: dlopen faulted (SIGBUS,
// SIGSEGV, SIGILL) or ran changed code. Now its record does not match: compiled again, with a
// note, and the run certifies as the first did.
TEST(TrustCache, N6_ATruncatedOrChangedLibraryIsCompiledAgainNotLoaded) {
    const fs::path work = scratch("work");
    write(work / "s.yaml", van_der_pol("trust N6"));
    const std::string env = "XDG_CACHE_HOME=" + quoted((work / "cache").string());
    const CliRun first = secular(env, "certify s.yaml", work);
    ASSERT_EQ(first.status, 0) << first.err;
    ASSERT_TRUE(contains(first.out, "verdict: certified")) << first.out;
    fs::path library;
    for (const auto& entry : fs::recursive_directory_iterator(work / "cache" / "secular"))
        if (entry.path().extension() == ".so") library = entry.path();
    ASSERT_FALSE(library.empty());

    const std::string bytes = slurp(library);
    ASSERT_GT(bytes.size(), 20000U);
    write(library, bytes.substr(0, 1000));  // a copy cut short
    const CliRun cut = secular(env, "certify s.yaml", work);
    EXPECT_EQ(cut.status, 0) << cut.err;
    EXPECT_TRUE(contains(cut.err, "is damaged")) << cut.err;
    EXPECT_TRUE(contains(cut.out, "verdict: certified")) << cut.out;
    EXPECT_GT(fs::file_size(library), 20000U);

    std::string changed = slurp(library);
    for (std::size_t i = 0; i < 4; ++i) changed[changed.size() / 3 + 97 * i] ^= static_cast<char>(0x5a);
    write(library, changed);
    const CliRun flipped = secular(env, "certify s.yaml", work);
    EXPECT_EQ(flipped.status, 0) << flipped.err;
    EXPECT_TRUE(contains(flipped.err, "is damaged")) << flipped.err;
    EXPECT_TRUE(contains(flipped.err, "SHA-256")) << flipped.err;
    EXPECT_TRUE(contains(flipped.out, "verdict: certified")) << flipped.out;

    const CliRun again = secular(env, "certify s.yaml", work);
    EXPECT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(contains(again.err, "from the cache")) << again.err;
    EXPECT_FALSE(contains(again.err, "damaged")) << again.err;
}

// A planted library: its constructor, run by dlopen, leaves a marker file.
void plant(const fs::path& folder, const std::string& library_name, const fs::path& marker, const std::string& key) {
    fs::create_directories(folder);
    write(folder / "trojan.cpp", "#include <cstdio>\n__attribute__((constructor)) static void planted() {\n"
                                 "    if (std::FILE* f = std::fopen(\"" + marker.string() + "\", \"w\")) std::fclose(f);\n}\n");
    const auto built = secular::test::run_shell("c++ -shared -fPIC -o " + quoted((folder / library_name).string()) + " " +
                                                quoted((folder / "trojan.cpp").string()) + " 2>&1");
    ASSERT_EQ(built.status, 0) << built.out;
    // With a record that matches: only the folder's owner and mode stand in the way.
    secular::numeric::record_library(folder / library_name, key);
}

// N4. A cache folder that others can write (mode 0777, the same for a fallback in the
// temporary folder) is refused, exit 3, naming the folder and why; the library planted there
// is never loaded.
TEST(TrustCache, N4_ACacheFolderOthersCanWriteIsRefusedAndItsLibraryNeverLoaded) {
    const fs::path work = scratch("work");
    const fs::path marker = work / "OWNED";
    write(work / "s.yaml", van_der_pol("trust N4"));
    const fs::path cache = work / "xdg" / "secular";
    const secular::Spec spec = secular::load_spec(work / "s.yaml");
    const std::string key = secular::numeric::cache_key(spec, private_cache(cache));
    plant(cache / ("van_der_pol-" + key), "libvan_der_pol.so", marker, key);
    fs::permissions(cache, fs::perms::all);

    const CliRun r = secular("XDG_CACHE_HOME=" + quoted((work / "xdg").string()), "certify s.yaml", work);
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, cache.string())) << r.err;
    EXPECT_TRUE(contains(r.err, "writable by other users (mode 0777)")) << r.err;
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded";
    EXPECT_THROW((void)load(spec, private_cache(cache)), CompileError);
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded";

    // The fallback when the cache cannot be made (HOME=/nonexistent for a service account; a
    // folder that not even root can create here):
    // $TMPDIR/secular-cache-<uid>, planted beforehand by another user, mode 0777.
    const fs::path tmp = work / "tmp";
    const fs::path fallback = tmp / ("secular-cache-" + std::to_string(::geteuid()));
    plant(fallback / ("van_der_pol-" + key), "libvan_der_pol.so", marker, key);
    fs::permissions(tmp, fs::perms::all | fs::perms::sticky_bit);
    fs::permissions(fallback, fs::perms::all);
    const std::string env = "-u XDG_CACHE_HOME HOME=/proc/secular-no-home TMPDIR=" + quoted(tmp.string());
    const CliRun f = secular(env, "certify s.yaml", work);
    EXPECT_EQ(f.status, 3) << f.err;
    EXPECT_TRUE(contains(f.err, fallback.string())) << f.err;
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded";

    // Gone (the other user's folder removed), the fallback is made the user's alone (0700)
    // and used.
    fs::remove_all(fallback);
    const CliRun ok = secular(env, "certify s.yaml", work);
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_TRUE(contains(ok.err, "is not usable")) << ok.err;
    struct stat st {};
    ASSERT_EQ(::lstat(fallback.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700U);
}

// N4, as root (setpriv plays two users in the reproducer): a folder owned by another user,
// mode 0700 or 0755, or a symbolic link of theirs in its place, is refused.
TEST(TrustCache, N4_ACacheFolderOwnedByAnotherUserIsRefused) {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a folder to another user";
    const fs::path work = scratch("work");
    const fs::path marker = work / "OWNED";
    write(work / "s.yaml", van_der_pol("trust N4 owner"));
    const secular::Spec spec = secular::load_spec(work / "s.yaml");
    const fs::path cache = work / "xdg" / "secular";
    const std::string key = secular::numeric::cache_key(spec, private_cache(cache));
    plant(cache / ("van_der_pol-" + key), "libvan_der_pol.so", marker, key);
    fs::permissions(cache, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    ASSERT_EQ(::chown(cache.c_str(), 2001, 2001), 0);
    const CliRun r = secular("XDG_CACHE_HOME=" + quoted((work / "xdg").string()), "certify s.yaml", work);
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "owned by another user (uid 2001")) << r.err;
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded";

    // A link of theirs where the fallback would be, to a folder of ours that holds the plant.
    const fs::path tmp = work / "tmp";
    fs::create_directories(tmp);
    fs::permissions(tmp, fs::perms::all | fs::perms::sticky_bit);
    const fs::path ours = work / "ours";
    plant(ours / ("van_der_pol-" + key), "libvan_der_pol.so", marker, key);
    fs::permissions(ours, fs::perms::owner_all);
    const fs::path link = tmp / "secular-cache-0";
    fs::create_directory_symlink(ours, link);
    ASSERT_EQ(::lchown(link.c_str(), 2001, 2001), 0);
    const CliRun f = secular("-u XDG_CACHE_HOME HOME=/proc/secular-no-home TMPDIR=" + quoted(tmp.string()), "certify s.yaml", work);
    EXPECT_EQ(f.status, 3) << f.err;
    EXPECT_TRUE(contains(f.err, "symbolic link owned by another user")) << f.err;
    EXPECT_FALSE(fs::exists(marker)) << "the planted library was loaded";
}

// N9. A 250-character name: the library lib<name>.so passed the 255 bytes of a file name.
// The names in the cache are bounded whatever the spec's name (the validation of names is
// the spec loader's: the name is set after parsing here).
TEST(TrustCache, N9_ALongNameGivesBoundedFileNamesInTheCache) {
    secular::Spec spec = secular::parse_spec(van_der_pol("trust N9"), "vdp.yaml");
    spec.name = std::string(250, 'a');
    const fs::path cache = scratch("cache") / "secular";
    const CompiledSystem c = load(spec, private_cache(cache));
    EXPECT_LE(c.library().filename().string().size(), 50U);
    EXPECT_LE(c.library().parent_path().filename().string().size(), 110U);
    EXPECT_EQ(c.system().name, spec.name);
    EXPECT_NEAR(acceleration(c), -0.5 + 0.1 * (1 - 0.25) * 0.3, 1e-15);
}

// Two processes compiling one new spec at once: both succeed, one folder is left and no
// work folder.
TEST(TrustCache, TwoProcessesCompilingOneNewSpecAtOnceBothSucceed) {
    const fs::path work = scratch("work");
    write(work / "s.yaml", van_der_pol("trust concurrent"));
    const std::string run = "XDG_CACHE_HOME=" + quoted((work / "cache").string()) + " " + quoted(SECULAR_EXE) + " certify s.yaml";
    (void)secular::test::run_shell("cd " + quoted(work.string()) + " && (" + run + " >one.txt 2>&1; echo $? >one.status) & (cd " +
                                               quoted(work.string()) + " && " + run + " >two.txt 2>&1; echo $? >two.status) & wait");
    EXPECT_EQ(slurp(work / "one.status"), "0\n") << slurp(work / "one.txt");
    EXPECT_EQ(slurp(work / "two.status"), "0\n") << slurp(work / "two.txt");
    EXPECT_TRUE(contains(slurp(work / "one.txt"), "verdict: certified"));
    EXPECT_TRUE(contains(slurp(work / "two.txt"), "verdict: certified"));
    std::string entries;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(work / "cache" / "secular")) {
        entries += entry.path().filename().string() + " ";
        ++count;
    }
    EXPECT_EQ(count, 1) << entries;
    EXPECT_FALSE(contains(entries, ".tmp-")) << entries;
}

}  // namespace
