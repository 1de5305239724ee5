// secular_precompile CACHE SPEC...: the build-time step that compiles the generated code of the
// specs the tool ships (derivations/) into the build's own cache, by the same code that compiles
// any spec at run time (numeric/jit/). `secular` searches that cache first (read-only), so the
// first run after a build needs no compiler. Folders of earlier builds are removed.
#include "study/study.h"
#include "study/failure.h"
#include "symbolic/algebra/canonical_order.h"

#include <filesystem>
#include <iostream>
#include <set>
#include <string>

int main(int argc, char** argv) {
    secular::install_canonical_printing();  // the same generated text on every build
    namespace fs = std::filesystem;
    if (argc < 2) {
        std::cerr << "usage: secular_precompile CACHE [SPEC ...]\n";
        return 2;
    }
    const fs::path cache = argv[1];
    std::set<std::string> keep;
    for (int i = 2; i < argc; ++i) {
        try {
            secular::StudyOptions options;
            options.compile.cache_dir = cache;
            options.compile.read_only_caches.clear();
            const secular::Study study = secular::Study::load(argv[i], options);
            keep.insert(study.compiled().library().parent_path().filename().string());
        } catch (...) {
            // A spec that does not compile is the tests' and the report's to show; the build goes on.
            const secular::Failure f = secular::classify(std::current_exception(), argv[i]);
            std::cerr << "secular_precompile: " << f.message << " (it will be compiled at run time)\n";
        }
    }
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(cache, ec)) {
        if (entry.is_directory() && keep.count(entry.path().filename().string()) == 0) fs::remove_all(entry.path(), ec);
    }
    return 0;
}
