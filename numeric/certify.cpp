#include "numeric/certify.h"

#include "io/interrupt.h"
#include "numeric/envelope.h"
#include "numeric/generated_integrate.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace secular::numeric {

std::string_view to_string(Certification verdict) { return verdict == Certification::certified ? "certified" : "not certified"; }


namespace {

using cplx = std::complex<double>;

// Centred average over one window of `w` intervals (w + 1 samples, trapezoid rule, exact
// for the harmonics of the window's period), at indices w/2 .. n - 1 - w/2.
// The position and velocity of coordinate c in a full state y of dimension ny: its own, or
// with a projection P (CertifyInput::projection) the modal sum_i P[c][i] q_i.
std::pair<double, double> observe(const double* y, std::size_t ny, int c, const std::vector<double>& projection) {
    const auto k = static_cast<std::size_t>(c);
    if (projection.empty()) return {y[2 * k], y[2 * k + 1]};
    const std::size_t n = ny / 2;
    double q = 0;
    double v = 0;
    for (std::size_t i = 0; i < n; ++i) {
        q += projection[k * n + i] * y[2 * i];
        v += projection[k * n + i] * y[2 * i + 1];
    }
    return {q, v};
}

// The slow state whose reconstruction at t = 0 matches y0 on the oscillator coordinates
// (Gauss-Newton from the leading-order map; the corrections make it a small shift).
double refine_initial(const generated::GeneratedSystem& sys, const std::vector<CertifiedAmplitude>& amps,
                      const std::vector<double>& projection, const std::vector<double>& y0, const std::vector<double>& p,
                      std::vector<double>& a) {
    const std::size_t ny = sys.full().dimension();
    std::vector<int> cols;
    for (const auto& amp : amps) {
        cols.push_back(amp.slow_re);
        cols.push_back(amp.slow_im);
    }
    auto residual = [&](const std::vector<double>& x) {
        std::vector<double> y(ny);
        sys.reconstruct(0.0, x.data(), y.data(), p.data());
        Eigen::VectorXd r(static_cast<Eigen::Index>(2 * amps.size()));
        for (std::size_t i = 0; i < amps.size(); ++i) {
            const auto [q, v] = observe(y.data(), ny, amps[i].coordinate, projection);
            const auto [q0, v0] = observe(y0.data(), ny, amps[i].coordinate, projection);
            r(static_cast<Eigen::Index>(2 * i)) = q - q0;
            r(static_cast<Eigen::Index>(2 * i + 1)) = v - v0;
        }
        return r;
    };
    Eigen::VectorXd r = residual(a);
    for (int iter = 0; iter < 8 && r.norm() > 1e-15; ++iter) {
        Eigen::MatrixXd j(static_cast<Eigen::Index>(2 * amps.size()), static_cast<Eigen::Index>(cols.size()));
        for (std::size_t c = 0; c < cols.size(); ++c) {
            std::vector<double> x = a;
            const double h = 1e-7 * std::max(1.0, std::abs(x[static_cast<std::size_t>(cols[c])]));
            x[static_cast<std::size_t>(cols[c])] += h;
            j.col(static_cast<Eigen::Index>(c)) = (residual(x) - r) / h;
        }
        const Eigen::VectorXd step = j.colPivHouseholderQr().solve(-r);
        for (std::size_t c = 0; c < cols.size(); ++c) a[static_cast<std::size_t>(cols[c])] += step(static_cast<Eigen::Index>(c));
        r = residual(a);
    }
    return r.norm();
}

// The time of the first turning point of a slow series (a maximum or a minimum), with a
// hysteresis of 2% of its range so that residual fast ripple is not taken for one; 0 if none.
double first_turning_point(const std::vector<double>& t, const std::vector<double>& r) {
    if (r.size() < 3) return 0;
    const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
    const double band = 0.02 * (*hi - *lo);
    if (band <= 0) return 0;
    int direction = 0;  // +1 rising, -1 falling, once it has moved by more than the band
    std::size_t extreme = 0;
    for (std::size_t i = 1; i < r.size(); ++i) {
        if (direction == 0) {
            if (std::abs(r[i] - r[0]) > band) direction = r[i] > r[0] ? 1 : -1;
            extreme = i;
            continue;
        }
        if ((direction > 0 && r[i] > r[extreme]) || (direction < 0 && r[i] < r[extreme])) extreme = i;
        if (std::abs(r[i] - r[extreme]) > band) return t[extreme];
    }
    return 0;
}

}  // namespace

double fit_power(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 2) return 0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double lx = std::log(x[i]);
        const double ly = std::log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double d = static_cast<double>(n) * sxx - sx * sx;
    return d == 0 ? 0 : (static_cast<double>(n) * sxy - sx * sy) / d;
}

namespace {

// A run as a grid point's numbers (parallel/grid.h: what goes between MPI ranks), and back.
// Counts are exact as doubles (below 2^53); the method's name goes a character a number.
void pack_text(std::vector<double>& v, const std::string& s) {
    v.push_back(static_cast<double>(s.size()));
    for (const char c : s) v.push_back(static_cast<double>(static_cast<unsigned char>(c)));
}

void pack_stats(std::vector<double>& v, const IntegrationStats& s) {
    pack_text(v, s.method);
    v.insert(v.end(), {static_cast<double>(s.rhs_evals), static_cast<double>(s.steps), static_cast<double>(s.failed_steps),
                       static_cast<double>(s.jacobian_evals), s.wall_s, s.cpu_s, s.t_reached, s.stiff_from});
}

void pack_series(std::vector<double>& v, const std::vector<double>& s) {
    v.push_back(static_cast<double>(s.size()));
    v.insert(v.end(), s.begin(), s.end());
}

parallel::PointResult pack_run(const CertifyRun& r) {
    std::vector<double> v{r.eps,          r.error,          r.phase_error, r.t_end, r.amplitude_max, r.t_peak, r.conservative ? 1.0 : 0.0,
                          r.energy_drift, r.initial_residual, r.peak_ratio};
    pack_stats(v, r.full);
    pack_stats(v, r.slow);
    pack_series(v, r.t);
    pack_series(v, r.r_full);
    pack_series(v, r.r_slow);
    return v;
}

class Reader {
public:
    explicit Reader(const std::vector<double>& v) : v_(v) {}
    double next() { return v_.at(at_++); }
    std::size_t count() { return static_cast<std::size_t>(next()); }
    long whole() { return static_cast<long>(next()); }
    std::string text() {
        std::string s(count(), '\0');
        for (auto& c : s) c = static_cast<char>(static_cast<unsigned char>(next()));
        return s;
    }
    IntegrationStats stats() {
        IntegrationStats s;
        s.method = text();
        s.rhs_evals = whole();
        s.steps = whole();
        s.failed_steps = whole();
        s.jacobian_evals = whole();
        s.wall_s = next();
        s.cpu_s = next();
        s.t_reached = next();
        s.stiff_from = next();
        return s;
    }
    std::vector<double> series() {
        std::vector<double> s(count());
        for (auto& x : s) x = next();
        return s;
    }

private:
    const std::vector<double>& v_;
    std::size_t at_ = 0;
};

CertifyRun unpack_run(const parallel::PointResult& v) {
    Reader in(v);
    CertifyRun r;
    r.eps = in.next();
    r.error = in.next();
    r.phase_error = in.next();
    r.t_end = in.next();
    r.amplitude_max = in.next();
    r.t_peak = in.next();
    r.conservative = in.next() != 0;
    r.energy_drift = in.next();
    r.initial_residual = in.next();
    r.peak_ratio = in.next();
    r.full = in.stats();
    r.slow = in.stats();
    r.t = in.series();
    r.r_full = in.series();
    r.r_slow = in.series();
    return r;
}

}  // namespace

double certify_periods(double horizon, int slow_timescale, double eps, double period) {
    return std::ceil(horizon / std::pow(eps, slow_timescale) / period);
}

CertifyRun certify_run(const CertifyInput& in, double eps, const std::vector<double>& p, const std::vector<double>& y0, const std::vector<double>& projection,
                       const std::function<void(double part, const std::string& what)>& progress) {
    if (!in.system) throw std::invalid_argument("certify: no generated system for " + in.name);
    const auto& sys = *in.system;
    if (in.amplitudes.empty()) throw std::invalid_argument("certify: " + in.name + " has no oscillator amplitude to certify");
    const double periods = certify_periods(in.horizon, in.slow_timescale, eps, in.period);
    if (!(periods <= certify_max_periods)) {
        std::ostringstream os;
        os << "certify: " << in.name << ": the horizon at eps = " << eps << " is " << periods << " base periods, more than " << certify_max_periods;
        throw std::invalid_argument(os.str());
    }
    constexpr std::size_t per_window = certify_samples_per_period;
    CertifyRun run;
    run.eps = eps;
    run.t_end = in.horizon / std::pow(eps, in.slow_timescale);
    const auto windows = static_cast<std::size_t>(certify_periods(in.horizon, in.slow_timescale, eps, in.period));
    const std::vector<double> times = uniform_times(0, static_cast<double>(windows) * in.period, windows * per_window + 1);
    run.t_end = times.back();
    auto report = [&progress](double part, const std::string& what) {
        if (progress) progress(part, what);
    };

    report(0.0, "eps = " + std::to_string(eps) + ": full equations");
    // The flows' compiled-in DOP853 for dop853 and auto (numeric/generated_integrate.h).
    // A failure says which run and which equations, beside the time reached.
    const auto at_eps = [eps](const char* which) {
        std::ostringstream os;
        os << which << " at eps = " << eps;
        return os.str();
    };
    const auto integrate_named = [&](const generated::GeneratedFlow& flow, const std::vector<double>& start, const IntegratorOptions& options,
                                     IntegrationStats* stats, const char* tag, const char* which) {
        try {
            return integrate_flow_trajectory(flow, p, 0, start, times, options, stats, in.name + " (" + tag + ")");
        } catch (const IntegrationError& e) {
            throw IntegrationError(e.method(), e.t(), at_eps(which) + ": " + e.reason());
        }
    };
    const Trajectory full = integrate_named(sys.full(), y0, in.full_options, &run.full, "full", "the full equations");
    run.conservative = static_cast<bool>(sys.energy);
    if (sys.energy) {
        const double e0 = sys.energy(full.state(0), p.data());
        const double scale = std::max(std::abs(e0), 1e-300);
        // At most 64 samples: the energy of a rotor costs a quadrature over its whole travel.
        const std::size_t stride = std::max<std::size_t>(1, full.t.size() / 64);
        for (std::size_t i = 0; i < full.t.size(); i += stride) {
            run.energy_drift = std::max(run.energy_drift, std::abs(sys.energy(full.state(i), p.data()) - e0) / scale);
        }
    }

    report(0.5, "eps = " + std::to_string(eps) + ": amplitude equations");
    std::vector<double> a0(sys.slow().dimension());
    sys.initial_amplitudes(y0.data(), a0.data(), p.data());
    if (in.refine_initial_amplitudes && sys.reconstruct) {
        run.initial_residual = refine_initial(sys, in.amplitudes, projection, y0, p, a0);
    }
    const Trajectory slow = integrate_named(sys.slow(), a0, in.slow_options, &run.slow, "slow", "the amplitude equations");

    // The asymptotic solution in the physical variables (leading order plus corrections),
    // so that it is measured exactly as the full solution is: the demodulation at the
    // unperturbed frequency biases both alike (an O(eps^k) frequency shift weighs the
    // velocity wrongly by as much), and the bias cancels in the difference.
    std::vector<double> reconstructed;
    if (in.measure_reconstruction && sys.reconstruct) {
        const std::size_t n = sys.full().dimension();
        reconstructed.resize(times.size() * n);
        for (std::size_t i = 0; i < times.size(); ++i) sys.reconstruct(times[i], slow.state(i), &reconstructed[i * n], p.data());
    }

    // Slow amplitudes of both, demodulated and averaged over the base period.
    double rmax = 0;
    double err = 0;
    double perr = 0;
    for (std::size_t k = 0; k < in.amplitudes.size(); ++k) {
        const auto& amp = in.amplitudes[k];
        std::vector<cplx> zf(times.size());
        std::vector<cplx> zs(times.size());
        const double scale = 2 * std::pow(eps, amp.power);
        const std::size_t n = sys.full().dimension();
        for (std::size_t i = 0; i < times.size(); ++i) {
            const auto [q, v] = observe(full.state(i), n, amp.coordinate, projection);
            zf[i] = slow_phasor(times[i], q, v, amp.frequency, scale);
            if (reconstructed.empty()) {
                zs[i] = cplx(slow.at(i, amp.slow_re), slow.at(i, amp.slow_im));
            } else {
                const auto [qs, vs] = observe(&reconstructed[i * n], n, amp.coordinate, projection);
                zs[i] = slow_phasor(times[i], qs, vs, amp.frequency, scale);
            }
            if (k == 0) run.amplitude_max = std::max(run.amplitude_max, std::abs(q));
        }
        const auto af = period_averages(zf, per_window);
        const auto as = period_averages(zs, per_window);
        double m = 0;
        for (const auto& z : as) m = std::max(m, std::abs(z));
        rmax = std::max(rmax, m);
        for (std::size_t i = 0; i < af.size(); ++i) {
            err = std::max(err, std::abs(std::abs(af[i]) - std::abs(as[i])));
            perr = std::max(perr, std::abs(af[i] - as[i]));
        }
        if (k == 0) {
            for (std::size_t i = 0; i < af.size(); ++i) {
                run.t.push_back(times[i + per_window / 2]);
                run.r_full.push_back(std::abs(af[i]));
                run.r_slow.push_back(std::abs(as[i]));
            }
            run.t_peak = first_turning_point(run.t, run.r_full);
            const double full_max = *std::max_element(run.r_full.begin(), run.r_full.end());
            const double slow_max = *std::max_element(run.r_slow.begin(), run.r_slow.end());
            run.peak_ratio = slow_max > 0 ? full_max / slow_max : 0;
        }
    }
    run.error = rmax > 0 ? err / rmax : err;
    run.phase_error = rmax > 0 ? perr / rmax : perr;
    return run;
}

CertifyResult certify(const CertifyInput& in) {
    if (!in.system) throw std::invalid_argument("certify: no generated system for " + in.name);
    if (in.amplitudes.empty()) throw std::invalid_argument("certify: " + in.name + " has no oscillator amplitude to certify");
    // Checked for every eps before the first run (the caller names the spec's entry first).
    for (double eps : in.eps) {
        const double periods = certify_periods(in.horizon, in.slow_timescale, eps, in.period);
        if (!(periods <= certify_max_periods)) {
            std::ostringstream os;
            os << "certify: " << in.name << ": the horizon at eps = " << eps << " is " << periods << " base periods, more than "
               << certify_max_periods;
            throw std::invalid_argument(os.str());
        }
    }
    // The runs' inputs first, on this thread: the callbacks may evaluate GiNaC expressions,
    // which are not thread-safe; the runs themselves are the points of a grid (parallel/grid.h).
    std::vector<std::vector<double>> parameters, initial, projections;
    for (const double eps : in.eps) {
        parameters.push_back(in.parameters(eps));
        initial.push_back(in.initial_state(eps));
        projections.push_back(in.projection ? in.projection(eps) : std::vector<double>{});
    }
    std::mutex progress_lock;  // the runs report from their threads
    std::size_t done = 0;
    const auto run_at = [&](std::size_t at) {
        io::check_interrupted();  // and inside each run, at its output times (numeric/integrator.h)
        const double eps = in.eps[at];
        auto report = [&](double part, const std::string& what, bool finished = false) {
            const std::lock_guard<std::mutex> hold(progress_lock);
            if (finished) ++done;
            if (in.progress) in.progress((static_cast<double>(done) + part) / static_cast<double>(in.eps.size()), what);
        };
        CertifyRun run = certify_run(in, eps, parameters[at], initial[at], projections[at],
                                     [&](double part, const std::string& what) { report(part, what); });
        report(0.0, "eps = " + std::to_string(eps) + ": done", true);
        return run;
    };
    parallel::GridRun grid;
    try {
        grid = parallel::run_grid(in.eps.size(), [&](std::size_t k) { return pack_run(run_at(k)); },
                                  parallel::GridOptions{.threads = in.threads, .cluster = in.cluster});
    } catch (const parallel::PointFailed& e) {
        // Computed here and no MPI: the run's own exception (an IntegrationError names the eps
        // and the equations), as before the runs were a grid.
        if (e.rank() < 0 && e.cause()) std::rethrow_exception(e.cause());
        throw;
    }
    std::vector<CertifyRun> runs;
    for (const auto& r : grid.results) runs.push_back(unpack_run(r));

    CertifyResult result = assess(std::move(runs), {in.expected_order, in.expected_is_lower_bound, in.tolerance, in.max_error,
                                                    in.amplitudes.front().power, in.slow_timescale});
    result.workers = parallel::workers_of(grid);
    // A stiff run is said (dop853's stiffness test, IntegrationStats::stiff_from): the verdict
    // stands, but the time went to stability, not accuracy.
    for (const auto& run : result.runs) {
        for (const auto& [stats, which] : {std::pair{&run.full, "full equations"}, std::pair{&run.slow, "amplitude equations"}}) {
            if (stats->stiff_from < 0) continue;
            std::ostringstream os;
            os << "the " << which << " at eps = " << run.eps << " seem stiff from t = " << stats->stiff_from << " on (" << stats->method
               << " took " << stats->steps << " steps): an implicit method takes far fewer";
            result.notes.push_back(os.str());
        }
    }
    return result;
}

CertifyResult assess(std::vector<CertifyRun> runs, const CertifyCriteria& in) {
    CertifyResult out;
    out.runs = std::move(runs);
    out.expected_order = in.expected_order;
    out.expected_is_lower_bound = in.expected_is_lower_bound;
    out.tolerance = in.tolerance;
    out.max_error = in.max_error;
    std::vector<double> eps;
    std::vector<double> errors;
    std::vector<double> phase_errors;
    std::vector<double> amax;
    std::vector<double> tpeak;
    for (const auto& r : out.runs) {
        eps.push_back(r.eps);
        errors.push_back(std::max(r.error, 1e-300));
        phase_errors.push_back(std::max(r.phase_error, 1e-300));
        amax.push_back(r.amplitude_max);
        tpeak.push_back(r.t_peak);
    }
    out.fitted_order = fit_power(eps, errors);
    out.phase_fitted_order = fit_power(eps, phase_errors);
    // Errors must fall as eps does (runs sorted by decreasing eps), both of them: a wrong
    // frequency leaves the modulus of a rotation-invariant flow alone and shows only in the phase.
    std::vector<std::size_t> order(out.runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return eps[a] > eps[b]; });
    out.errors_decrease = out.runs.size() >= 2;
    for (std::size_t i = 1; i < order.size(); ++i) {
        const std::size_t a = order[i - 1], b = order[i];
        out.errors_decrease = out.errors_decrease && errors[b] < errors[a] && phase_errors[b] < phase_errors[a];
        out.phase_local_orders.push_back(fit_power({eps[a], eps[b]}, {phase_errors[a], phase_errors[b]}));
    }
    std::size_t worst = 0;
    for (std::size_t i = 0; i < out.runs.size(); ++i) {
        if (!(out.runs[i].phase_error <= out.runs[worst].phase_error)) worst = i;
    }
    out.largest_error = out.runs.empty() ? 0 : out.runs[worst].phase_error;
    // NaN fails: an error that is not a number is no small error.
    out.errors_small = !out.runs.empty() && out.largest_error <= in.max_error;

    out.amplitude.expected = in.amplitude_power;
    out.amplitude.fitted = fit_power(eps, amax);
    out.amplitude.holds = std::abs(out.amplitude.fitted - out.amplitude.expected) <= in.tolerance;
    out.time.expected = -in.slow_timescale;
    bool peaks_inside = true;
    for (const auto& r : out.runs) peaks_inside = peaks_inside && r.t_peak > 0.05 * r.t_end && r.t_peak < 0.95 * r.t_end;
    if (peaks_inside) {
        out.time.fitted = fit_power(eps, tpeak);
        out.time.holds = std::abs(out.time.fitted - out.time.expected) <= in.tolerance;
    } else {
        out.time.fitted = out.time.expected;
        out.time.holds = true;
        out.notes.push_back("the slow amplitude peaks at an end of the horizon: the time scaling is not measured");
    }

    // The predicted order is that of the complex amplitude, the whole reconstruction: the
    // omitted scale changes A by O(eps^order) over the horizon. The error with the phase must
    // fall at that order, and the modulus too; the modulus may fall faster (a frequency
    // correction leaves |A| alone in a rotation-invariant flow: van der Pol, Duffing), and both
    // may when the leading term of the omitted one vanishes for this system: then the error
    // with the phase must show the next order for the note to say so.
    const double lowest = in.expected_order - in.tolerance;
    const bool modulus_ok = out.fitted_order >= lowest;
    const bool phase_ok = out.phase_fitted_order >= lowest;
    bool local_ok = true;
    for (const double o : out.phase_local_orders) local_ok = local_ok && o >= lowest;
    std::ostringstream os;
    os << std::setprecision(3);
    if (modulus_ok && phase_ok && !in.expected_is_lower_bound && std::max(out.fitted_order, out.phase_fitted_order) > in.expected_order + in.tolerance) {
        if (out.phase_fitted_order <= in.expected_order + in.tolerance) {
            os << "fitted " << out.fitted_order << " above the expected " << in.expected_order << ": the error falls faster than predicted"
               << "; the error with the phase falls at order " << out.phase_fitted_order
               << ", as predicted: the omitted scale corrects the phase, not the modulus";
        } else if (out.phase_fitted_order >= in.expected_order + 1 - in.tolerance) {
            os << "fitted " << out.fitted_order << " above the expected " << in.expected_order << ": the error falls faster than predicted"
               << " (with the phase " << out.phase_fitted_order << ", the next order): the leading error term vanishes for this system";
        } else {
            os << "fitted " << out.fitted_order << " above the expected " << in.expected_order << ": the error falls faster than predicted"
               << " (with the phase " << out.phase_fitted_order << ", short of the next order " << in.expected_order + 1
               << "): the leading error term is small for this system";
        }
        out.notes.push_back(os.str());
    }
    const bool ok = modulus_ok && phase_ok && local_ok && out.errors_small && out.errors_decrease && out.amplitude.holds && out.time.holds;
    out.verdict = ok ? Certification::certified : Certification::not_certified;
    if (!out.errors_decrease) out.notes.push_back("the error (the modulus or with the phase) does not fall monotonically as eps decreases");
    // A ratio of the peaks that does not tend to 1 is a systematic error of the amplitude
    // equation (a coefficient), not an accumulated phase error.
    if (!ok && out.runs.size() >= 2) {
        const double last = out.runs[order.back()].peak_ratio;
        if (std::abs(last - 1) > 0.05) {
            std::ostringstream note;
            note << "the peak of the full solution's slow amplitude stays at " << last
                 << " times that of the amplitude equation at the smallest eps: a systematic O(1) error of the amplitude "
                    "equation (a missing or wrong term), not an accumulated phase error";
            out.notes.push_back(note.str());
        }
    }
    if (!modulus_ok) {
        std::ostringstream note;
        note << "fitted order " << out.fitted_order << " is below the expected " << in.expected_order << " by more than the tolerance " << in.tolerance;
        out.notes.push_back(note.str());
    }
    if (!phase_ok) {
        std::ostringstream note;
        note << std::setprecision(3) << "the error with the phase falls at order " << out.phase_fitted_order << ", below the expected "
             << in.expected_order << " by more than the tolerance " << in.tolerance;
        if (modulus_ok) note << ", while the modulus falls at order " << out.fitted_order << ": the amplitude equations get the phase (a frequency) wrong";
        out.notes.push_back(note.str());
    }
    if (phase_ok && !local_ok) {
        for (std::size_t i = 1; i < order.size(); ++i) {
            const double o = out.phase_local_orders[i - 1];
            if (o >= lowest) continue;
            std::ostringstream note;
            note << std::setprecision(3) << "between eps = " << eps[order[i - 1]] << " and " << eps[order[i]] << " the error with the phase falls at order "
                 << o << ", below the expected " << in.expected_order << " by more than the tolerance " << in.tolerance
                 << ": these eps are not where the expansion is asymptotic (take smaller ones)";
            out.notes.push_back(note.str());
        }
    }
    if (!out.errors_small && !out.runs.empty()) {
        std::ostringstream note;
        note << std::setprecision(3) << "the error with the phase reaches " << out.largest_error << " at eps = " << out.runs[worst].eps
             << ", above the tolerance " << in.max_error << ": an order fitted on such errors says nothing (eps too large for the "
             << "expansion, or amplitude equations in error)";
        out.notes.push_back(note.str());
    }
    if (!out.amplitude.holds) out.notes.push_back("the amplitude does not scale as eps^" + std::to_string(out.amplitude.expected));
    if (!out.time.holds) out.notes.push_back("the slow time does not scale as eps^" + std::to_string(out.time.expected));
    return out;
}

}  // namespace secular::numeric
