#include "study/response.h"
#include "study/numbers.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "io/text.h"
#include "numeric/continuation.h"
#include "plot/toolkit.h"
#include "numeric/generated_integrate.h"
#include "plot/gnuplot.h"
#include "numeric/lambdify.h"
#include "symbolic/algebra/ginac_util.h"
#include "study/map_common.h"
#include "study/seed.h"
#include "study/simulation.h"
#include "symbolic/print/tex_names.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <numeric>
#include <sstream>

namespace secular {

namespace {

using GiNaC::ex;
namespace fs = std::filesystem;

using text::join;

double real_value(const ex& e, const std::string& what) {
    const ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        throw InputError({}, "response: " + what + " = " + to_string(e) + " is not a real number");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// Everything the computation needs from the spec and the request.
struct Setup {
    double eps = 0.1;
    std::map<std::string, double> values;  // every parameter but the continued one
    GiNaC::exmap numbers;                  // the same, and eps, as a substitution
    std::size_t coordinate = 0;
};

Setup resolve(const Study& study, const ResponseRequest& r) {
    const Spec& spec = study.spec();
    const SourceLocation where{spec.file, 0, 0};
    const auto& ps = spec.parameters;
    if (std::find(ps.begin(), ps.end(), r.parameter) == ps.end())
        throw InputError(where, "--parameter " + r.parameter + ": unknown parameter (the parameters are: " + (ps.empty() ? "none" : join(ps)) + ")");
    if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || !(r.lo < r.hi))
        throw InputError({"--range", 0, 0}, "the range " + text::finite_number(r.lo) + ":" + text::finite_number(r.hi) + " must be finite with LO < HI");
    if (r.points < 2) throw InputError({"--points", 0, 0}, "at least 2 grid points");
    if (!r.over.empty()) {
        if (std::find(ps.begin(), ps.end(), r.over) == ps.end())
            throw InputError({"--over", 0, 0}, "--over " + r.over + ": unknown parameter (the parameters are: " + (ps.empty() ? "none" : join(ps)) + ")");
        if (r.over == r.parameter) throw InputError({"--over", 0, 0}, "--over " + r.over + ": it is the parameter of the range; give another");
    }
    Setup s;
    if (r.eps) {
        s.eps = *r.eps;
    } else if (spec.certify && !spec.certify->eps.empty()) {
        s.eps = spec.certify->eps.front();
    }
    if (!std::isfinite(s.eps) || !(s.eps > 0)) throw InputError({"--eps", 0, 0}, spec.small_name + " must be a finite positive number");
    const StudyNumbers at = study.at(s.eps);
    if (spec.certify) {
        for (const auto& [name, value] : spec.certify->parameters) {
            if (name != r.parameter && name != r.over) s.values[name] = at.value(value, "the parameter " + name);
        }
    }
    for (const auto& [name, value] : r.set) {
        if (std::find(ps.begin(), ps.end(), name) == ps.end())
            throw InputError({"--set", 0, 0}, "--set " + name + ": unknown parameter (the parameters are: " + (ps.empty() ? "none" : join(ps)) + ")");
        if (name == r.parameter) throw InputError({"--set", 0, 0}, "--set " + name + ": it is the parameter of the range");
        if (name == r.over) throw InputError({"--set", 0, 0}, "--set " + name + ": it is the parameter of --over, which gives its values");
        if (!std::isfinite(value)) throw InputError({"--set", 0, 0}, "--set " + name + ": not a finite number");
        s.values[name] = value;
    }
    for (const auto& name : ps) {
        if (name != r.parameter && name != r.over && s.values.count(name) == 0)
            throw InputError(where, "no value for the parameter '" + name + "': give --set " + name + "=V");
    }
    for (const auto& [name, value] : s.values) s.numbers[spec.symbols.at(name)] = value;
    s.numbers[spec.small()] = s.eps;
    if (!r.coordinate.empty()) {
        std::size_t i = 0;
        while (i < spec.physical_coordinates().size() && spec.physical_coordinates()[i].name != r.coordinate) ++i;
        if (i == spec.physical_coordinates().size()) throw InputError(where, "--coordinate " + r.coordinate + ": not a coordinate of the spec");
        s.coordinate = i;
    }
    return s;
}

// The autonomous slow flow in Cartesian form D_j = x_j + I y_j, the parameter values put in,
// as residual and Jacobian for the continuation.
struct SlowSystem {
    std::vector<GiNaC::realsymbol> state;  // x_1, y_1, x_2, ...
    std::vector<ex> rhs;
    std::shared_ptr<numeric::Lambdified> f, jacobian;  // inputs: state, then the parameter
    std::size_t dim() const { return state.size(); }
};

// The flow continued: the reconstituted flow of every slow scale the spec carries (order 0 or its
// number of scales), else the first order's (order 1, or a spec of one slow scale).
int flow_order(const Analysis& a, const Spec& spec, int requested) {
    int carried = a.reconstituted.orders > 1 ? a.reconstituted.orders : 1;
    // By default, the first order where the reconstituted flow has no autonomous frame (its note says why).
    if (requested == 0 && !a.reconstituted.frame.found) carried = 1;
    if (requested != 0 && requested != 1 && requested != carried)
        throw InputError({"--order", 0, 0}, "--order " + std::to_string(requested) + ": the slow flow of " + spec.name + " carries " + std::to_string(carried) +
                                                " slow scale" + (carried == 1 ? "" : "s") + "; give --order 1 (the first) or " + std::to_string(carried) + " (all)");
    return requested == 1 ? 1 : carried;
}

// `second`: a second parameter left free (the fold curves' Q), an input after the parameter.
SlowSystem slow_system(const Analysis& a, const Spec& spec, const Setup& s, const std::string& parameter, int order, const std::string& second = "") {
    const SourceLocation where{spec.file, 0, 0};
    const bool whole = order > 1;
    const SlowFlow& flow = whole ? a.reconstituted.autonomous : a.autonomous;
    if (!(whole ? a.reconstituted.frame : a.frame).found) throw InputError(where, "response: no rotating frame makes the slow flow autonomous: it has no fixed points to trace");
    if (!flow.states.empty())
        throw InputError(where, "response: the slow flow has real states besides the amplitudes (" + flow.state_names() + "): not supported");
    if (flow.amps.empty()) throw InputError(where, "response: the slow flow has no amplitudes");
    SlowSystem sys;
    GiNaC::exmap cartesian;
    for (const auto& amp : flow.amps) {
        sys.state.emplace_back("x_" + amp.name);
        sys.state.emplace_back("y_" + amp.name);
        const ex z = sys.state[sys.state.size() - 2] + GiNaC::I * sys.state.back();
        cartesian[amp.a] = z;
        cartesian[amp.ab] = z.conjugate();
    }
    for (const auto& amp : flow.amps) {
        const ex f = amp.rhs.subs(cartesian, GiNaC::subs_options::no_pattern).subs(s.numbers, GiNaC::subs_options::no_pattern).expand();
        if (f.has(flow.T)) throw InputError(where, "response: the slow flow of " + amp.name + " depends on the slow time in its rotating frame");
        sys.rhs.push_back(flow.positive.real_part(f).expand());
        sys.rhs.push_back(flow.positive.imag_part(f).expand());
    }
    const GiNaC::realsymbol p = GiNaC::ex_to<GiNaC::realsymbol>(spec.symbols.at(parameter));
    std::vector<ex> inputs(sys.state.begin(), sys.state.end());
    inputs.push_back(p);
    if (!second.empty()) inputs.push_back(spec.symbols.at(second));
    std::vector<ex> jac;
    for (const auto& f : sys.rhs) {
        for (const auto& v : inputs) jac.push_back(f.diff(GiNaC::ex_to<GiNaC::symbol>(v)));
    }
    try {
        sys.f = std::make_shared<numeric::Lambdified>(sys.rhs, inputs);
        sys.jacobian = std::make_shared<numeric::Lambdified>(jac, inputs);
    } catch (const std::invalid_argument& e) {
        throw InputError(where, std::string("response: the slow flow cannot be evaluated with ") + parameter + (second.empty() ? "" : " and " + second) +
                                    " as the only free parameter" + (second.empty() ? "" : "s") + ": " + e.what());
    }
    return sys;
}

numeric::ContinuationProblem problem_of(const SlowSystem& sys) {
    numeric::ContinuationProblem pb;
    pb.dim = sys.dim();
    const std::size_t m = pb.dim;
    auto buffer = std::make_shared<std::vector<double>>(m + 1);
    auto jbuf = std::make_shared<std::vector<double>>(m * (m + 1));
    auto f = sys.f;
    auto jac = sys.jacobian;
    pb.residual = [f, buffer, m](const double* x, double p, double* out) {
        std::copy(x, x + m, buffer->begin());
        (*buffer)[m] = p;
        (*f)(buffer->data(), out);
    };
    pb.jacobian = [jac, buffer, jbuf, m](const double* x, double p, double* jx, double* jp) {
        std::copy(x, x + m, buffer->begin());
        (*buffer)[m] = p;
        (*jac)(buffer->data(), jbuf->data());
        for (std::size_t r = 0; r < m; ++r) {
            for (std::size_t c = 0; c < m; ++c) jx[r * m + c] = (*jbuf)[r * (m + 1) + c];
            jp[r] = (*jbuf)[r * (m + 1) + m];
        }
    };
    return pb;
}

// The amplitude of the coordinate is sum_j c_j |D_j| (|D_j| = |A_j|): c_j from the leading-order
// part of the code model's reconstruction of the coordinate (its lowest power of eps), which
// for u = eps^p (A e^{i w t} + c.c.) is 2 eps^p at every t. Checked at two times: a
// leading order that is not one harmonic of each amplitude is refused.
std::vector<double> amplitude_factors(const Study& study, const Analysis& a, const Setup& s) {
    const Spec& spec = study.spec();
    const codegen::Model& model = study.model();
    const codegen::Flow& slow = model.flows.at(1);
    const Coordinate& c = spec.physical_coordinates()[s.coordinate];
    ex q = model.reconstruct.at(2 * s.coordinate);
    // eps = e^D with D the common denominator of the expansion's powers: a polynomial in e.
    int denominator = 1;
    for (const auto& term : c.expansion) denominator = std::lcm(denominator, term.power.denom().to_int());
    const GiNaC::possymbol e("e");  // positive: (e^2)^(1/2) = e
    q = q.subs(spec.small() == GiNaC::pow(e, denominator)).expand();
    const int low = q.ldegree(e);
    const ex leading = q.coeff(e, low);
    const double scale = std::pow(s.eps, static_cast<double>(low) / denominator);
    GiNaC::exmap numbers = s.numbers;
    std::vector<double> factors;
    for (const auto& amp : a.flow.amps) {
        GiNaC::exmap zero;
        ex re, im;
        for (std::size_t i = 0; i < slow.state.size(); ++i) {
            zero[slow.state[i]] = 0;
            if (slow.state_names[i] == "Re(" + amp.name + ")") re = slow.state[i];
            if (slow.state_names[i] == "Im(" + amp.name + ")") im = slow.state[i];
        }
        if (re.is_zero() || im.is_zero()) throw EngineError("response: the code model has no slow state for " + amp.name);
        double factor = 0;
        for (const double t : {0.0, 0.731}) {
            GiNaC::exmap at = zero;
            at[model.flows.at(0).time] = t;
            for (const auto& [k, v] : numbers) at[k] = v;
            GiNaC::exmap unit_re = at, unit_im = at;
            unit_re[re] = 1;
            unit_im[im] = 1;
            const double lr = real_value(leading.subs(unit_re, GiNaC::subs_options::no_pattern), "the leading order of " + c.name);
            const double li = real_value(leading.subs(unit_im, GiNaC::subs_options::no_pattern), "the leading order of " + c.name);
            const double f = std::hypot(lr, li);
            if (t > 0 && std::abs(f - factor) > 1e-9 * (1 + factor))
                throw InputError({spec.file, 0, 0}, "response: the leading order of " + c.name + " is not a single harmonic of " + amp.name);
            factor = f;
        }
        factors.push_back(factor * scale);
    }
    return factors;
}

double amplitude_of(const Eigen::VectorXd& x, const std::vector<double>& factors) {
    double a = 0;
    for (std::size_t j = 0; j < factors.size(); ++j) a += factors[j] * std::hypot(x[static_cast<Eigen::Index>(2 * j)], x[static_cast<Eigen::Index>(2 * j + 1)]);
    return a;
}

// The frequencies of the explicit time dependence of the equations at these values (the
// coefficients of t in sin, cos and exp): the sweeps run whole periods of the lowest, so
// that a run ends where the next one starts, in the phase of the forcing.
std::vector<double> forcing_frequencies(const Spec& spec, const GiNaC::exmap& numbers) {
    std::vector<double> out;
    const GiNaC::realsymbol t = spec.time();
    for (const auto& c : spec.physical_coordinates()) {
        for (auto it = c.rhs.preorder_begin(); it != c.rhs.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::function>(*it) || !it->has(t)) continue;
            ex w, phase;
            if (!linear_in(it->op(0), t, w, phase)) continue;
            if (GiNaC::ex_to<GiNaC::function>(*it).get_name() == "exp") w = (w / GiNaC::I).expand();
            const ex v = GiNaC::evalf(w.subs(numbers, GiNaC::subs_options::no_pattern));
            if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
                const double d = std::abs(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
                if (d > 0) out.push_back(d);
            }
        }
    }
    return out;
}

double lowest_leading_frequency(const Spec& spec, const GiNaC::exmap& numbers) {
    double w = 0;
    for (const auto& m : spec.leading) {
        if (m.kind != ModeKind::oscillator) continue;
        const GiNaC::ex v = GiNaC::evalf(m.frequency.subs(numbers, GiNaC::subs_options::no_pattern));
        const double f = GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real() ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : 1.0;
        w = w == 0 ? f : std::min(w, f);
    }
    return w > 0 ? w : 1.0;
}

// Half the peak-to-peak of samples, each extreme refined by the parabola through its neighbours.
double half_peak_to_peak(const std::vector<double>& v) {
    if (v.size() < 3) return 0;
    const auto refined = [&v](std::size_t i) {
        if (i == 0 || i + 1 == v.size()) return v[i];
        const double a = v[i - 1], b = v[i], c = v[i + 1], d = a - 2 * b + c;
        return d == 0 ? b : b - (c - a) * (c - a) / (8 * d);
    };
    const auto mx = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
    const auto mn = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
    return 0.5 * (refined(mx) - refined(mn));
}

struct SweepContext {
    const generated::GeneratedFlow* full = nullptr;
    std::vector<double> parameters;  // in the order of the generated system
    std::size_t slot = 0;            // of the continued parameter
    std::size_t coordinate = 0;      // index in the full state
    std::vector<std::size_t> positions;  // index in the full state of every physical coordinate
    double decay_time = 0;           // of the slow flow, in t
    std::string method = "dop853";   // of the integrations (ResponseRequest::method, auto resolved)
};

// The period of the lowest forcing frequency at p (of the lowest leading frequency where the
// equations are autonomous): the sweeps run whole periods of it. GiNaC: computed before the
// sweeps, never inside a grid point.
double forcing_period(const Spec& spec, GiNaC::exmap numbers, const GiNaC::ex& parameter, double p) {
    numbers[parameter] = p;
    const std::vector<double> w = forcing_frequencies(spec, numbers);
    const double omega = w.empty() ? lowest_leading_frequency(spec, numbers) : *std::min_element(w.begin(), w.end());
    return 2 * std::numbers::pi / omega;
}

// One grid value: whole forcing periods from t = 0, chunk by chunk, until the amplitude over
// the last periods of a chunk changes by less than 1e-5 of itself (at most 60 decay times).
// `amplitudes`: the same measure for every physical coordinate, over the last chunk's window.
// Numbers only (no GiNaC): safe on a grid's worker threads.
SweepPoint settle(const SweepContext& ctx, double p, double period, std::vector<double>& y, std::vector<double>& amplitudes) {
    std::vector<double> params = ctx.parameters;
    params[ctx.slot] = p;
    const double periods_per_chunk = std::max(20.0, std::ceil(ctx.decay_time / period));
    const double chunk = periods_per_chunk * period;
    constexpr int window_periods = 10, per_period = 64;
    numeric::IntegratorOptions options;
    options.method = ctx.method;
    options.rtol = 1e-10;
    options.atol = 1e-12;
    SweepPoint out;
    out.parameter = p;
    double previous = -1;
    const int max_chunks = static_cast<int>(std::ceil(60 * ctx.decay_time / chunk)) + 3;
    std::vector<std::vector<double>> q(ctx.positions.size());
    for (int k = 0; k < max_chunks; ++k) {
        io::check_interrupted();
        const std::vector<double> times = numeric::uniform_times(chunk - window_periods * period, chunk, window_periods * per_period + 1);
        for (auto& v : q) {
            v.clear();
            v.reserve(times.size());
        }
        numeric::integrate_flow(*ctx.full, params, 0, chunk, y, options, times, [&](double, const double* s) {
            for (std::size_t i = 0; i < q.size(); ++i) q[i].push_back(s[ctx.positions[i]]);
        });
        out.time += chunk;
        out.amplitude = half_peak_to_peak(q.at(ctx.coordinate / 2));
        if (k >= 2 && std::abs(out.amplitude - previous) < 1e-5 * out.amplitude + 1e-12) {
            out.settled = true;
            break;
        }
        previous = out.amplitude;
    }
    amplitudes.clear();
    for (const auto& v : q) amplitudes.push_back(half_peak_to_peak(v));
    return out;
}

// A fixed point of the slow flow at one parameter value, with its stability from the
// eigenvalues of the Jacobian there (+1 stable, -1 unstable, 0 neither) and the leading-order
// amplitude of each physical coordinate.
struct FixedPointAt {
    Eigen::VectorXd x;
    int stability = 0;
    std::vector<double> amplitudes;
};

int stability_at(const numeric::ContinuationProblem& pb, const Eigen::VectorXd& x, double p) {
    const auto m = static_cast<Eigen::Index>(pb.dim);
    Eigen::MatrixXd jx(m, m);
    std::vector<double> j(pb.dim * pb.dim), jp(pb.dim);
    pb.jacobian(x.data(), p, j.data(), jp.data());
    for (Eigen::Index r = 0; r < m; ++r)
        for (Eigen::Index c = 0; c < m; ++c) jx(r, c) = j[static_cast<std::size_t>(r * m + c)];
    const Eigen::VectorXcd l = Eigen::EigenSolver<Eigen::MatrixXd>(jx, false).eigenvalues();
    double largest = -INFINITY, size = 0;
    for (const auto& v : l) {
        largest = std::max(largest, v.real());
        size = std::max(size, std::abs(v));
    }
    const double tol = 1e-9 * (1 + size);
    return largest > tol ? -1 : (largest < -tol ? 1 : 0);
}

// Every fixed point at p: Newton from each branch's interpolated state across p, and the
// trivial state where it is one (a branch point of the continuation, where it may be split).
std::vector<FixedPointAt> fixed_points_at(const numeric::ContinuationProblem& pb, const numeric::ContinuationOptions& o,
                                          const std::vector<ResponseBranch>& branches, const std::vector<std::vector<double>>& factors, double p) {
    std::vector<Eigen::VectorXd> xs;
    const auto add = [&xs](const Eigen::VectorXd& x) {
        for (const auto& y : xs)
            if ((x - y).norm() <= 1e-7 * (1 + x.norm())) return;
        xs.push_back(x);
    };
    for (const auto& b : branches) {
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const auto& a = b.points[i];
            const auto& c = b.points[i + 1];
            if (p < std::min(a.parameter, c.parameter) || p > std::max(a.parameter, c.parameter) || a.parameter == c.parameter) continue;
            const double w = (p - a.parameter) / (c.parameter - a.parameter);
            Eigen::VectorXd x(static_cast<Eigen::Index>(a.state.size()));
            for (std::size_t k = 0; k < a.state.size(); ++k) x[static_cast<Eigen::Index>(k)] = (1 - w) * a.state[k] + w * c.state[k];
            if (numeric::solve_at(pb, p, x, o)) add(x);
        }
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pb.dim));
    Eigen::VectorXd f(static_cast<Eigen::Index>(pb.dim));
    pb.residual(zero.data(), p, f.data());
    if (f.norm() < 1e-12) add(zero);
    std::vector<FixedPointAt> out;
    for (const auto& x : xs) {
        FixedPointAt fp{x, stability_at(pb, x, p), {}};
        for (const auto& fc : factors) fp.amplitudes.push_back(fc.empty() ? 0.0 : amplitude_of(x, fc));
        out.push_back(std::move(fp));
    }
    return out;
}

double distance(const std::vector<double>& measured, const std::vector<double>& predicted, const std::vector<std::vector<double>>& factors) {
    double d = 0;
    for (std::size_t i = 0; i < measured.size() && i < predicted.size(); ++i)
        if (!factors[i].empty()) d += (measured[i] - predicted[i]) * (measured[i] - predicted[i]);
    return std::sqrt(d);
}

// The fixed point whose amplitudes are nearest to the measured ones (none: no fixed point at p).
const FixedPointAt* nearest(const std::vector<FixedPointAt>& fps, const std::vector<double>& measured, const std::vector<std::vector<double>>& factors) {
    const FixedPointAt* best = nullptr;
    double d = INFINITY;
    for (const auto& fp : fps) {
        const double e = distance(measured, fp.amplitudes, factors);
        if (e < d) {
            d = e;
            best = &fp;
        }
    }
    return best;
}

std::optional<Jump> largest_jump(const std::vector<SweepPoint>& sweep, const std::vector<ResponsePoint>& folds) {
    if (sweep.size() < 2) return std::nullopt;
    Jump j;
    double best = -1;
    for (std::size_t i = 0; i + 1 < sweep.size(); ++i) {
        if (sweep[i].at_rest && sweep[i + 1].at_rest) continue;  // the same invariant state twice: no jump
        const double d = std::abs(sweep[i + 1].amplitude - sweep[i].amplitude);
        if (d > best) {
            best = d;
            j.from = sweep[i].parameter;
            j.to = sweep[i + 1].parameter;
            j.before = sweep[i].amplitude;
            j.after = sweep[i + 1].amplitude;
        }
    }
    if (!(best > 0)) return std::nullopt;
    const double mid = 0.5 * (j.from + j.to), step = std::abs(j.to - j.from);
    for (const auto& f : folds) {
        if (!j.fold || std::abs(f.parameter - mid) < std::abs(*j.fold - mid)) j.fold = f.parameter;
    }
    if (j.fold) j.grid_steps = std::abs(mid - *j.fold) / step;
    return j;
}

// The amplitude of each stable solution at p (Newton from the branch's interpolated state).
std::vector<double> stable_amplitudes_at(const numeric::ContinuationProblem& pb, const numeric::ContinuationOptions& o,
                                         const std::vector<ResponseBranch>& branches, const std::vector<double>& factors, double p) {
    std::vector<double> out;
    for (const auto& b : branches) {
        if (!b.stable || !*b.stable) continue;
        for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
            const auto& a = b.points[i];
            const auto& c = b.points[i + 1];
            if (p < std::min(a.parameter, c.parameter) || p > std::max(a.parameter, c.parameter) || a.parameter == c.parameter) continue;
            const double w = (p - a.parameter) / (c.parameter - a.parameter);
            Eigen::VectorXd x(static_cast<Eigen::Index>(a.state.size()));
            for (std::size_t k = 0; k < a.state.size(); ++k) x[static_cast<Eigen::Index>(k)] = (1 - w) * a.state[k] + w * c.state[k];
            if (numeric::solve_at(pb, p, x, o)) out.push_back(amplitude_of(x, factors));
        }
    }
    return out;
}


// The two-parameter fold condition: G(x, p; q) = (F(x, p, q), det dF/dx) = 0, with unknowns
// (x, p) and parameter q, continued by numeric/continuation.h as any one-parameter problem; its
// turning points in q are the cusps (where the two folds of the one-parameter curves meet).
struct FoldSystem {
    std::size_t m = 0;  // of the slow state
    std::shared_ptr<numeric::Lambdified> g, jacobian;  // inputs x, p, q; g: m + 1 values; jacobian: (m + 1) x (m + 2)
};

FoldSystem fold_system(const Spec& spec, const SlowSystem& sys, const std::string& parameter, const std::string& curve) {
    FoldSystem fs;
    fs.m = sys.dim();
    if (fs.m > 8) throw InputError({"--curve", 0, 0}, "the fold curves: a slow flow of " + std::to_string(fs.m) + " real states is beyond the determinant's bound of 8");
    GiNaC::matrix j(static_cast<unsigned>(fs.m), static_cast<unsigned>(fs.m));
    for (std::size_t r = 0; r < fs.m; ++r)
        for (std::size_t c = 0; c < fs.m; ++c) j(static_cast<unsigned>(r), static_cast<unsigned>(c)) = sys.rhs[r].diff(sys.state[c]);
    std::vector<ex> g = sys.rhs;
    g.push_back(j.determinant().expand());
    std::vector<ex> inputs(sys.state.begin(), sys.state.end());
    inputs.push_back(spec.symbols.at(parameter));
    inputs.push_back(spec.symbols.at(curve));
    std::vector<ex> jac;
    for (const auto& f : g)
        for (const auto& v : inputs) jac.push_back(f.diff(GiNaC::ex_to<GiNaC::symbol>(v)));
    try {
        fs.g = std::make_shared<numeric::Lambdified>(g, inputs);
        fs.jacobian = std::make_shared<numeric::Lambdified>(jac, inputs);
    } catch (const std::invalid_argument& e) {
        throw InputError({"--curve", 0, 0}, "the fold condition in " + parameter + " and " + curve + " cannot be evaluated: " + e.what());
    }
    return fs;
}

// G as a problem in (x, p) with parameter q.
numeric::ContinuationProblem fold_problem(const FoldSystem& fs) {
    numeric::ContinuationProblem pb;
    const std::size_t m = fs.m;
    pb.dim = m + 1;
    auto in = std::make_shared<std::vector<double>>(m + 2);
    auto out = std::make_shared<std::vector<double>>((m + 1) * (m + 2));
    auto g = fs.g;
    auto jac = fs.jacobian;
    pb.residual = [g, in, m](const double* z, double q, double* f) {
        std::copy(z, z + m + 1, in->begin());
        (*in)[m + 1] = q;
        (*g)(in->data(), f);
    };
    pb.jacobian = [jac, in, out, m](const double* z, double q, double* jz, double* jq) {
        std::copy(z, z + m + 1, in->begin());
        (*in)[m + 1] = q;
        (*jac)(in->data(), out->data());
        for (std::size_t r = 0; r <= m; ++r) {
            for (std::size_t c = 0; c <= m; ++c) jz[r * (m + 1) + c] = (*out)[r * (m + 2) + c];
            jq[r] = (*out)[r * (m + 2) + m + 1];
        }
    };
    return pb;
}

// The one-parameter problem in p of a function of (x, p, q) at a fixed q: `f` gives `rows`
// values of which the first m are the residual, `jacobian` their derivatives, `rows` x (m + 2)
// row-major (the columns x, p, q). Buffers of its own: one problem a thread.
numeric::ContinuationProblem at_fixed_second(const std::shared_ptr<numeric::Lambdified>& f, const std::shared_ptr<numeric::Lambdified>& jacobian,
                                             std::size_t m, std::size_t rows, double q) {
    numeric::ContinuationProblem pb;
    pb.dim = m;
    auto in = std::make_shared<std::vector<double>>(m + 2);
    auto vals = std::make_shared<std::vector<double>>(rows);
    auto out = std::make_shared<std::vector<double>>(rows * (m + 2));
    pb.residual = [f, in, vals, m, q](const double* x, double p, double* r) {
        std::copy(x, x + m, in->begin());
        (*in)[m] = p;
        (*in)[m + 1] = q;
        (*f)(in->data(), vals->data());
        std::copy(vals->begin(), vals->begin() + static_cast<std::ptrdiff_t>(m), r);
    };
    pb.jacobian = [jacobian, in, out, m, q](const double* x, double p, double* jx, double* jp) {
        std::copy(x, x + m, in->begin());
        (*in)[m] = p;
        (*in)[m + 1] = q;
        (*jacobian)(in->data(), out->data());
        for (std::size_t r = 0; r < m; ++r) {
            for (std::size_t c = 0; c < m; ++c) jx[r * m + c] = (*out)[r * (m + 2) + c];
            jp[r] = (*out)[r * (m + 2) + m];
        }
    };
    return pb;
}

// F at a fixed q, as the one-parameter problem in p.
numeric::ContinuationProblem fixed_curve_problem(const FoldSystem& fs, double q) { return at_fixed_second(fs.g, fs.jacobian, fs.m, fs.m + 1, q); }

// "branch point" where [dF/dx dF/dp] is singular too (two branches cross), else "fold".
std::string fold_kind(const numeric::ContinuationProblem& fixed, const Eigen::VectorXd& x, double p) {
    const auto m = static_cast<Eigen::Index>(fixed.dim);
    std::vector<double> jx(fixed.dim * fixed.dim), jp(fixed.dim);
    fixed.jacobian(x.data(), p, jx.data(), jp.data());
    Eigen::MatrixXd a(m, m + 1);
    for (Eigen::Index r = 0; r < m; ++r) {
        for (Eigen::Index c = 0; c < m; ++c) a(r, c) = jx[static_cast<std::size_t>(r * m + c)];
        a(r, m) = jp[static_cast<std::size_t>(r)];
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
    return sv[m - 1] <= 1e-6 * std::max(1.0, sv[0]) ? "branch point" : "fold";
}

// The fixed points at (p, q): counted (roots from scattered starts), and the stable ones.
PlaneCount count_at(const FoldSystem& fs, double p, double q, const numeric::ContinuationOptions& o) {
    const numeric::ContinuationProblem fixed = fixed_curve_problem(fs, q);
    PlaneCount c{p, q, 0, 0};
    for (const auto& x : numeric::roots_at(fixed, p, o)) {
        ++c.fixed_points;
        if (stability_at(fixed, x, p) > 0) ++c.stable;
    }
    return c;
}

std::vector<FoldCurve> trace_fold_curves(const Analysis& a, const Spec& spec, const Setup& s, const ResponseRequest& r, int order,
                                         const std::vector<double>& factors, std::vector<std::string>& notes) {
    if (r.curve == r.parameter) throw InputError({"--curve", 0, 0}, "--curve " + r.curve + ": it is the parameter of the range; give another");
    const auto& ps = spec.parameters;
    if (std::find(ps.begin(), ps.end(), r.curve) == ps.end())
        throw InputError({"--curve", 0, 0}, "--curve " + r.curve + ": unknown parameter (the parameters are: " + (ps.empty() ? "none" : join(ps)) + ")");
    if (!std::isfinite(r.curve_lo) || !std::isfinite(r.curve_hi) || !(r.curve_lo < r.curve_hi))
        throw InputError({"--curve", 0, 0}, "the range of " + r.curve + " " + text::finite_number(r.curve_lo) + ":" + text::finite_number(r.curve_hi) + " must be finite with LO < HI");
    Setup free = s;
    free.numbers.erase(spec.symbols.at(r.curve));
    const SlowSystem sys = slow_system(a, spec, free, r.parameter, order, r.curve);
    const FoldSystem fs = fold_system(spec, sys, r.parameter, r.curve);
    const numeric::ContinuationProblem pb = fold_problem(fs);
    numeric::ContinuationOptions one;  // the one-parameter curves whose folds start the fold curves
    one.lo = r.lo;
    one.hi = r.hi;
    one.samples = 5;
    numeric::ContinuationOptions o;
    o.lo = r.curve_lo;
    o.hi = r.curve_hi;
    o.samples = std::max(2, r.curve_samples);
    o.scale = std::max({1.0, std::abs(r.lo), std::abs(r.hi)});
    const auto m = static_cast<Eigen::Index>(fs.m);
    // The fold curves are followed while P stays within one range's width of its range.
    const double width = r.hi - r.lo;
    o.inside = [m, lo = r.lo - width, hi = r.hi + width](const Eigen::VectorXd& z, double) { return z[m] >= lo && z[m] <= hi; };
    o.starts_at = [&](double q) {
        std::vector<Eigen::VectorXd> starts;
        const numeric::ContinuationResult c = numeric::continue_solutions(fixed_curve_problem(fs, q), one);
        for (const auto& f : c.folds) {
            Eigen::VectorXd z(m + 1);
            z << f.x, f.p;
            starts.push_back(z);
        }
        return starts;
    };
    numeric::ContinuationResult cont;
    try {
        cont = numeric::continue_solutions(pb, o);
    } catch (const std::exception& e) {
        throw NumericalFailure("response: the fold curves in (" + r.parameter + ", " + r.curve + ") failed: " + e.what());
    }
    for (const auto& n : cont.notes) notes.push_back("fold curves: " + n);
    // The segments of one curve (split where G's own stability changes, which means nothing
    // here) joined back: each starts where the one before ended.
    std::vector<std::vector<numeric::CurvePoint>> curves;
    for (const auto& seg : cont.segments) {
        if (!curves.empty() && !curves.back().empty() && !seg.points.empty()) {
            const auto& last = curves.back().back();
            const auto& first = seg.points.front();
            if (first.p == last.p && (first.x - last.x).norm() == 0) {
                curves.back().insert(curves.back().end(), seg.points.begin() + 1, seg.points.end());
                continue;
            }
        }
        curves.push_back(seg.points);
    }
    std::vector<FoldCurve> out;
    for (const auto& c : curves) {
        FoldCurve fc;
        for (const auto& pt : c) {
            const Eigen::VectorXd x = pt.x.head(m);
            const double p = pt.x[m];
            const numeric::ContinuationProblem fixed = fixed_curve_problem(fs, pt.p);
            fc.points.push_back({p, pt.p, amplitude_of(x, factors), fold_kind(fixed, x, p)});
            for (const auto& f : cont.folds) {
                if (std::abs(f.p - pt.p) <= 1e-9 * (1 + std::abs(f.p)) && (f.x - pt.x).norm() <= 1e-9 * (1 + f.x.norm())) {
                    fc.points.back().kind = "cusp";
                    fc.cusp = fc.points.back();
                }
            }
        }
        if (fc.points.size() < 2) continue;
        if (fc.cusp) {
            // A point between the two folds: halfway in q from the cusp to the farthest point of
            // the curve, halfway between the curve's two crossings of that q.
            double far = fc.cusp->q;
            for (const auto& pt : fc.points) far = std::abs(pt.q - fc.cusp->q) > std::abs(far - fc.cusp->q) ? pt.q : far;
            const double q = 0.5 * (fc.cusp->q + far);
            std::vector<double> at;
            for (std::size_t i = 0; i + 1 < fc.points.size(); ++i) {
                const auto& u = fc.points[i];
                const auto& v = fc.points[i + 1];
                if ((u.q - q) * (v.q - q) <= 0 && u.q != v.q) at.push_back(u.p + (q - u.q) / (v.q - u.q) * (v.p - u.p));
            }
            if (at.size() == 2) fc.inside = count_at(fs, 0.5 * (at[0] + at[1]), q, one);
        }
        out.push_back(std::move(fc));
    }
    if (out.empty()) notes.push_back("fold curves: no fold of the response in " + r.parameter + " over [" + text::finite_number(r.lo) + ", " + text::finite_number(r.hi) + "] at any of " +
                                     std::to_string(o.samples) + " values of " + r.curve + " in [" + text::finite_number(r.curve_lo) + ", " + text::finite_number(r.curve_hi) + "]: no hysteresis there");
    return out;
}

nlohmann::ordered_json fold_curves_json(const ResponseRequest& r, const std::vector<FoldCurve>& curves) {
    const auto point = [&r](const FoldCurvePoint& p) {
        return nlohmann::ordered_json{{r.parameter, p.p}, {r.curve, p.q}, {"amplitude", p.amplitude}, {"kind", p.kind}};
    };
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& c : curves) {
        nlohmann::ordered_json pts = nlohmann::ordered_json::array();
        for (const auto& p : c.points) pts.push_back(point(p));
        nlohmann::ordered_json e{{"points", pts}, {"cusp", c.cusp ? point(*c.cusp) : nlohmann::ordered_json(nullptr)}};
        if (c.inside) {
            e["inside"] = {{r.parameter, c.inside->p}, {r.curve, c.inside->q}, {"fixed_points", c.inside->fixed_points}, {"stable", c.inside->stable}};
        } else {
            e["inside"] = nullptr;
        }
        a.push_back(e);
    }
    return a;
}


// A state mapped by a sign symmetry of the flow (D_j -> s_j D_j).
std::vector<double> mirrored(const std::vector<double>& x, const std::vector<int>& s) {
    std::vector<double> y = x;
    for (std::size_t j = 0; j < s.size() && 2 * j + 1 < y.size(); ++j) {
        y[2 * j] *= s[j];
        y[2 * j + 1] *= s[j];
    }
    return y;
}

bool same_state(const std::vector<double>& a, const std::vector<double>& b, double pa, double pb) {
    double d = 0, n = 0;
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
        d += (a[k] - b[k]) * (a[k] - b[k]);
        n += a[k] * a[k];
    }
    return std::abs(pa - pb) <= 1e-7 * (1 + std::abs(pa)) && std::sqrt(d) <= 1e-6 * (1 + std::sqrt(n));
}

std::vector<std::string> amplitude_names(const SlowFlow& flow) {
    std::vector<std::string> names;
    for (const auto& amp : flow.amps) names.push_back(amp.name);
    return names;
}

std::string flipped_names(const std::vector<std::string>& names, const std::vector<int>& s) {
    std::string t;
    for (std::size_t j = 0; j < s.size() && j < names.size(); ++j)
        if (s[j] < 0) t += (t.empty() ? "" : ", ") + names[j] + " -> -" + names[j];
    return t;
}

std::string flipped_names(const SlowFlow& flow, const std::vector<int>& s) { return flipped_names(amplitude_names(flow), s); }

// Branches and folds that are the mirror images of others under a sign symmetry of the flow
// (the absorber's D -> -D: the same physical states, the same amplitudes) are dropped, with a
// note. The symmetries (sign_symmetries, GiNaC) and the amplitudes' names found before: numbers
// only here, so that a grid point can do it too.
void drop_mirror_images(const std::vector<std::vector<int>>& symmetries, const std::vector<std::string>& names, std::vector<ResponseBranch>& branches,
                        std::vector<ResponsePoint>& folds_in, std::vector<std::string>& notes) {
    if (symmetries.empty()) return;
    std::vector<ResponseBranch> kept;
    std::size_t dropped = 0;
    std::string which;
    for (auto& b : branches) {
        bool mirror = false;
        for (const auto& k : kept) {
            for (const auto& s : symmetries) {
                const auto f = mirrored(b.points.front().state, s), l = mirrored(b.points.back().state, s);
                const auto& kf = k.points.front();
                const auto& kl = k.points.back();
                const bool forward = same_state(f, kf.state, b.points.front().parameter, kf.parameter) && same_state(l, kl.state, b.points.back().parameter, kl.parameter);
                const bool backward = same_state(f, kl.state, b.points.front().parameter, kl.parameter) && same_state(l, kf.state, b.points.back().parameter, kf.parameter);
                if ((forward || backward) && b.points.size() > 1) {
                    mirror = true;
                    which = flipped_names(names, s);
                    break;
                }
            }
            if (mirror) break;
        }
        if (mirror) {
            ++dropped;
        } else {
            kept.push_back(std::move(b));
        }
    }
    branches = std::move(kept);
    std::vector<ResponsePoint> folds;
    for (auto& f : folds_in) {
        bool mirror = false;
        for (const auto& g : folds)
            for (const auto& s : symmetries) mirror = mirror || same_state(mirrored(f.state, s), g.state, f.parameter, g.parameter);
        if (!mirror) folds.push_back(std::move(f));
    }
    const std::size_t fold_copies = folds_in.size() - folds.size();
    folds_in = std::move(folds);
    if (dropped > 0 || fold_copies > 0)
        notes.push_back("symmetric copies listed once: " + std::to_string(dropped) + " branch" + (dropped == 1 ? "" : "es") + " and " + std::to_string(fold_copies) + " fold" +
                        (fold_copies == 1 ? "" : "s") + " are the mirror images (" + which + ") of others, the same steady motions half a period of the flipped amplitude later");
}

void drop_mirror_images(const SlowFlow& flow, ResponseOutcome& out) {
    drop_mirror_images(sign_symmetries(flow), amplitude_names(flow), out.branches, out.folds, out.notes);
}

// The refined changes of stability that are not folds, named from the eigenvalue that crosses.
std::vector<Bifurcation> bifurcations_of(const SlowFlow& flow, const numeric::ContinuationResult& cont, const std::vector<double>& factors) {
    const auto symmetries = sign_symmetries(flow);
    std::vector<Bifurcation> out;
    std::vector<std::pair<double, std::vector<double>>> seen;
    for (const auto& seg : cont.segments) {
        for (const auto& pt : seg.points) {
            if (!pt.boundary || pt.stability != 0) continue;
            const std::vector<double> x(pt.x.data(), pt.x.data() + pt.x.size());
            const bool fold = std::any_of(cont.folds.begin(), cont.folds.end(), [&](const numeric::Fold& f) {
                return same_state(x, std::vector<double>(f.x.data(), f.x.data() + f.x.size()), pt.p, f.p);
            });
            bool known = false;
            for (const auto& [p, y] : seen) {
                known = known || same_state(x, y, pt.p, p);
                for (const auto& s : symmetries) known = known || same_state(mirrored(x, s), y, pt.p, p);
            }
            if (fold || known) continue;
            seen.emplace_back(pt.p, x);
            // The eigenvalue nearest the imaginary axis crosses it here.
            std::complex<double> crossing = pt.eigenvalues.empty() ? 0.0 : pt.eigenvalues.front();
            double size = 0;
            for (const auto& l : pt.eigenvalues) {
                size = std::max(size, std::abs(l));
                if (std::abs(l.real()) < std::abs(crossing.real())) crossing = l;
            }
            Bifurcation b{pt.p, amplitude_of(pt.x, factors), ""};
            if (std::abs(crossing.imag()) > 1e-6 * (1 + size)) {
                b.kind = "Hopf (a complex pair crosses the imaginary axis)";
            } else {
                for (const auto& s : symmetries) {
                    if (b.kind.empty() && same_state(mirrored(x, s), x, pt.p, pt.p))
                        b.kind = "pitchfork (a real eigenvalue through 0 on the state that " + flipped_names(flow, s) + " fixes: the coupled branches break that symmetry)";
                }
                if (b.kind.empty()) b.kind = "branch point (a real eigenvalue through 0)";
            }
            out.push_back(std::move(b));
        }
    }
    std::sort(out.begin(), out.end(), [](const auto& u, const auto& v) { return u.parameter < v.parameter; });
    return out;
}

nlohmann::ordered_json points_json(const std::vector<ResponsePoint>& pts) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& p : pts) a.push_back({{"parameter", p.parameter}, {"amplitude", p.amplitude}});
    return a;
}

nlohmann::ordered_json sweep_json(const std::vector<SweepPoint>& pts) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& p : pts) {
        a.push_back({{"parameter", p.parameter}, {"amplitude", p.amplitude}, {"time", p.time}, {"settled", p.settled},
                     {"slow_flow_stable", p.slow_flow_stable ? nlohmann::ordered_json(*p.slow_flow_stable) : nlohmann::ordered_json(nullptr)},
                     {"seeded", p.seeded}, {"held", p.held}, {"unstable", p.unstable}, {"at_rest", p.at_rest}});
    }
    return a;
}

nlohmann::ordered_json jump_json(const std::optional<Jump>& j) {
    if (!j) return nullptr;
    nlohmann::ordered_json o{{"from", j->from}, {"to", j->to}, {"before", j->before}, {"after", j->after}};
    o["fold"] = j->fold ? nlohmann::ordered_json(*j->fold) : nlohmann::ordered_json(nullptr);
    o["grid_steps"] = j->grid_steps;
    return o;
}


// The forcing frequency as a function of the continued parameter: the one frequency of the
// equations' explicit time dependence that moves with it, linear in it (1 + eps*sigma). Throws
// InputError otherwise (--physical-axis asks for it).
struct ForcingAxis {
    double at_zero = 0, slope = 0;  // omega = at_zero + slope * parameter
    [[nodiscard]] double at(double p) const { return at_zero + slope * p; }
};

ForcingAxis forcing_axis(const Spec& spec, const Setup& s, const ResponseRequest& r) {
    const ex sym = spec.symbols.at(r.parameter);
    const auto at = [&](double p) {
        GiNaC::exmap numbers = s.numbers;
        numbers[sym] = p;
        return forcing_frequencies(spec, numbers);
    };
    const double mid = 0.5 * (r.lo + r.hi);
    const std::vector<double> w0 = at(r.lo), w1 = at(r.hi), wm = at(mid);
    const InputError none({"--physical-axis", 0, 0}, "the equations of " + spec.name +
                                                         " have no explicit forcing (sin, cos or exp of a multiple of " + spec.time_name +
                                                         ") whose frequency moves with " + r.parameter + ": no physical frequency to draw");
    if (w0.empty() || w0.size() != w1.size() || w0.size() != wm.size()) throw none;
    std::optional<ForcingAxis> found;
    for (std::size_t i = 0; i < w0.size(); ++i) {
        if (std::abs(w1[i] - w0[i]) <= 1e-12 * std::max(1.0, std::abs(w0[i]))) continue;  // does not move with the parameter
        ForcingAxis f;
        f.slope = (w1[i] - w0[i]) / (r.hi - r.lo);
        f.at_zero = w0[i] - f.slope * r.lo;
        if (std::abs(f.at(mid) - wm[i]) > 1e-9 * std::max(1.0, std::abs(wm[i])))
            throw InputError({"--physical-axis", 0, 0}, "the forcing frequency of " + spec.name + " is not linear in " + r.parameter +
                                                            ": a second axis cannot show it");
        if (found && (std::abs(found->slope - f.slope) > 1e-12 * std::abs(f.slope) || std::abs(found->at_zero - f.at_zero) > 1e-12 * std::abs(f.at_zero)))
            throw InputError({"--physical-axis", 0, 0}, "the equations of " + spec.name + " have several forcing frequencies that move with " +
                                                            r.parameter + ": no single physical frequency to draw");
        found = f;
    }
    if (!found) throw none;
    return *found;
}

// A jump of a sweep worth an arrow: larger than a tenth of the sweep's largest amplitude and
// than three times its median step (a sweep without hysteresis has a largest step too).
bool significant(const std::optional<Jump>& j, const std::vector<SweepPoint>& sweep) {
    if (!j || sweep.size() < 3) return false;
    std::vector<double> steps;
    double top = 0;
    for (std::size_t i = 0; i + 1 < sweep.size(); ++i) steps.push_back(std::abs(sweep[i + 1].amplitude - sweep[i].amplitude));
    for (const auto& p : sweep) top = std::max(top, p.amplitude);
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    const double d = std::abs(j->after - j->before);
    return d > 0.1 * top && d > 3 * steps[steps.size() / 2];
}

// The response figure's curves, in the order they are drawn and listed in the key: the
// branches of the slow flow by stability, the backbone, the folds, and with --full the
// sweeps of the full equations and their jumps (vertical arrows between the two grid values
// where the amplitude jumped). A curve without rows is neither drawn nor in the key.
std::vector<figures::Curve> response_curves(const ResponseRequest& r, const ResponseOutcome& out, const Backbone& backbone, double x0, double x1) {
    const std::vector<std::string> xy{r.parameter, "amplitude"};
    std::vector<figures::Curve> c;
    const auto add = [&c, &xy](const std::string& suffix, const std::string& style, const std::string& title) -> figures::DataTable& {
        c.push_back({suffix, figures::DataTable(xy), style, title});
        return c.back().table;
    };
    const std::string flow = out.order > 1 ? "slow flow, order " + std::to_string(out.order) : "slow flow";
    add("stable", "using 1:2 with lines lc rgb 'black' lw 2 dt 1", "stable (" + flow + ")");
    add("unstable", "using 1:2 with lines lc rgb 'black' lw 2 dt 2", "unstable (" + flow + ")");
    add("neutral", "using 1:2 with lines lc rgb '#2ca02c' lw 2 dt 4", "neutral (centre)");
    for (const auto& b : out.branches) {
        const std::size_t k = !b.stable ? 2 : (*b.stable ? 0 : 1);
        for (const auto& p : b.points) c[k].table.row({p.parameter, p.amplitude});
        c[k].table.gap();
    }
    // The backbone of the order continued; the first order's, labelled so, where that order has none.
    const std::string bb_title = out.order <= 1 ? "backbone" : (backbone.order > 1 ? "backbone (order " + std::to_string(backbone.order) + ")" : "backbone (first order)");
    auto& bb = add("backbone", "using 1:2 with lines lc rgb '#7b4fa0' lw 2 dt 3", bb_title);
    for (const auto& [p, a] : backbone.points) {
        if (p >= x0 && p <= x1) {
            bb.row({p, a});
        } else {
            bb.gap();
        }
    }
    auto& folds = add("folds", "using 1:2 with points pt 7 ps 1.6 lc rgb '#d62728'", "fold");
    for (const auto& f : out.folds) folds.row({f.parameter, f.amplitude});
    auto& bifurcations = add("bifurcations", "using 1:2 with points pt 13 ps 1.8 lc rgb '#2ca02c'", "pitchfork / branch point");
    for (const auto& b : out.bifurcations) bifurcations.row({b.parameter, b.amplitude});
    if (r.full) {
        auto& up = add("up", "using 1:2 with points pt 8 ps 1.8 lw 1.5 lc rgb '#1f77b4'", "full equations, sweep up");
        for (const auto& p : out.up) up.row({p.parameter, p.amplitude});
        auto& down = add("down", "using 1:2 with points pt 11 ps 1.0 lc rgb '#ff7f0e'", "full equations, sweep down");
        for (const auto& p : out.down) down.row({p.parameter, p.amplitude});
        // The sweeps' states the slow flow calls unstable and that were not left: marked apart, so
        // that no full-equation marker on an unstable branch passes for a confirmation.
        auto& on_unstable = add("unstable_full", "using 1:2 with points pt 6 ps 2.4 lw 2 lc rgb '#d62728'", "full equations on an unstable state (not left)");
        for (const auto* sweep : {&out.up, &out.down}) {
            for (const auto& p : *sweep) {
                if (p.unstable) on_unstable.row({p.parameter, p.amplitude});
            }
        }
        const std::vector<std::string> arrow{r.parameter, "amplitude", "d_" + r.parameter, "d_amplitude"};
        const auto jump = [&](const std::string& suffix, const std::optional<Jump>& j, const std::vector<SweepPoint>& sweep, const char* colour,
                              const std::string& title) {
            c.push_back({suffix, figures::DataTable(arrow),
                         std::string("using 1:2:3:4 with vectors head filled size screen 0.015,20 lw 2 lc rgb '") + colour + "'", title});
            if (significant(j, sweep)) c.back().table.row({0.5 * (j->from + j->to), j->before, 0, j->after - j->before});
        };
        jump("jump_up", out.up_jump, out.up, "#1f77b4", "jump, sweep up");
        jump("jump_down", out.down_jump, out.down, "#ff7f0e", "jump, sweep down");
    }
    return c;
}

// A name as gnuplot enhanced text, from the spec's tex: names (sigma -> σ).
std::string tex_label(const Spec& spec, const std::string& name) { return figures::tex_to_enhanced(tex_name(name, spec.tex)); }

// The key outside the data, below the plot, in as many columns as it needs; the plot of the
// curves; and their data beside the figure, each curve as .dat (gnuplot's) and .csv.
void plot_and_write_curves(std::ostream& g, const ResponseRequest& r, const std::string& stem, const std::vector<figures::Curve>& curves,
                           std::vector<std::string>& files) {
    g << "set key outside below center horizontal Left reverse noopaque nobox width 1 samplen 2.5"
      << (r.size == figures::FigureSize::single ? " font ',7' spacing 0.9" : "") << "\n";
    g << figures::plot_curves(stem, curves);
    for (const auto& curve : curves) {
        curve.table.write(r.output / "data" / (stem + "_" + curve.suffix + ".dat"));
        files.push_back("data/" + stem + "_" + curve.suffix + ".dat");
        files.push_back("data/" + stem + "_" + curve.suffix + ".csv");
    }
}

// A figure of the response, 1000 x 700 on screen: its script written and rendered as the request
// asks (size, formats), its files listed in `files`.
figures::RenderResult write_response_figure(const ResponseRequest& r, const std::string& stem, const std::string& script_text,
                                            std::vector<std::string>& files) {
    figures::PlotScript script{stem, 1000, 700, script_text};
    script.size = r.size;
    script.formats = r.formats;
    return figures::write_figure(r.output, script, r.render, files);
}


void write_figure(const Study& study, const Setup& s, const ResponseRequest& r, const std::optional<ForcingAxis>& axis, ResponseOutcome& out) {
    const Spec& spec = study.spec();
    const std::string stem = "response_" + spec.name;
    fs::create_directories(r.output / "data");
    // Nothing clipped: the x range a little wider than the request (markers at its ends), the
    // y range from 0 to a tenth above the highest point drawn.
    const double margin = 0.02 * (r.hi - r.lo), x0 = r.lo - margin, x1 = r.hi + margin;
    double top = 0;
    for (const auto& b : out.branches) {
        for (const auto& p : b.points) top = std::max(top, p.amplitude);
    }
    for (const auto* sweep : {&out.up, &out.down}) {
        for (const auto& p : *sweep) top = std::max(top, p.amplitude);
    }
    Backbone backbone = backbone_of(study.analysis(), s.numbers, r.parameter, out.coordinate, top > 0 ? 1.05 * top : 1.0, out.order);
    if (backbone.peak) {  // drawn up to its peak, where the response curve turns over it
        std::erase_if(backbone.points, [&backbone](const auto& p) { return p.second > backbone.peak->second * 1.001; });
        backbone.points.emplace_back(backbone.peak->first, backbone.peak->second);
    }
    if (backbone.peak && backbone.peak->first >= x0 && backbone.peak->first <= x1) top = std::max(top, backbone.peak->second);
    if (!(top > 0) || !std::isfinite(top)) top = 1;
    const std::vector<figures::Curve> curves = response_curves(r, out, backbone, x0, x1);

    std::ostringstream g;
    g << "set encoding utf8\n";
    if (r.size == figures::FigureSize::screen) {  // a journal's figure has its caption instead
        std::string values;
        for (const auto& [name, v] : out.values) values += (values.empty() ? "" : ", ") + name + " = " + text::finite_number(v, 4);
        g << "set title " << figures::quote("Response of " + spec.name + " (" + spec.small_name + " = " + text::finite_number(out.eps, 4) + (values.empty() ? "" : ", " + values) + ")")
          << " font ',12' noenhanced" << (axis ? " offset 0,1" : "") << "\n";
    }
    // Axis labels from the spec's TeX names (its `tex:`, else sigma -> σ, delta1 -> δ_1), as
    // enhanced text; user text, quoted.
    const auto label = [&spec](const std::string& name) { return tex_label(spec, name); };
    g << "set xlabel " << figures::quote(label(r.parameter)) << "\nset ylabel " << figures::quote("amplitude of " + label(out.coordinate)) << "\n";
    // A branch at amplitude 0 (a semi-trivial state, rest inside a tongue) would lie on the frame:
    // the y range then starts a little below 0.
    bool at_zero = false;
    for (const auto& b : out.branches)
        for (const auto& p : b.points) at_zero = at_zero || p.amplitude <= 1e-12 * top;
    g << "set xrange [" << x0 << ":" << x1 << "]\nset yrange [" << (at_zero ? -0.03 * top : 0.0) << ":" << 1.1 * top << "]\nset grid lc rgb '#dddddd'\n";
    if (axis) {
        // The mapping in the label: "forcing frequency 1 + 0.05σ".
        const std::string mapping = text::finite_number(axis->at_zero, 6) + (axis->slope < 0 ? " − " : " + ") + text::finite_number(std::abs(axis->slope), 6) + label(r.parameter);
        g << "set xtics nomirror\nset x2tics\nset x2range [" << axis->at(x0) << ":" << axis->at(x1) << "]\nset x2label "
          << figures::quote("forcing frequency " + mapping) << "\n";
    }
    plot_and_write_curves(g, r, stem, curves, out.files);
    // Every branch point in one CSV beside the figure, with its stability (1 stable, 0
    // unstable, NaN neither) and branch.
    figures::DataTable all({r.parameter, "amplitude", "stable", "branch"});
    for (std::size_t k = 0; k < out.branches.size(); ++k) {
        const auto& b = out.branches[k];
        for (const auto& p : b.points) all.row({p.parameter, p.amplitude, b.stable ? (*b.stable ? 1.0 : 0.0) : NAN, static_cast<double>(k)});
    }
    all.write_csv(r.output / (stem + ".csv"));
    out.files.push_back(stem + ".csv");
    const figures::RenderResult rr = write_response_figure(r, stem, g.str(), out.files);
    out.rendered = rr.ok;
    out.render_message = rr.message;
}


// The fold curves in the (parameter, curve) plane: each curve solid, the cusps red, the region
// between the two folds that meet at a cusp shaded and labelled with the fixed points counted
// inside it, and the curve parameter's value of the response figure dashed.
void write_fold_figure(const Study& study, const ResponseRequest& r, ResponseOutcome& out) {
    const Spec& spec = study.spec();
    const std::string stem = "response_" + spec.name + "_fold_curves";
    fs::create_directories(r.output / "data");
    const std::vector<std::string> xy{r.parameter, r.curve};
    std::vector<figures::Curve> c;
    c.reserve(5);  // the tables below are filled through references into it
    const auto add = [&c, &xy](const std::string& suffix, const std::string& style, const std::string& title) -> figures::DataTable& {
        c.push_back({suffix, figures::DataTable(xy), style, title});
        return c.back().table;
    };
    std::string region_title = "between the folds";
    for (const auto& fc : out.fold_curves) {
        if (fc.inside) {
            region_title = (fc.inside->stable >= 2 ? "hysteresis: " : "") + std::to_string(fc.inside->fixed_points) + " fixed points, " +
                           std::to_string(fc.inside->stable) + " stable";
            break;
        }
    }
    auto& region = add("region", "using 1:2 with filledcurves closed fc rgb '#9ecae1' fs solid 0.45 noborder", region_title);
    auto& lines = add("curves", "using 1:2 with lines lc rgb 'black' lw 2", "fold (saddle-node)");
    auto& branch = add("branch_points", "using 1:2 with points pt 6 ps 1.2 lc rgb '#2ca02c'", "branch point (two branches cross)");
    auto& cusps = add("cusps", "using 1:2 with points pt 7 ps 1.8 lc rgb '#d62728'", "cusp");
    const auto value = out.values.find(r.curve);
    for (const auto& fc : out.fold_curves) {
        for (const auto& p : fc.points) {
            lines.row({p.p, p.q});
            if (p.kind == "branch point") branch.row({p.p, p.q});
        }
        lines.gap();
        if (fc.cusp) {
            cusps.row({fc.cusp->p, fc.cusp->q});
            for (const auto& p : fc.points) region.row({p.p, p.q});
            region.gap();
        }
    }
    if (value != out.values.end()) {
        auto& level = add("level", "using 1:2 with lines lc rgb '#7f7f7f' lw 1.5 dt 2", "the response figure's " + r.curve + " = " + text::finite_number(value->second, 4));
        level.row({r.lo, value->second});
        level.row({r.hi, value->second});
    }
    std::ostringstream g;
    g << "set encoding utf8\n";
    if (r.size == figures::FigureSize::screen) {
        g << "set title " << figures::quote("Folds of " + spec.name + " in (" + r.parameter + ", " + r.curve + ")") << " font ',12' noenhanced\n";
    }
    const auto label = [&spec](const std::string& name) { return tex_label(spec, name); };
    const double mx = 0.02 * (r.hi - r.lo), my = 0.02 * (r.curve_hi - r.curve_lo);
    g << "set xlabel " << figures::quote(label(r.parameter)) << "\nset ylabel " << figures::quote(label(r.curve)) << "\n";
    g << "set xrange [" << r.lo - mx << ":" << r.hi + mx << "]\nset yrange [" << r.curve_lo - my << ":" << r.curve_hi + my << "]\nset grid lc rgb '#dddddd'\n";
    plot_and_write_curves(g, r, stem, c, out.files);
    // Every point of every fold curve beside the figure, with its kind.
    std::ostringstream csv;
    csv << figures::csv_field(r.parameter) << "," << figures::csv_field(r.curve) << ",amplitude,kind,curve\n";
    csv.precision(10);
    for (std::size_t k = 0; k < out.fold_curves.size(); ++k)
        for (const auto& p : out.fold_curves[k].points) csv << p.p << "," << p.q << "," << p.amplitude << "," << figures::csv_field(p.kind) << "," << k << "\n";
    io::write_file(r.output / (stem + ".csv"), csv.str());
    out.files.push_back(stem + ".csv");
    const figures::RenderResult rr = write_response_figure(r, stem, g.str(), out.files);
    if (!rr.ok && out.rendered) {
        out.rendered = false;
        out.render_message = rr.message;
    }
}

// What the sweeps check their states against: the continued problem and the amplitude
// factors of every physical coordinate (none where its leading order is not one harmonic).
struct SweepChecks {
    const numeric::ContinuationProblem* problem = nullptr;
    const numeric::ContinuationOptions* options = nullptr;
    std::vector<std::vector<double>> factors;
};

// Everything a pair of sweeps needs but the slow flow's branches, as numbers and compiled
// functions: made on the thread that holds the study (GiNaC), then used by any thread.
struct SweepInputs {
    SweepContext ctx;                // decay_time left 0: from the continuation (decay_time_of)
    std::vector<double> grid;        // the parameter's values, up
    std::vector<double> periods;     // of the forcing at each grid value
    std::vector<double> start;       // the up sweep's first state, in the order of the generated system
    double slow_scale = 1;           // eps^timescale: slow time per t
    std::size_t dim = 0;             // of the slow state
    double unit = 1;                 // the physical amplitude of a unit slow amplitude, the largest over the coordinates
    double seed_amplitude = 0;
    std::uint64_t seed = 1;
};

// The slow decay time, in t: from the median over the stable points of -trace/dim, in the slow time.
double decay_time_of(const numeric::ContinuationResult& cont, std::size_t dim, double slow_scale) {
    std::vector<double> rates;
    for (const auto& seg : cont.segments) {
        if (seg.stability != 1) continue;
        for (const auto& pt : seg.points) {
            double tr = 0;
            for (const auto& l : pt.eigenvalues) tr += l.real();
            rates.push_back(-tr / static_cast<double>(dim));
        }
    }
    double rate = 1;
    if (!rates.empty()) {
        std::nth_element(rates.begin(), rates.begin() + static_cast<std::ptrdiff_t>(rates.size() / 2), rates.end());
        rate = std::max(rates[rates.size() / 2], 1e-3);
    }
    return 1 / (slow_scale * rate);
}

// The sweeps' inputs at these values (s.numbers: every parameter but the swept one, and eps).
SweepInputs sweep_inputs(const Study& study, const numeric::CompiledSystem& compiled, const ResponseRequest& r, const Setup& s, std::size_t dim,
                         const std::vector<std::vector<double>>& factors) {
    const Spec& spec = study.spec();
    SweepInputs in;
    SweepContext& ctx = in.ctx;
    ctx.full = &compiled.system().full();
    ctx.method = r.method == "auto" ? "dop853" : r.method;
    // Refused here, before any sweep or grid point: a method by name, and taylor on a flow with an
    // operation that has no recurrence.
    numeric::check_method(r.method);
    if (ctx.method == "taylor") numeric::check_taylor(*ctx.full, spec.name);
    ctx.coordinate = 2 * s.coordinate;
    for (std::size_t i = 0; i < spec.physical_coordinates().size(); ++i) ctx.positions.push_back(2 * i);
    const auto& names = compiled.system().parameters;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string n(names[i]);
        if (n == spec.small_name) {
            ctx.parameters.push_back(s.eps);
        } else if (n == r.parameter) {
            ctx.slot = i;
            ctx.parameters.push_back(r.lo);
        } else {
            ctx.parameters.push_back(s.values.at(n));
        }
    }
    in.slow_scale = std::pow(s.eps, study.analysis().autonomous.timescale);
    in.dim = dim;
    const GiNaC::ex symbol = spec.symbols.at(r.parameter);
    for (int i = 0; i < r.points; ++i) {
        in.grid.push_back(r.lo + (r.hi - r.lo) * i / (r.points - 1));
        in.periods.push_back(forcing_period(spec, s.numbers, symbol, in.grid.back()));
    }
    // The up sweep's first state: certify.initial and --initial, rest where neither says.
    const std::vector<double> start = study.at(s.eps).initial_state(r.initial, 0.0);
    in.start.assign(ctx.full->dimension(), 0.0);
    for (std::size_t i = 0; i < ctx.full->dimension(); ++i) {
        std::size_t k = 0;
        while (k < spec.physical_coordinates().size() && spec.physical_coordinates()[k].name != ctx.full->state[i] &&
               spec.physical_coordinates()[k].derivative_name != ctx.full->state[i])
            ++k;
        if (k == spec.physical_coordinates().size()) throw EngineError("response: the generated full state has " + std::string(ctx.full->state[i]) + ", not a coordinate");
        in.start[i] = start.at(2 * k + (spec.physical_coordinates()[k].name == ctx.full->state[i] ? 0 : 1));
    }
    double unit = 0;
    for (const auto& f : factors)
        for (const double v : f) unit = std::max(unit, v);
    in.unit = unit > 0 ? unit : 1;
    in.seed_amplitude = r.seed_amplitude.value_or(1e-4 * in.unit);
    in.seed = r.seed;
    return in;
}

struct Sweeps {
    std::vector<SweepPoint> up, down;
};

// The up and the down sweep: numbers only (no GiNaC, nothing shared that changes), so that a
// grid point of `response --over` runs it on any thread; `say` may be empty.
Sweeps sweep_both(const SweepInputs& in, double decay_time, const SweepChecks& checks, const std::vector<ResponseBranch>& branches, const std::string& parameter,
                  const std::function<void(const std::string&)>& say) {
    SweepContext ctx = in.ctx;
    ctx.decay_time = decay_time;
    const std::vector<std::vector<double>>& factors = checks.factors;
    const double seed_amplitude = in.seed_amplitude;
    std::vector<double> y = in.start;
    SeedStream seeds(in.seed);
    std::vector<double> amplitudes, before;
    Sweeps out;
    const std::size_t n = in.grid.size();
    for (int direction = 0; direction < 2; ++direction) {
        auto& sweep = direction == 0 ? out.up : out.down;
        const std::string which = direction == 0 ? "up" : "down";
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t at = direction == 0 ? i : n - 1 - i;
            const double p = in.grid[at];
            io::check_interrupted();  // a Ctrl-C stops the sweeps here (each grid value takes milliseconds)
            const std::vector<FixedPointAt> fps = fixed_points_at(*checks.problem, *checks.options, branches, factors, p);
            SweepPoint point;
            // A state that the slow flow calls unstable is left with a seed perturbation: the
            // trivial state inside a Mathieu tongue is invariant, and the full equations started
            // at it stay there. At most two seeds; a rerun that comes back means the full
            // equations hold the state (a stable state the leading order does not have there).
            for (int attempt = 0;; ++attempt) {
                SweepPoint run;
                try {
                    run = settle(ctx, p, in.periods[at], y, amplitudes);
                } catch (const std::exception& e) {
                    throw NumericalFailure("response: the full equations at " + parameter + " = " + text::finite_number(p) + " (sweep " + which + "): " + e.what());
                }
                run.time += point.time;
                run.seeded = point.seeded;
                point = run;
                double largest = 0;
                for (const double a : amplitudes) largest = std::max(largest, a);
                point.at_rest = largest <= 1e-6 * in.unit;
                const FixedPointAt* near = nearest(fps, amplitudes, factors);
                if (near != nullptr && near->stability != 0) point.slow_flow_stable = near->stability > 0;
                // Only a settled state is checked: a run still moving at the time limit (a
                // conservative flow has no attractor) is reported as not settled instead.
                const bool suspect = point.settled && near != nullptr && near->stability < 0;
                if (!suspect) break;
                if (attempt > 0) {
                    // Came back to the state it was perturbed from?
                    double d = 0, size = 0;
                    for (std::size_t k = 0; k < amplitudes.size(); ++k) {
                        d += (amplitudes[k] - before[k]) * (amplitudes[k] - before[k]);
                        size = std::max({size, amplitudes[k], before[k]});
                    }
                    if (std::sqrt(d) <= 1e-3 * size + 10 * seed_amplitude) {
                        point.held = true;
                        break;
                    }
                }
                if (seed_amplitude == 0 || attempt == 2) {
                    point.unstable = true;
                    break;
                }
                before = amplitudes;
                const std::vector<double> d = seeds.next(y.size(), seed_amplitude);
                for (std::size_t k = 0; k < y.size(); ++k) y[k] += d[k];
                point.seeded = true;
            }
            sweep.push_back(point);
            if (say)
                say("sweep " + which + ": " + parameter + " = " + text::finite_number(p, 4) + ", amplitude " + text::finite_number(point.amplitude, 5) +
                    (point.seeded ? " (seeded)" : "") + (point.unstable ? " (on an unstable state)" : ""));
        }
    }
    return out;
}

// The notes and warnings of a pair of sweeps, from their points' flags: the points not settled,
// the states left with a seed, those held, those not left. `where`: "" or "k = 0.3: ".
void sweep_notes(const Sweeps& sweeps, const std::string& parameter, std::uint64_t seed, double seed_amplitude, const std::string& where,
                 std::vector<std::string>& notes, std::vector<std::string>& warnings) {
    for (int direction = 0; direction < 2; ++direction) {
        const auto& sweep = direction == 0 ? sweeps.up : sweeps.down;
        const std::string which = where + "sweep " + (direction == 0 ? "up" : "down");
        std::vector<std::string> left, held, unstable;
        for (const auto& point : sweep) {
            const double p = point.parameter;
            if (point.unstable) unstable.push_back(text::finite_number(p, 5));
            else if (point.held) held.push_back(text::finite_number(p, 5));
            else if (point.seeded) left.push_back(text::finite_number(p, 5));
            if (!point.settled) notes.push_back(which + ": not settled at " + parameter + " = " + text::finite_number(p));
        }
        const std::string seed_words = "seed " + std::to_string(seed) + ", amplitude " + text::finite_number(seed_amplitude, 4);
        if (!left.empty())
            notes.push_back(which + ": left a state the slow flow calls unstable with a seed perturbation (" + seed_words + ") at " + parameter + " = " + join(left));
        if (!held.empty())
            notes.push_back(which + ": the slow flow's nearest fixed point is unstable, but a perturbed rerun (" + seed_words +
                            ") came back: kept as a state the full equations hold, at " + parameter + " = " + join(held));
        if (!unstable.empty())
            warnings.push_back(which + ": settled on a state the slow flow calls unstable" +
                               (seed_amplitude == 0 ? std::string(" (no seed: --seed-amplitude 0)") : " (two seed perturbations did not leave it, " + seed_words + ")") +
                               " at " + parameter + " = " + join(unstable) + ": these points are not the full equations' attractors");
    }
}

std::string decay_note(double decay_time, const Spec& spec) {
    return "sweeps: each grid value integrated in whole forcing periods until the amplitude settles (decay time " + text::finite_number(decay_time, 4) + " in " +
           spec.time_name + ")";
}

void run_sweeps(const Study& study, const ResponseRequest& r, const Setup& s, const SlowSystem& sys, const numeric::ContinuationResult& cont,
                const SweepChecks& checks, ResponseOutcome& out) {
    const auto say = [&r](const std::string& m) {
        if (r.message) r.message(m);
    };
    const numeric::CompiledSystem& compiled = study.compiled();
    for (const auto& note : compiled.notes()) say(note);
    const SweepInputs in = sweep_inputs(study, compiled, r, s, sys.dim(), checks.factors);
    const double decay_time = decay_time_of(cont, sys.dim(), in.slow_scale);
    out.notes.push_back(decay_note(decay_time, study.spec()));
    out.seed_amplitude = in.seed_amplitude;
    out.seed = r.seed;
    Sweeps sweeps = sweep_both(in, decay_time, checks, out.branches, r.parameter, say);
    sweep_notes(sweeps, r.parameter, r.seed, in.seed_amplitude, "", out.notes, out.warnings);
    out.up = std::move(sweeps.up);
    out.down = std::move(sweeps.down);
    out.up_jump = largest_jump(out.up, out.folds);
    out.down_jump = largest_jump(out.down, out.folds);
}

// What every outcome of a response starts with: the parameter, the coordinate, eps, the order
// continued and the other parameters' values.
ResponseOutcome outcome_of(const ResponseRequest& r, const Spec& spec, const Setup& s, int order) {
    ResponseOutcome out;
    out.parameter = r.parameter;
    out.coordinate = spec.physical_coordinates()[s.coordinate].name;
    out.eps = s.eps;
    out.order = order;
    out.values = s.values;
    return out;
}

// Where the first order is continued of a spec that carries more slow scales: a note says so, and why.
void first_order_note(const Analysis& a, const ResponseRequest& r, int order, std::vector<std::string>& notes) {
    if (order == 1 && a.reconstituted.orders > 1)
        notes.push_back(std::string("the first order only") + (r.order == 1 ? " (--order 1)" : ": " + a.reconstituted.note) + "; the spec carries " +
                        std::to_string(a.reconstituted.orders) + " slow scales");
}

// The slow flow with the second parameter left free (slow_system's `second`) at one value of
// it, as the one-parameter problem in the swept parameter (buffers of its own: one a point).
numeric::ContinuationProblem problem_at(const SlowSystem& sys, double q) { return at_fixed_second(sys.f, sys.jacobian, sys.dim(), sys.dim(), q); }

// A sweep point as numbers (a grid point's result) and back.
constexpr std::size_t sweep_point_size = 9;
void pack(const SweepPoint& p, std::vector<double>& out) {
    out.insert(out.end(), {p.parameter, p.amplitude, p.time, p.settled ? 1.0 : 0.0, p.slow_flow_stable ? (*p.slow_flow_stable ? 1.0 : 0.0) : NAN,
                           p.seeded ? 1.0 : 0.0, p.held ? 1.0 : 0.0, p.unstable ? 1.0 : 0.0, p.at_rest ? 1.0 : 0.0});
}
SweepPoint unpack(const double* v) {
    SweepPoint p;
    p.parameter = v[0];
    p.amplitude = v[1];
    p.time = v[2];
    p.settled = v[3] != 0;
    if (!std::isnan(v[4])) p.slow_flow_stable = v[4] != 0;
    p.seeded = v[5] != 0;
    p.held = v[6] != 0;
    p.unstable = v[7] != 0;
    p.at_rest = v[8] != 0;
    return p;
}

// The up and the down sweep differ at a grid value: by more than this fraction of the larger
// amplitude. Two sweeps on one attractor agree to the settling test's 1e-5 (a few times that
// where the decay is slow); two attractors differ by far more, but near a cusp by little: there
// the map shows less hysteresis than the slow flow's folds enclose.
constexpr double hysteresis_tolerance = 1e-2;

bool differ(const SweepPoint& up, const SweepPoint& down, double unit) {
    if (up.at_rest && down.at_rest) return false;
    const double larger = std::max(std::abs(up.amplitude), std::abs(down.amplitude));
    return std::abs(up.amplitude - down.amplitude) > hysteresis_tolerance * larger && larger > 1e-6 * unit;
}

// The map's figure: the cells where the sweeps differ shaded, the slow flow's fold curves and
// their cusps over them. Its data beside it.
void write_hysteresis_figure(const Study& study, const ResponseRequest& r, const std::vector<double>& ps, const std::vector<double>& qs, ResponseOutcome& out,
                             const std::string& stem) {
    const Spec& spec = study.spec();
    fs::create_directories(r.output / "data");
    figures::DataTable cells({r.parameter, r.over, "hysteresis"});
    for (std::size_t j = 0; j < qs.size(); ++j) {
        for (std::size_t i = 0; i < ps.size(); ++i) cells.row({ps[i], qs[j], out.rows[j].hysteresis[i] ? 1.0 : 0.0});
        cells.gap();
    }
    cells.write(r.output / "data" / (stem + "_cells.dat"));
    out.files.push_back("data/" + stem + "_cells.dat");
    out.files.push_back("data/" + stem + "_cells.csv");
    figures::DataTable lines({r.parameter, r.over}), cusps({r.parameter, r.over});
    for (const auto& fc : out.fold_curves) {
        for (const auto& p : fc.points) lines.row({p.p, p.q});
        lines.gap();
        if (fc.cusp) cusps.row({fc.cusp->p, fc.cusp->q});
    }
    const auto keep = [&](const figures::DataTable& t, const std::string& suffix) {
        if (t.rows() == 0) return;  // gnuplot refuses an empty file: the key says so instead
        t.write(r.output / "data" / (stem + "_" + suffix + ".dat"));
        out.files.push_back("data/" + stem + "_" + suffix + ".dat");
        out.files.push_back("data/" + stem + "_" + suffix + ".csv");
    };
    keep(lines, "fold_curves");
    keep(cusps, "cusps");
    std::size_t differing = 0;
    for (const auto& row : out.rows) differing += static_cast<std::size_t>(std::count(row.hysteresis.begin(), row.hysteresis.end(), true));

    std::ostringstream g;
    g << "set encoding utf8\n";
    if (r.size == figures::FigureSize::screen)
        g << "set title " << figures::quote("Hysteresis of " + spec.name + ": the full equations' sweeps up and down in " + r.parameter + " against the slow flow's folds")
          << " font ',12' noenhanced\n";
    const auto label = [&spec](const std::string& name) { return tex_label(spec, name); };
    g << "set xlabel " << figures::quote(label(r.parameter)) << "\nset ylabel " << figures::quote(label(r.over)) << "\n";
    // Each cell centred on its grid value, the image's edges half a cell beyond the extremes.
    const double hx = 0.5 * (ps.back() - ps.front()) / static_cast<double>(ps.size() - 1), hy = 0.5 * (qs.back() - qs.front()) / static_cast<double>(qs.size() - 1);
    g << "set xrange [" << ps.front() - hx << ":" << ps.back() + hx << "]\nset yrange [" << qs.front() - hy << ":" << qs.back() + hy << "]\n";
    g << "set cbrange [0:1]\nunset colorbox\nset palette defined (0 '#ffffff', 1 '#9ecae1')\nset tics out\n";
    g << "set key outside below center horizontal Left reverse noopaque nobox width 1 samplen 2.5" << (r.size == figures::FigureSize::single ? " font ',7' spacing 0.9" : "")
      << "\n";
    g << "plot " << figures::quote("data/" + stem + "_cells.dat") << " using 1:2:3 with image notitle, \\\n     NaN with boxes fs solid 1.0 fc rgb '#9ecae1' title "
      << figures::quote(differing > 0 ? "hysteresis: the full equations' sweeps differ" : "no hysteresis: the full equations' sweeps agree");
    if (lines.rows() > 0) {
        g << ", \\\n     " << figures::quote("data/" + stem + "_fold_curves.dat") << " using 1:2 with lines lc rgb 'black' lw 2 title "
          << figures::quote("folds of the slow flow");
    } else {
        g << ", \\\n     NaN with lines lc rgb 'black' lw 2 title " << figures::quote("no fold of the slow flow here");
    }
    if (cusps.rows() > 0) g << ", \\\n     " << figures::quote("data/" + stem + "_cusps.dat") << " using 1:2 with points pt 7 ps 1.8 lc rgb '#d62728' title " << figures::quote("cusp");
    g << "\n";
    const figures::RenderResult rr = write_response_figure(r, stem, g.str(), out.files);
    out.rendered = rr.ok;
    out.render_message = rr.message;
}

// `response --full --over Q:LO:HI:N`: the sweeps at each value of Q, one grid point each.
// What --over refuses before any work: options it does not draw, a bad range, a bad seed.
void check_map_request(const ResponseRequest& r) {
    const SourceLocation over_option{"--over", 0, 0};
    if (!r.full) throw InputError(over_option, "--over maps the sweeps of the full equations: give --full");
    if (!r.curve.empty()) throw InputError(over_option, "--over traces the fold curves in (" + r.parameter + ", " + r.over + ") itself: leave out --curve");
    if (r.physical_axis) throw InputError(over_option, "--physical-axis draws the response figure, which --over does not: leave it out");
    if (r.over_n < 2 || !std::isfinite(r.over_lo) || !std::isfinite(r.over_hi) || !(r.over_lo < r.over_hi))
        throw InputError(over_option, "the values of " + r.over + " must be at least 2, in a finite range with LO < HI");
    if (r.seed_amplitude && (!std::isfinite(*r.seed_amplitude) || *r.seed_amplitude < 0))
        throw InputError({"--seed-amplitude", 0, 0}, "the seed amplitude must be a finite number >= 0 (0: never seed)");
}

// A row of the map before the grid: its sweeps' inputs and the amplitude factors, GiNaC's work.
struct MapRow {
    SweepInputs in;
    std::vector<double> factors;              // of the coordinate
    std::vector<std::vector<double>> checks;  // of every coordinate (empty: not one harmonic)
};

std::vector<MapRow> map_rows(const Study& study, const numeric::CompiledSystem& compiled, const ResponseRequest& r, const Setup& s, std::size_t dim,
                             const std::vector<double>& qs) {
    const Spec& spec = study.spec();
    const Analysis& a = study.analysis();
    std::vector<MapRow> rows;
    rows.reserve(qs.size());
    const GiNaC::ex q_symbol = spec.symbols.at(r.over);
    for (const double q : qs) {
        Setup at = s;
        at.values[r.over] = q;
        at.numbers[q_symbol] = q;
        MapRow row;
        row.factors = amplitude_factors(study, a, at);
        for (std::size_t c = 0; c < spec.physical_coordinates().size(); ++c) {
            Setup other = at;
            other.coordinate = c;
            try {
                row.checks.push_back(c == s.coordinate ? row.factors : amplitude_factors(study, a, other));
            } catch (const InputError&) {
                row.checks.emplace_back();
            }
        }
        row.in = sweep_inputs(study, compiled, r, at, dim, row.checks);
        rows.push_back(std::move(row));
    }
    return rows;
}

// What a grid point needs besides its row: the slow flow with Q an input and its symmetries.
struct MapFlow {
    const SlowSystem* sys = nullptr;
    std::vector<std::vector<int>> symmetries;
    std::vector<std::string> names;
};

// A point of the map, numbers only: the continuation in P at its Q and the two sweeps. Its
// result: the decay time, the folds' count and places, then every point of the up and the down sweep.
parallel::PointResult map_point(const MapRow& row, double q, const MapFlow& flow, const ResponseRequest& r) {
    numeric::ContinuationOptions o;
    o.lo = r.lo;
    o.hi = r.hi;
    o.samples = r.samples;
    const numeric::ContinuationProblem pb = problem_at(*flow.sys, q);
    numeric::ContinuationResult cont;
    try {
        cont = numeric::continue_solutions(pb, o);
    } catch (const std::exception& e) {
        throw NumericalFailure(std::string("response: the continuation in ") + r.parameter + " failed: " + e.what());
    }
    std::vector<ResponseBranch> branches;
    for (const auto& seg : cont.segments) {
        ResponseBranch b;
        if (seg.stability != 0) b.stable = seg.stability > 0;
        for (const auto& pt : seg.points) b.points.push_back({pt.p, amplitude_of(pt.x, row.factors), std::vector<double>(pt.x.data(), pt.x.data() + pt.x.size())});
        branches.push_back(std::move(b));
    }
    std::vector<ResponsePoint> folds;
    for (const auto& f : cont.folds) folds.push_back({f.p, amplitude_of(f.x, row.factors), std::vector<double>(f.x.data(), f.x.data() + f.x.size())});
    std::sort(folds.begin(), folds.end(), [](const auto& x, const auto& y) { return x.parameter < y.parameter; });
    std::vector<std::string> unused;
    drop_mirror_images(flow.symmetries, flow.names, branches, folds, unused);
    const SweepChecks checks{&pb, &o, row.checks};
    const double decay_time = decay_time_of(cont, flow.sys->dim(), row.in.slow_scale);
    const Sweeps sweeps = sweep_both(row.in, decay_time, checks, branches, r.parameter, {});
    parallel::PointResult result{decay_time, static_cast<double>(folds.size())};
    for (const auto& f : folds) result.push_back(f.parameter);
    for (const auto& sp : sweeps.up) pack(sp, result);
    for (const auto& sp : sweeps.down) pack(sp, result);
    return result;
}

// The rows from the grid's results (on rank 0), with their jumps, hysteresis and notes.
void unpack_rows(const parallel::GridRun& run, const std::vector<MapRow>& rows, const std::vector<double>& qs, const ResponseRequest& r,
                 const Spec& spec, ResponseOutcome& out) {
    const std::size_t n = static_cast<std::size_t>(r.points);
    double shortest = INFINITY, longest = 0;
    for (std::size_t j = 0; j < qs.size(); ++j) {
        const std::vector<double>& v = run.results[j];
        HysteresisRow row;
        row.value = qs[j];
        row.decay_time = v.at(0);
        const auto count = static_cast<std::size_t>(v.at(1));
        row.folds.assign(v.begin() + 2, v.begin() + 2 + static_cast<std::ptrdiff_t>(count));
        const std::size_t first = 2 + count;
        if (v.size() != first + 2 * n * sweep_point_size) throw EngineError("response --over: the result of row " + std::to_string(j) + " has the wrong size");
        for (std::size_t i = 0; i < n; ++i) row.up.push_back(unpack(v.data() + first + i * sweep_point_size));
        for (std::size_t i = 0; i < n; ++i) row.down.push_back(unpack(v.data() + first + (n + i) * sweep_point_size));
        std::vector<ResponsePoint> folds;
        for (const double f : row.folds) folds.push_back({f, 0, {}});
        row.up_jump = largest_jump(row.up, folds);
        row.down_jump = largest_jump(row.down, folds);
        for (std::size_t i = 0; i < n; ++i) row.hysteresis.push_back(differ(row.up[i], row.down[n - 1 - i], rows[j].in.unit));
        shortest = std::min(shortest, row.decay_time);
        longest = std::max(longest, row.decay_time);
        sweep_notes({row.up, row.down}, r.parameter, r.seed, rows[j].in.seed_amplitude, r.over + " = " + text::finite_number(qs[j], 6) + ": ", out.notes, out.warnings);
        out.rows.push_back(std::move(row));
    }
    out.notes.insert(out.notes.begin(), "sweeps: each grid value integrated in whole forcing periods until the amplitude settles (decay time " +
                                            text::finite_number(shortest, 4) + (longest > shortest ? " to " + text::finite_number(longest, 4) : std::string()) + " in " +
                                            spec.time_name + ")");
}

// The map's JSON (design.md's keys of a response where they apply, and the map's own).
void map_json(const Spec& spec, const ResponseRequest& r, const Setup& s, int order, const std::vector<double>& ps, const std::vector<double>& qs,
              const ResponseRequest& fold_request, const parallel::GridRun& run, ResponseOutcome& out) {
    const std::size_t n = ps.size();
    auto& j = out.json;
    j["spec"] = spec.file;
    j["name"] = spec.name;
    j["parameter"] = r.parameter;
    j["range"] = {r.lo, r.hi};
    j["values"] = ps;
    j["coordinate"] = out.coordinate;
    j["eps"] = s.eps;
    j["order"] = order;
    j["parameters"] = s.values;
    j["over"] = {{"name", r.over}, {"values", qs}};
    // One row per value of Q, one column per value of P (increasing): the up sweep's amplitude,
    // the down sweep's at the same P, and whether they differ.
    nlohmann::ordered_json up = nlohmann::ordered_json::array(), down = nlohmann::ordered_json::array(), hysteresis = nlohmann::ordered_json::array(),
                           sweeps = nlohmann::ordered_json::array();
    std::size_t cells = 0;
    for (const auto& row : out.rows) {
        std::vector<double> u, d;
        for (std::size_t i = 0; i < n; ++i) {
            u.push_back(row.up[i].amplitude);
            d.push_back(row.down[n - 1 - i].amplitude);
        }
        up.push_back(u);
        down.push_back(d);
        hysteresis.push_back(row.hysteresis);
        cells += static_cast<std::size_t>(std::count(row.hysteresis.begin(), row.hysteresis.end(), true));
        sweeps.push_back({{r.over, row.value}, {"up", sweep_json(row.up)}, {"down", sweep_json(row.down)},
                          {"jumps", {{"up", jump_json(row.up_jump)}, {"down", jump_json(row.down_jump)}}}, {"folds", row.folds}, {"decay_time", row.decay_time}});
    }
    j["up"] = up;
    j["down"] = down;
    j["hysteresis"] = hysteresis;
    j["hysteresis_tolerance"] = hysteresis_tolerance;
    j["hysteresis_cells"] = cells;
    j["sweeps"] = sweeps;
    j["curve"] = {{"parameter", r.over}, {"range", {r.over_lo, r.over_hi}}};
    j["fold_curves"] = fold_curves_json(fold_request, out.fold_curves);
    j["seed"] = {{"seed", out.seed}, {"amplitude", out.seed_amplitude}};
    j["method"] = r.method;  // of the sweeps' integrations
    j["warnings"] = out.warnings;
    j["notes"] = out.notes;
    j["workers"] = map_detail::workers_json(run);
    j["wall_s"] = run.wall_s;
}

// The map's files: every cell as CSV (both amplitudes, whether they differ, whether each
// settled), the figure, and the JSON.
void write_map_files(const Study& study, const ResponseRequest& r, const std::vector<double>& ps, const std::vector<double>& qs, ResponseOutcome& out) {
    const std::size_t n = ps.size();
    const std::string stem = "response_" + study.spec().name + "_over_" + r.over;
    fs::create_directories(r.output);
    figures::DataTable csv({r.parameter, r.over, "up", "down", "hysteresis", "up_settled", "down_settled"});
    for (const auto& row : out.rows)
        for (std::size_t i = 0; i < n; ++i) {
            const SweepPoint& u = row.up[i];
            const SweepPoint& d = row.down[n - 1 - i];
            csv.row({ps[i], row.value, u.amplitude, d.amplitude, row.hysteresis[i] ? 1.0 : 0.0, u.settled ? 1.0 : 0.0, d.settled ? 1.0 : 0.0});
        }
    csv.write_csv(r.output / (stem + ".csv"));
    out.files.push_back(stem + ".csv");
    write_hysteresis_figure(study, r, ps, qs, out, stem);
    out.files.push_back(stem + ".json");
    out.json["files"] = out.files;
    io::write_file(r.output / (stem + ".json"), out.json.dump(2) + "\n");
}

// `response --full --over Q:LO:HI:N`: the sweeps at each value of Q, one grid point each.
ResponseOutcome hysteresis_map(const Study& study, const ResponseRequest& r, const Setup& s) {
    const Spec& spec = study.spec();
    check_map_request(r);
    const auto say = [&r](const std::string& m) {
        if (r.message) r.message(m);
    };
    const Analysis& a = study.analysis();
    const int order = flow_order(a, spec, r.order);
    const SlowFlow& slow = order > 1 ? a.reconstituted.autonomous : a.autonomous;
    // Everything symbolic here, once, on this thread: the slow flow with Q an input, its sign
    // symmetries, and per value of Q the amplitude factors and the forcing periods.
    const SlowSystem sys = slow_system(a, spec, s, r.parameter, order, r.over);
    const MapFlow flow{&sys, sign_symmetries(slow), amplitude_names(slow)};
    const numeric::CompiledSystem& compiled = study.compiled_once();  // under mpirun: rank 0 compiles, the others load
    for (const auto& note : compiled.notes()) say(note);
    MapAxis axis;
    axis.name = r.over;
    axis.lo = r.over_lo;
    axis.hi = r.over_hi;
    axis.n = r.over_n;
    axis.option = "--over";
    const std::vector<double> qs = axis.values();
    const std::vector<MapRow> rows = map_rows(study, compiled, r, s, sys.dim(), qs);
    say("the hysteresis map, " + std::to_string(qs.size()) + " values of " + r.over + ", each a sweep up and down in " + r.parameter + " over " +
        std::to_string(r.points) + " values");
    const std::vector<double>& ps = rows.front().in.grid;
    // The rows as the grid's points: a failure is named "at k = ..".
    parallel::GridRun run;
    try {
        parallel::GridOptions grid = r.grid;
        if (r.message && !grid.progress) grid.progress = parallel::progress_lines(r.message, "the hysteresis map", "rows");
        run = parallel::run_grid(qs.size(), [&](std::size_t j) { return map_point(rows[j], qs[j], flow, r); }, grid);
    } catch (const parallel::PointFailed& e) {
        throw e.at("at " + r.over + " = " + text::finite_number(qs.at(e.index()), 8));  // the row's value; rank and cause kept
    }

    // Everything below from run.results alone, on rank 0: one place writes every output.
    ResponseOutcome out = outcome_of(r, spec, s, order);
    out.seed = r.seed;
    out.seed_amplitude = rows.front().in.seed_amplitude;
    out.hysteresis_tolerance = hysteresis_tolerance;
    first_order_note(a, r, order, out.notes);
    unpack_rows(run, rows, qs, r, spec, out);
    // The slow flow's prediction: the fold curves in (P, Q) over Q's range, as --curve traces them.
    ResponseRequest fold_request = r;
    fold_request.curve = r.over;
    fold_request.curve_lo = r.over_lo;
    fold_request.curve_hi = r.over_hi;
    try {
        out.fold_curves = trace_fold_curves(a, spec, s, fold_request, order, rows.front().factors, out.notes);
    } catch (const NumericalFailure& e) {
        out.notes.push_back(std::string("fold curves not drawn: ") + e.what());
    }
    map_json(spec, r, s, order, ps, qs, fold_request, run, out);
    run.results.clear();
    out.grid = std::move(run);
    if (!r.output.empty()) write_map_files(study, r, ps, qs, out);
    return out;
}

}  // namespace

ResponseOutcome frequency_response(const Study& study, const ResponseRequest& r) {
    const Spec& spec = study.spec();
    const Setup s = resolve(study, r);
    if (!r.over.empty()) return hysteresis_map(study, r, s);
    // Checked before the work: a request for an axis that cannot be drawn is a bad request.
    std::optional<ForcingAxis> axis;
    if (r.physical_axis) axis = forcing_axis(spec, s, r);
    const Analysis& a = study.analysis();
    const int order = flow_order(a, spec, r.order);
    const SlowSystem sys = slow_system(a, spec, s, r.parameter, order);
    const numeric::ContinuationProblem pb = problem_of(sys);
    numeric::ContinuationOptions o;
    o.lo = r.lo;
    o.hi = r.hi;
    o.samples = r.samples;
    numeric::ContinuationResult cont;
    try {
        cont = numeric::continue_solutions(pb, o);
    } catch (const std::exception& e) {
        throw NumericalFailure(std::string("response: the continuation in ") + r.parameter + " failed: " + e.what());
    }
    const std::vector<double> factors = amplitude_factors(study, a, s);

    ResponseOutcome out = outcome_of(r, spec, s, order);
    out.notes = cont.notes;
    if (axis)
        out.notes.push_back("the top axis: the forcing frequency " + text::finite_number(axis->at_zero, 8) + (axis->slope < 0 ? " - " : " + ") + text::finite_number(std::abs(axis->slope), 8) +
                            "*" + r.parameter + " (in 1/" + spec.time_name + ")");
    first_order_note(a, r, order, out.notes);
    for (const auto& seg : cont.segments) {
        ResponseBranch b;
        if (seg.stability != 0) b.stable = seg.stability > 0;
        for (const auto& pt : seg.points) b.points.push_back({pt.p, amplitude_of(pt.x, factors), std::vector<double>(pt.x.data(), pt.x.data() + pt.x.size())});
        out.branches.push_back(std::move(b));
    }
    for (const auto& f : cont.folds) out.folds.push_back({f.p, amplitude_of(f.x, factors), std::vector<double>(f.x.data(), f.x.data() + f.x.size())});
    std::sort(out.folds.begin(), out.folds.end(), [](const auto& x, const auto& y) { return x.parameter < y.parameter; });
    {
        const SlowFlow& flow = order > 1 ? a.reconstituted.autonomous : a.autonomous;
        drop_mirror_images(flow, out);
        out.bifurcations = bifurcations_of(flow, cont, factors);
    }
    if (!r.curve.empty()) out.fold_curves = trace_fold_curves(a, spec, s, r, order, factors, out.notes);
    if (r.full) {
        if (r.seed_amplitude && (!std::isfinite(*r.seed_amplitude) || *r.seed_amplitude < 0))
            throw InputError({"--seed-amplitude", 0, 0}, "the seed amplitude must be a finite number >= 0 (0: never seed)");
        SweepChecks checks{&pb, &o, {}};
        for (std::size_t c = 0; c < spec.physical_coordinates().size(); ++c) {
            Setup other = s;
            other.coordinate = c;
            try {
                checks.factors.push_back(c == s.coordinate ? factors : amplitude_factors(study, a, other));
            } catch (const InputError&) {
                checks.factors.emplace_back();  // not a single harmonic: left out of the comparison
            }
        }
        run_sweeps(study, r, s, sys, cont, checks, out);
        for (const auto* sweep : {&out.up, &out.down}) {
            for (const auto& pt : *sweep) {
                const auto amps = stable_amplitudes_at(pb, o, out.branches, factors, pt.parameter);
                double best = INFINITY;
                for (const double v : amps) best = std::min(best, std::abs(v - pt.amplitude));
                if (std::isfinite(best)) {
                    out.max_distance_to_stable = std::max(out.max_distance_to_stable, best);
                    out.compared_to_stable = true;
                }
            }
        }
    }

    auto& j = out.json;
    j["spec"] = spec.file;
    j["name"] = spec.name;
    j["parameter"] = r.parameter;
    j["range"] = {r.lo, r.hi};
    j["coordinate"] = out.coordinate;
    j["eps"] = s.eps;
    j["order"] = order;  // slow scales of the flow continued
    j["parameters"] = s.values;
    j["branches"] = nlohmann::ordered_json::array();
    for (const auto& b : out.branches) {
        j["branches"].push_back({{"stable", b.stable ? nlohmann::ordered_json(*b.stable) : nlohmann::ordered_json(nullptr)}, {"points", points_json(b.points)}});
    }
    j["folds"] = points_json(out.folds);
    j["bifurcations"] = nlohmann::ordered_json::array();
    for (const auto& b : out.bifurcations) j["bifurcations"].push_back({{"parameter", b.parameter}, {"amplitude", b.amplitude}, {"kind", b.kind}});
    if (!r.curve.empty()) {
        j["curve"] = {{"parameter", r.curve}, {"range", {r.curve_lo, r.curve_hi}}};
        j["fold_curves"] = fold_curves_json(r, out.fold_curves);
    }
    if (r.full) {
        j["full"] = {{"up", sweep_json(out.up)}, {"down", sweep_json(out.down)}};
        j["jumps"] = {{"up", jump_json(out.up_jump)}, {"down", jump_json(out.down_jump)}};
        // null: no stable branch at any grid value (a conservative flow), nothing to compare with.
        j["max_distance_to_stable"] = out.compared_to_stable ? nlohmann::ordered_json(out.max_distance_to_stable) : nlohmann::ordered_json(nullptr);
        j["seed"] = {{"seed", out.seed}, {"amplitude", out.seed_amplitude}};
        j["method"] = r.method;  // of the sweeps' integrations
        j["warnings"] = out.warnings;
    }
    j["curves"] = cont.curves;
    j["newton_solves"] = cont.newton_solves;
    j["notes"] = out.notes;
    if (!r.output.empty()) {
        write_figure(study, s, r, axis, out);
        if (!r.curve.empty()) write_fold_figure(study, r, out);
        const std::string name = "response_" + spec.name + ".json";
        out.files.push_back(name);
        j["files"] = out.files;
        io::write_file(r.output / name, j.dump(2) + "\n");
    }
    return out;
}

Backbone backbone_of(const Analysis& a, const GiNaC::exmap& values, const std::string& parameter, const std::string& coordinate, double amplitude_max,
                     int order) {
    Backbone b;
    const auto value = [&values](const ex& e, const ex& sym, double at) -> std::optional<double> {
        GiNaC::exmap numbers = values;
        if (GiNaC::is_a<GiNaC::symbol>(sym)) numbers[sym] = at;
        const ex v = GiNaC::evalf(e.subs(numbers, GiNaC::subs_options::no_pattern));
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nullopt;
        const double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        return std::isfinite(d) ? std::optional<double>(d) : std::nullopt;
    };
    constexpr int n = 200;
    const FrequencyResponse* first = nullptr;
    for (const auto& fr : a.frequency_response) {
        if (fr.parameter != parameter || fr.coordinate != coordinate || fr.backbone.is_zero()) continue;
        first = &fr;
        for (int i = 0; i <= n; ++i) {
            const double amp = amplitude_max * i / n;
            if (const auto p = value(fr.backbone, fr.amplitude_symbol, amp)) b.points.emplace_back(*p, amp);
        }
        if (!fr.peak_amplitude.is_zero()) {
            const auto pa = value(fr.peak_amplitude, fr.amplitude_symbol, 0), pp = value(fr.peak_parameter, fr.amplitude_symbol, 0);
            if (pa && pp) b.peak = std::make_pair(*pp, *pa);
        }
        break;
    }
    if (order <= 1 || first == nullptr) return b;
    // The backbone of the reconstituted flow (order N): its relation has no closed-form backbone
    // (analyze says so), so d relation/d parameter = 0 is solved by Newton in the parameter at
    // each amplitude, from the first order's backbone; the peak where the relation vanishes on it.
    for (const auto& fr : a.reconstituted.frequency_response) {
        if (fr.parameter != parameter || fr.coordinate != coordinate || fr.relation.is_zero() || !first) continue;
        const auto it = std::find_if(values.begin(), values.end(), [&](const auto& kv) { return GiNaC::ex_to<GiNaC::symbol>(kv.first).get_name() == parameter; });
        ex p_sym;
        for (auto e = fr.relation.preorder_begin(); e != fr.relation.preorder_end(); ++e)
            if (GiNaC::is_a<GiNaC::symbol>(*e) && GiNaC::ex_to<GiNaC::symbol>(*e).get_name() == parameter) p_sym = *e;
        if (it != values.end() || !GiNaC::is_a<GiNaC::symbol>(p_sym)) break;
        const GiNaC::symbol& ps = GiNaC::ex_to<GiNaC::symbol>(p_sym);
        const ex rel = fr.relation.subs(values, GiNaC::subs_options::no_pattern);
        const ex d1 = rel.diff(ps), d2 = d1.diff(ps);
        const auto eval = [&](const ex& e, double amp, double p) -> double {
            const ex v = GiNaC::evalf(e.subs(GiNaC::exmap{{fr.amplitude_symbol, amp}, {p_sym, p}}, GiNaC::subs_options::no_pattern));
            return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real() ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
        };
        const auto on_backbone = [&](double amp, double p) -> std::optional<double> {
            for (int it2 = 0; it2 < 30; ++it2) {
                const double f = eval(d1, amp, p), df = eval(d2, amp, p);
                if (!std::isfinite(f) || !std::isfinite(df) || df == 0) return std::nullopt;
                const double step = f / df;
                p -= step;
                if (std::abs(step) < 1e-12 * (1 + std::abs(p))) return p;
            }
            return std::nullopt;
        };
        Backbone whole;
        whole.order = order;
        // From the largest amplitude down, each Newton solve from the last one's parameter: near
        // a = 0 the eps terms free of a (eps k^2 sigma/2 for forced Duffing) move the order-N
        // backbone far from the first order's, and it is followed out of the frame there.
        std::optional<double> last;
        double previous_amp = 0, previous_rel = NAN;
        for (int i = n; i >= 1; --i) {
            const double amp = amplitude_max * i / n;
            const auto start = last ? last : value(first->backbone, first->amplitude_symbol, amp);
            if (!start) break;
            const auto p = on_backbone(amp, *start);
            if (!p) break;
            last = p;
            whole.points.emplace_back(*p, amp);
            const double r = eval(rel, amp, *p);
            if (!whole.peak && std::isfinite(previous_rel) && (r > 0) != (previous_rel > 0)) {
                // Bisection in the amplitude for the peak, on the backbone.
                double lo = amp, hi = previous_amp, plo = *p, r_lo = r;
                for (int k = 0; k < 60 && hi - lo > 1e-13 * hi; ++k) {
                    const double mid = 0.5 * (lo + hi);
                    const auto pm = on_backbone(mid, plo);
                    if (!pm) break;
                    const double rm = eval(rel, mid, *pm);
                    if ((rm > 0) == (r_lo > 0)) {
                        lo = mid;
                        plo = *pm;
                        r_lo = rm;
                    } else {
                        hi = mid;
                    }
                }
                if (const auto pp = on_backbone(0.5 * (lo + hi), plo)) whole.peak = std::make_pair(*pp, 0.5 * (lo + hi));
            }
            previous_amp = amp;
            previous_rel = r;
        }
        std::reverse(whole.points.begin(), whole.points.end());
        if (whole.peak) return whole;
        break;
    }
    return b;  // the first order's: Backbone::order says so
}

}  // namespace secular
