#include "symbolic/engine/derivation.h"

namespace secular {

const AmplitudeEquation* Derivation::equation(const std::string& amplitude, int timescale) const {
    for (const auto& eq : equations) {
        if (eq.amplitude == amplitude && eq.timescale == timescale) return &eq;
    }
    return nullptr;
}

}  // namespace secular
