// The integration anchor of issue 26, side by side in one run: the full dimer eq:FuscoExact
// (derivations/dimer_well.yaml at eps = 0.224, Kt = 0.158, chi0 = 0.48, t in [0, 20000]) to an
// end-state error of 1e-8 against a long-double reference, with
//   taylor   the generated flow's Taylor method (numeric/taylor.h, recurrences from codegen),
//   dop853   the generated flow's compiled-in DOP853 (numeric/dop853.h),
//   cvode-adams  SUNDIALS CVODE (Adams) through integrate_flow (an OdeSystem around the rhs),
//   rkf78    Boost.Odeint's runge_kutta_fehlberg78 called directly (std::array, inlined rhs),
// each at the loosest tolerance (rtol = atol, half decades) from which every tighter one
// reaches 1e-8; CPU times are the best of interleaved rounds. With --secular=PATH, the same
// through `PATH simulate` (the JSON's cpu_s: the integration with its output times, CPU), each
// method at its tolerance (rkf78 too: Odeint's stepper on the generated rhs). Then the free
// Duffing oscillator's energy drift under taylor and dop853 at tolerance 1e-15 over
// --periods=N periods (default 1e6; 0 skips it).
//
// Run: bench/run.sh anchor, or build/bench/bench_anchor [--rounds=N] [--periods=N] [--secular=build/secular].
#include "numeric/generated_integrate.h"
#include "numeric/generated_registry.h"
#include "numeric/integrator.h"
#include "numeric/jit/compiled_system.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <time.h>

namespace {

using namespace secular::numeric;

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

constexpr double eps = 0.224;
constexpr double t_end = 20000;
constexpr double target_error = 1e-8;
const double K = 0.158 * eps * eps;

template <class Real>
inline void dimer(const Real* y, Real* f, Real k) {
    using std::cos;
    using std::sin;
    const Real sx = sin(y[0]), cx = cos(y[0]), sy = sin(y[2]), cy = cos(y[2]);
    f[0] = y[1];
    f[1] = -sx * cy;
    f[2] = y[3];
    f[3] = -2 * k * y[2] - cx * sy;
}

std::vector<double> initial_state() { return {0.0, 2 * eps * std::sqrt(1 - 0.48), 0.0, 2 * eps * std::sqrt(0.48)}; }

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::array<long double, 4> reference(long double tol) {
    namespace odeint = boost::numeric::odeint;
    using State = std::array<long double, 4>;
    const long double e = 0.224L, c = 0.48L;
    State x = {0.0L, 2 * e * std::sqrt(1 - c), 0.0L, 2 * e * std::sqrt(c)};
    const long double k = 0.158L * e * e;
    auto sys = [k](const State& y, State& f, long double) { dimer(y.data(), f.data(), k); };
    odeint::runge_kutta_fehlberg78<State, long double, State, long double> stepper;
    odeint::integrate_adaptive(odeint::make_controlled(tol, tol, stepper), sys, x, 0.0L, static_cast<long double>(t_end), 0.01L);
    return x;
}

IntegrationStats rkf78_direct(double tol, std::vector<double>& y) {
    namespace odeint = boost::numeric::odeint;
    using State = std::array<double, 4>;
    State x{y[0], y[1], y[2], y[3]};
    long evals = 0;
    auto sys = [&evals](const State& s, State& f, double) {
        ++evals;
        dimer(s.data(), f.data(), K);
    };
    odeint::runge_kutta_fehlberg78<State> stepper;
    const std::size_t steps = odeint::integrate_adaptive(odeint::make_controlled(tol, tol, stepper), sys, x, 0.0, t_end, 0.01);
    std::copy(x.begin(), x.end(), y.begin());
    IntegrationStats st;
    st.method = "rkf78";
    st.rhs_evals = evals;
    st.steps = static_cast<long>(steps);
    return st;
}
#pragma GCC diagnostic pop

std::array<long double, 4> ref;

double end_error(const std::vector<double>& y) {
    double e = 0;
    for (std::size_t i = 0; i < 4; ++i) e = std::max(e, static_cast<double>(std::abs(static_cast<long double>(y[i]) - ref[i])));
    return e;
}

struct Method {
    Method(std::string n, std::function<IntegrationStats(double, std::vector<double>&)> f) : name(std::move(n)), run(std::move(f)) {}
    std::string name;
    std::function<IntegrationStats(double tol, std::vector<double>& y)> run;
    double tol = 0;
    double error = 0;
    double best_s = 1e300;
    IntegrationStats stats;
};

}  // namespace

int main(int argc, char** argv) {
    int rounds = 5;
    double periods = 1e6;
    std::string secular_exe;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--rounds=", 9) == 0) rounds = std::max(1, std::atoi(argv[i] + 9));
        if (std::strncmp(argv[i], "--periods=", 10) == 0) periods = std::atof(argv[i] + 10);
        if (std::strncmp(argv[i], "--secular=", 10) == 0) secular_exe = argv[i] + 10;
    }
    const double ref_start = cpu_seconds();
    ref = reference(1e-17L);
    const std::array<long double, 4> ref2 = reference(1e-18L);
    long double ref_diff = 0;
    for (std::size_t i = 0; i < 4; ++i) ref_diff = std::max(ref_diff, std::abs(ref[i] - ref2[i]));
    std::printf("reference: long double rkf78 at 1e-17 (%.1f s for both), differs from 1e-18 by %.1Le\n", cpu_seconds() - ref_start, ref_diff);

    const secular::generated::GeneratedSystem* sys = secular::generated::find_generated_system("dimer_well");
    const secular::generated::GeneratedFlow& full = sys->full();
    const std::vector<double> p{eps, 0.158};
    auto through_flow = [&full, &p](const std::string& method) {
        return [&full, &p, method](double tol, std::vector<double>& y) {
            IntegratorOptions o;
            o.method = method;
            o.rtol = tol;
            o.atol = tol;
            return integrate_flow(full, p, 0, t_end, y, o);
        };
    };
    std::vector<Method> methods;
    methods.emplace_back("taylor", through_flow("taylor"));
    methods.emplace_back("dop853", through_flow("dop853"));
    methods.emplace_back("cvode-adams", through_flow("cvode-adams"));
    methods.emplace_back("rkf78", rkf78_direct);

    // The loosest tolerance from which every tighter one on the grid reaches the target.
    for (auto& m : methods) {
        std::vector<std::pair<double, double>> scan;  // tol, error
        for (int k = 14; k <= 30; ++k) {
            const double tol = std::pow(10.0, -k / 2.0);
            std::vector<double> y = initial_state();
            m.run(tol, y);
            scan.emplace_back(tol, end_error(y));
            std::fprintf(stderr, "  scan %-12s tol %.1e error %.2e\n", m.name.c_str(), tol, scan.back().second);
            if (scan.size() >= 2 && scan.back().second < 0.1 * target_error && scan[scan.size() - 2].second <= target_error) break;
        }
        for (std::size_t i = 0; i < scan.size(); ++i) {
            bool all = true;
            for (std::size_t j = i; j < scan.size(); ++j) all = all && scan[j].second <= target_error;
            if (all) {
                m.tol = scan[i].first;
                break;
            }
        }
        if (m.tol == 0) m.tol = scan.back().first;
    }
    for (int r = 0; r < rounds; ++r) {
        for (auto& m : methods) {
            std::vector<double> y = initial_state();
            const double start = cpu_seconds();
            m.stats = m.run(m.tol, y);
            m.best_s = std::min(m.best_s, cpu_seconds() - start);
            m.error = end_error(y);
        }
    }
    const double rkf = methods.back().best_s;
    std::printf("\nThe anchor: dimer eq:FuscoExact, eps = 0.224, t in [0, 20000], end-state error <= 1e-8; best of %d interleaved rounds (CPU)\n\n", rounds);
    std::printf("| method | rtol = atol | end-state error | time (ms) | rhs evals (taylor: jets) | steps | ratio to rkf78 |\n|---|---|---|---|---|---|---|\n");
    for (const auto& m : methods) {
        std::printf("| %s | %.1e | %.1e%s | %.1f | %ld | %ld | %.2f |\n", m.name.c_str(), m.tol, m.error, m.error <= target_error ? "" : " (not reached)",
                    m.best_s * 1e3, m.stats.rhs_evals, m.stats.steps, m.best_s / rkf);
    }
    std::fflush(stdout);

    if (!secular_exe.empty()) {
        std::printf("\nThrough `secular simulate derivations/dimer_well.yaml --eps 0.224 --t-end 20000` (its JSON's cpu_s: the process's CPU time in the integration, "
                    "with its ~64000 output times; best of %d)\n\n| method | rtol = atol | end-state error | cpu_s (ms) | rhs evals | steps | ratio to rkf78 (in-process) |\n|---|---|---|---|---|---|---|\n",
                    rounds);
        for (const auto& m : methods) {
            // rkf78 through simulate is Odeint's stepper on the generated rhs behind a
            // std::function (no compiled-in entry), landing on the output times.
            double best = 1e300, error = 0;
            long evals = 0, steps = 0;
            for (int r = 0; r < rounds; ++r) {
                char command[1024];
                std::snprintf(command, sizeof command,
                              "%s simulate %s/derivations/dimer_well.yaml --eps 0.224 --t-end 20000 --method %s --rtol %.17g --atol %.17g 2>/dev/null",
                              secular_exe.c_str(), SECULAR_SOURCE_DIR, m.name.c_str(), m.tol, m.tol);
                FILE* pipe = popen(command, "r");
                if (pipe == nullptr) break;
                std::string out;
                char buffer[4096];
                std::size_t n = 0;
                while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
                pclose(pipe);
                auto number = [&out](const std::string& key, std::size_t from = 0) {
                    const std::size_t at = out.find("\"" + key + "\": ", from);
                    return at == std::string::npos ? std::nan("") : std::strtod(out.c_str() + at + key.size() + 4, nullptr);
                };
                const std::size_t final_at = out.find("\"final\"");
                if (final_at == std::string::npos) break;
                const std::vector<double> y{number("x", final_at), number("diff(x,t)", final_at), number("y", final_at), number("diff(y,t)", final_at)};
                error = end_error(y);
                best = std::min(best, number("cpu_s"));
                evals = static_cast<long>(number("rhs_evals"));
                steps = static_cast<long>(number("steps"));
            }
            std::printf("| simulate --method %s | %.1e | %.1e | %.1f | %ld | %ld | %.2f |\n", m.name.c_str(), m.tol, error, best * 1e3, evals, steps, best / rkf);
        }
        std::fflush(stdout);
    }

    // The free Duffing oscillator's energy under taylor and dop853 (its dense output, as
    // simulate) at 1e-15 (u(0) = 1, u'(0) = 0, eps = 0.1).
    if (periods > 0) {
        const secular::Spec spec = secular::load_spec(std::string(SECULAR_SOURCE_DIR) + "/bench/specs/free_duffing.yaml");
        const CompiledSystem duffing = CompiledSystem::load(spec, [&spec] { return secular::codegen::build_model(spec, secular::derive(spec)); });
        const auto& flow = duffing.system().full();
        const std::vector<double> q{0.1};
        const double period = 2 * M_PI / (1 + 3.0 / 8.0 * 0.1);  // Lindstedt's frequency at amplitude 1, to first order
        const double t_long = periods * period;
        const double e0 = [&] {
            const std::vector<double> start{1.0, 0.0};
            return duffing.system().energy(start.data(), q.data());
        }();
        for (const char* method : {"taylor", "dop853"}) {
            std::vector<double> y{1.0, 0.0};
            double drift = 0;
            IntegratorOptions o;
            o.method = method;
            o.rtol = 1e-15;
            o.atol = 1e-15;
            o.dense_output = true;
            o.max_steps = 2'000'000'000;
            const double start = cpu_seconds();
            const IntegrationStats s = integrate_flow(flow, q, 0, t_long, y, o, uniform_times(0, t_long, 10001), [&](double, const double* x) {
                drift = std::max(drift, std::abs(duffing.system().energy(x, q.data()) - e0) / e0);
            });
            const double cpu = cpu_seconds() - start;
            std::printf("\nFree Duffing u'' + u + 0.1 u^3 = 0, u(0) = 1: %s at rtol = atol = 1e-15 over %.0e periods (t = %.4g): "
                        "%ld steps, %ld rhs evals (taylor: jets), %.1f s; max relative energy drift %.2e (10001 checks), at the end %.2e\n",
                        method, periods, t_long, s.steps, s.rhs_evals, cpu, drift, std::abs(duffing.system().energy(y.data(), q.data()) - e0) / e0);
            std::fflush(stdout);
        }
    }
    return 0;
}
