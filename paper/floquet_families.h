// The paper's Floquet families (numeric/floquet.h), from its equations linearised about a
// solution:
//  - mathieu_family(): the parametrically forced Duffing equation (eq:pendulum) linearised
//    about u = 0, the Mathieu equation u'' + (1 + delta - eps cos 2t) u = 0; p = delta,
//    period pi.
//  - sliding_dimer_family(): the sliding dimer (eq:eqmvyanhaadim) linearised about y = 0,
//    y'' + (1/4 - eta eps^2 + eps^2 cos x(tau)) y = 0 on the sliding solution
//    x'' = -eps^2 sin x, x(0) = 0, x'(0) = 1; p = eta, period that of x mod 2 pi,
//    P = int_0^{2 pi} dx / sqrt(1 - 2 eps^2 (1 - cos x)).
#pragma once

#include "numeric/floquet.h"

namespace secular::paper {

floquet::Family mathieu_family();
floquet::Family sliding_dimer_family();

}  // namespace secular::paper
