// Small GiNaC helpers the symbolic modules share.
#pragma once

#include <ginac/ginac.h>

#include <sstream>
#include <string>

namespace secular {

// An expression in GiNaC's default print syntax (`3/2*I*A^2*conjugate(A)`).
inline std::string to_string(const GiNaC::ex& e) {
    std::ostringstream os;
    os << GiNaC::dflt << e;
    return os.str();
}

// Whether e is a call of the GiNaC function `name` (sin, cos, exp, ...).
inline bool is_function(const GiNaC::ex& e, const char* name) {
    return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == name;
}

inline bool is_exp(const GiNaC::ex& e) { return is_function(e, "exp"); }

}  // namespace secular
