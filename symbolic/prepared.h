// A spec already loaded, derived and analysed by the caller (a study, study/study.h), handed to a
// stage that would otherwise load it again from its path (verification, figures).
#pragma once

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

}  // namespace secular
