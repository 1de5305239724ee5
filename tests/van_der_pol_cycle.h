// The van der Pol cycle of the full equations, u'' + u = eps (1 - u^2) u', computed apart from
// the tool: the reference the limit-cycle exponents of analyze are checked against
// (test_higher_orders, test_orders).
#pragma once

#include <vector>

namespace secular::test {

// The exponent of the full equations' cycle: by Liouville, the non-trivial multiplier is
// exp(int_0^T eps (1 - u^2) dt), so the exponent is that integral over one period divided by
// the period. RK4 onto the cycle, then one period between two up-crossings of u = 0, each
// landed on exactly with Henon's trick (u as the independent variable for the last step).
inline double vdp_cycle_exponent(double eps) {
    struct State {
        double u, v, t, I;
    };
    auto f = [eps](const State& s) {
        return State{s.v, -s.u + eps * (1 - s.u * s.u) * s.v, 1, eps * (1 - s.u * s.u)};
    };
    auto axpy = [](const State& s, double h, const State& k) {
        return State{s.u + h * k.u, s.v + h * k.v, s.t + h * k.t, s.I + h * k.I};
    };
    auto rk4 = [&](const State& s, double h, auto&& rhs) {
        const State k1 = rhs(s), k2 = rhs(axpy(s, h / 2, k1)), k3 = rhs(axpy(s, h / 2, k2)), k4 = rhs(axpy(s, h, k3));
        return State{s.u + h / 6 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u), s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
                     s.t + h / 6 * (k1.t + 2 * k2.t + 2 * k3.t + k4.t), s.I + h / 6 * (k1.I + 2 * k2.I + 2 * k3.I + k4.I)};
    };
    // d(state)/du = f / u'.
    auto by_u = [&](const State& s) {
        const State k = f(s);
        return State{1, k.v / s.v, k.t / s.v, k.I / s.v};
    };
    const double h = 0.002;
    State s{2, 0, 0, 0};
    while (s.t < 40 / eps) s = rk4(s, h, f);
    std::vector<State> crossings;
    while (crossings.size() < 2) {
        const State next = rk4(s, h, f);
        if (s.u < 0 && next.u >= 0 && s.v > 0) {
            crossings.push_back(rk4(s, -s.u, by_u));
            s = rk4(crossings.back(), h, f);
            continue;
        }
        s = next;
    }
    return (crossings[1].I - crossings[0].I) / (crossings[1].t - crossings[0].t);
}

}  // namespace secular::test
