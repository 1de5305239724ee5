// libFuzzer target: the claims loader, what `secular verify` does before it reads the spec
// (YAML, the structure, the kinds, every expression's syntax).
#include "fuzz/fuzz_common.h"

#include "symbolic/spec/claims.h"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return secular::fuzz::run(data, size, [](const std::string& text) {
        // `spec:` is resolved against this folder, never opened by the loader.
        static const std::filesystem::path folder = std::filesystem::temp_directory_path();
        (void)secular::parse_claims(text, "fuzz.claims.yaml", folder);
    });
}
