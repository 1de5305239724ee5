// Our own explicit embedded Runge-Kutta: DOP853 (Dormand & Prince's 8th-order method with the
// 5th- and 3rd-order error estimators of Hairer's dop853; E. Hairer, S. P. Norsett,
// G. Wanner, Solving Ordinary Differential Equations I, 2nd ed., Springer 1993, sec. II.10;
// the coefficients are those published with dop853.f). 12 evaluations per step (the last
// stage is f at the new point, reused as the first stage of the next step).
//
// Kept because it measurably beats Boost.Odeint's rkf78 on the paper's dimer (fewer
// evaluations for the same end-state error and less overhead per step: bench/bench_integrate,
// docs/numerics.md). The state lives in fixed-size arrays for small systems (dim <= 8), so
// the stage sums compile to straight-line code.
#include "numeric/integrator_backends.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <vector>

namespace secular::numeric::detail {

namespace {

constexpr int stages = 12;

constexpr double c[13] = {0.0,
                          0.526001519587677318785587544488e-01,
                          0.789002279381515978178381316732e-01,
                          0.118350341907227396726757197510,
                          0.281649658092772603273242802490,
                          0.333333333333333333333333333333,
                          0.25,
                          0.307692307692307692307692307692,
                          0.651282051282051282051282051282,
                          0.6,
                          0.857142857142857142857142857142,
                          1.0,
                          1.0};

struct Tableau {
    double a[13][12] = {};
    double b[12] = {};
    double e3[12] = {};
    double e5[12] = {};
    constexpr Tableau() {
        a[1][0] = 5.26001519587677318785587544488e-2;
        a[2][0] = 1.97250569845378994544595329183e-2;
        a[2][1] = 5.91751709536136983633785987549e-2;
        a[3][0] = 2.95875854768068491816892993775e-2;
        a[3][2] = 8.87627564304205475450678981324e-2;
        a[4][0] = 2.41365134159266685502369798665e-1;
        a[4][2] = -8.84549479328286085344864962717e-1;
        a[4][3] = 9.24834003261792003115737966543e-1;
        a[5][0] = 3.7037037037037037037037037037e-2;
        a[5][3] = 1.70828608729473871279604482173e-1;
        a[5][4] = 1.25467687566822425016691814123e-1;
        a[6][0] = 3.7109375e-2;
        a[6][3] = 1.70252211019544039314978060272e-1;
        a[6][4] = 6.02165389804559606850219397283e-2;
        a[6][5] = -1.7578125e-2;
        a[7][0] = 3.70920001185047927108779319836e-2;
        a[7][3] = 1.70383925712239993810214054705e-1;
        a[7][4] = 1.07262030446373284651809199168e-1;
        a[7][5] = -1.53194377486244017527936158236e-2;
        a[7][6] = 8.27378916381402288758473766002e-3;
        a[8][0] = 6.24110958716075717114429577812e-1;
        a[8][3] = -3.36089262944694129406857109825;
        a[8][4] = -8.68219346841726006818189891453e-1;
        a[8][5] = 2.75920996994467083049415600797e1;
        a[8][6] = 2.01540675504778934086186788979e1;
        a[8][7] = -4.34898841810699588477366255144e1;
        a[9][0] = 4.77662536438264365890433908527e-1;
        a[9][3] = -2.48811461997166764192642586468;
        a[9][4] = -5.90290826836842996371446475743e-1;
        a[9][5] = 2.12300514481811942347288949897e1;
        a[9][6] = 1.52792336328824235832596922938e1;
        a[9][7] = -3.32882109689848629194453265587e1;
        a[9][8] = -2.03312017085086261358222928593e-2;
        a[10][0] = -9.3714243008598732571704021658e-1;
        a[10][3] = 5.18637242884406370830023853209;
        a[10][4] = 1.09143734899672957818500254654;
        a[10][5] = -8.14978701074692612513997267357;
        a[10][6] = -1.85200656599969598641566180701e1;
        a[10][7] = 2.27394870993505042818970056734e1;
        a[10][8] = 2.49360555267965238987089396762;
        a[10][9] = -3.0467644718982195003823669022;
        a[11][0] = 2.27331014751653820792359768449;
        a[11][3] = -1.05344954667372501984066689879e1;
        a[11][4] = -2.00087205822486249909675718444;
        a[11][5] = -1.79589318631187989172765950534e1;
        a[11][6] = 2.79488845294199600508499808837e1;
        a[11][7] = -2.85899827713502369474065508674;
        a[11][8] = -8.87285693353062954433549289258;
        a[11][9] = 1.23605671757943030647266201528e1;
        a[11][10] = 6.43392746015763530355970484046e-1;
        b[0] = 5.42937341165687622380535766363e-2;
        b[5] = 4.45031289275240888144113950566;
        b[6] = 1.89151789931450038304281599044;
        b[7] = -5.8012039600105847814672114227;
        b[8] = 3.1116436695781989440891606237e-1;
        b[9] = -1.52160949662516078556178806805e-1;
        b[10] = 2.01365400804030348374776537501e-1;
        b[11] = 4.47106157277725905176885569043e-2;
        for (int j = 0; j < 12; ++j) {
            a[12][j] = b[j];
            e3[j] = b[j];
        }
        e3[0] -= 0.244094488188976377952755905512;
        e3[8] -= 0.733846688281611857341361741547;
        e3[11] -= 0.220588235294117647058823529412e-1;
        e5[0] = 0.1312004499419488073250102996e-1;
        e5[5] = -0.1225156446376204440720569753e1;
        e5[6] = -0.4957589496572501915214079952;
        e5[7] = 0.1664377182454986536961530415e1;
        e5[8] = -0.3503288487499736816886487290;
        e5[9] = 0.3341791187130174790297318841;
        e5[10] = 0.8192320648511571246570742613e-1;
        e5[11] = -0.2235530786388629525884427845e-1;
    }
};

constexpr Tableau tab;

// Storage of N doubles: a fixed array for N > 0, a vector sized at run time for N == 0.
template <int N>
struct Vec {
    std::array<double, N> v{};
    explicit Vec(int) {}
    double& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
    double operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
    double* data() { return v.data(); }
    const double* data() const { return v.data(); }
};
template <>
struct Vec<0> {
    std::vector<double> v;
    explicit Vec(int n) : v(static_cast<std::size_t>(n)) {}
    double& operator[](int i) { return v[static_cast<std::size_t>(i)]; }
    double operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
    double* data() { return v.data(); }
    const double* data() const { return v.data(); }
};

template <int N>
void dop853(Run& run) {
    const int n = N > 0 ? N : run.system.dim;
    const std::string method = "dop853";
    const RhsFunction& f = run.system.rhs;
    long& evals = run.stats.rhs_evals;
    const double rtol = run.options.rtol, atol = run.options.atol;
    const double max_step = run.options.max_step > 0 ? run.options.max_step : std::numeric_limits<double>::infinity();

    std::array<Vec<N>, 13> k{Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n),
                             Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n)};
    Vec<N> y(n), stage(n), ynew(n);
    for (int i = 0; i < n; ++i) y[i] = run.y[static_cast<std::size_t>(i)];
    double t = run.t0;

    auto eval = [&](double tt, const Vec<N>& state, Vec<N>& out) {
        ++evals;
        f(tt, state.data(), out.data());
    };
    auto fail = [&](const std::string& why) {
        for (int i = 0; i < n; ++i) run.y[static_cast<std::size_t>(i)] = y[i];
        run.stats.t_reached = t;
        throw IntegrationError(method, t, why);
    };

    std::size_t next = 0;
    auto emit_due = [&]() {
        while (next < run.times.size() && run.times[next] <= t) {
            if (run.sampler) run.sampler(run.times[next], y.data());
            ++next;
        }
    };

    try {
        emit_due();
        eval(t, y, k[0]);
        // First step (as in odeint_integrator.cpp).
        double h = run.options.initial_step;
        if (!(h > 0)) {
            double d0 = 0, d1 = 0;
            for (int i = 0; i < n; ++i) {
                d0 = std::max(d0, std::abs(y[i]));
                d1 = std::max(d1, std::abs(k[0][i]));
            }
            h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
            h = std::min(h, 0.01 * (run.t_end - run.t0));
        }
        bool rejected = false;
        int rejected_in_a_row = 0;
        while (t < run.t_end) {
            const double target = next < run.times.size() ? std::min(run.times[next], run.t_end) : run.t_end;
            h = std::min(h, max_step);
            const bool truncated = h >= target - t;
            const double step = truncated ? target - t : h;

            // Stage sums column by column (j outer, i inner): independent across components,
            // so they vectorise, and the zero coefficients are skipped.
            for (int s = 1; s < stages; ++s) {
                for (int i = 0; i < n; ++i) stage[i] = 0;
                for (int j = 0; j < s; ++j) {
                    const double a = tab.a[s][j];
                    if (a == 0) continue;
                    const Vec<N>& kj = k[static_cast<std::size_t>(j)];
                    for (int i = 0; i < n; ++i) stage[i] += a * kj[i];
                }
                for (int i = 0; i < n; ++i) stage[i] = y[i] + step * stage[i];
                eval(t + c[s] * step, stage, k[static_cast<std::size_t>(s)]);
            }
            Vec<N>& e5 = k[12];  // scratch until the FSAL evaluation below overwrites it
            for (int i = 0; i < n; ++i) {
                ynew[i] = 0;
                e5[i] = 0;
                stage[i] = 0;  // e3
            }
            for (int j = 0; j < stages; ++j) {
                const Vec<N>& kj = k[static_cast<std::size_t>(j)];
                const double b = tab.b[j], c5 = tab.e5[j], c3 = tab.e3[j];
                for (int i = 0; i < n; ++i) {
                    ynew[i] += b * kj[i];
                    e5[i] += c5 * kj[i];
                    stage[i] += c3 * kj[i];
                }
            }
            double err5 = 0, err3 = 0;
            bool finite = true;
            for (int i = 0; i < n; ++i) {
                ynew[i] = y[i] + step * ynew[i];
                const double scale = atol + rtol * std::max(std::abs(y[i]), std::abs(ynew[i]));
                err5 += (e5[i] / scale) * (e5[i] / scale);
                err3 += (stage[i] / scale) * (stage[i] / scale);
                finite = finite && std::isfinite(ynew[i]);
            }
            double error = 0;
            if (err5 > 0 || err3 > 0) error = step * err5 / std::sqrt((err5 + 0.01 * err3) * n);
            if (!finite || !std::isfinite(error)) {
                ++run.stats.failed_steps;
                h = 0.25 * step;
                rejected = true;
                if (!(h > 1e-14 * std::max(1.0, std::abs(t))))
                    fail("step size underflow (the solution may blow up or be non-smooth here)");
                if (++rejected_in_a_row > 200) fail("200 rejected steps in a row");
                continue;
            }
            if (error <= 1) {
                ++run.stats.steps;
                rejected_in_a_row = 0;
                const double new_t = truncated ? target : t + step;
                eval(new_t, ynew, k[12]);  // FSAL: f at the new point, the next step's first stage
                y = ynew;
                k[0] = k[12];
                t = new_t;
                double factor = error == 0 ? 10.0 : std::min(10.0, 0.9 * std::pow(error, -1.0 / 8));
                if (rejected) factor = std::min(1.0, factor);
                rejected = false;
                const double proposed = step * factor;
                h = truncated ? std::max(h, proposed) : proposed;  // a shortened step says nothing against h
                emit_due();
                if (run.stats.steps >= run.options.max_steps && t < run.t_end)
                    fail("too many steps (" + std::to_string(run.options.max_steps) + ")");
            } else {
                ++run.stats.failed_steps;
                h = step * std::max(0.2, 0.9 * std::pow(error, -1.0 / 8));
                rejected = true;
                if (!(h > 1e-14 * std::max(1.0, std::abs(t))))
                    fail("step size underflow (the solution may blow up or be non-smooth here)");
                if (++rejected_in_a_row > 200) fail("200 rejected steps in a row");
            }
        }
    } catch (const IntegrationError&) {
        throw;
    } catch (const std::exception& e) {
        fail(std::string("the right-hand side threw: ") + e.what());
    }
    for (int i = 0; i < n; ++i) run.y[static_cast<std::size_t>(i)] = y[i];
    run.stats.t_reached = t;
}

}  // namespace

void integrate_explicit(const std::string& /*method: dop853*/, Run& run) {
    switch (run.system.dim) {
        case 1: return dop853<1>(run);
        case 2: return dop853<2>(run);
        case 3: return dop853<3>(run);
        case 4: return dop853<4>(run);
        case 6: return dop853<6>(run);
        case 8: return dop853<8>(run);
        default: return dop853<0>(run);
    }
}

}  // namespace secular::numeric::detail
