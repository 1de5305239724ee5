// Slow amplitudes and phases of one oscillating coordinate, from a full numerical solution.
//
// Convention (that of the spec's `leading:` modes): q(t) = A e^{i w t} + c.c. + corrections,
// so that q = 2|A| cos(w t + arg A); the paper's x = 2 eps a cos(t + phi) is A = eps a e^{i phi}.
//
// Two extractions, compared in docs/numerics.md (and tests/test_envelope.cpp):
//  - envelope_paper: the paper's App. C (App:Measuring): the amplitude 2|A| from the local
//    maxima of q (each refined by a parabola through three samples), interpolated (cubic
//    Catmull-Rom) onto the slow grid; the phase from the demodulations <q cos wt> = |A| cos(phi)
//    and <q sin wt> = -|A| sin(phi), averaged over one fast period 2 pi / w.
//  - envelope_state (better, the default): Z = (q - i q'/w) e^{-i w t} / 2 averaged over one
//    fast period, which removes every harmonic k w (k != 1) of the corrections exactly, then
//    A = <Z> + (i / 2w) d<Z>/dt, which removes the O(A'/w) bias of the slow drift.
// Relative phases as in eq:thetanum: theta = Arg(Z_psi^2 / Z_phi^2), see relative_phase.
//
// Averages are trapezoid sums over the samples in [t - T/2, t + T/2] (exact for the harmonics
// when the samples divide the period: use fast_period_times for the output times).
//
// The one demodulator of the tree: slow_phasor is Z at one sample, period_averages its
// averages over one period on samples that divide it (certify's measured amplitudes, the
// figures' demodulated envelopes); envelope_state adds the windows between samples and the
// drift correction.
#pragma once

#include <complex>
#include <vector>

namespace secular::numeric {

// Samples of one coordinate: times (increasing), q and dq/dt at those times.
struct CoordinateSamples {
    std::vector<double> t;
    std::vector<double> q;
    std::vector<double> dq;
};

// A slow series: the complex amplitude A at each slow time.
struct EnvelopeSeries {
    std::vector<double> t;
    std::vector<std::complex<double>> amplitude;
    [[nodiscard]] std::vector<double> modulus() const;  // |A|  (the paper's eps*a)
    [[nodiscard]] std::vector<double> phase() const;    // arg A (the paper's phi), unwrapped
};

struct EnvelopeOptions {
    // The slow grid. Empty: one point per fast period, t0 + T/2 + k T, as far as the samples go.
    std::vector<double> slow_times;
    // envelope_state only: false gives the plain average <Z> (for comparison; biased by
    // -(i/2w) A', first order in the slow rate).
    bool drift_correction = true;
};

// Z = (q - i q'/w) e^{-i w t} / scale at one sample (scale 2: the amplitude A itself).
std::complex<double> slow_phasor(double t, double q, double dq, double w, double scale);

// The trapezoid averages of z over windows of per_period + 1 consecutive samples (per_period
// intervals: one fast period when the samples divide it), centred at the samples h .. n-1-h,
// h = per_period / 2; empty when there are no more than per_period samples. Each window is
// summed afresh (no running sum), so that an average does not carry the rounding of the
// samples before it.
std::vector<std::complex<double>> period_averages(const std::vector<std::complex<double>>& z, std::size_t per_period);

// Output times with exactly `per_period` samples per fast period 2 pi / w from t0 up to t1.
std::vector<double> fast_period_times(double w, double t0, double t1, int per_period = 32);

// The slow grid used when EnvelopeOptions::slow_times is empty.
std::vector<double> default_slow_times(const CoordinateSamples& s, double w);

EnvelopeSeries envelope_state(const CoordinateSamples& samples, double w, const EnvelopeOptions& options = {});
EnvelopeSeries envelope_paper(const CoordinateSamples& samples, double w, const EnvelopeOptions& options = {});

// theta = Arg(Z_psi^2 / Z_phi^2), Z = A/|A| (eq:thetanum; for two series on the same grid),
// in (-pi, pi].
std::vector<double> relative_phase(const EnvelopeSeries& phi, const EnvelopeSeries& psi);

}  // namespace secular::numeric
