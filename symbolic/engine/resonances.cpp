#include "symbolic/engine/resonances.h"

#include "symbolic/algebra/frequencies.h"
#include "symbolic/algebra/ginac_util.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace secular {

std::vector<std::string> near_resonances(const std::vector<SmallDivisor>& divisors, const std::map<std::string, double>& values) {
    std::vector<std::string> out;
    for (const auto& d : divisors) {
        const auto w = frequency_value(d.w, values);
        const auto omega = frequency_value(d.omega, values);
        if (!w || !omega) continue;
        const double divisor = *w * *w - *omega * *omega;
        if (std::abs(divisor) >= *w * *w / 100) continue;
        std::ostringstream os;
        os << std::setprecision(6) << d.where << ": the harmonic " << d.harmonic << " (frequency " << to_string(d.omega) << " = " << *omega
           << ") is near resonance with the frequency " << to_string(d.w) << " = " << *w << std::setprecision(3)
           << " at these parameter values: its small divisor w^2 - omega^2 = " << divisor << " magnifies it " << (divisor == 0 ? HUGE_VAL : std::abs(1 / divisor))
           << " times in the correction, which is then valid only for eps well below the divisor (exactly resonant values need the resonance "
              "written as a detuning in the equations: w2 = 2*w1 + eps*sigma)";
        if (std::find(out.begin(), out.end(), os.str()) == out.end()) out.push_back(os.str());
    }
    return out;
}

}  // namespace secular
