// The SUNDIALS back end: CVODE (Adams, BDF) and ARKODE ERKStep.
//
// RAII owns every SUNDIALS object; every call goes through SECULAR_SUN (it names the call
// in the error); the C callbacks never let an exception out (they store it, return -1, and
// the driver rethrows it as an IntegrationError with the time reached).
#include "numeric/integrator_backends.h"

#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <exception>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace secular::numeric::detail {

namespace {

// ---- RAII

class Context {
public:
    Context() {
        if (SUNContext_Create(nullptr, &ctx_) != 0 || ctx_ == nullptr) throw std::runtime_error("SUNContext_Create failed");
    }
    ~Context() { SUNContext_Free(&ctx_); }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    operator SUNContext() const { return ctx_; }  // NOLINT: implicit on purpose, for the C calls

private:
    SUNContext ctx_ = nullptr;
};

struct VectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
    void operator()(void* mem) const { CVodeFree(&mem); }
};
struct ErkDeleter {
    void operator()(void* mem) const { ERKStepFree(&mem); }
};
struct TableDeleter {
    void operator()(ARKodeButcherTable b) const { ARKodeButcherTable_Free(b); }
};

using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using CvodeMemory = std::unique_ptr<void, CvodeDeleter>;
using ErkMemory = std::unique_ptr<void, ErkDeleter>;
using Table = std::unique_ptr<std::remove_pointer_t<ARKodeButcherTable>, TableDeleter>;

// ---- callbacks

struct CallbackData {
    const OdeSystem* system = nullptr;
    long* rhs_evals = nullptr;
    long* jacobian_evals = nullptr;
    std::exception_ptr error;  // what a callback caught
    double error_t = 0;
    std::string message;       // the last message of SUNDIALS' error handler
    std::vector<double> jac;   // row-major scratch for the Jacobian
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
    auto* d = static_cast<CallbackData*>(user_data);
    try {
        ++*d->rhs_evals;
        const int n = d->system->dim;
        double* out = N_VGetArrayPointer(ydot);
        d->system->rhs(t, N_VGetArrayPointer(y), out);
        return all_finite(out, n) ? 0 : 1;  // 1: recoverable, the integrator retries with a smaller step
    } catch (...) {
        d->error = std::current_exception();
        d->error_t = t;
        return -1;
    }
}

int jacobian_callback(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data, N_Vector, N_Vector,
                      N_Vector) noexcept {
    auto* d = static_cast<CallbackData*>(user_data);
    try {
        ++*d->jacobian_evals;
        const int n = d->system->dim;
        d->jac.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
        d->system->jacobian(t, N_VGetArrayPointer(y), d->jac.data());
        for (int j = 0; j < n; ++j) {
            double* column = SUNDenseMatrix_Column(jac, j);
            for (int i = 0; i < n; ++i) column[i] = d->jac[static_cast<std::size_t>(i * n + j)];
        }
        return all_finite(d->jac.data(), n * n) ? 0 : 1;
    } catch (...) {
        d->error = std::current_exception();
        d->error_t = t;
        return -1;
    }
}

void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* user_data) noexcept {
    auto* d = static_cast<CallbackData*>(user_data);
    try {
        d->message = std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (msg ? msg : "");
    } catch (...) {
    }
}

// ---- checking every call

// Throws IntegrationError naming the call; a stored callback exception takes precedence.
class Checker {
public:
    Checker(std::string method, CallbackData& data, double& t, char* (*flag_name)(long))
        : method_(std::move(method)), data_(data), t_(t), flag_name_(flag_name) {}
    // Once the integrator exists: where it is (the end of its last accepted step).
    void attach(std::function<double()> time_reached) { time_reached_ = std::move(time_reached); }
    [[nodiscard]] double time_reached() const { return time_reached_ ? time_reached_() : t_; }

    int flag(int value, const char* call) const {
        if (value >= 0) return value;
        if (data_.error) {
            std::ostringstream at;
            at.precision(17);
            at << " (evaluated at t = " << data_.error_t << ")";
            try {
                std::rethrow_exception(data_.error);
            } catch (const std::exception& e) {
                throw IntegrationError(method_, time_reached(), std::string("the right-hand side threw: ") + e.what() + at.str());
            } catch (...) {
                throw IntegrationError(method_, time_reached(), "the right-hand side threw" + at.str());
            }
        }
        std::string name = std::to_string(value);
        if (flag_name_) {
            if (char* s = flag_name_(value)) {
                name = s;
                std::free(s);  // NOLINT: SUNDIALS allocates it with malloc
            }
        }
        std::string what = std::string(call) + " returned " + name;
        if (!data_.message.empty()) what += " (" + data_.message + ")";
        throw IntegrationError(method_, time_reached(), what);
    }
    template <class P>
    P* pointer(P* value, const char* call) const {
        if (value == nullptr) throw IntegrationError(method_, t_, std::string(call) + " returned NULL");
        return value;
    }

private:
    std::string method_;
    CallbackData& data_;
    double& t_;
    char* (*flag_name_)(long);  // the integrator's name of a return flag
    std::function<double()> time_reached_;
};

#define SECULAR_SUN(call) check.flag((call), #call)
#define SECULAR_SUN_PTR(call) check.pointer((call), #call)

// The step controls of Run::options, for CVODE and ERKStep alike (Prefix: CVode or ERKStep);
// each call is spelled out so that an error names it.
#define SECULAR_SUN_STEP_OPTIONS(Prefix, mem, options)                                                     \
    do {                                                                                                \
        SECULAR_SUN(Prefix##SStolerances(mem, options.rtol, options.atol));                             \
        SECULAR_SUN(Prefix##SetMaxNumSteps(mem, options.max_steps));                                    \
        if (options.initial_step > 0) SECULAR_SUN(Prefix##SetInitStep(mem, options.initial_step));      \
        if (options.max_step > 0) SECULAR_SUN(Prefix##SetMaxStep(mem, options.max_step));               \
    } while (false)

// ---- what both drivers share

// One integration: the callback data, the checker, the context and the state vector, made
// before the integrator memory; then the loop over the output times.
class Session {
public:
    Session(std::string method, Run& run, char* (*flag_name)(long))
        : check(std::move(method), data, t_, flag_name), run_(run), t_(run.t0) {
        data.system = &run.system;
        data.rhs_evals = &run.stats.rhs_evals;
        data.jacobian_evals = &run.stats.jacobian_evals;
        const int n = run.system.dim;
        y.reset(SECULAR_SUN_PTR(N_VNew_Serial(n, ctx)));
        std::copy(run.y.begin(), run.y.end(), N_VGetArrayPointer(y.get()));
        SECULAR_SUN(N_VEnableFusedOps_Serial(y.get(), SUNTRUE));
    }

    // Once the integrator memory exists: its current time (the end of its last accepted step).
    void track(std::function<double()> now) {
        check.attach(now);
        now_ = std::move(now);
    }

    // Takes the integrator to each output time in turn (advance(tout, tret)), sampling there,
    // then on to t_end. The state, the time and the statistics reached (stats()) go into the
    // run, also when an IntegrationError propagates.
    template <class Advance, class Stats>
    void drive(const Advance& advance, const Stats& stats) {
        const double* state = N_VGetArrayPointer(y.get());
        auto finish = [&] {
            std::copy(state, state + run_.system.dim, run_.y.begin());
            t_ = now_();
            run_.stats.t_reached = t_;
            stats();
        };
        try {
            double tret = run_.t0;
            for (double tout : run_.times) {
                if (tout > tret) {
                    advance(tout, tret);
                    t_ = tret;
                }
                if (run_.sampler) run_.sampler(tout, state);
            }
            if (tret < run_.t_end) advance(run_.t_end, tret);
            t_ = tret;
        } catch (const IntegrationError&) {
            finish();
            throw;
        }
        finish();
    }

    CallbackData data;
    Checker check;  // what SECULAR_SUN calls in the drivers
    Context ctx;
    Vector y;  // the state

private:
    Run& run_;
    double t_;  // the time reached, for errors before the integrator memory exists
    std::function<double()> now_;
};

// ---- tables

// Fehlberg 7(8) (13 stages; Fehlberg 1968, NASA TR R-287; the coefficients of Boost.Odeint's
// runge_kutta_fehlberg78), made genuinely FSAL with a 14th stage c = 1, a_14j = b_j:
// that stage is f(t_n+1, y_n+1), which the next step needs anyway, so the cost stays 13
// evaluations per step, and ARKODE's FSAL reuse (which it applies whenever the last node
// is 1, llnl/sundials#311) is then correct.
Table fehlberg78_fsal_table() {
    constexpr int s = 14;
    double c[s] = {0, 2.0 / 27, 1.0 / 9, 1.0 / 6, 5.0 / 12, 1.0 / 2, 5.0 / 6, 1.0 / 6, 2.0 / 3, 1.0 / 3, 1, 0, 1, 1};
    double a[s][s] = {};
    a[1][0] = 2.0 / 27;
    a[2][0] = 1.0 / 36; a[2][1] = 1.0 / 12;
    a[3][0] = 1.0 / 24; a[3][2] = 1.0 / 8;
    a[4][0] = 5.0 / 12; a[4][2] = -25.0 / 16; a[4][3] = 25.0 / 16;
    a[5][0] = 1.0 / 20; a[5][3] = 1.0 / 4; a[5][4] = 1.0 / 5;
    a[6][0] = -25.0 / 108; a[6][3] = 125.0 / 108; a[6][4] = -65.0 / 27; a[6][5] = 125.0 / 54;
    a[7][0] = 31.0 / 300; a[7][4] = 61.0 / 225; a[7][5] = -2.0 / 9; a[7][6] = 13.0 / 900;
    a[8][0] = 2; a[8][3] = -53.0 / 6; a[8][4] = 704.0 / 45; a[8][5] = -107.0 / 9; a[8][6] = 67.0 / 90; a[8][7] = 3;
    a[9][0] = -91.0 / 108; a[9][3] = 23.0 / 108; a[9][4] = -976.0 / 135; a[9][5] = 311.0 / 54; a[9][6] = -19.0 / 60;
    a[9][7] = 17.0 / 6; a[9][8] = -1.0 / 12;
    a[10][0] = 2383.0 / 4100; a[10][3] = -341.0 / 164; a[10][4] = 4496.0 / 1025; a[10][5] = -301.0 / 82;
    a[10][6] = 2133.0 / 4100; a[10][7] = 45.0 / 82; a[10][8] = 45.0 / 164; a[10][9] = 18.0 / 41;
    a[11][0] = 3.0 / 205; a[11][5] = -6.0 / 41; a[11][6] = -3.0 / 205; a[11][7] = -3.0 / 41; a[11][8] = 3.0 / 41;
    a[11][9] = 6.0 / 41;
    a[12][0] = -1777.0 / 4100; a[12][3] = -341.0 / 164; a[12][4] = 4496.0 / 1025; a[12][5] = -289.0 / 82;
    a[12][6] = 2193.0 / 4100; a[12][7] = 51.0 / 82; a[12][8] = 33.0 / 164; a[12][9] = 12.0 / 41; a[12][11] = 1;
    double b[s] = {0, 0, 0, 0, 0, 34.0 / 105, 9.0 / 35, 9.0 / 35, 9.0 / 280, 9.0 / 280, 0, 41.0 / 840, 41.0 / 840, 0};
    double d[s] = {41.0 / 840, 0, 0, 0, 0, 34.0 / 105, 9.0 / 35, 9.0 / 35, 9.0 / 280, 9.0 / 280, 41.0 / 840, 0, 0, 0};
    for (int j = 0; j < s - 1; ++j) a[13][j] = b[j];
    return Table(ARKodeButcherTable_Create(s, 8, 7, c, &a[0][0], b, d));
}

// ---- drivers

void fill_stats_cvode(void* mem, Run& run) {
    long n = 0;
    if (CVodeGetNumSteps(mem, &n) == CV_SUCCESS) run.stats.steps = n;
    long fails = 0, conv = 0;
    CVodeGetNumErrTestFails(mem, &fails);
    CVodeGetNumNonlinSolvConvFails(mem, &conv);
    run.stats.failed_steps = fails + conv;
}

void fill_stats_erk(void* mem, Run& run) {
    long n = 0;
    if (ERKStepGetNumSteps(mem, &n) == ARK_SUCCESS) run.stats.steps = n;
    long fails = 0;
    ERKStepGetNumErrTestFails(mem, &fails);
    run.stats.failed_steps = fails;
}

}  // namespace

void integrate_cvode(bool bdf, Run& run) {
    const int n = run.system.dim;
    Session session(bdf ? "cvode-bdf" : "cvode-adams", run, CVodeGetReturnFlagName);
    CallbackData& data = session.data;
    Checker& check = session.check;
    Context& ctx = session.ctx;
    Vector& y = session.y;

    CvodeMemory mem(SECULAR_SUN_PTR(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx)));
    session.track([&mem] {
        double now = 0;
        CVodeGetCurrentTime(mem.get(), &now);
        return now;
    });
    SECULAR_SUN(CVodeSetErrHandlerFn(mem.get(), error_handler, &data));
    SECULAR_SUN(CVodeInit(mem.get(), rhs_callback, run.t0, y.get()));
    SECULAR_SUN(CVodeSetUserData(mem.get(), &data));
    SECULAR_SUN_STEP_OPTIONS(CVode, mem.get(), run.options);
    SECULAR_SUN(CVodeSetStopTime(mem.get(), run.t_end));

    // Newton iteration with a dense linear solver for both Adams and BDF. The fixed-point
    // iteration, usual for Adams, is not used: in SUNDIALS 6.4.1 an unrecoverable failure
    // of the right-hand side (-1) inside it is retried as a convergence failure, and CVODE
    // creeps towards the failing time with ever smaller steps until mxstep (minutes of
    // work) instead of returning CV_RHSFUNC_FAIL.
    Matrix a(SECULAR_SUN_PTR(SUNDenseMatrix(n, n, ctx)));
    LinearSolver ls(SECULAR_SUN_PTR(SUNLinSol_Dense(y.get(), a.get(), ctx)));
    SECULAR_SUN(CVodeSetLinearSolver(mem.get(), ls.get(), a.get()));
    if (run.system.jacobian) SECULAR_SUN(CVodeSetJacFn(mem.get(), jacobian_callback));

    session.drive([&](double tout, double& tret) { SECULAR_SUN(CVode(mem.get(), tout, y.get(), &tret, CV_NORMAL)); },
                  [&] {
                      fill_stats_cvode(mem.get(), run);
                      if (!run.system.jacobian) {
                          long j = 0;
                          CVodeGetNumJacEvals(mem.get(), &j);
                          run.stats.jacobian_evals = j;
                      }
                  });
}

void integrate_arkode(const std::string& method, Run& run) {
    Session session(method, run, ERKStepGetReturnFlagName);
    CallbackData& data = session.data;
    Checker& check = session.check;
    Context& ctx = session.ctx;
    Vector& y = session.y;

    ErkMemory mem(SECULAR_SUN_PTR(ERKStepCreate(rhs_callback, run.t0, y.get(), ctx)));
    // No ERKStepSetPostprocessStepFn to track the last accepted step: with one, ARKODE
    // re-evaluates f at every step start (one more evaluation per step of an FSAL table).
    session.track([&mem] {
        double now = 0;
        ERKStepGetCurrentTime(mem.get(), &now);
        return now;
    });
    SECULAR_SUN(ERKStepSetErrHandlerFn(mem.get(), error_handler, &data));
    SECULAR_SUN(ERKStepSetUserData(mem.get(), &data));
    SECULAR_SUN_STEP_OPTIONS(ERKStep, mem.get(), run.options);
    if (method == "arkode-rkf78") {
        const Table table(SECULAR_SUN_PTR(fehlberg78_fsal_table().release()));
        SECULAR_SUN(ERKStepSetTable(mem.get(), table.get()));  // ERKStep keeps a copy
    } else if (method == "arkode-dp5") {
        SECULAR_SUN(ERKStepSetTableNum(mem.get(), ARKODE_DORMAND_PRINCE_7_4_5));
    } else if (method == "arkode-fehlberg78-builtin") {
        SECULAR_SUN(ERKStepSetTableNum(mem.get(), ARKODE_FEHLBERG_13_7_8));
    } else if (method == "arkode-verner65-builtin") {
        SECULAR_SUN(ERKStepSetTableNum(mem.get(), ARKODE_VERNER_8_5_6));
    } else {
        throw std::invalid_argument("unknown ARKODE method '" + method + "'");
    }

    // Steps land on the output times (a stop time at each), so samples are step values,
    // not interpolated.
    session.drive(
        [&](double tout, double& tret) {
            SECULAR_SUN(ERKStepSetStopTime(mem.get(), tout));
            SECULAR_SUN(ERKStepEvolve(mem.get(), tout, y.get(), &tret, ARK_NORMAL));
        },
        [&] { fill_stats_erk(mem.get(), run); });
}

}  // namespace secular::numeric::detail
