// The steady states of an autonomous slow flow of several amplitudes (internal resonances, the
// autoparametric absorber): its fixed points at the certify values, found numerically with their
// stability and type, listed once per symmetric family; and in closed form where the engine can
// give it, the states with one amplitude excited (the semi-trivial ones, on an invariant
// subspace), the pitchfork where they lose stability to the coupled states, and the saturation
// of the excited amplitude on those.
#include "symbolic/algebra/radicals.h"
#include "symbolic/analysis/analysis.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/analysis/polynomial_system.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <sstream>

namespace secular {

using GiNaC::ex;

namespace {

// A polynomial in real variables with numeric coefficients: evaluated fast for Newton.
struct Polynomial {
    std::vector<double> coefficients;
    std::vector<std::vector<int>> powers;
};

// A product of numbers and parameters (one term of an expanded expression, the variables taken
// out) at the given values: each factor a double, multiplied in ascending order, so that the
// result does not depend on the order in which GiNaC keeps the factors (it differs between
// memory layouts, and the last digits of the fixed points did: tests/test_reproducible.cpp).
std::optional<double> product_at(const ex& c, const GiNaC::exmap& values) {
    std::vector<double> f;
    const auto factor = [&](const ex& e) -> bool {
        const ex v = GiNaC::evalf(e.subs(values, GiNaC::subs_options::no_pattern));
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return false;
        f.push_back(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
        return true;
    };
    if (GiNaC::is_a<GiNaC::mul>(c)) {
        for (std::size_t i = 0; i < c.nops(); ++i)
            if (!factor(c.op(i))) return std::nullopt;
    } else if (!factor(c)) {
        return std::nullopt;
    }
    std::sort(f.begin(), f.end());
    double r = 1;
    for (const double v : f) r *= v;
    return r;
}

// e (exact, in the variables and parameters) as a polynomial in the variables at the values:
// like terms summed in ascending order, the terms sorted by their powers (layout-independent).
bool to_polynomial(const ex& e, const std::vector<GiNaC::realsymbol>& vars, const GiNaC::exmap& values, Polynomial& out) {
    const ex p = e.expand();
    for (const auto& v : vars)
        if (!p.is_polynomial(v)) return false;
    std::map<std::vector<int>, std::vector<double>> terms;
    const auto term = [&](const ex& t) {
        std::vector<int> powers;
        ex c = t;
        for (const auto& v : vars) {
            const int d = t.degree(v);
            powers.push_back(d);
            c = c.coeff(v, d);
        }
        const auto n = product_at(c, values);
        if (!n) return false;
        terms[powers].push_back(*n);
        return true;
    };
    if (GiNaC::is_a<GiNaC::add>(p)) {
        for (std::size_t i = 0; i < p.nops(); ++i)
            if (!term(p.op(i))) return false;
    } else if (!p.is_zero() && !term(p)) {
        return false;
    }
    for (auto& [powers, list] : terms) {
        std::sort(list.begin(), list.end());
        double sum = 0;
        for (const double v : list) sum += v;
        out.coefficients.push_back(sum);
        out.powers.push_back(powers);
    }
    return true;
}

double power(double x, int n) {
    double r = 1;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
}

double evaluate(const Polynomial& p, const Eigen::VectorXd& x) {
    double s = 0;
    for (std::size_t t = 0; t < p.coefficients.size(); ++t) {
        double v = p.coefficients[t];
        for (std::size_t i = 0; i < p.powers[t].size(); ++i) v *= power(x[static_cast<Eigen::Index>(i)], p.powers[t][i]);
        s += v;
    }
    return s;
}

double derivative(const Polynomial& p, const Eigen::VectorXd& x, std::size_t j) {
    double s = 0;
    for (std::size_t t = 0; t < p.coefficients.size(); ++t) {
        const int k = p.powers[t][j];
        if (k == 0) continue;
        double v = p.coefficients[t] * k;
        for (std::size_t i = 0; i < p.powers[t].size(); ++i) v *= power(x[static_cast<Eigen::Index>(i)], i == j ? k - 1 : p.powers[t][i]);
        s += v;
    }
    return s;
}

struct System {
    std::vector<Polynomial> f;
    Eigen::VectorXd value(const Eigen::VectorXd& x) const {
        Eigen::VectorXd v(static_cast<Eigen::Index>(f.size()));
        for (std::size_t i = 0; i < f.size(); ++i) v[static_cast<Eigen::Index>(i)] = evaluate(f[i], x);
        return v;
    }
    Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) const {
        const auto n = static_cast<Eigen::Index>(f.size());
        Eigen::MatrixXd j(n, n);
        for (Eigen::Index r = 0; r < n; ++r)
            for (Eigen::Index c = 0; c < n; ++c) j(r, c) = derivative(f[static_cast<std::size_t>(r)], x, static_cast<std::size_t>(c));
        return j;
    }
};

// Damped Newton; false when it does not converge or the Jacobian is singular.
bool newton(const System& s, Eigen::VectorXd& x) {
    Eigen::VectorXd fx = s.value(x);
    for (int it = 0; it < 80; ++it) {
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(s.jacobian(x));
        if (!(std::abs(lu.determinant()) > 1e-300)) return false;
        const Eigen::VectorXd dx = -lu.solve(fx);
        if (!dx.allFinite()) return false;
        if (dx.norm() < 1e-13 * (1 + x.norm())) {
            x += dx;
            return x.allFinite();
        }
        double lambda = 1;
        Eigen::VectorXd trial, ft;
        for (; lambda > 1e-4; lambda /= 2) {
            trial = x + lambda * dx;
            ft = s.value(trial);
            if (ft.allFinite() && ft.norm() <= (1 - lambda / 4) * fx.norm()) break;
        }
        if (lambda <= 1e-4) return false;
        x = trial;
        fx = ft;
    }
    return false;
}

// The certify value of every parameter (eps at the first of certify.eps); the names without one.
GiNaC::exmap values_of(const Spec& spec, const std::vector<ex>& exprs, std::vector<std::string>& missing, std::map<std::string, ex>& used) {
    GiNaC::exmap m;
    for (const auto& e : exprs) {
        for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::symbol>(*it) || m.count(*it)) continue;
            const std::string name = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
            if (name == spec.small_name && spec.certify && !spec.certify->eps.empty()) {
                m[*it] = GiNaC::numeric(spec.certify->eps.front());
                used[name] = m[*it];
                continue;
            }
            if (std::find(spec.parameters.begin(), spec.parameters.end(), name) == spec.parameters.end()) continue;
            if (spec.certify) {
                const auto p = spec.certify->parameters.find(name);
                if (p != spec.certify->parameters.end()) {
                    ex v = p->second;
                    if (!spec.certify->eps.empty()) v = v.subs(spec.small() == GiNaC::numeric(spec.certify->eps.front()));
                    m[*it] = GiNaC::evalf(v);
                    used[name] = m[*it];
                    continue;
                }
            }
            if (std::find(missing.begin(), missing.end(), name) == missing.end()) missing.push_back(name);
        }
    }
    return m;
}

std::optional<double> number(const ex& e) {
    const ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (std::abs(n.imag().to_double()) > 1e-12 * (1 + std::abs(n.real().to_double()))) return std::nullopt;
    const double d = n.real().to_double();
    return std::isfinite(d) ? std::optional<double>(d) : std::nullopt;
}

// The flow in Cartesian form, A_j = x_j + I y_j: two real equations per amplitude.
struct Cartesian {
    std::vector<GiNaC::realsymbol> vars;  // x_1, y_1, x_2, ...
    std::vector<ex> rhs;
    GiNaC::exmap to;                      // a_j -> x_j + I y_j, ab_j -> x_j - I y_j
};
Cartesian cartesian_of(const SlowFlow& flow) {
    Cartesian c;
    for (const auto& amp : flow.amps) {
        c.vars.emplace_back("x_" + amp.name);
        c.vars.emplace_back("y_" + amp.name);
        const ex z = c.vars[c.vars.size() - 2] + GiNaC::I * c.vars.back();
        c.to[amp.a] = z;
        c.to[amp.ab] = c.vars[c.vars.size() - 2] - GiNaC::I * c.vars.back();
    }
    for (const auto& amp : flow.amps) {
        const ex f = amp.rhs.subs(c.to, GiNaC::subs_options::no_pattern).expand();
        c.rhs.push_back(flow.positive.real_part(f).expand());
        c.rhs.push_back(flow.positive.imag_part(f).expand());
    }
    return c;
}

}  // namespace

std::vector<std::vector<int>> sign_symmetries(const SlowFlow& flow) {
    const std::size_t n = flow.amps.size();
    std::vector<std::vector<int>> out;
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
        GiNaC::exmap flip;
        std::vector<int> s(n, 1);
        for (std::size_t j = 0; j < n; ++j) {
            if (mask & (1u << j)) {
                s[j] = -1;
                flip[flow.amps[j].a] = -flow.amps[j].a;
                flip[flow.amps[j].ab] = -flow.amps[j].ab;
            }
        }
        bool invariant = true;
        for (std::size_t j = 0; j < n && invariant; ++j) {
            const ex d = (flow.amps[j].rhs.subs(flip, GiNaC::subs_options::no_pattern) - s[j] * flow.amps[j].rhs).expand();
            invariant = d.is_zero();
        }
        if (invariant) out.push_back(s);
    }
    return out;
}


std::vector<FixedPoint> multi_amplitude_fixed_points(const Spec& spec, const Derivation& d, const SlowFlow& flow, const PolarForm& polar, std::string& skipped) {
    std::vector<FixedPoint> out;
    const std::size_t n = flow.amps.size();
    const Cartesian c = cartesian_of(flow);
    std::vector<std::string> missing;
    std::map<std::string, ex> used;
    const GiNaC::exmap values = values_of(spec, c.rhs, missing, used);
    if (!missing.empty()) {
        std::string names;  // in the order of the spec's `parameters:` (not of GiNaC's terms, which moves)
        for (const auto& m : spec.parameters)
            if (std::find(missing.begin(), missing.end(), m) != missing.end()) names += (names.empty() ? "" : ", ") + m;
        skipped = "a flow of " + std::to_string(n) + " amplitudes has no closed-form fixed points here, and the numerical search needs a value of every parameter: give " +
                  names + " in certify.parameters";
        return out;
    }
    System sys;
    for (const auto& r : c.rhs) {
        Polynomial p;
        if (!to_polynomial(r, c.vars, values, p)) {
            skipped = "the slow flow is not a polynomial in the amplitudes (" + to_string(r) + "): the numerical search for its fixed points needs one";
            return out;
        }
        sys.f.push_back(std::move(p));
    }
    // Starts: rest, then scattered directions from 1e-2 to 10 in size, a third of them on each
    // invariant subspace where one amplitude is zero (Newton keeps to it: the semi-trivial states).
    const auto dim = static_cast<Eigen::Index>(c.vars.size());
    std::mt19937 gen(20261224);  // the same starts on every run
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> decades(-2, 1);
    std::vector<Eigen::VectorXd> roots;
    for (int i = 0; i < 400; ++i) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(dim);
        if (i > 0) {
            for (Eigen::Index k = 0; k < dim; ++k) x[k] = normal(gen);
            const int sub = i % static_cast<int>(n + 1);
            if (sub < static_cast<int>(n)) x.segment(2 * sub, 2).setZero();
            if (x.norm() == 0) continue;
            x *= std::pow(10.0, decades(gen)) / x.norm();
        }
        if (!newton(sys, x)) continue;
        if (std::none_of(roots.begin(), roots.end(), [&](const Eigen::VectorXd& r) { return (r - x).norm() < 1e-7 * (1 + r.norm()); })) roots.push_back(x);
    }
    // Clean zeros (exactly on an invariant subspace), then the order: by the number of excited
    // amplitudes, then by size.
    double largest = 0;
    for (const auto& r : roots) largest = std::max(largest, r.norm());
    for (auto& r : roots) {
        for (std::size_t j = 0; j < n; ++j)
            if (std::hypot(r[static_cast<Eigen::Index>(2 * j)], r[static_cast<Eigen::Index>(2 * j + 1)]) < 1e-9 * (1 + largest)) r.segment(static_cast<Eigen::Index>(2 * j), 2).setZero();
    }
    const auto excited = [n](const Eigen::VectorXd& x) {
        int e = 0;
        for (std::size_t j = 0; j < n; ++j) e += x.segment(static_cast<Eigen::Index>(2 * j), 2).norm() > 0 ? 1 : 0;
        return e;
    };
    std::stable_sort(roots.begin(), roots.end(), [&](const auto& a, const auto& b) {
        return excited(a) != excited(b) ? excited(a) < excited(b) : a.norm() < b.norm();
    });
    const auto symmetries = sign_symmetries(flow);
    std::vector<Eigen::VectorXd> kept;
    std::vector<double> frequency(n, 0);
    std::vector<std::optional<PhysicalScale>> scales(n);  // of the coordinate amplitude j leads, per unit |A_j|
    for (std::size_t j = 0; j < n; ++j) {
        scales[j] = physical_scale(spec, d, d.amplitudes.size() == n ? d.amplitudes[j].name : flow.amps[j].name);
        if (scales[j]) frequency[j] = number(scales[j]->frequency.subs(values)).value_or(0);
    }
    for (const auto& x : roots) {
        // A symmetric copy of a point already listed: counted there.
        bool copy = false;
        for (std::size_t k = 0; k < kept.size() && !copy; ++k) {
            for (const auto& s : symmetries) {
                Eigen::VectorXd image = x;
                for (std::size_t j = 0; j < n; ++j) image.segment(static_cast<Eigen::Index>(2 * j), 2) *= s[j];
                if ((image - kept[k]).norm() >= 1e-7 * (1 + x.norm()) || (image - x).norm() < 1e-12) continue;
                copy = true;
                FixedPoint& fp = out[k];
                ++fp.copies;
                std::string flipped, shift;
                for (std::size_t j = 0; j < n; ++j)
                    if (s[j] < 0) flipped += (flipped.empty() ? "" : ", ") + flow.amps[j].name + " -> -" + flow.amps[j].name;
                // The same motion shifted in time when one shift turns every flipped amplitude's
                // oscillation by pi and every other one's by a multiple of 2 pi.
                double lowest = 0;
                for (std::size_t j = 0; j < n; ++j)
                    if (s[j] < 0 && frequency[j] > 0) lowest = lowest == 0 ? frequency[j] : std::min(lowest, frequency[j]);
                bool same = lowest > 0;
                for (std::size_t j = 0; j < n && same; ++j) {
                    const double turns = frequency[j] / lowest;  // in units of pi
                    same = std::abs(turns - std::round(turns)) < 1e-9 && (static_cast<long>(std::round(turns)) % 2 == (s[j] < 0 ? 1 : 0));
                }
                fp.note = "listed once for " + std::to_string(fp.copies) + " fixed points: " + flipped + " maps the slow flow onto itself" +
                          (same ? ", and that copy is the same steady motion shifted in time by half a period of the flipped amplitude's oscillation (a phase of pi)"
                                : ", and that copy has the same amplitudes, stability and type");
                break;
            }
        }
        if (copy) continue;
        kept.push_back(x);
        FixedPoint fp;
        const Eigen::MatrixXd j = sys.jacobian(x);
        const Eigen::VectorXcd l = Eigen::EigenSolver<Eigen::MatrixXd>(j, false).eigenvalues();
        fp.type = fixed_point_type(std::span<const std::complex<double>>(l.data(), static_cast<std::size_t>(l.size())));
        fp.stable = is_stable(fp.type);
        fp.classification = to_string(fp.type);
        fp.jacobian = GiNaC::matrix(static_cast<unsigned>(dim), static_cast<unsigned>(dim));
        for (Eigen::Index r = 0; r < dim; ++r)
            for (Eigen::Index k = 0; k < dim; ++k) fp.jacobian(static_cast<unsigned>(r), static_cast<unsigned>(k)) = GiNaC::numeric(j(r, k));
        fp.trace = GiNaC::numeric(j.trace());
        fp.determinant = GiNaC::numeric(j.determinant());
        std::vector<std::complex<double>> ev(l.begin(), l.end());
        // In a fixed order whatever the eigensolver's: by the real part (to 1e-9, so that a pair
        // of equal real parts is not ordered by rounding), then the size of the imaginary part.
        double top = 0;
        for (const auto& v : ev) top = std::max(top, std::abs(v));
        const double grain = 1e-9 * (1 + top);
        std::sort(ev.begin(), ev.end(), [grain](const auto& a, const auto& b) {
            const double ra = std::round(a.real() / grain), rb = std::round(b.real() / grain);
            if (ra != rb) return ra < rb;
            if (std::abs(std::abs(a.imag()) - std::abs(b.imag())) > grain) return std::abs(a.imag()) < std::abs(b.imag());
            return a.imag() < b.imag();
        });
        for (const auto& v : ev) fp.eigenvalues.push_back(GiNaC::numeric(v.real()) + GiNaC::I * GiNaC::numeric(std::abs(v.imag()) < 1e-14 ? 0.0 : v.imag()));
        std::string zero, on;
        for (std::size_t k = 0; k < n; ++k) {
            const double re = x[static_cast<Eigen::Index>(2 * k)], im = x[static_cast<Eigen::Index>(2 * k + 1)];
            const double r = std::hypot(re, im);
            const std::string rn = k < polar.radius.size() ? polar.radius[k].get_name() : "R_" + flow.amps[k].name;
            const std::string pn = k < polar.phase.size() ? polar.phase[k].get_name() : "phi_" + flow.amps[k].name;
            fp.values[rn] = GiNaC::numeric(r);
            if (r > 0) fp.values[pn] = GiNaC::numeric(std::atan2(im, re));
            if (scales[k]) {
                if (const auto f = number(scales[k]->scale.subs(values))) fp.values["amplitude of " + scales[k]->coordinate] = GiNaC::numeric(*f * r);
            }
            (r > 0 ? on : zero) += std::string((r > 0 ? on : zero).empty() ? "" : ", ") + flow.amps[k].name;
        }
        fp.kind = on.empty() ? "trivial" : (zero.empty() ? "coupled" : "semi-trivial (" + zero + " = 0, only " + on + " excited)");
        fp.at = used;
        out.push_back(std::move(fp));
    }
    if (out.empty()) skipped = "the numerical search (Newton from 400 starts at the certify values) found no fixed point";
    if (!out.empty() && out.front().kind != "trivial") {
        // Say why rest is missing: the amplitudes whose equations do not vanish there.
        GiNaC::exmap rest;
        for (const auto& amp : flow.amps) {
            rest[amp.a] = 0;
            rest[amp.ab] = 0;
        }
        std::string driven;
        for (const auto& amp : flow.amps)
            if (!amp.rhs.subs(rest, GiNaC::subs_options::no_pattern).expand().is_zero()) driven += (driven.empty() ? "" : ", ") + amp.name;
        if (!driven.empty()) out.front().note = "the trivial state is not a fixed point: the forcing drives " + driven + (out.front().note.empty() ? "" : "; " + out.front().note);
    }
    return out;
}

std::vector<Pitchfork> pitchforks(const Spec& spec, const Derivation& d, const SlowFlow& flow, const SolveLimits& limits) {
    std::vector<Pitchfork> out;
    const std::size_t n = flow.amps.size();
    for (std::size_t e = 0; e < n; ++e) {
        std::vector<const SlowAmplitude*> zeroed;
        GiNaC::exmap zero;
        for (std::size_t j = 0; j < n; ++j) {
            if (j == e) continue;
            zeroed.push_back(&flow.amps[j]);
            zero[flow.amps[j].a] = 0;
            zero[flow.amps[j].ab] = 0;
        }
        // The others' zero must be invariant: their equations vanish there whatever the excited one.
        bool invariant = true;
        for (const auto* z : zeroed) invariant = invariant && z->rhs.subs(zero, GiNaC::subs_options::no_pattern).expand().is_zero();
        if (!invariant || zeroed.size() != 1) continue;
        const SlowAmplitude& ex_amp = flow.amps[e];
        const SlowAmplitude& z_amp = *zeroed.front();
        Pitchfork pf;
        pf.excited = ex_amp.name;
        pf.about = z_amp.name + " = 0";
        // The semi-trivial state: the excited amplitude's own equation, in Cartesian form.
        const GiNaC::realsymbol x("x"), y("y");
        const GiNaC::exmap to{{ex_amp.a, x + GiNaC::I * y}, {ex_amp.ab, x - GiNaC::I * y}};
        const ex g = ex_amp.rhs.subs(zero, GiNaC::subs_options::no_pattern).subs(to, GiNaC::subs_options::no_pattern).expand();
        std::vector<RealEquation> planar{{"x", x, flow.positive.real_part(g).expand()}, {"y", y, flow.positive.imag_part(g).expand()}};
        const auto states = fixed_points(planar, {}, limits, nullptr);
        std::vector<const FixedPoint*> nonzero;
        for (const auto& s : states) {
            const bool rest = s.values.count("x") && s.values.at("x").is_zero() && s.values.count("y") && s.values.at("y").is_zero();
            if (!rest && s.values.count("x") && s.values.count("y")) nonzero.push_back(&s);
        }
        if (nonzero.size() != 1) continue;  // the excited amplitude alone: one forced state (a linear equation), else not handled here
        const ex xs = nonzero.front()->values.at("x"), ys = nonzero.front()->values.at("y");
        const auto scale = physical_scale(spec, d, d.amplitudes.size() == n ? d.amplitudes[e].name : ex_amp.name);
        const ex factor = scale ? scale->scale : ex(2);
        pf.coordinate = scale ? scale->coordinate : ex_amp.name;
        pf.semi_trivial = (factor * sqrt((xs * xs + ys * ys).normal())).normal();
        // The zeroed amplitude's linearisation on the semi-trivial state (A = u + I v, linear in u, v).
        const GiNaC::realsymbol u("u"), v("v");
        const ex lin = linear_part(z_amp.rhs, {&z_amp});
        const GiNaC::exmap zto{{z_amp.a, u + GiNaC::I * v}, {z_amp.ab, u - GiNaC::I * v}};
        const ex f = lin.subs(zto, GiNaC::subs_options::no_pattern).subs(to, GiNaC::subs_options::no_pattern).expand();
        const ex re = flow.positive.real_part(f).expand(), im = flow.positive.imag_part(f).expand();
        const ex m00 = re.coeff(u, 1), m01 = re.coeff(v, 1), m10 = im.coeff(u, 1), m11 = im.coeff(v, 1);
        const ex det_e = (m00 * m11 - m01 * m10).expand();  // in x, y: any state of the excited amplitude
        const GiNaC::exmap on{{x, xs}, {y, ys}};
        pf.condition = det_e.subs(on, GiNaC::subs_options::no_pattern).normal();
        pf.trace = (m00 + m11).subs(on, GiNaC::subs_options::no_pattern).normal();
        // The forcing amplitude: the parameter of the excited equation's term free of every amplitude.
        GiNaC::exmap all_zero = zero;
        all_zero[ex_amp.a] = 0;
        all_zero[ex_amp.ab] = 0;
        const ex forcing = ex_amp.rhs.subs(all_zero, GiNaC::subs_options::no_pattern);
        std::vector<std::string> candidates;
        for (const auto& p : spec.parameters)
            if (symbol_named(forcing, p)) candidates.push_back(p);
        std::vector<std::string> missing;
        std::map<std::string, ex> used;
        const GiNaC::exmap values = values_of(spec, {pf.condition, pf.semi_trivial, det_e}, missing, used);
        if (candidates.size() == 1) {
            pf.parameter = candidates.front();
            const GiNaC::realsymbol p = GiNaC::ex_to<GiNaC::realsymbol>(*symbol_named(forcing, pf.parameter));
            const auto sols = solve_polynomials({pf.condition.numer()}, {p}, limits);
            for (const auto& s : sols.solutions) {
                const ex t = s.values.at(p);
                const auto at = missing.empty() ? number(t.subs(values)) : std::nullopt;
                if (at && *at > 0) {
                    pf.threshold = t;
                    pf.threshold_value = *at;
                    break;
                }
                if (!missing.empty() && pf.threshold.is_zero()) pf.threshold = t;
            }
            if (pf.threshold.is_zero() && missing.empty()) {
                GiNaC::exmap others = values;
                others.erase(p);
                for (const double r : numeric_real_roots(pf.condition.numer().subs(others).expand(), p)) {
                    if (r > 0) {
                        pf.threshold_value = r;
                        break;
                    }
                }
                if (pf.threshold_value) pf.note = "the threshold has no closed form here: a root at the certify values";
            }
        }
        // Saturation: the zeroed amplitude's equation linear in it (dA = alpha A + beta conj(A), alpha
        // and beta in the excited amplitude), so that A != 0 at a fixed point needs det = 0, a
        // condition on the excited amplitude alone, whatever the forcing.
        if ((lin - z_amp.rhs).expand().is_zero()) {
            const GiNaC::realsymbol R("R");
            const ex d0 = det_e.subs(GiNaC::exmap{{x, R}, {y, 0}}).expand();
            bool rotation = true;
            for (const auto& [cx, cy] : {std::pair<int, int>{3, 4}, {5, 12}}) {
                const int h = cx == 3 ? 5 : 13;
                rotation = rotation && (det_e.subs(GiNaC::exmap{{x, R * GiNaC::numeric(cx, h)}, {y, R * GiNaC::numeric(cy, h)}}) - d0).expand().is_zero();
            }
            if (rotation && d0.has(R)) {
                const auto sols = solve_polynomials({d0}, {R}, limits);
                for (const auto& s : sols.solutions) {
                    const ex r = s.values.at(R);
                    const auto at = missing.empty() ? number(r.subs(values)) : std::nullopt;
                    if ((at && *at > 0) || (!missing.empty() && pf.saturation.is_zero() && !r.is_zero())) {
                        pf.saturation = (factor * r).normal();
                        if (at) pf.saturation_value = *number((factor * r).subs(values));
                        if (at) break;
                    }
                }
            }
        }
        for (const auto& [k, val] : used) pf.at[k] = val;
        // Printed: the squares out of the roots (sqrt(256*a1^2*...) -> 16*abs(a1)*sqrt(...)).
        pf.semi_trivial = take_squares_out_of_roots(pf.semi_trivial);
        pf.threshold = take_squares_out_of_roots(pf.threshold);
        pf.saturation = take_squares_out_of_roots(pf.saturation);
        out.push_back(std::move(pf));
    }
    return out;
}

}  // namespace secular
