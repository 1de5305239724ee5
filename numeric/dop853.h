// Our own explicit embedded Runge-Kutta DOP853, header-only and templated on the right-hand
// side: Dormand & Prince's 8th-order method with the 5th- and 3rd-order error estimators of
// Hairer's dop853 (E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary Differential
// Equations I, 2nd ed., Springer 1993, sec. II.10; the coefficients are those published with
// dop853.f). 12 evaluations per step: the last stage is f at the new point, reused as the
// first stage of the next step (FSAL).
//
//   integrate_dop853(rhs, dim, t0, t_end, y, options, times, sample)
//
// takes any callable rhs(double t, const double* y, double* dydt) and calls it directly, so
// a right-hand side whose definition is visible (a lambda, an inline function) is inlined
// into the stages, and one defined elsewhere (a registry function pointer, see GeneratedRhs
// below) costs a plain call. The build-time generated code instantiates the stepper in its own
// sources on each flow's inline rhs (integrate_dop853_fixed; GeneratedFlow::integrate_dop853,
// numeric/generated_registry.h), which is the tool's default path for generated flows. `sample(t, y)`
// is any callable too. integrate() (numeric/integrator.h) with method "dop853" runs the same
// template on the OdeSystem's std::function (numeric/explicit_integrator.cpp), so both paths
// give the same numbers, bit for bit, for the same right-hand side.
//
// The state lives in fixed-size arrays for dim in {1, 2, 3, 4, 6, 8} (std::vector above),
// the stage sums are unrolled at compile time with the tableau's zeros dropped, and nothing
// is allocated per step. Output times are landed on exactly (steps shortened, never
// interpolated; a shortened step does not shrink the next one), or with
// IntegratorOptions::dense_output read off Hairer's dense output of order 7 (the steps then
// do not depend on the output times). Failures throw IntegrationError as integrate() does.
#pragma once

#include "numeric/integrator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace secular::numeric {

namespace dop853_detail {

inline constexpr int stages = 12;

inline constexpr double c[13] = {0.0,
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
    double e3[12] = {};  // b - bhh (the 3rd-order estimator)
    double e5[12] = {};  // the 5th-order estimator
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

inline constexpr Tableau tab{};

// Hairer's dense output of order 7 (dop853.f's CONTD8, after Shampine 1986): three more stages
// at c = 0.1, 0.2 and 7/9 on top of the step's 12 and the FSAL evaluation at its end, then
// the coefficients r1..r8 of
//   y(t + s h) = r1 + s (r2 + s' (r3 + s (r4 + s' (r5 + s (r6 + s' (r7 + s r8)))))),  s' = 1 - s.
// Stage numbering as k[] below: 0-11 the step's stages, 12 the FSAL f(t + h, y_new), 13-15
// the three extra stages.
inline constexpr double dense_c[3] = {0.1, 0.2, 0.777777777777777777777777777778};
struct DenseTableau {
    double a[3][16] = {};  // the extra stages' rows (stage 13 + row)
    double d[4][16] = {};  // r5..r8 (before the factor h)
    constexpr DenseTableau() {
        a[0][0] = 5.61675022830479523392909219681e-2;
        a[0][6] = 2.53500210216624811088794765333e-1;
        a[0][7] = -2.46239037470802489917441475441e-1;
        a[0][8] = -1.24191423263816360469010140626e-1;
        a[0][9] = 1.5329179827876569731206322685e-1;
        a[0][10] = 8.20105229563468988491666602057e-3;
        a[0][11] = 7.56789766054569976138603589584e-3;
        a[0][12] = -8.298e-3;
        a[1][0] = 3.18346481635021405060768473261e-2;
        a[1][5] = 2.83009096723667755288322961402e-2;
        a[1][6] = 5.35419883074385676223797384372e-2;
        a[1][7] = -5.49237485713909884646569340306e-2;
        a[1][10] = -1.08347328697249322858509316994e-4;
        a[1][11] = 3.82571090835658412954920192323e-4;
        a[1][12] = -3.40465008687404560802977114492e-4;
        a[1][13] = 1.41312443674632500278074618366e-1;
        a[2][0] = -4.28896301583791923408573538692e-1;
        a[2][5] = -4.69762141536116384314449447206;
        a[2][6] = 7.68342119606259904184240953878;
        a[2][7] = 4.06898981839711007970213554331;
        a[2][8] = 3.56727187455281109270669543021e-1;
        a[2][12] = -1.39902416515901462129418009734e-3;
        a[2][13] = 2.9475147891527723389556272149;
        a[2][14] = -9.15095847217987001081870187138;
        constexpr double rows[4][12] = {
            {-0.84289382761090128651353491142e+01, 0.56671495351937776962531783590e+00, -0.30689499459498916912797304727e+01,
             0.23846676565120698287728149680e+01, 0.21170345824450282767155149946e+01, -0.87139158377797299206789907490e+00,
             0.22404374302607882758541771650e+01, 0.63157877876946881815570249290e+00, -0.88990336451333310820698117400e-01,
             0.18148505520854727256656404962e+02, -0.91946323924783554000451984436e+01, -0.44360363875948939664310572000e+01},
            {0.10427508642579134603413151009e+02, 0.24228349177525818288430175319e+03, 0.16520045171727028198505394887e+03,
             -0.37454675472269020279518312152e+03, -0.22113666853125306036270938578e+02, 0.77334326684722638389603898808e+01,
             -0.30674084731089398182061213626e+02, -0.93321305264302278729567221706e+01, 0.15697238121770843886131091075e+02,
             -0.31139403219565177677282850411e+02, -0.93529243588444783865713862664e+01, 0.35816841486394083752465898540e+02},
            {0.19985053242002433820987653617e+02, -0.38703730874935176555105901742e+03, -0.18917813819516756882830838328e+03,
             0.52780815920542364900561016686e+03, -0.11573902539959630126141871134e+02, 0.68812326946963000169666922661e+01,
             -0.10006050966910838403183860980e+01, 0.77771377980534432092869265740e+00, -0.27782057523535084065932004339e+01,
             -0.60196695231264120758267380846e+02, 0.84320405506677161018159903784e+02, 0.11992291136182789328035130030e+02},
            {-0.25693933462703749003312586129e+02, -0.15418974869023643374053993627e+03, -0.23152937917604549567536039109e+03,
             0.35763911791061412378285349910e+03, 0.93405324183624310003907691704e+02, -0.37458323136451633156875139351e+02,
             0.10409964950896230045147246184e+03, 0.29840293426660503123344363579e+02, -0.43533456590011143754432175058e+02,
             0.96324553959188282948394950600e+02, -0.39177261675615439165231486172e+02, -0.14972683625798562581422125276e+03}};
        // The published d_{i,j} for j = 1, 6..16 (stages 0, 5..15 here; stages 1..4 have none).
        constexpr int stage_of[12] = {0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
        for (int r = 0; r < 4; ++r) {
            for (int j = 0; j < 12; ++j) d[r][stage_of[j]] = rows[r][j];
        }
    }
};
inline constexpr DenseTableau dense_tab{};

// Storage of N doubles: a fixed array for N > 0, a vector sized once at run time for N == 0.
template <int N>
struct Vec {
    std::array<double, static_cast<std::size_t>(N)> v{};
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
using Stages = std::array<Vec<N>, 13>;

// The coefficient rows by number: 0-12 the rows of a, then b, the 5th- and 3rd-order
// estimators (constants, so that the sums below are unrolled with the zeros dropped).
inline constexpr int row_b = 13, row_e5 = 14, row_e3 = 15;
constexpr double coefficient(int row, int j) {
    return row == row_b ? tab.b[j] : row == row_e5 ? tab.e5[j] : row == row_e3 ? tab.e3[j] : tab.a[row][j];
}

// A stage value just written by the right-hand side, read as one scalar. When the right-hand
// side is not inlined it stores its results one double at a time, and the vectorised stage
// sums would read two of them with one 16-byte load, which the store buffer cannot forward:
// the load then waits for the stores to retire, on the critical path of every stage. An
// empty asm on the value makes the compiler load it as a scalar (forwarded at once) and pack
// it in registers. Measured on the dimer with an out-of-line rhs: 70 against 78 ms.
inline double fresh(const double& x) {
    double v = x;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    asm("" : "+x"(v));
#endif
    return v;
}

// sum_j coefficient(Row, j) k_j[i] over the nonzero coefficients, j = 0 ... Last, left to
// right. The j = 0 coefficient is nonzero in every row, which starts the sum without a `0 +`.
template <int Row, int Last, int N>
inline double partial_sum(const Stages<N>& k, int i) {
    static_assert(coefficient(Row, 0) != 0);
    double acc = coefficient(Row, 0) * k[0][i];
    [&]<int... J>(std::integer_sequence<int, J...>) {
        [[maybe_unused]] auto term = [&]<int j>() {
            if constexpr (coefficient(Row, j) != 0) acc += coefficient(Row, j) * k[j][i];
        };
        (term.template operator()<J + 1>(), ...);
    }(std::make_integer_sequence<int, Last>{});
    return acc;
}

// The stage state y + h sum_j a[S][j] k_j, as (y + h sum_{j < S-1} a[S][j] k_j) + (h a[S][S-1]) k_{S-1}:
// everything but the newest stage k_{S-1} is summed while the right-hand side computes it,
// and only one multiply-add waits for it (instead of four; a[S][S-1] != 0 in every row).
template <int S, int N>
inline void stage_state(int n, const Vec<N>& y, const Stages<N>& k, double h, Vec<N>& out) {
    static_assert(coefficient(S, S - 1) != 0);
    const double h_newest = h * coefficient(S, S - 1);
    for (int i = 0; i < n; ++i) {
        if constexpr (S == 1) {
            out[i] = y[i] + h_newest * fresh(k[0][i]);
        } else {
            out[i] = (y[i] + h * partial_sum<S, S - 2, N>(k, i)) + h_newest * fresh(k[S - 1][i]);
        }
    }
}

// The stage j of 0..15: the step's 0-11, its FSAL evaluation 12, the dense output's 13-15.
template <int j, int N>
const Vec<N>& stage_at(const Stages<N>& k, const std::array<Vec<N>, 3>& extra) {
    if constexpr (j < 13) {
        return k[j];
    } else {
        return extra[j - 13];
    }
}

// The callables are taken by reference and called directly.
template <int N, class Rhs, class Sample>
void run(Rhs& f, int dim, double t0, double t_end, double* y_io, const IntegratorOptions& options,
         const std::vector<double>& times, Sample& sample, IntegrationStats& stats) {
    const int n = N > 0 ? N : dim;
    const double rtol = options.rtol, atol = options.atol;
    const double max_step = options.max_step > 0 ? options.max_step : std::numeric_limits<double>::infinity();
    const long max_steps = options.max_steps;
    const std::size_t n_times = times.size();

    Stages<N> k{Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n),
                Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n), Vec<N>(n)};
    Vec<N> y(n), stage(n), ynew(n), e3(n), e5(n);
    // Dense output (options.dense_output): the extra stages 13-15 and the sample's state.
    const bool dense = options.dense_output && n_times > 0;
    std::array<Vec<N>, 3> extra{Vec<N>(dense ? n : 0), Vec<N>(dense ? n : 0), Vec<N>(dense ? n : 0)};
    Vec<N> dense_y(dense ? n : 0);
    for (int i = 0; i < n; ++i) y[i] = y_io[i];
    double t = t0;
    // Counted locally (the right-hand side is opaque to the compiler when not inlined, so a
    // counter in `stats` would be stored at every evaluation) and written back at the end.
    long evals = 0, steps = 0, failed = 0;

    auto finish = [&]() {
        for (int i = 0; i < n; ++i) y_io[i] = y[i];
        stats.rhs_evals += evals;
        stats.steps += steps;
        stats.failed_steps += failed;
        stats.t_reached = t;
    };
    // Hairer's stiffness test (DOP853's NSTIFF = 1000): every 1000th accepted step, and each
    // step while it fires, h times the Lipschitz estimate of the last two evaluations (both at
    // t + h) against the stability boundary 6.1; 15 firings with no 6 quiet steps between them
    // say that the step is held down by stability, not accuracy.
    int stiff_firings = 0, quiet = 0;
    auto fail = [&](const std::string& why) {
        finish();
        std::string message = why;
        if (stats.stiff_from >= 0) {
            std::ostringstream os;
            os << "; the problem seems stiff from t = " << stats.stiff_from << ": try an implicit method (--method cvode-bdf)";
            message += os.str();
        }
        throw IntegrationError("dop853", t, message);
    };

    std::size_t next = 0;
    auto emit_due = [&]() {
        while (next < n_times && times[next] <= t) {
            sample(times[next], static_cast<const double*>(y.data()));
            ++next;
        }
    };

    try {
        emit_due();
        f(t, static_cast<const double*>(y.data()), k[0].data());
        ++evals;
        // First step (as in odeint_integrator.cpp).
        double h = options.initial_step;
        if (!(h > 0)) {
            double d0 = 0, d1 = 0;
            for (int i = 0; i < n; ++i) {
                d0 = std::max(d0, std::abs(y[i]));
                d1 = std::max(d1, std::abs(k[0][i]));
            }
            h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
            h = std::min(h, 0.01 * (t_end - t0));
        }
        bool rejected = false;
        int rejected_in_a_row = 0;
        auto stage_eval = [&]<int S>(double step) {
            stage_state<S, N>(n, y, k, step, stage);
            f(t + c[S] * step, static_cast<const double*>(stage.data()), k[S].data());
        };
        auto reject = [&](double new_h) {
            ++failed;
            h = new_h;
            rejected = true;
            if (!(h > 1e-14 * std::max(1.0, std::abs(t))))
                fail("step size underflow (the solution may blow up or be non-smooth here)");
            if (++rejected_in_a_row > 200) fail("200 rejected steps in a row");
        };
        // sum_j coefficients[j] k_j[i] over the stages 0..15 (stage_at), unrolled with the
        // zeros dropped as partial_sum.
        auto dense_sum = [&]<const double* Coefficients>(int i) {
            double acc = 0;
            [&]<int... J>(std::integer_sequence<int, J...>) {
                [[maybe_unused]] auto term = [&]<int j>() {
                    if constexpr (Coefficients[j] != 0) acc += Coefficients[j] * stage_at<j>(k, extra)[i];
                };
                (term.template operator()<J>(), ...);
            }(std::make_integer_sequence<int, 16>{});
            return acc;
        };
        auto extra_stage = [&]<int E>(double step) {
            for (int i = 0; i < n; ++i) stage[i] = y[i] + step * dense_sum.template operator()<dense_tab.a[E]>(i);
            f(t + dense_c[E] * step, static_cast<const double*>(stage.data()), extra[E].data());
        };
        // The output times strictly inside the step just accepted (t, t + step), from the
        // dense output; y, k[0..12] are still those of the step. A time at its end is landed
        // on by emit_due with the step's own end state.
        auto emit_dense = [&](double step, double new_t) {
            if (!(next < n_times && times[next] < new_t)) return;
            extra_stage.template operator()<0>(step);
            extra_stage.template operator()<1>(step);
            extra_stage.template operator()<2>(step);
            evals += 3;
            // Each sample as y + sum_j W_j(s) k_j: contd8's r2..r8 are h times combinations of the
            // stages (r2 = h sum b_j k_j, r3 = h k_0 - r2, r4 = r2 - h k_12 - r3, r5..r8 = h sum
            // d_j k_j), so its polynomial is y + sum_j W_j k_j with 12 scalar weights W_j of s,
            // cheaper than the 8 rows of coefficients for one sample or two a step.
            while (next < n_times && times[next] < new_t) {
                const double s = (times[next] - t) / step, s1 = 1 - s;
                const double p1 = s, p2 = s * s1, p3 = p2 * s, p4 = p3 * s1, p5 = p4 * s, p6 = p5 * s1, p7 = p6 * s;
                for (int i = 0; i < n; ++i) dense_y[i] = 0;
                [&]<int... J>(std::integer_sequence<int, J...>) {
                    [[maybe_unused]] auto term = [&]<int j>() {
                        constexpr double b = j < 12 ? tab.b[j] : 0.0;
                        constexpr double d0 = dense_tab.d[0][j], d1 = dense_tab.d[1][j], d2 = dense_tab.d[2][j], d3 = dense_tab.d[3][j];
                        constexpr double c3 = (j == 0 ? 1.0 : 0.0) - b, c4 = 2 * b - (j == 0 ? 1.0 : 0.0) - (j == 12 ? 1.0 : 0.0);
                        if constexpr (b != 0 || c3 != 0 || c4 != 0 || d0 != 0 || d1 != 0 || d2 != 0 || d3 != 0) {
                            static_assert(d0 != 0 && d1 != 0 && d2 != 0 && d3 != 0, "every stage with a weight has all four d");
                            double w = p4 * d0 + p5 * d1 + p6 * d2 + p7 * d3;
                            if constexpr (b != 0) w += p1 * b;
                            if constexpr (c3 != 0) w += p2 * c3;
                            if constexpr (c4 != 0) w += p3 * c4;
                            const Vec<N>& kj = stage_at<j>(k, extra);
                            for (int i = 0; i < n; ++i) dense_y[i] += w * kj[i];
                        }
                    };
                    (term.template operator()<J>(), ...);
                }(std::make_integer_sequence<int, 16>{});
                for (int i = 0; i < n; ++i) dense_y[i] = y[i] + step * dense_y[i];
                sample(times[next], static_cast<const double*>(dense_y.data()));
                ++next;
            }
        };
        while (t < t_end) {
            // Landing: the step ends on the next output time. Dense output: only on t_end.
            const double target = next < n_times && !dense ? std::min(times[next], t_end) : t_end;
            h = std::min(h, max_step);
            const bool truncated = h >= target - t;
            const double step = truncated ? target - t : h;

            [&]<int... S>(std::integer_sequence<int, S...>) {
                (stage_eval.template operator()<S + 1>(step), ...);
            }(std::make_integer_sequence<int, stages - 1>{});
            evals += stages - 1;

            double err5 = 0, err3 = 0;
            bool finite = true;
            // The same split as in stage_state: the last stage k_11 comes last.
            const double b_newest = step * coefficient(row_b, stages - 1);
            for (int i = 0; i < n; ++i) {
                const double newest = fresh(k[stages - 1][i]);
                ynew[i] = (y[i] + step * partial_sum<row_b, stages - 2, N>(k, i)) + b_newest * newest;
                e5[i] = partial_sum<row_e5, stages - 2, N>(k, i) + coefficient(row_e5, stages - 1) * newest;
                e3[i] = partial_sum<row_e3, stages - 2, N>(k, i) + coefficient(row_e3, stages - 1) * newest;
            }
            for (int i = 0; i < n; ++i) {
                const double inv_scale = 1 / (atol + rtol * std::max(std::abs(y[i]), std::abs(ynew[i])));
                const double r5 = e5[i] * inv_scale, r3 = e3[i] * inv_scale;
                err5 += r5 * r5;
                err3 += r3 * r3;
                finite = finite && std::isfinite(ynew[i]);
            }
            double error = 0;
            if (err5 > 0 || err3 > 0) error = step * err5 / std::sqrt((err5 + 0.01 * err3) * n);
            if (!finite || !std::isfinite(error)) {
                reject(0.25 * step);
                continue;
            }
            // error^(-1/8) as three square roots: the same to rounding, and cheaper than pow
            // on the critical path (the next step's stages wait for h).
            const double root8 = std::sqrt(std::sqrt(std::sqrt(error)));
            if (error <= 1) {
                ++steps;
                rejected_in_a_row = 0;
                const double new_t = truncated ? target : t + step;
                f(new_t, static_cast<const double*>(ynew.data()), k[12].data());  // FSAL
                ++evals;
                if (steps % 1000 == 0 || stiff_firings > 0) {
                    double num = 0, den = 0;  // stage 12 (at t + h, its state in `stage`) against the FSAL evaluation
                    for (int i = 0; i < n; ++i) {
                        const double df = k[12][i] - k[stages - 1][i], dy = ynew[i] - stage[i];
                        num += df * df;
                        den += dy * dy;
                    }
                    if (den > 0 && step * std::sqrt(num / den) > 6.1) {
                        quiet = 0;
                        if (++stiff_firings == 15 && stats.stiff_from < 0) stats.stiff_from = t;
                    } else if (++quiet == 6) {
                        stiff_firings = 0;
                    }
                }
                if (dense) emit_dense(step, new_t);
                std::swap(y, ynew);
                std::swap(k[0], k[12]);
                t = new_t;
                double factor = error == 0 ? 10.0 : std::min(10.0, 0.9 / root8);
                if (rejected) factor = std::min(1.0, factor);
                rejected = false;
                const double proposed = step * factor;
                h = truncated ? std::max(h, proposed) : proposed;  // a shortened step says nothing against h
                emit_due();
                if (steps >= max_steps && t < t_end) fail("too many steps (" + std::to_string(max_steps) + ")");
            } else {
                reject(step * std::max(0.2, 0.9 / root8));
            }
        }
    } catch (const IntegrationError&) {
        throw;
    } catch (const std::exception& e) {
        fail(std::string("the right-hand side threw: ") + e.what());
    }
    finish();
}

struct NoSample {
    void operator()(double, const double*) const {}
};

// Throws std::invalid_argument as integrate() does, with the same messages. Inline, so that
// generated code compiled at run time (numeric/jit/) needs nothing of the tool's library.
inline void check_arguments(int dim, double t0, double t_end, const std::vector<double>& y, const IntegratorOptions& options,
                            const std::vector<double>& times) {
    if (dim <= 0) throw std::invalid_argument("integrate: empty system");
    if (static_cast<int>(y.size()) != dim) throw std::invalid_argument("integrate: the initial state has the wrong size");
    if (!(t_end > t0) || !std::isfinite(t0) || !std::isfinite(t_end))
        throw std::invalid_argument("integrate: need finite t0 < t_end");
    if (!(options.rtol > 0) || !(options.atol > 0)) throw std::invalid_argument("integrate: rtol and atol must be positive");
    for (const double v : y) {
        if (!std::isfinite(v)) throw std::invalid_argument("integrate: the initial state is not finite");
    }
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (times[i] < t0 || times[i] > t_end || (i > 0 && times[i] < times[i - 1]))
            throw std::invalid_argument("integrate: output times must be non-decreasing and within [t0, t_end]");
    }
}

// The storage run<N> uses for a system of dimension dim: fixed size for the dimensions
// below, run-time sized (N = 0) otherwise. run_any and integrate_dop853_fixed both follow it,
// so a system integrated either way runs the same code on the same storage.
constexpr int storage_for(int dim) {
    return dim == 1 || dim == 2 || dim == 3 || dim == 4 || dim == 6 || dim == 8 ? dim : 0;
}

// Dispatch on the dimension: the fixed sizes, else run-time sized storage.
template <class Rhs, class Sample>
void run_any(Rhs& f, int dim, double t0, double t_end, double* y, const IntegratorOptions& options,
             const std::vector<double>& times, Sample& sample, IntegrationStats& stats) {
    static_assert(storage_for(5) == 0 && storage_for(8) == 8, "keep the cases below in step with storage_for");
    switch (dim) {
        case 1: return run<1>(f, dim, t0, t_end, y, options, times, sample, stats);
        case 2: return run<2>(f, dim, t0, t_end, y, options, times, sample, stats);
        case 3: return run<3>(f, dim, t0, t_end, y, options, times, sample, stats);
        case 4: return run<4>(f, dim, t0, t_end, y, options, times, sample, stats);
        case 6: return run<6>(f, dim, t0, t_end, y, options, times, sample, stats);
        case 8: return run<8>(f, dim, t0, t_end, y, options, times, sample, stats);
        default: return run<0>(f, dim, t0, t_end, y, options, times, sample, stats);
    }
}

}  // namespace dop853_detail

// DOP853 on any callable rhs(t, y, dydt), as integrate() with method "dop853" (options.method
// is ignored): same arguments, checks, counts and failures; `sample(t, y)` is called at each
// of `times`. stats.wall_s is the wall time of the call.
template <class Rhs, class Sample = dop853_detail::NoSample>
IntegrationStats integrate_dop853(Rhs&& rhs, int dim, double t0, double t_end, std::vector<double>& y,
                                  const IntegratorOptions& options, const std::vector<double>& times = {},
                                  Sample&& sample = {}) {
    dop853_detail::check_arguments(dim, t0, t_end, y, options, times);
    IntegrationStats stats;
    stats.method = "dop853";
    stats.t_reached = t0;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    dop853_detail::run_any(rhs, dim, t0, t_end, y.data(), options, times, sample, stats);
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.cpu_s = process_cpu_seconds() - cpu_start;
    return stats;
}

// The same with the dimension known at compile time: one instantiation of the stepper (the
// storage of storage_for(Dim)) instead of one per supported size. The build-time generated
// code instantiates it once per flow, on its own right-hand side, in its own translation unit
// (GeneratedFlow::integrate_dop853, numeric/generated_registry.h), so that the right-hand
// side is inlined without LTO.
template <int Dim, class Rhs, class Sample = dop853_detail::NoSample>
IntegrationStats integrate_dop853_fixed(Rhs&& rhs, double t0, double t_end, std::vector<double>& y,
                                        const IntegratorOptions& options, const std::vector<double>& times = {},
                                        Sample&& sample = {}) {
    dop853_detail::check_arguments(Dim, t0, t_end, y, options, times);
    IntegrationStats stats;
    stats.method = "dop853";
    stats.t_reached = t0;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    dop853_detail::run<dop853_detail::storage_for(Dim)>(rhs, Dim, t0, t_end, y.data(), options, times, sample, stats);
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.cpu_s = process_cpu_seconds() - cpu_start;
    return stats;
}

// A build-time generated right-hand side (numeric/generated_registry.h: GeneratedFlow::rhs,
// or a typed generated_<name>.h function through a lambda) with its parameter array, as a
// callable for integrate_dop853: one direct call per evaluation, no std::function.
struct GeneratedRhs {
    void (*function)(double time, const double* x, double* dxdt, const double* p) = nullptr;
    const double* parameters = nullptr;
    void operator()(double t, const double* x, double* dxdt) const { function(t, x, dxdt, parameters); }
};

}  // namespace secular::numeric
