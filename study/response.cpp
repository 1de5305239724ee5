#include "study/response.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "numeric/continuation.h"
#include "numeric/figures_internal.h"
#include "numeric/generated_integrate.h"
#include "numeric/gnuplot.h"
#include "numeric/lambdify.h"
#include "symbolic/ginac_util.h"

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

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

std::string num(double v, int digits = 6) { return figures::detail::num(v, digits); }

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

Setup resolve(const Spec& spec, const ResponseRequest& r) {
    const SourceLocation where{spec.file, 0, 0};
    const auto& ps = spec.parameters;
    if (std::find(ps.begin(), ps.end(), r.parameter) == ps.end())
        throw InputError(where, "--parameter " + r.parameter + ": unknown parameter (the parameters are: " + (ps.empty() ? "none" : join(ps)) + ")");
    if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || !(r.lo < r.hi))
        throw InputError({"--range", 0, 0}, "the range " + num(r.lo) + ":" + num(r.hi) + " must be finite with LO < HI");
    if (r.points < 2) throw InputError({"--points", 0, 0}, "at least 2 grid points");
    Setup s;
    if (r.eps) {
        s.eps = *r.eps;
    } else if (spec.certify && !spec.certify->eps.empty()) {
        s.eps = spec.certify->eps.front();
    }
    if (!std::isfinite(s.eps) || !(s.eps > 0)) throw InputError({"--eps", 0, 0}, spec.small_name + " must be a finite positive number");
    const GiNaC::exmap at_eps{{spec.small(), GiNaC::numeric(s.eps)}};
    if (spec.certify) {
        for (const auto& [name, value] : spec.certify->parameters) {
            if (name != r.parameter) s.values[name] = real_value(value.subs(at_eps), "certify.parameters." + name);
        }
    }
    for (const auto& [name, value] : r.set) {
        if (std::find(ps.begin(), ps.end(), name) == ps.end())
            throw InputError({"--set", 0, 0}, "--set " + name + ": unknown parameter (the parameters are: " + (ps.empty() ? "none" : join(ps)) + ")");
        if (name == r.parameter) throw InputError({"--set", 0, 0}, "--set " + name + ": it is the parameter of the range");
        if (!std::isfinite(value)) throw InputError({"--set", 0, 0}, "--set " + name + ": not a finite number");
        s.values[name] = value;
    }
    for (const auto& name : ps) {
        if (name != r.parameter && s.values.count(name) == 0)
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

SlowSystem slow_system(const Analysis& a, const Spec& spec, const Setup& s, const std::string& parameter, int order) {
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
        sys.rhs.push_back(f.real_part().expand());
        sys.rhs.push_back(f.imag_part().expand());
    }
    const GiNaC::realsymbol p = GiNaC::ex_to<GiNaC::realsymbol>(spec.symbols.at(parameter));
    std::vector<ex> inputs(sys.state.begin(), sys.state.end());
    inputs.push_back(p);
    std::vector<ex> jac;
    for (const auto& f : sys.rhs) {
        for (const auto& v : inputs) jac.push_back(f.diff(GiNaC::ex_to<GiNaC::symbol>(v)));
    }
    try {
        sys.f = std::make_shared<numeric::Lambdified>(sys.rhs, inputs);
        sys.jacobian = std::make_shared<numeric::Lambdified>(jac, inputs);
    } catch (const std::invalid_argument& e) {
        throw InputError(where, std::string("response: the slow flow cannot be evaluated with ") + parameter + " as the only free parameter: " + e.what());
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
    double decay_time = 0;           // of the slow flow, in t
    const Spec* spec = nullptr;
    GiNaC::exmap numbers;
    GiNaC::ex parameter_symbol;  // of the continued parameter
};

// One grid value: whole forcing periods from t = 0, chunk by chunk, until the amplitude over
// the last periods of a chunk changes by less than 1e-5 of itself (at most 60 decay times).
SweepPoint settle(const SweepContext& ctx, double p, std::vector<double>& y) {
    std::vector<double> params = ctx.parameters;
    params[ctx.slot] = p;
    GiNaC::exmap numbers = ctx.numbers;
    numbers[ctx.parameter_symbol] = p;
    const std::vector<double> w = forcing_frequencies(*ctx.spec, numbers);
    const double omega = w.empty() ? lowest_leading_frequency(*ctx.spec, numbers) : *std::min_element(w.begin(), w.end());
    const double period = 2 * std::numbers::pi / omega;
    const double periods_per_chunk = std::max(20.0, std::ceil(ctx.decay_time / period));
    const double chunk = periods_per_chunk * period;
    constexpr int window_periods = 10, per_period = 64;
    numeric::IntegratorOptions options;
    options.method = "dop853";
    options.rtol = 1e-10;
    options.atol = 1e-12;
    SweepPoint out;
    out.parameter = p;
    double previous = -1;
    const int max_chunks = static_cast<int>(std::ceil(60 * ctx.decay_time / chunk)) + 3;
    for (int k = 0; k < max_chunks; ++k) {
        io::check_interrupted();
        const std::vector<double> times = numeric::uniform_times(chunk - window_periods * period, chunk, window_periods * per_period + 1);
        std::vector<double> u;
        u.reserve(times.size());
        numeric::integrate_flow(*ctx.full, params, 0, chunk, y, options, times, [&](double, const double* s) { u.push_back(s[ctx.coordinate]); });
        out.time += chunk;
        out.amplitude = half_peak_to_peak(u);
        if (k >= 2 && std::abs(out.amplitude - previous) < 1e-5 * out.amplitude + 1e-12) {
            out.settled = true;
            break;
        }
        previous = out.amplitude;
    }
    return out;
}

std::optional<Jump> largest_jump(const std::vector<SweepPoint>& sweep, const std::vector<ResponsePoint>& folds) {
    if (sweep.size() < 2) return std::nullopt;
    Jump j;
    double best = -1;
    for (std::size_t i = 0; i + 1 < sweep.size(); ++i) {
        const double d = std::abs(sweep[i + 1].amplitude - sweep[i].amplitude);
        if (d > best) {
            best = d;
            j.from = sweep[i].parameter;
            j.to = sweep[i + 1].parameter;
            j.before = sweep[i].amplitude;
            j.after = sweep[i + 1].amplitude;
        }
    }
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

nlohmann::ordered_json points_json(const std::vector<ResponsePoint>& pts) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& p : pts) a.push_back({{"parameter", p.parameter}, {"amplitude", p.amplitude}});
    return a;
}

nlohmann::ordered_json sweep_json(const std::vector<SweepPoint>& pts) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& p : pts) a.push_back({{"parameter", p.parameter}, {"amplitude", p.amplitude}, {"time", p.time}, {"settled", p.settled}});
    return a;
}

nlohmann::ordered_json jump_json(const std::optional<Jump>& j) {
    if (!j) return nullptr;
    nlohmann::ordered_json o{{"from", j->from}, {"to", j->to}, {"before", j->before}, {"after", j->after}};
    o["fold"] = j->fold ? nlohmann::ordered_json(*j->fold) : nlohmann::ordered_json(nullptr);
    o["grid_steps"] = j->grid_steps;
    return o;
}

void write_figure(const Spec& spec, const ResponseRequest& r, ResponseOutcome& out) {
    const std::string stem = "response_" + spec.name;
    fs::create_directories(r.output / "data");
    figures::DataTable stable({r.parameter, "amplitude"}), unstable({r.parameter, "amplitude"}), neutral({r.parameter, "amplitude"}),
        folds({r.parameter, "amplitude"});
    for (const auto& b : out.branches) {
        auto& t = !b.stable ? neutral : (*b.stable ? stable : unstable);
        for (const auto& p : b.points) t.row({p.parameter, p.amplitude});
        t.gap();
    }
    for (const auto& f : out.folds) folds.row({f.parameter, f.amplitude});
    std::vector<std::pair<std::string, figures::DataTable*>> tables{{"stable", &stable}, {"unstable", &unstable}, {"neutral", &neutral}, {"folds", &folds}};
    figures::DataTable up({r.parameter, "amplitude"}), down({r.parameter, "amplitude"});
    for (const auto& p : out.up) up.row({p.parameter, p.amplitude});
    for (const auto& p : out.down) down.row({p.parameter, p.amplitude});
    if (r.full) {
        tables.emplace_back("up", &up);
        tables.emplace_back("down", &down);
    }
    std::ostringstream g;
    g << "set encoding utf8\n";
    std::string values;
    for (const auto& [name, v] : out.values) values += (values.empty() ? "" : ", ") + name + " = " + num(v, 4);
    g << "set title " << figures::quote("Response of " + spec.name + " (" + spec.small_name + " = " + num(out.eps, 4) + (values.empty() ? "" : ", " + values) + ")")
      << " font ',12' noenhanced\n";
    g << "set xlabel " << figures::quote(r.parameter) << " noenhanced\nset ylabel " << figures::quote("amplitude of " + out.coordinate) << " noenhanced\n";
    g << "set xrange [" << r.lo << ":" << r.hi << "]\nset yrange [0:*]\nset grid lc rgb '#dddddd'\nset key top left box opaque\n";
    std::vector<std::string> plots;
    const auto file = [&](const std::string& what) { return figures::quote("data/" + stem + "_" + what + ".dat"); };
    const std::string flow = out.order > 1 ? "slow flow, order " + std::to_string(out.order) : "slow flow";
    if (stable.rows() > 0) plots.push_back(file("stable") + " using 1:2 with lines lc rgb 'black' lw 2 dt 1 title " + figures::quote("stable (" + flow + ")"));
    if (unstable.rows() > 0) plots.push_back(file("unstable") + " using 1:2 with lines lc rgb 'black' lw 2 dt 2 title 'unstable'");
    if (neutral.rows() > 0) plots.push_back(file("neutral") + " using 1:2 with lines lc rgb '#2ca02c' lw 2 dt 4 title 'neutral (centre)'");
    if (folds.rows() > 0) plots.push_back(file("folds") + " using 1:2 with points pt 7 ps 1.6 lc rgb '#d62728' title 'folds'");
    if (r.full && up.rows() > 0) plots.push_back(file("up") + " using 1:2 with points pt 8 ps 1.8 lw 1.5 lc rgb '#1f77b4' title 'full equations, sweep up'");
    if (r.full && down.rows() > 0) plots.push_back(file("down") + " using 1:2 with points pt 11 ps 1.0 lc rgb '#ff7f0e' title 'full equations, sweep down'");
    if (plots.empty()) plots.push_back("NaN notitle");
    g << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) g << (i ? ", \\\n     " : "") << plots[i];
    g << "\n";
    for (const auto& [what, table] : tables) {
        table->write(r.output / "data" / (stem + "_" + what + ".dat"));
        out.files.push_back("data/" + stem + "_" + what + ".dat");
    }
    const figures::RenderResult rr = figures::write_figure(r.output, figures::PlotScript{stem, 1000, 700, g.str()}, r.render, out.files);
    out.rendered = rr.ok;
    out.render_message = rr.message;
}

void run_sweeps(const Study& study, const ResponseRequest& r, const Setup& s, const SlowSystem& sys, const numeric::ContinuationResult& cont,
                ResponseOutcome& out) {
    const auto say = [&r](const std::string& m) {
        if (r.message) r.message(m);
    };
    const Spec& spec = study.spec();
    const numeric::CompiledSystem& compiled = study.compiled();
    for (const auto& note : compiled.notes()) say(note);
    SweepContext ctx;
    ctx.full = &compiled.system().full();
    ctx.spec = &spec;
    ctx.numbers = s.numbers;
    ctx.parameter_symbol = spec.symbols.at(r.parameter);
    ctx.coordinate = 2 * s.coordinate;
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
    // The slow decay rate: the median over the stable points of -trace/dim, in the slow time.
    std::vector<double> rates;
    for (const auto& seg : cont.segments) {
        if (seg.stability != 1) continue;
        for (const auto& pt : seg.points) {
            double tr = 0;
            for (const auto& l : pt.eigenvalues) tr += l.real();
            rates.push_back(-tr / static_cast<double>(sys.dim()));
        }
    }
    double rate = 1;
    if (!rates.empty()) {
        std::nth_element(rates.begin(), rates.begin() + static_cast<std::ptrdiff_t>(rates.size() / 2), rates.end());
        rate = std::max(rates[rates.size() / 2], 1e-3);
    }
    ctx.decay_time = 1 / (std::pow(s.eps, study.analysis().autonomous.timescale) * rate);
    out.notes.push_back("sweeps: each grid value integrated in whole forcing periods until the amplitude settles (decay time " + num(ctx.decay_time, 4) +
                        " in " + spec.time_name + ")");

    std::vector<double> grid;
    for (int i = 0; i < r.points; ++i) grid.push_back(r.lo + (r.hi - r.lo) * i / (r.points - 1));
    std::vector<double> y(ctx.full->dimension(), 0.0);
    for (int direction = 0; direction < 2; ++direction) {
        auto& sweep = direction == 0 ? out.up : out.down;
        for (std::size_t i = 0; i < grid.size(); ++i) {
            const double p = direction == 0 ? grid[i] : grid[grid.size() - 1 - i];
            io::check_interrupted();  // a Ctrl-C stops the sweeps here (each grid value takes milliseconds)
            try {
                sweep.push_back(settle(ctx, p, y));
            } catch (const std::exception& e) {
                throw NumericalFailure("response: the full equations at " + r.parameter + " = " + num(p) + " (sweep " + (direction == 0 ? "up" : "down") +
                                       "): " + e.what());
            }
            if (!sweep.back().settled) out.notes.push_back("sweep " + std::string(direction == 0 ? "up" : "down") + ": not settled at " + r.parameter + " = " + num(p));
            say(std::string("sweep ") + (direction == 0 ? "up" : "down") + ": " + r.parameter + " = " + num(p, 4) + ", amplitude " + num(sweep.back().amplitude, 5));
        }
    }
    out.up_jump = largest_jump(out.up, out.folds);
    out.down_jump = largest_jump(out.down, out.folds);
}

}  // namespace

ResponseOutcome frequency_response(const Study& study, const ResponseRequest& r) {
    const Spec& spec = study.spec();
    const Setup s = resolve(spec, r);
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

    ResponseOutcome out;
    out.parameter = r.parameter;
    out.coordinate = spec.physical_coordinates()[s.coordinate].name;
    out.eps = s.eps;
    out.order = order;
    out.values = s.values;
    out.notes = cont.notes;
    if (order == 1 && a.reconstituted.orders > 1)
        out.notes.push_back(std::string("the first order only") + (r.order == 1 ? " (--order 1)" : ": " + a.reconstituted.note) + "; the spec carries " +
                            std::to_string(a.reconstituted.orders) + " slow scales");
    for (const auto& seg : cont.segments) {
        ResponseBranch b;
        if (seg.stability != 0) b.stable = seg.stability > 0;
        for (const auto& pt : seg.points) b.points.push_back({pt.p, amplitude_of(pt.x, factors), std::vector<double>(pt.x.data(), pt.x.data() + pt.x.size())});
        out.branches.push_back(std::move(b));
    }
    for (const auto& f : cont.folds) out.folds.push_back({f.p, amplitude_of(f.x, factors), std::vector<double>(f.x.data(), f.x.data() + f.x.size())});
    std::sort(out.folds.begin(), out.folds.end(), [](const auto& x, const auto& y) { return x.parameter < y.parameter; });
    if (r.full) {
        run_sweeps(study, r, s, sys, cont, out);
        for (const auto* sweep : {&out.up, &out.down}) {
            for (const auto& pt : *sweep) {
                const auto amps = stable_amplitudes_at(pb, o, out.branches, factors, pt.parameter);
                double best = INFINITY;
                for (const double v : amps) best = std::min(best, std::abs(v - pt.amplitude));
                if (std::isfinite(best)) out.max_distance_to_stable = std::max(out.max_distance_to_stable, best);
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
    if (r.full) {
        j["full"] = {{"up", sweep_json(out.up)}, {"down", sweep_json(out.down)}};
        j["jumps"] = {{"up", jump_json(out.up_jump)}, {"down", jump_json(out.down_jump)}};
        j["max_distance_to_stable"] = out.max_distance_to_stable;
    }
    j["curves"] = cont.curves;
    j["newton_solves"] = cont.newton_solves;
    j["notes"] = out.notes;
    if (!r.output.empty()) {
        write_figure(spec, r, out);
        const std::string name = "response_" + spec.name + ".json";
        out.files.push_back(name);
        j["files"] = out.files;
        io::write_file(r.output / name, j.dump(2) + "\n");
    }
    return out;
}

}  // namespace secular
