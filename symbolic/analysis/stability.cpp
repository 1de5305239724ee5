// Fixed points, linear stability and instability tongues of slow flows.
#include "symbolic/analysis/analysis.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/analysis/polynomial_system.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace secular {

using GiNaC::ex;

std::string classify(const ex& trace, const ex& determinant) {
    const ex tr = trace.normal();
    const ex det = determinant.normal();
    auto sign = [](const ex& e) -> int {
        if (GiNaC::is_a<GiNaC::numeric>(e)) {
            const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
            return n.is_zero() ? 0 : (n > 0 ? 1 : -1);
        }
        return 2;  // unknown
    };
    const int sd = sign(det);
    const int st = sign(tr);
    if (sd == -1) return "saddle";
    if (st == 0) {
        if (sd == 1) return "centre";
        if (sd == 0) return "degenerate (zero eigenvalues)";
        return "saddle where det < 0, centre where det > 0 (det = " + to_string(det) + ")";
    }
    if (sd == 1 && st != 2) {
        const ex disc = (tr * tr - 4 * det).normal();
        const int sdisc = sign(disc);
        const std::string kind = st < 0 ? "stable" : "unstable";
        if (sdisc == -1) return kind + " focus";
        if (sdisc >= 0 && sdisc != 2) return kind + " node";
        return kind + " node or focus (disc = " + to_string(disc) + ")";
    }
    return "depends on the parameters (trace = " + to_string(tr) + ", det = " + to_string(det) + ")";
}

namespace {
int numeric_sign(const ex& e) {
    if (!GiNaC::is_a<GiNaC::numeric>(e)) return 2;  // not a number: unknown
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) return 2;
    return n.is_zero() ? 0 : (n > 0 ? 1 : -1);
}
}  // namespace

FixedPointType fixed_point_type(const ex& trace, const ex& determinant, const ex& sign_of_determinant) {
    const int sd = numeric_sign(sign_of_determinant.normal());
    const int st = numeric_sign(trace.normal());
    if (sd == -1) return FixedPointType::saddle;
    if (sd == 0) return FixedPointType::degenerate;
    if (sd == 2 || st == 2) return FixedPointType::undetermined;
    if (st == 0) return FixedPointType::centre;
    const int sdisc = numeric_sign((trace * trace - 4 * determinant).normal());
    if (sdisc == 2) return FixedPointType::undetermined;
    if (sdisc < 0) return st < 0 ? FixedPointType::stable_focus : FixedPointType::unstable_focus;
    return st < 0 ? FixedPointType::stable_node : FixedPointType::unstable_node;
}

std::optional<bool> is_stable(FixedPointType type) {
    switch (type) {
        case FixedPointType::stable_node:
        case FixedPointType::stable_focus: return true;
        case FixedPointType::unstable_node:
        case FixedPointType::unstable_focus:
        case FixedPointType::saddle: return false;
        case FixedPointType::centre:
        case FixedPointType::degenerate:
        case FixedPointType::undetermined: return std::nullopt;
    }
    return std::nullopt;
}

std::string to_string(FixedPointType type) {
    switch (type) {
        case FixedPointType::stable_node: return "stable node";
        case FixedPointType::unstable_node: return "unstable node";
        case FixedPointType::stable_focus: return "stable focus";
        case FixedPointType::unstable_focus: return "unstable focus";
        case FixedPointType::saddle: return "saddle";
        case FixedPointType::centre: return "centre";
        case FixedPointType::degenerate: return "degenerate";
        case FixedPointType::undetermined: return "undetermined";
    }
    return "undetermined";
}

FixedPointType fixed_point_type(std::span<const std::complex<double>> eigenvalues) {
    double size = 0;
    for (const auto& v : eigenvalues) size = std::max(size, std::abs(v));
    const double tol = fixed_point_tolerance * (1 + size);
    int pos = 0, neg = 0, zero_real = 0, zero = 0;
    bool complex = false;
    for (const auto& v : eigenvalues) {
        if (v.real() > tol) ++pos;
        else if (v.real() < -tol) ++neg;
        else if (std::abs(v.imag()) > tol) ++zero_real;
        else ++zero;
        complex = complex || std::abs(v.imag()) > tol;
    }
    if (pos > 0 && neg > 0) return FixedPointType::saddle;
    if (zero > 0) return pos > 0 ? FixedPointType::unstable_node : FixedPointType::degenerate;
    if (zero_real > 0) return pos > 0 ? FixedPointType::unstable_focus : FixedPointType::centre;
    if (pos > 0) return complex ? FixedPointType::unstable_focus : FixedPointType::unstable_node;
    return complex ? FixedPointType::stable_focus : FixedPointType::stable_node;
}

std::array<std::complex<double>, 2> planar_eigenvalues(double trace, double determinant) {
    const std::complex<double> root = std::sqrt(std::complex<double>(trace * trace - 4 * determinant, 0));
    return {(trace + root) / 2.0, (trace - root) / 2.0};
}

std::vector<ex> planar_eigenvalues(const ex& trace, const ex& determinant) {
    const ex half = (trace / 2).normal();
    const ex disc = (trace * trace / 4 - determinant).normal();
    const ex root = sqrt(disc);
    return {(half - root).normal(), (half + root).normal()};
}

void set_stability(FixedPoint& fp, const ex& proxy) {
    fp.type = fixed_point_type(fp.trace, fp.determinant, proxy);
    fp.stable = is_stable(fp.type);
    // Node or focus may be open (the discriminant's sign) while stability is not.
    const int sd = numeric_sign(proxy.normal());
    const int st = numeric_sign(fp.trace.normal());
    if (!fp.stable && sd == 1 && (st == 1 || st == -1)) fp.stable = st < 0;
    fp.eigenvalues = planar_eigenvalues(fp.trace, fp.determinant);
}

std::vector<FixedPoint> fixed_points(const std::vector<RealEquation>& system, const std::vector<ex>& angles, const SolveLimits& limits,
                                     std::vector<std::string>* unsolved) {
    std::vector<FixedPoint> out;
    if (system.size() != 2) return out;
    std::vector<GiNaC::realsymbol> vars;
    std::vector<ex> eqs;
    std::vector<std::pair<ex, std::pair<GiNaC::realsymbol, GiNaC::realsymbol>>> trig;
    for (const auto& angle : angles) {
        const std::string n = GiNaC::ex_to<GiNaC::symbol>(angle).get_name();
        trig.push_back({angle, {GiNaC::realsymbol("cos_" + n), GiNaC::realsymbol("sin_" + n)}});
    }
    for (const auto& eq : system) {
        bool is_angle = false;
        for (const auto& t : trig) is_angle = is_angle || eq.symbol.is_equal(t.first);
        if (!is_angle) vars.push_back(GiNaC::ex_to<GiNaC::realsymbol>(eq.symbol));
    }
    for (const auto& eq : system) {
        ex p = eq.rhs;
        for (const auto& t : trig) p = trig_to_polynomial(p, t.first, t.second.first, t.second.second);
        eqs.push_back(p);
    }
    for (const auto& t : trig) {
        vars.push_back(t.second.first);
        vars.push_back(t.second.second);
        eqs.push_back(pow(t.second.first, 2) + pow(t.second.second, 2) - 1);
    }
    auto sols = solve_polynomials(eqs, vars, limits);
    if (unsolved) unsolved->insert(unsolved->end(), sols.unsolved.begin(), sols.unsolved.end());
    // The trivial state, when the solver missed it: it gives up on a system whose other
    // solutions form a continuum (a circle of fixed points, as for van der Pol on T1).
    if (angles.empty()) {
        GiNaC::exmap zero;
        for (const auto& v : vars) zero[v] = 0;
        bool vanishes = true;
        for (const auto& e : eqs) vanishes = vanishes && e.subs(zero).normal().is_zero();
        bool found = false;
        for (const auto& sol : sols.solutions) {
            bool all_zero = true;
            for (const auto& [v, val] : sol.values) all_zero = all_zero && val.is_zero();
            found = found || all_zero;
        }
        if (vanishes && !found) sols.solutions.insert(sols.solutions.begin(), PolynomialSolution{zero, {}});
    }
    // Jacobian in the original variables.
    GiNaC::matrix jac(2, 2);
    for (std::size_t i = 0; i < 2; ++i) {
        for (std::size_t j = 0; j < 2; ++j) jac(i, j) = system[i].rhs.diff(GiNaC::ex_to<GiNaC::symbol>(system[j].symbol));
    }
    for (const auto& s : sols.solutions) {
        FixedPoint fp;
        fp.conditions = s.conditions;
        GiNaC::exmap at;
        for (const auto& [v, val] : s.values) {
            fp.values[GiNaC::ex_to<GiNaC::symbol>(v).get_name()] = val;
            at[v] = val;
        }
        GiNaC::matrix j(2, 2);
        for (std::size_t a = 0; a < 2; ++a) {
            for (std::size_t b = 0; b < 2; ++b) {
                ex e = jac(a, b);
                for (const auto& t : trig) e = trig_to_polynomial(e, t.first, t.second.first, t.second.second);
                j(a, b) = e.subs(at).normal();
            }
        }
        fp.jacobian = j;
        fp.trace = (j(0, 0) + j(1, 1)).normal();
        fp.determinant = (j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0)).normal();
        // Where the point exists (condition c > 0), det = q*c with a numeric q has the sign of q.
        ex proxy = fp.determinant;
        for (const auto& cond : fp.conditions) {
            const ex q = (fp.determinant / cond).normal();
            if (GiNaC::is_a<GiNaC::numeric>(q) && !q.is_zero()) proxy = q;
        }
        fp.classification = classify(fp.trace, proxy);
        if (!proxy.is_equal(fp.determinant)) fp.classification += " (wherever it exists)";
        set_stability(fp, proxy);
        out.push_back(std::move(fp));
    }
    return out;
}

namespace {

// The real 2n x 2n matrix of a linear complex flow dA = alpha A + beta conj(A), A = x + I y.
GiNaC::matrix real_matrix(const SlowFlow& lin) {
    const std::size_t n = lin.amps.size();
    GiNaC::matrix m(2 * n, 2 * n);
    std::vector<GiNaC::realsymbol> x;
    std::vector<GiNaC::realsymbol> y;
    GiNaC::exmap cart;
    for (std::size_t j = 0; j < n; ++j) {
        x.emplace_back("x" + std::to_string(j));
        y.emplace_back("y" + std::to_string(j));
        cart[lin.amps[j].a] = x[j] + GiNaC::I * y[j];
        cart[lin.amps[j].ab] = x[j] - GiNaC::I * y[j];
    }
    for (std::size_t j = 0; j < n; ++j) {
        const ex f = lin.amps[j].rhs.subs(cart, GiNaC::subs_options::no_pattern).expand();
        const ex re = lin.positive.real_part(f).expand();
        const ex im = lin.positive.imag_part(f).expand();
        for (std::size_t l = 0; l < n; ++l) {
            m(2 * j, 2 * l) = re.coeff(x[l], 1).expand();
            m(2 * j, 2 * l + 1) = re.coeff(y[l], 1).expand();
            m(2 * j + 1, 2 * l) = im.coeff(x[l], 1).expand();
            m(2 * j + 1, 2 * l + 1) = im.coeff(y[l], 1).expand();
        }
    }
    return m;
}

// Sorts roots by their value with every other symbol set to 1 (the parameters of
// a tongue are positive scales such as a0), and those of the damping (`small`, the symbols of
// the linearisation's trace) to 0.01: the edges of a damped tongue, for small damping.
double sample(const ex& e, const GiNaC::realsymbol& p, const std::set<std::string>& small = {}) {
    GiNaC::exmap ones;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && !it->is_equal(p))
            ones[*it] = small.count(GiNaC::ex_to<GiNaC::symbol>(*it).get_name()) ? GiNaC::numeric(1, 100) : GiNaC::numeric(1);
    }
    const ex v = GiNaC::evalf(e.subs(ones));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return 0;
    return GiNaC::ex_to<GiNaC::numeric>(v).real().to_double();
}

}  // namespace

Tongue find_tongue(const SlowFlow& flow, const TongueRequest& request) {
    Tongue out;
    out.parameter = request.parameter;
    if (!flow.amplitudes_closed()) {
        throw ExpansionError("tongue in " + request.parameter + ": the amplitude equations depend on the real states " + flow.state_names() +
                             ", which move; a linearisation of the amplitudes alone would freeze them");
    }
    std::vector<const SlowAmplitude*> perturbed;
    std::vector<const SlowAmplitude*> carried;
    for (const auto& a : flow.amps) {
        const bool about = request.about.count(a.name) > 0;
        if (request.about.empty() || about) {
            perturbed.push_back(&a);
        } else {
            carried.push_back(&a);
        }
    }
    for (const auto& [name, value] : request.about) {
        if (flow.index(name) < 0) throw ExpansionError("tongue: no amplitude named " + name + " in the slow flow");
        if (!value.is_zero()) throw ExpansionError("tongue: only a partial state with " + name + " = 0 is supported");
    }
    if (request.about.empty()) {
        out.about = "trivial state";
    } else {
        for (const auto& [name, value] : request.about) out.about += (out.about.empty() ? "" : ", ") + name + " = " + to_string(value);
    }

    // The carried amplitudes on their own nonlinear solution a0*exp(I*Omega*T).
    GiNaC::exmap zero;
    for (const auto* a : perturbed) {
        zero[a->a] = 0;
        zero[a->ab] = 0;
    }
    GiNaC::exmap state;
    for (const auto* a : carried) {
        const ex f = a->rhs.subs(zero, GiNaC::subs_options::no_pattern).expand();
        std::string lower = a->name;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
        const GiNaC::realsymbol r(lower + "0", lower + "_0");
        GiNaC::realsymbol phase("phase");
        const ex g = combine_exponentials((f / a->a).subs(GiNaC::exmap{{a->a, r * exp(GiNaC::I * phase)}, {a->ab, r * exp(-GiNaC::I * phase)}}, GiNaC::subs_options::no_pattern).expand());
        const ex omega = (g / GiNaC::I).expand();
        if (g.has(phase) || g.has(flow.T) || !(flow.positive.conjugate(omega) - omega).expand().is_zero()) {
            throw ExpansionError("tongue about " + out.about + ": the equation of " + a->name + " alone, d" + a->name +
                                 "/dT = " + to_string(f) + ", has no solution of the form " + lower + "0*exp(I*Omega*T)");
        }
        const ex sol = r * exp(GiNaC::I * omega * flow.T);
        state[a->a] = sol;
        state[a->ab] = r * exp(-GiNaC::I * omega * flow.T);
        out.steps.push_back(a->name + " = " + to_string(sol) + " (with " + out.about + ")");
    }

    // The linearised flow of the perturbed amplitudes, made autonomous.
    SlowFlow lin;
    lin.T = flow.T;
    lin.timescale = flow.timescale;
    lin.positive = flow.positive;
    for (const auto* a : perturbed) {
        SlowAmplitude la = *a;
        la.rhs = combine_exponentials(linear_part(a->rhs, perturbed).subs(state, GiNaC::subs_options::no_pattern));
        lin.amps.push_back(la);
    }
    const RotatingFrame frame = find_rotating_frame(lin);
    if (!frame.found) throw ExpansionError("tongue about " + out.about + ": no rotating frame makes the linearised flow autonomous");
    if (frame.needed) {
        for (std::size_t j = 0; j < lin.amps.size(); ++j) {
            if (frame.omega[j].is_zero()) continue;
            out.steps.push_back(lin.amps[j].name + " = " + frame.new_names[j] + "*" + to_string(exp(GiNaC::I * frame.omega[j] * flow.T)));
        }
        lin = apply_frame(lin, frame);
    }
    for (const auto& a : lin.amps) {
        if (a.rhs.has(flow.T)) throw ExpansionError("tongue about " + out.about + ": linearised flow still depends on " + to_string(flow.T));
    }
    const GiNaC::matrix m = real_matrix(lin);
    if (m.rows() != 2) throw ExpansionError("tongue: only one perturbed amplitude (a 2 x 2 linearisation) is supported");
    const ex tr = (m(0, 0) + m(1, 1)).normal();
    out.determinant = (m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0)).expand();
    // A damped linearisation (trace tr, independent of the parameter): the eigenvalues are
    // tr/2 +- sqrt(tr^2/4 - det), so for tr <= 0 the state is unstable exactly where det < 0,
    // as without damping; the edges are still the roots of det. A trace that depends on the
    // parameter (or is positive: self-excitation, unstable everywhere) is not a tongue.
    std::set<std::string> damping;
    out.trace = tr;
    if (!tr.is_zero()) {
        for (GiNaC::const_preorder_iterator it = tr.preorder_begin(); it != tr.preorder_end(); ++it) {
            if (GiNaC::is_a<GiNaC::symbol>(*it)) damping.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
        }
        if (!request.parameter.empty() && damping.count(request.parameter)) {
            throw ExpansionError("tongue in " + request.parameter + ": the linearisation's trace " + to_string(tr) + " depends on " +
                                 request.parameter + "; the instability is then not bounded by det = 0 alone");
        }
        if (damping.empty() && GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(tr)).to_double() > 0) {
            throw ExpansionError("tongue: the linearisation has trace " + to_string(tr) + " > 0: the state is unstable for every " +
                                 request.parameter + " (self-excited), there is no tongue");
        }
        out.steps.push_back("damped: trace " + to_string(tr) + "; for trace <= 0 the state is unstable where det < 0, edges at det = 0" +
                            " (real only where the damping is small enough: the tongue closes beyond)");
    }
    if (!request.parameter.empty()) {
        const auto parameter = symbol_named(out.determinant, request.parameter);
        if (!parameter) {
            throw ExpansionError("tongue: the linearisation about " + out.about + " does not depend on " + request.parameter +
                                 " (det = " + to_string(out.determinant) + ")");
        }
        const GiNaC::realsymbol p = GiNaC::ex_to<GiNaC::realsymbol>(*parameter);
        const auto sols = solve_polynomials({out.determinant}, {p});
        std::vector<ex> roots;
        for (const auto& s : sols.solutions) roots.push_back(s.values.at(p));
        if (roots.size() != 2) {
            throw ExpansionError("tongue: det = " + to_string(out.determinant) + " does not have two roots in " + request.parameter);
        }
        std::sort(roots.begin(), roots.end(), [&](const ex& a, const ex& b) { return sample(a, p, damping) < sample(b, p, damping); });
        const ex mid = (roots[0] + roots[1]) / 2;
        if (sample(out.determinant.subs(p == mid), p, damping) >= 0) {
            throw ExpansionError("tongue: the linearisation is unstable outside (" + to_string(roots[0]) + ", " + to_string(roots[1]) + "), not inside");
        }
        out.lower = roots[0];
        out.upper = roots[1];
    }
    return out;
}

}  // namespace secular
