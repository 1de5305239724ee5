#include "io/text.h"

#include <cmath>
#include <sstream>

namespace secular::text {

std::string join(const std::vector<std::string>& items, std::string_view separator) {
    std::string out;
    for (const auto& item : items) {
        if (!out.empty()) out += separator;
        out += item;
    }
    return out;
}

std::string number(double v, int digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    return os.str();
}

std::string finite_number(double v, int digits) { return std::isfinite(v) ? number(v, digits) : "nan"; }

}  // namespace secular::text
