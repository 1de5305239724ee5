// Polar form and reduced phase variables of a slow flow.
#include "symbolic/analysis/analysis.h"

#include <numeric>

namespace secular {

using GiNaC::ex;

PolarForm polar_form(const SlowFlow& flow, const PolarNames& names) {
    PolarForm out;
    const std::size_t n = flow.amps.size();
    for (std::size_t j = 0; j < n; ++j) {
        const std::string& a = flow.amps[j].name;
        const std::string r = j < names.radius.size() ? names.radius[j] : (n == 1 ? "R" : "R_" + a);
        const std::string p = j < names.phase.size() ? names.phase[j] : (n == 1 ? "phi" : "phi_" + a);
        out.radius.emplace_back(r);
        out.phase.emplace_back(p, p == "phi" ? "\\phi" : (p == "psi" ? "\\psi" : p));
    }
    GiNaC::exmap subs;
    for (std::size_t j = 0; j < n; ++j) {
        subs[flow.amps[j].a] = out.radius[j] * exp(GiNaC::I * out.phase[j]);
        subs[flow.amps[j].ab] = out.radius[j] * exp(-GiNaC::I * out.phase[j]);
    }
    for (std::size_t j = 0; j < n; ++j) {
        // dA/dT = (dR/dT + I R dphi/dT) exp(I phi)
        const ex g = flow.positive.within(exp(-GiNaC::I * out.phase[j]) * flow.amps[j].rhs.subs(subs, GiNaC::subs_options::no_pattern),
                                          [](const ex& x) { return exponentials_to_trig(x); });
        out.equations.push_back({out.radius[j].get_name(), out.radius[j], flow.positive.real_part(g).expand()});
        out.equations.push_back({out.phase[j].get_name(), out.phase[j], (flow.positive.imag_part(g) / out.radius[j]).expand()});
    }
    // The real states, with the amplitudes in polar form (their rhs are real).
    for (const auto& s : flow.states) {
        const ex g = exponentials_to_trig(s.rhs.subs(subs, GiNaC::subs_options::no_pattern));
        const ex im = flow.positive.imag_part(g).expand();
        out.states.push_back({s.name, s.symbol, im.is_zero() || im.normal().is_zero() ? flow.positive.real_part(g).expand() : g});
    }
    return out;
}

namespace {

// Integer coefficients of a linear combination of the phases, or false.
bool phase_vector(const ex& arg, const std::vector<GiNaC::realsymbol>& phases, std::vector<int>& v) {
    v.assign(phases.size(), 0);
    ex rest = arg.expand();
    for (std::size_t j = 0; j < phases.size(); ++j) {
        const ex c = rest.diff(phases[j]);
        if (!GiNaC::is_a<GiNaC::numeric>(c) || !GiNaC::ex_to<GiNaC::numeric>(c).is_integer()) return false;
        v[j] = GiNaC::ex_to<GiNaC::numeric>(c).to_int();
        rest = (rest - c * phases[j]).expand();
    }
    return rest.is_zero();
}

bool is_trig(const ex& e) {
    if (!GiNaC::is_a<GiNaC::function>(e)) return false;
    const auto& name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    return name == "sin" || name == "cos";
}

}  // namespace

ReducedForm reduce_phases(const SlowFlow& flow, const PolarForm& polar) {
    ReducedForm out;
    const std::size_t n = polar.phase.size();
    if (n < 2) return out;
    // Amplitude equations that depend on moving real states are not a closed system of
    // the radii and one phase combination.
    if (!flow.amplitudes_closed()) return out;
    // Every trig argument must be a multiple m * g of one integer vector g.
    std::vector<std::vector<int>> args;
    for (const auto& eq : polar.equations) {
        for (GiNaC::const_preorder_iterator it = eq.rhs.preorder_begin(); it != eq.rhs.preorder_end(); ++it) {
            if (!is_trig(*it)) continue;
            std::vector<int> v;
            if (!phase_vector(it->op(0), polar.phase, v)) return out;
            args.push_back(v);
        }
    }
    if (args.empty()) return out;
    std::vector<int> g = args.front();
    int common = 0;
    for (int x : g) common = std::gcd(common, x);
    for (auto& x : g) x /= common;  // primitive direction
    int last = 0;
    for (int x : g) last = x != 0 ? x : last;
    if (last < 0) {
        for (auto& x : g) x = -x;
    }
    int multiple = 0;  // gcd of the multiples of g that occur
    for (const auto& v : args) {
        int m = 0;
        for (std::size_t j = 0; j < n; ++j) {
            if (g[j] != 0) {
                m = v[j] / g[j];
                break;
            }
        }
        for (std::size_t j = 0; j < n; ++j) {
            if (v[j] != m * g[j]) return out;  // two independent combinations: not reduced here
        }
        multiple = std::gcd(multiple, m);
    }
    for (auto& x : g) x *= multiple;
    out.theta_coefficients = g;

    struct ToTheta : GiNaC::map_function {
        const PolarForm& polar;
        const std::vector<int>& g;
        const GiNaC::realsymbol& theta;
        ToTheta(const PolarForm& p, const std::vector<int>& gg, const GiNaC::realsymbol& t) : polar(p), g(gg), theta(t) {}
        ex operator()(const ex& e) override {
            if (is_trig(e)) {
                std::vector<int> v;
                phase_vector(e.op(0), polar.phase, v);
                int m = 0;
                for (std::size_t j = 0; j < g.size(); ++j) {
                    if (g[j] != 0) {
                        m = v[j] / g[j];
                        break;
                    }
                }
                const bool is_sin = GiNaC::ex_to<GiNaC::function>(e).get_name() == "sin";
                if (is_sin) return m < 0 ? -sin(-m * theta) : sin(m * theta);
                return cos(std::abs(m) * theta);
            }
            return e.map(*this);
        }
    } to_theta(polar, g, out.theta);

    ex dtheta = 0;
    for (std::size_t j = 0; j < n; ++j) {
        out.equations.push_back({polar.radius[j].get_name(), polar.radius[j], to_theta(polar.equations[2 * j].rhs).expand()});
        dtheta += g[j] * to_theta(polar.equations[2 * j + 1].rhs);
    }
    out.equations.push_back({"theta", out.theta, dtheta.expand()});
    for (const auto& eq : out.equations) {
        for (const auto& ph : polar.phase) {
            if (eq.rhs.has(ph)) {
                out.equations.clear();
                return out;
            }
        }
    }
    out.found = true;

    // chi: with two radii and N = R1^2 + lambda R2^2 conserved.
    if (n != 2) return out;
    const ex d1 = (2 * polar.radius[0] * out.equations[0].rhs).expand();
    const ex d2 = (2 * polar.radius[1] * out.equations[1].rhs).expand();
    if (d2.is_zero()) return out;
    const ex lambda = (-d1 / d2).normal();
    if (lambda.has(polar.radius[0]) || lambda.has(polar.radius[1]) || lambda.has(out.theta) ||
        !GiNaC::is_a<GiNaC::numeric>(lambda) || !(GiNaC::ex_to<GiNaC::numeric>(lambda) > 0)) {
        return out;
    }
    GiNaC::exmap radii{{polar.radius[0], sqrt(out.norm * (1 - out.chi))}, {polar.radius[1], sqrt(out.norm * out.chi / lambda)}};
    const ex dchi = (lambda * d2 / out.norm).subs(radii).expand().normal();
    const ex dth = out.equations[2].rhs.subs(radii).expand();
    if (dchi.has(polar.radius[0]) || dth.has(polar.radius[1])) return out;
    out.has_chi = true;
    out.chi_equations.push_back({"chi", out.chi, dchi.expand()});
    out.chi_equations.push_back({"theta", out.theta, dth});
    return out;
}

}  // namespace secular
