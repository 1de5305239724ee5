#include "symbolic/engine/derivation.h"

#include "symbolic/spec/spec.h"

namespace secular {

const AmplitudeEquation* Derivation::equation(const std::string& amplitude, int timescale) const {
    for (const auto& eq : equations) {
        if (eq.amplitude == amplitude && eq.timescale == timescale) return &eq;
    }
    return nullptr;
}

std::optional<PhysicalScale> physical_scale(const Spec& spec, const Derivation& d, const std::string& amplitude) {
    for (const auto& info : d.amplitudes) {
        if (info.name != amplitude || info.rotor) continue;
        for (const auto& c : spec.coordinates) {
            if (c.expansion.empty() || c.expansion.front().unknown != info.unknown) continue;
            return PhysicalScale{c.name, 2 * pow(d.small, c.expansion.front().power), info.frequency};
        }
    }
    return std::nullopt;
}

}  // namespace secular
