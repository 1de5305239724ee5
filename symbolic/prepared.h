// A spec already loaded, derived and analysed by the caller (a study, study/study.h), handed to a
// stage that would otherwise load it again from its path (verification, figures).
#pragma once

#include <functional>
#include <map>
#include <string>

namespace secular {

struct Spec;
struct Derivation;
struct Analysis;

struct PreparedSpec {
    const Spec* spec = nullptr;
    const Derivation* derivation = nullptr;
    const Analysis* analysis = nullptr;
};

// By the spec's path, lexically normal (std::filesystem::path::lexically_normal).
using PreparedSpecs = std::map<std::string, PreparedSpec>;

// The caller's spec at a path (lexically normal), loaded, derived and analysed its own way (a
// study with its options): what it points to outlives the stage. It throws what loading,
// deriving and analysing throw; an empty PreparedSpec leaves the spec to the stage.
using SpecPreparer = std::function<PreparedSpec(const std::string& spec_path)>;

}  // namespace secular
