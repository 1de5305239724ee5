#include "numeric/envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace secular::numeric {

namespace {

using cd = std::complex<double>;

void check(const CoordinateSamples& s, double w) {
    if (!(w > 0)) throw std::invalid_argument("envelope: the frequency must be positive");
    if (s.t.size() < 3 || s.q.size() != s.t.size() || (!s.dq.empty() && s.dq.size() != s.t.size()))
        throw std::invalid_argument("envelope: need at least three samples, with q (and dq) at each time");
    for (std::size_t i = 1; i < s.t.size(); ++i)
        if (!(s.t[i] > s.t[i - 1])) throw std::invalid_argument("envelope: sample times must increase");
}

// (1/(b-a)) * integral over [a, b] of the piecewise-linear interpolant of f on the samples:
// trapezoid sums, with partial intervals at the ends.
template <class F>
auto window_average(const std::vector<double>& t, F&& f, double a, double b) -> decltype(f(std::size_t{0})) {
    using V = decltype(f(std::size_t{0}));
    if (a < t.front() - 1e-12 * (1 + std::abs(t.front())) || b > t.back() + 1e-12 * (1 + std::abs(t.back())))
        throw std::invalid_argument("envelope: an averaging window leaves the samples");
    auto value_at = [&](std::size_t i, double x) {  // linear between samples i and i+1
        const double u = (x - t[i]) / (t[i + 1] - t[i]);
        return f(i) * (1 - u) + f(i + 1) * u;
    };
    std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), a) - t.begin());
    i = i == 0 ? 0 : i - 1;
    V sum{};
    double x = a;
    V fx = value_at(std::min(i, t.size() - 2), a);
    while (x < b && i + 1 < t.size()) {
        const double next = std::min(t[i + 1], b);
        const V fn = next == t[i + 1] ? f(i + 1) : value_at(i, next);
        sum += 0.5 * (fx + fn) * (next - x);
        x = next;
        fx = fn;
        ++i;
    }
    return sum / (b - a);
}

std::vector<double> slow_grid(const CoordinateSamples& s, double w, const EnvelopeOptions& o) {
    return o.slow_times.empty() ? default_slow_times(s, w) : o.slow_times;
}

// Catmull-Rom through (x, y) (x increasing, at least two points), linear at the ends.
double catmull_rom(const std::vector<double>& x, const std::vector<double>& y, double at) {
    const std::size_t n = x.size();
    if (at <= x.front()) return y.front() + (n > 1 ? (y[1] - y[0]) / (x[1] - x[0]) * (at - x[0]) : 0.0);
    if (at >= x.back()) return y.back() + (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]) * (at - x[n - 1]);
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
    auto slope = [&](std::size_t k) {
        if (k == 0) return (y[1] - y[0]) / (x[1] - x[0]);
        if (k == n - 1) return (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
        return (y[k + 1] - y[k - 1]) / (x[k + 1] - x[k - 1]);
    };
    const double h = x[i + 1] - x[i], u = (at - x[i]) / h;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    return h00 * y[i] + h10 * h * slope(i) + h01 * y[i + 1] + h11 * h * slope(i + 1);
}

}  // namespace

std::vector<double> EnvelopeSeries::modulus() const {
    std::vector<double> out;
    out.reserve(amplitude.size());
    for (const auto& a : amplitude) out.push_back(std::abs(a));
    return out;
}

std::vector<double> EnvelopeSeries::phase() const {
    std::vector<double> out;
    out.reserve(amplitude.size());
    for (const auto& a : amplitude) {
        double p = std::arg(a);
        if (!out.empty()) p += 2 * M_PI * std::round((out.back() - p) / (2 * M_PI));
        out.push_back(p);
    }
    return out;
}

std::complex<double> slow_phasor(double t, double q, double dq, double w, double scale) {
    return cd(q, -dq / w) * std::exp(cd(0, -w * t)) / scale;
}

std::vector<cd> period_averages(const std::vector<cd>& z, std::size_t per_period) {
    std::vector<cd> out;
    if (z.size() <= per_period) return out;
    const std::size_t h = per_period / 2;
    for (std::size_t i = h; i + h < z.size(); ++i) {
        cd s = 0.5 * (z[i - h] + z[i + h]);
        for (std::size_t k = i - h + 1; k < i + h; ++k) s += z[k];
        out.push_back(s / static_cast<double>(2 * h));
    }
    return out;
}

std::vector<double> fast_period_times(double w, double t0, double t1, int per_period) {
    if (!(w > 0) || !(t1 > t0) || per_period < 4) throw std::invalid_argument("fast_period_times: bad arguments");
    const double h = 2 * M_PI / w / per_period;
    const auto n = static_cast<std::size_t>(std::floor((t1 - t0) / h * (1 + 1e-14)));
    std::vector<double> out(n + 1);
    for (std::size_t k = 0; k <= n; ++k) out[k] = t0 + static_cast<double>(k) * h;
    return out;
}

std::vector<double> default_slow_times(const CoordinateSamples& s, double w) {
    const double period = 2 * M_PI / w;
    std::vector<double> out;
    const double slack = 1e-9 * period;
    for (double c = s.t.front() + period / 2; c + period / 2 <= s.t.back() + slack; c += period) out.push_back(c);
    return out;
}

EnvelopeSeries envelope_state(const CoordinateSamples& s, double w, const EnvelopeOptions& o) {
    check(s, w);
    if (s.dq.empty()) throw std::invalid_argument("envelope_state: needs dq/dt");
    const double period = 2 * M_PI / w;
    auto z = [&](std::size_t i) { return slow_phasor(s.t[i], s.q[i], s.dq[i], w, 2.0); };
    EnvelopeSeries out;
    out.t = slow_grid(s, w, o);
    // Z = A - (i/2w)(A' + conj(A') e^{-2iwt}) + harmonics k != 1 of the corrections. Its box
    // average over one period about c removes the harmonics and gives, to second order in the
    // slow rate,
    //   <Z> = A - (i/2w) A' + (T^2/24) A'' + (1/4w^2) conj(A'') e^{-2iwc},
    // so A = <Z> + (i/2w) <Z>' - (1/4w^2 + T^2/24) <Z>'' - (1/4w^2) conj(<Z>'') e^{-2iwc},
    // with <Z>' and <Z>'' from <Z> at c - T/2, c, c + T/2 (the stencil shifted inwards at the
    // ends of the samples). The error is then third order in the slow rate.
    const double h = period / 2;
    const double lo = s.t.front() + period / 2, hi = s.t.back() - period / 2;  // admissible centres
    auto average = [&](double c) { return window_average(s.t, z, c - period / 2, c + period / 2); };
    for (double c : out.t) {
        const cd zc = average(c);
        cd d1 = 0, d2 = 0;
        if (o.drift_correction && hi - lo >= 2 * h * (1 - 1e-12)) {
            const double mid = std::clamp(c, lo + h, hi - h);
            const cd zl = average(std::max(mid - h, lo)), zm = mid == c ? zc : average(mid), zr = average(std::min(mid + h, hi));
            d2 = (zr - 2.0 * zm + zl) / (h * h);
            d1 = (zr - zl) / (2 * h) + (c - mid) * d2;
        }
        const cd i(0, 1);
        out.amplitude.push_back(zc + i / (2 * w) * d1 - (1 / (4 * w * w) + period * period / 24) * d2 -
                                1 / (4 * w * w) * std::conj(d2) * std::polar(1.0, -2 * w * c));
    }
    return out;
}

EnvelopeSeries envelope_paper(const CoordinateSamples& s, double w, const EnvelopeOptions& o) {
    check(s, w);
    const double period = 2 * M_PI / w;
    // Local maxima, refined by the parabola through the three samples around each.
    std::vector<double> tm, qm;
    for (std::size_t i = 1; i + 1 < s.t.size(); ++i) {
        if (!(s.q[i] > s.q[i - 1] && s.q[i] >= s.q[i + 1])) continue;
        const double t0 = s.t[i - 1], t1 = s.t[i], t2 = s.t[i + 1];
        const double y0 = s.q[i - 1], y1 = s.q[i], y2 = s.q[i + 1];
        // Lagrange parabola: vertex where its derivative vanishes.
        const double d01 = (y1 - y0) / (t1 - t0), d12 = (y2 - y1) / (t2 - t1);
        const double a = (d12 - d01) / (t2 - t0);
        double tv = t1, yv = y1;
        if (a < 0) {
            tv = 0.5 * (t0 + t1) - d01 / (2 * a);
            yv = y0 + d01 * (tv - t0) + a * (tv - t0) * (tv - t1);
        }
        tm.push_back(tv);
        qm.push_back(yv);
    }
    if (tm.size() < 2) throw std::invalid_argument("envelope_paper: fewer than two local maxima");
    EnvelopeSeries out;
    out.t = slow_grid(s, w, o);
    for (double c : out.t) {
        const double amplitude = catmull_rom(tm, qm, c);  // 2|A|
        const double cq = window_average(s.t, [&](std::size_t i) { return s.q[i] * std::cos(w * s.t[i]); }, c - period / 2, c + period / 2);
        const double sq = window_average(s.t, [&](std::size_t i) { return s.q[i] * std::sin(w * s.t[i]); }, c - period / 2, c + period / 2);
        const double phi = std::atan2(-sq, cq);
        out.amplitude.push_back(std::polar(0.5 * amplitude, phi));
    }
    return out;
}

std::vector<double> relative_phase(const EnvelopeSeries& phi, const EnvelopeSeries& psi) {
    if (phi.amplitude.size() != psi.amplitude.size()) throw std::invalid_argument("relative_phase: different grids");
    std::vector<double> out;
    out.reserve(phi.amplitude.size());
    for (std::size_t k = 0; k < phi.amplitude.size(); ++k) {
        const cd zphi = phi.amplitude[k] / std::abs(phi.amplitude[k]);
        const cd zpsi = psi.amplitude[k] / std::abs(psi.amplitude[k]);
        out.push_back(std::arg((zpsi * zpsi) / (zphi * zphi)));
    }
    return out;
}

}  // namespace secular::numeric
