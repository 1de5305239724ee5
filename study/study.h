// One loaded study of a spec: the object every stage takes.
//
//     auto s = Study::load("my.yaml");
//     certify(s, {});            // study/certification.h
//     s.analysis();              // symbolic/analysis/analysis.h
//
// The spec is read and validated once; the derivation, the analysis, the predicted order of
// the certification error and the compiled code (numeric/jit/) are computed on first use and
// then shared by every stage that asks for them, so that `secular paper` derives each system
// once. Copies share the same state; a Study is not meant to be used from several threads at
// once.
#pragma once

#include "numeric/jit/compiled_system.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/analysis/error_order.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <filesystem>
#include <memory>
#include <string>

namespace secular::parallel {
class Cluster;  // parallel/cluster.h
}

namespace secular {

class StudyNumbers;  // study/numbers.h

// The tool's version (the build defines SECULAR_VERSION; the fallback keeps a source buildable alone).
#ifdef SECULAR_VERSION
inline constexpr const char* version = SECULAR_VERSION;
#else
inline constexpr const char* version = "0.1.0";
#endif

struct StudyOptions {
    DeriveOptions derive;  // every derivation of the study (its own, the longer one of predicted_order())
    AnalyzeLimits analyze;  // its analysis (--max-analysis-seconds)
    numeric::CompileOptions compile;
    // Under `mpirun -n N`: the ranks (main() owns them), for the grid commands' run_grid and
    // compiled_once(); null in a process of its own.
    const parallel::Cluster* cluster = nullptr;
};

class Study {
public:
    // Throws InputError naming the file, the line and the problem.
    static Study load(const std::filesystem::path& spec_file, const StudyOptions& options = {});
    static Study from_spec(Spec spec, const StudyOptions& options = {});

    [[nodiscard]] const Spec& spec() const;
    [[nodiscard]] const std::string& name() const { return spec().name; }
    [[nodiscard]] const std::string& file() const { return spec().file; }
    // What the study was loaded with: a stage that compiles a variant of the spec's code (the
    // certification of stated amplitude equations) compiles it as compiled() does.
    [[nodiscard]] const StudyOptions& options() const;

    // Each computed once, on first use (exceptions of the stage propagate, and are thrown
    // again on the next call).
    [[nodiscard]] const Derivation& derivation() const;
    [[nodiscard]] const Analysis& analysis() const;
    [[nodiscard]] const PredictedOrder& predicted_order() const;
    [[nodiscard]] const codegen::Model& model() const;
    // The spec's generated code, compiled at run time or taken from the cache.
    [[nodiscard]] const numeric::CompiledSystem& compiled() const;
    [[nodiscard]] bool has_compiled() const;  // compiled() was called and succeeded
    // compiled(), under MPI compiled once: rank 0 compiles (or finds the code in the cache)
    // first, then every other rank loads it from the cache (whose folders are renamed into place
    // whole, so a rank on a shared file system never sees half of one). A rank that read another
    // spec text than rank 0 stops with a message.
    [[nodiscard]] const numeric::CompiledSystem& compiled_once() const;
    // The study's numbers at `eps` (study/numbers.h): the certify section's parameter values and
    // initial state, the frequencies, the base period, the amplitudes' slots in the code.
    [[nodiscard]] StudyNumbers at(double eps) const;

    struct State;

private:
    std::shared_ptr<State> state_;
};

}  // namespace secular
