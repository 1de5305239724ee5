// numeric/jit/: generated code compiled at run time, loaded, cached, and checked against the
// spec it was generated from.
#include "numeric/jit/compiled_system.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using secular::numeric::CompiledOrigin;
using secular::numeric::CompiledSystem;
using secular::numeric::CompileError;
using secular::numeric::CompileOptions;

// Van der Pol, u'' = -u + eps (1 - u^2) u', with a coefficient to edit.
std::string van_der_pol(const std::string& coefficient) {
    return "name: jit_van_der_pol\n"
           "parameters: []\n"
           "equations:\n"
           "  u: \"-u + " + coefficient + "*eps*(1 - u^2)*diff(u,t)\"\n"
           "expansion:\n"
           "  u: \"u0 + eps*u1\"\n"
           "timescales: [T0, T1]\n"
           "leading:\n"
           "  u0: {oscillator: 1, amplitude: A}\n";
}

fs::path fresh_cache(const std::string& purpose) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / ("secular_test_jit_" + std::string(info->name()) + "_" + purpose);
    fs::remove_all(dir);
    return dir;
}

CompiledSystem load(const secular::Spec& spec, const CompileOptions& options, int* models = nullptr) {
    return CompiledSystem::load(spec, [&] {
        if (models != nullptr) ++*models;
        return secular::codegen::build_model(spec, secular::derive(spec));
    }, options);
}

// u'' at (u, u') = (0.5, 0.3) with eps = 0.1, from the loaded library's full flow.
double acceleration(const CompiledSystem& c) {
    const auto& full = c.system().full();
    const double x[2] = {0.5, 0.3};
    double dx[2] = {0, 0};
    const double p[1] = {0.1};
    full.rhs(0.0, x, dx, p);
    return dx[1];
}

TEST(CompiledSystem, CompilesOnceThenTakesTheLibraryFromTheCacheWithoutDeriving) {
    const secular::Spec spec = secular::parse_spec(van_der_pol("1"), "vdp.yaml");
    CompileOptions options;
    options.cache_dir = fresh_cache("cache");
    int models = 0;
    const CompiledSystem first = load(spec, options, &models);
    EXPECT_EQ(first.origin(), CompiledOrigin::compiled);
    EXPECT_EQ(models, 1);
    EXPECT_GT(first.compile_seconds(), 0);
    EXPECT_TRUE(fs::exists(first.library()));
    EXPECT_EQ(first.system().name, "jit_van_der_pol");
    EXPECT_NEAR(acceleration(first), -0.5 + 0.1 * (1 - 0.25) * 0.3, 1e-15);

    const CompiledSystem second = load(spec, options, &models);
    EXPECT_EQ(second.origin(), CompiledOrigin::cache);
    EXPECT_EQ(models, 1) << "a cache hit must not derive again";
    EXPECT_EQ(second.library(), first.library());
    EXPECT_NEAR(acceleration(second), acceleration(first), 0);
}

TEST(CompiledSystem, AnEditedSpecIsCompiledAgainAndIntegratesItsOwnEquations) {
    CompileOptions options;
    options.cache_dir = fresh_cache("cache");
    const secular::Spec original = secular::parse_spec(van_der_pol("1"), "vdp.yaml");
    const secular::Spec edited = secular::parse_spec(van_der_pol("3"), "vdp.yaml");
    EXPECT_NE(secular::numeric::cache_key(original, options), secular::numeric::cache_key(edited, options));
    const CompiledSystem a = load(original, options);
    const CompiledSystem b = load(edited, options);
    EXPECT_EQ(b.origin(), CompiledOrigin::compiled);
    EXPECT_NE(a.library(), b.library());
    EXPECT_NEAR(acceleration(b), -0.5 + 3 * 0.1 * (1 - 0.25) * 0.3, 1e-15);
    EXPECT_NEAR(acceleration(a), -0.5 + 0.1 * (1 - 0.25) * 0.3, 1e-15) << "both stay loaded side by side";
}

TEST(CompiledSystem, ALibraryGeneratedFromAnotherTextIsRefused) {
    // A library found under the key of one text but generated from another (a tampered cache,
    // its record forged for the key: without it, the library is compiled again) is an error,
    // never integrated.
    CompileOptions options;
    options.cache_dir = fresh_cache("cache");
    const secular::Spec original = secular::parse_spec(van_der_pol("1"), "vdp.yaml");
    const secular::Spec edited = secular::parse_spec(van_der_pol("-100"), "vdp.yaml");
    const CompiledSystem a = load(original, options);
    const fs::path forged = options.cache_dir / ("jit_van_der_pol-" + secular::numeric::cache_key(edited, options));
    fs::create_directories(forged);
    fs::copy_file(a.library(), forged / a.library().filename());
    secular::numeric::record_library(forged / a.library().filename(), secular::numeric::cache_key(edited, options));
    try {
        (void)load(edited, options);
        FAIL() << "the forged library was loaded";
    } catch (const CompileError& e) {
        EXPECT_NE(std::string(e.what()).find("another text"), std::string::npos) << e.what();
    }
}

TEST(CompiledSystem, AnUnusableCacheFolderFallsBackToTheTemporaryDirectoryWithANote) {
    CompileOptions options;
    options.cache_dir = "/proc/secular-cannot-be-created";
    const secular::Spec spec = secular::parse_spec(van_der_pol("1"), "vdp.yaml");
    const CompiledSystem c = load(spec, options);
    ASSERT_FALSE(c.notes().empty());
    EXPECT_NE(c.notes().front().find("is not usable"), std::string::npos) << c.notes().front();
    EXPECT_EQ(c.library().parent_path().parent_path().parent_path(), fs::temp_directory_path());
    EXPECT_NEAR(acceleration(c), -0.5 + 0.1 * (1 - 0.25) * 0.3, 1e-15);
}

TEST(CompiledSystem, AMissingCompilerIsACompileErrorThatNamesIt) {
    CompileOptions options;
    options.cache_dir = fresh_cache("cache");
    options.compiler = "/nonexistent/secular-c++";
    const secular::Spec spec = secular::parse_spec(van_der_pol("1"), "vdp.yaml");
    try {
        (void)load(spec, options);
        FAIL() << "compiled without a compiler";
    } catch (const CompileError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/secular-c++"), std::string::npos) << e.what();
    }
    // Nothing half-made is left in the cache: the next run with a compiler compiles.
    options.compiler.clear();
    EXPECT_EQ(load(spec, options).origin(), CompiledOrigin::compiled);
}

TEST(CompiledSystem, ACompilerErrorQuotesTheCompilersOwnMessage) {
    CompileOptions options;
    options.cache_dir = fresh_cache("cache");
    options.flags += " -DSECULAR_TEST_BREAK=1 -include /nonexistent/secular-missing-header.h";
    const secular::Spec spec = secular::parse_spec(van_der_pol("1"), "vdp.yaml");
    try {
        (void)load(spec, options);
        FAIL() << "compiled with a missing forced include";
    } catch (const CompileError& e) {
        EXPECT_NE(std::string(e.what()).find("secular-missing-header.h"), std::string::npos) << e.what();
    }
}

}  // namespace
