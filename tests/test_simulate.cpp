// The full equations of a spec at run time (numeric/runtime_rhs.h), the energy of
// conservative systems (numeric/energy.h), and `secular simulate` end to end.
#include "shell.h"
#include "numeric/energy.h"
#include "numeric/integrator.h"
#include "numeric/runtime_rhs.h"
#include "symbolic/spec/spec.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace secular::numeric;
using secular::Spec;

const fs::path source_dir = SECULAR_SOURCE_DIR;

Spec spec_file(const std::string& relative) { return secular::load_spec(source_dir / relative); }

// The spec's right-hand sides evaluated by GiNaC directly, at a state.
std::vector<double> ginac_rhs(const Spec& spec, double eps, const std::map<std::string, double>& parameters, double t,
                              const std::vector<double>& y) {
    GiNaC::exmap m;
    m[spec.small()] = GiNaC::numeric(eps);
    for (const auto& [name, value] : parameters) m[spec.symbols.at(name)] = GiNaC::numeric(value);
    m[spec.time()] = GiNaC::numeric(t);
    std::size_t k = 0;
    for (const auto& c : spec.coordinates) {
        m[spec.symbols.at(c.name)] = GiNaC::numeric(y[k++]);
        m[spec.symbols.at(c.derivative_name)] = GiNaC::numeric(y[k++]);
    }
    std::vector<double> out;
    k = 0;
    for (const auto& c : spec.coordinates) {
        out.push_back(y[2 * k + 1]);
        out.push_back(GiNaC::ex_to<GiNaC::numeric>(c.rhs.subs(m).evalf()).to_double());
        ++k;
    }
    return out;
}

TEST(RuntimeRhs, AgreesWithGiNaCEvaluation) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> u(-0.7, 0.7);
    struct Case {
        std::string file;
        double eps;
        std::map<std::string, double> parameters;
    };
    for (const Case& c : {Case{"derivations/dimer_well.yaml", 0.224, {{"Kt", 0.158}}},
                          Case{"derivations/parametric_duffing.yaml", 0.04, {{"delta1", 0.25}}},
                          Case{"derivations/dimer_sliding.yaml", 0.2, {{"eta", 0.5}, {"kappa3", 0.1}, {"kappa4", 1.0 / 3}}},
                          Case{"tests/specs/textbook/damped_linear.yaml", 0.1, {{"mu", 0.3}}}}) {
        const Spec spec = spec_file(c.file);
        const RuntimeRhs compiled(spec, c.eps, c.parameters);
        RuntimeRhsOptions no_compile;
        no_compile.allow_compile = false;
        const RuntimeRhs evalf(spec, c.eps, c.parameters, no_compile);
        EXPECT_EQ(compiled.backend(), RhsBackend::compiled) << c.file << ": " << compiled.fallback_reason();
        EXPECT_EQ(evalf.backend(), RhsBackend::evalf);
        EXPECT_EQ(compiled.dim(), static_cast<int>(2 * spec.coordinates.size()));
        for (int trial = 0; trial < 5; ++trial) {
            std::vector<double> y(static_cast<std::size_t>(compiled.dim()));
            for (auto& v : y) v = u(random);
            const double t = 10 * u(random);
            const std::vector<double> expected = ginac_rhs(spec, c.eps, c.parameters, t, y);
            std::vector<double> a(y.size()), b(y.size());
            compiled.rhs(t, y.data(), a.data());
            evalf.rhs(t, y.data(), b.data());
            for (std::size_t i = 0; i < y.size(); ++i) {
                EXPECT_NEAR(a[i], expected[i], 1e-14 * (1 + std::abs(expected[i]))) << c.file << " component " << i;
                EXPECT_NEAR(b[i], expected[i], 1e-14 * (1 + std::abs(expected[i]))) << c.file << " component " << i;
            }
            // The Jacobian against centred differences.
            const int n = compiled.dim();
            std::vector<double> jac(static_cast<std::size_t>(n * n));
            compiled.jacobian(t, y.data(), jac.data());
            for (int j = 0; j < n; ++j) {
                std::vector<double> yp = y, ym = y, fp(y.size()), fm(y.size());
                const double h = 1e-6;
                yp[static_cast<std::size_t>(j)] += h;
                ym[static_cast<std::size_t>(j)] -= h;
                compiled.rhs(t, yp.data(), fp.data());
                compiled.rhs(t, ym.data(), fm.data());
                for (int i = 0; i < n; ++i)
                    EXPECT_NEAR(jac[static_cast<std::size_t>(i * n + j)], (fp[static_cast<std::size_t>(i)] - fm[static_cast<std::size_t>(i)]) / (2 * h), 1e-7)
                        << c.file << " d f" << i << "/d y" << j;
            }
        }
        EXPECT_EQ(compiled.autonomous(), c.file.find("parametric") == std::string::npos) << c.file;
    }
}

TEST(RuntimeRhs, NamesAndErrors) {
    const Spec spec = spec_file("derivations/dimer_well.yaml");
    const RuntimeRhs rhs(spec, 0.224, {{"Kt", 0.158}});
    EXPECT_EQ(rhs.state_names(), (std::vector<std::string>{"x", "diff(x,t)", "y", "diff(y,t)"}));
    EXPECT_THROW(RuntimeRhs(spec, 0.224, {}), secular::InputError);
    EXPECT_THROW(RuntimeRhs(spec, 0.224, {{"Kt", 0.1}, {"K", 1.0}}), secular::InputError);
}

TEST(RuntimeRhs, TheEvalfFallbackIntegrates) {
    const Spec spec = spec_file("derivations/dimer_well.yaml");
    RuntimeRhsOptions no_compile;
    no_compile.allow_compile = false;
    const RuntimeRhs slow(spec, 0.224, {{"Kt", 0.158}}, no_compile);
    const RuntimeRhs fast(spec, 0.224, {{"Kt", 0.158}});
    IntegratorOptions o;
    o.rtol = o.atol = 1e-10;
    std::vector<double> a{0, 0.3, 0, 0.3}, b = a;
    integrate(slow.system(), 0, 5, a, o);
    integrate(fast.system(), 0, 5, b, o);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-13);
}

// eq:FuscoExact: E = (x'^2 + y'^2)/2 + 1 - cos x cos y + K y^2 (the paper's U/2; zero at rest).
double dimer_energy(const double* s, double K) {
    return 0.5 * (s[1] * s[1] + s[3] * s[3]) + 1 - std::cos(s[0]) * std::cos(s[2]) + K * s[2] * s[2];
}

TEST(Energy, DimerEnergyIsTheExactOne) {
    const Spec spec = spec_file("derivations/dimer_well.yaml");
    const double eps = 0.224, K = 0.158 * eps * eps;
    const RuntimeRhs rhs(spec, eps, {{"Kt", 0.158}});
    const ConservativeCheck check = check_conservative(rhs);
    EXPECT_TRUE(check.conservative) << check.reason;
    const EnergyFunction energy(rhs);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int trial = 0; trial < 20; ++trial) {
        const std::array<double, 4> s{u(random), u(random), u(random), u(random)};
        EXPECT_NEAR(energy(s.data()), dimer_energy(s.data(), K), 1e-13) << trial;
    }
}

TEST(Energy, DriftAlongTheDimerIsSmall) {
    const Spec spec = spec_file("derivations/dimer_well.yaml");
    const double eps = 0.224;
    const RuntimeRhs rhs(spec, eps, {{"Kt", 0.158}});
    const std::vector<double> y0{0, 2 * eps * std::sqrt(0.52), 0, 2 * eps * std::sqrt(0.48)};
    EnergyMonitor monitor(EnergyFunction(rhs), y0.data());
    IntegratorOptions o;
    o.rtol = o.atol = 1e-12;
    std::vector<double> y = y0;
    integrate(rhs.system(), 0, 2000, y, o, uniform_times(0, 2000, 501), [&](double, const double* s) { monitor.observe(s); });
    EXPECT_EQ(monitor.observations(), 501);
    EXPECT_NEAR(monitor.initial(), 2 * eps * eps, 1e-15);  // all kinetic: (x'^2 + y'^2)/2 = 2 eps^2
    EXPECT_LT(monitor.max_relative_drift(), 1e-9);
    EXPECT_GT(monitor.max_relative_drift(), 0);
}

TEST(Energy, NonConservativeSystemsAreRecognised) {
    const Spec duffing = spec_file("derivations/parametric_duffing.yaml");
    EXPECT_FALSE(check_conservative(RuntimeRhs(duffing, 0.04, {{"delta1", 0.25}})).conservative);
    const Spec damped = spec_file("tests/specs/textbook/damped_linear.yaml");
    const ConservativeCheck c = check_conservative(RuntimeRhs(damped, 0.1, {{"mu", 1.0}}));
    EXPECT_FALSE(c.conservative);
    EXPECT_NE(c.reason.find("velocity"), std::string::npos) << c.reason;
    const Spec circulatory = secular::parse_spec(R"(name: circulatory
time: t
small: eps
equations:
  x: "-x + eps*y"
  y: "-y - eps*x"
expansion:
  x: "eps*x1"
  y: "eps*y1"
timescales: [T0, T1]
leading:
  x1: {oscillator: 1, amplitude: A}
  y1: {oscillator: 1, amplitude: B}
)",
                                                 "circulatory.yaml");
    const ConservativeCheck d = check_conservative(RuntimeRhs(circulatory, 0.1, {}));
    EXPECT_FALSE(d.conservative);
    EXPECT_NE(d.reason.find("gradient"), std::string::npos) << d.reason;
    EXPECT_THROW(EnergyFunction(RuntimeRhs(circulatory, 0.1, {})), std::invalid_argument);
}

// ---- the CLI

struct Result {
    int status = -1;
    std::string out;
    std::string err;
};

Result secular_run(const std::string& args) {
    const fs::path err_file = fs::temp_directory_path() / ("secular_test_simulate_" +
                                                           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".err");
    const std::string command = "cd '" + source_dir.string() + "' && '" + std::string(SECULAR_EXE) + "' " + args + " 2>'" + err_file.string() + "'";
    const secular::test::ShellRun shell = secular::test::run_shell(command);
    Result r;
    r.status = shell.status;
    r.out = shell.out;
    r.err = secular::test::slurp(err_file);
    return r;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(SimulateCli, ParametricDuffingJson) {
    const Result r = secular_run("simulate derivations/parametric_duffing.yaml --t-end 200");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("method"), "dop853");  // the default for small systems
    EXPECT_DOUBLE_EQ(j.at("eps").get<double>(), 0.04);  // the first of certify.eps
    EXPECT_DOUBLE_EQ(j.at("initial").at("u").get<double>(), 2 * std::sqrt(0.04) * 0.00816);
    EXPECT_TRUE(j.at("final").contains("u"));
    EXPECT_TRUE(j.at("final").contains("diff(u,t)"));
    EXPECT_GT(j.at("rhs_evals").get<long>(), 0);
    EXPECT_GT(j.at("steps").get<long>(), 0);
    EXPECT_GE(j.at("wall_s").get<double>(), 0);
    EXPECT_EQ(j.at("conservative"), false);
    // The spec's generated code, compiled at run time: the run takes the flow's own integrator.
    EXPECT_EQ(j.at("rhs_backend"), "compiled");
    EXPECT_EQ(j.at("compiled_code").at("integrator"), "compiled-in dop853");
    // Against the same integration in process.
    const Spec spec = spec_file("derivations/parametric_duffing.yaml");
    const RuntimeRhs rhs(spec, 0.04, {{"delta1", 0.25}});
    std::vector<double> y{2 * std::sqrt(0.04) * 0.00816, 0};
    IntegratorOptions o;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    integrate(rhs.system(), 0, 200, y, o);
    // (the CLI lands steps on its output times, so the step sequences differ)
    EXPECT_NEAR(j.at("final").at("u").get<double>(), y[0], 1e-8);
}

TEST(SimulateCli, DimerWellConservesEnergy) {
    const Result r = secular_run("simulate derivations/dimer_well.yaml --t-end 1000 --rtol 1e-11 --atol 1e-13");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("conservative"), true);
    EXPECT_LT(j.at("energy").at("max_relative_drift").get<double>(), 1e-8);
    EXPECT_NEAR(j.at("initial").at("diff(y,t)").get<double>(), 2 * 0.224 * std::sqrt(0.48), 1e-15);
    EXPECT_DOUBLE_EQ(j.at("rtol").get<double>(), 1e-11);
}

// dop853 reads simulate's output times off its dense output (issue 26): 4001 samples cost
// no step and change no digit of the end state against 2 (landing on each took 4001 steps against 1474).
TEST(SimulateCli, Dop853StepsDoNotDependOnTheSamples) {
    const Result few = secular_run("simulate derivations/dimer_well.yaml --t-end 400 --method dop853 --samples 2");
    const Result many = secular_run("simulate derivations/dimer_well.yaml --t-end 400 --method dop853 --samples 4001");
    ASSERT_EQ(few.status, 0) << few.err;
    ASSERT_EQ(many.status, 0) << many.err;
    const auto a = nlohmann::json::parse(few.out), b = nlohmann::json::parse(many.out);
    EXPECT_EQ(a.at("steps"), b.at("steps"));
    EXPECT_EQ(a.at("final"), b.at("final"));
    EXPECT_LT(b.at("steps").get<long>(), 4000);
    // The energy at the 4001 interpolated states: the integration's level, not the interpolant's.
    EXPECT_EQ(b.at("energy").at("checks"), 4001);
    EXPECT_LT(b.at("energy").at("max_relative_drift").get<double>(), 1e-8);
}

TEST(SimulateCli, OptionsOverrideTheSpec) {
    const Result r = secular_run(
        "simulate derivations/dimer_well.yaml --eps 0.1 --set Kt=0.2 --initial x=0.01 --initial 'diff(y,t)=2*eps*0.5' "
        "--t-end 10 --method cvode-adams");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_DOUBLE_EQ(j.at("eps").get<double>(), 0.1);
    EXPECT_DOUBLE_EQ(j.at("parameters").at("Kt").get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(j.at("initial").at("x").get<double>(), 0.01);
    EXPECT_NEAR(j.at("initial").at("diff(y,t)").get<double>(), 0.1, 1e-15);
    EXPECT_EQ(j.at("method"), "cvode-adams");
    EXPECT_DOUBLE_EQ(j.at("t_end").get<double>(), 10);
}

TEST(SimulateCli, CsvTrajectory) {
    const Result r = secular_run("simulate derivations/dimer_well.yaml --t-end 10 --format csv --samples 11");
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    std::string header, line;
    std::getline(lines, header);
    EXPECT_EQ(header, "t,x,dx_dt,y,dy_dt");  // no commas inside names (design.md)
    int rows = 0;
    std::string last;
    while (std::getline(lines, line)) {
        ++rows;
        last = line;
    }
    EXPECT_EQ(rows, 11);
    EXPECT_EQ(last.rfind("10,", 0), 0u) << last;
    EXPECT_TRUE(contains(r.err, "energy drift")) << r.err;
}

// design.md: "a header that CSV readers take (no unquoted commas in names)". The old header
// t,x,diff(x,t),... split into seven columns over five values in every reader.
TEST(SimulateCli, CsvHeaderIsReadByCsvReaders) {
    if (secular::test::run_shell("python3 -c 'pass' 2>/dev/null").status != 0) GTEST_SKIP() << "python3 is not installed";
    const fs::path csv = fs::temp_directory_path() / "secular_test_simulate_readers.csv";
    const Result r = secular_run("simulate derivations/dimer_well.yaml --t-end 10 --format csv --samples 11 > '" + csv.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string script =
        "import csv, sys\n"
        "path = sys.argv[1]\n"
        "rows = list(csv.reader(open(path, newline='')))\n"
        "assert rows[0] == ['t', 'x', 'dx_dt', 'y', 'dy_dt'], rows[0]\n"
        "assert len(rows) == 12 and all(len(row) == 5 for row in rows), [len(row) for row in rows]\n"
        "float(rows[-1][2])\n"
        "try:\n"
        "    import numpy\n"
        "except ImportError:\n"
        "    print('csv module: ok; numpy is not installed: numpy.genfromtxt(names=True) not checked')\n"
        "    sys.exit(0)\n"
        "a = numpy.genfromtxt(path, delimiter=',', names=True)\n"
        "assert a.dtype.names == ('t', 'x', 'dx_dt', 'y', 'dy_dt'), a.dtype.names\n"
        "assert a.shape == (11,) and not numpy.isnan(a['dy_dt']).any(), a\n"
        "print('csv module: ok; numpy.genfromtxt(names=True): ok')\n";
    const fs::path py = fs::temp_directory_path() / "secular_test_simulate_readers.py";
    std::ofstream(py) << script;
    const secular::test::ShellRun check = secular::test::run_shell("python3 " + secular::test::quoted(py.string()) + " " +
                                                                   secular::test::quoted(csv.string()) + " 2>&1");
    EXPECT_EQ(check.status, 0) << check.out;
    std::cout << check.out;  // says whether numpy took part
}

TEST(SimulateCli, BadInputIsExitTwo) {
    for (const char* args :
         {"simulate derivations/dimer_well.yaml --set K=1", "simulate derivations/dimer_well.yaml --initial z=1",
          "simulate derivations/dimer_well.yaml --initial 'diff(z,t)=1'", "simulate derivations/dimer_well.yaml --method euler",
          "simulate derivations/dimer_well.yaml --set Kt=abc", "simulate derivations/dimer_well.yaml --rtol -1",
          "simulate derivations/no_such.yaml", "simulate tests/specs/textbook/internal_resonance.yaml --set a1=1 --set a2=1"}) {
        const Result r = secular_run(args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.err;
        EXPECT_FALSE(r.err.empty()) << args;
        EXPECT_FALSE(contains(r.err, "internal error")) << args << ": " << r.err;
    }
    const Result unknown = secular_run("simulate derivations/dimer_well.yaml --set K=1");
    EXPECT_TRUE(contains(unknown.err, "unknown parameter 'K'")) << unknown.err;
    EXPECT_TRUE(contains(unknown.err, "Kt")) << unknown.err;
    // Values given are checked as given: NaN is not "not given", inf is no tolerance, and eps = 0
    // is a problem of eps (the reliability reproducer F_simulate_nan_inf_options.sh).
    for (const auto& [args, phrase] : std::vector<std::pair<std::string, std::string>>{
             {"--eps nan", "eps must be a finite positive number"},
             {"--eps 0", "eps must be a finite positive number"},
             {"--t-end nan", "--t-end must be a positive number"},
             {"--rtol inf --atol inf", "--rtol and --atol must be finite positive numbers"}}) {
        const Result r = secular_run("simulate derivations/parametric_duffing.yaml " + args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.out << r.err;
        EXPECT_TRUE(contains(r.err, phrase)) << args << ": " << r.err;
    }
    // A spec without a `certify` section gives no initial state.
    const Result missing = secular_run("simulate tests/specs/textbook/internal_resonance.yaml --set a1=1 --set a2=1 --eps 0.1 --t-end 1");
    EXPECT_TRUE(contains(missing.err, "no initial value for 'x'")) << missing.err;
}

// A final time beyond any integrator's step budget (at least one step a period of the fastest
// oscillation, 5e7 steps) is refused before anything is compiled or integrated: --t-end 1e300
// ran until "too many steps" after minutes. The largest final time that fits is in the message.
TEST(SimulateCli, AFinalTimeBeyondTheStepBudgetIsRefusedAtOnce) {
    for (const char* t_end : {"1e300", "1e9"}) {
        const auto start = std::chrono::steady_clock::now();
        const Result r = secular_run(std::string("simulate derivations/parametric_duffing.yaml --t-end ") + t_end);
        EXPECT_EQ(r.status, 2) << t_end << ": " << r.err;
        EXPECT_EQ(r.err.rfind("--t-end: t_end = ", 0), 0u) << r.err;
        EXPECT_TRUE(contains(r.err, "give a final time of at most 3.14159e+08")) << r.err;
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0 * secular::test::time_scale());
    }
    // Within the budget it is accepted (and integrated: a short run).
    const Result fits = secular_run("simulate derivations/parametric_duffing.yaml --t-end 100");
    EXPECT_EQ(fits.status, 0) << fits.err;
}

// DOP853's stiffness test: a relaxation oscillation (Van der Pol, eps*mu = 1000) is said to be
// stiff, with the time and the method to use instead; an oscillator that is not stiff is not.
TEST(SimulateCli, AStiffSystemIsSaidToBeStiffAndANonStiffOneIsNot) {
    const Result stiff = secular_run("simulate tests/specs/numerics/stiff_van_der_pol.yaml --t-end 10");
    ASSERT_EQ(stiff.status, 0) << stiff.err;
    const auto j = nlohmann::json::parse(stiff.out);
    ASSERT_TRUE(j.contains("stiff_from")) << stiff.out;
    EXPECT_GT(j.at("stiff_from").get<double>(), 0);
    EXPECT_LT(j.at("stiff_from").get<double>(), 10);
    EXPECT_TRUE(contains(stiff.err, "the problem seems stiff from t = ")) << stiff.err;
    EXPECT_TRUE(contains(stiff.err, "--method cvode-bdf")) << stiff.err;
    // The method it names takes far fewer steps, and is not said to be stiff (its test is dop853's).
    const Result bdf = secular_run("simulate tests/specs/numerics/stiff_van_der_pol.yaml --t-end 10 --method cvode-bdf");
    ASSERT_EQ(bdf.status, 0) << bdf.err;
    const auto b = nlohmann::json::parse(bdf.out);
    EXPECT_FALSE(b.contains("stiff_from"));
    EXPECT_LT(10 * b.at("steps").get<long>(), j.at("steps").get<long>());
    // Tens of thousands of dop853 steps on an oscillator that is not stiff: no word of stiffness.
    const Result smooth = secular_run("simulate derivations/parametric_duffing.yaml --t-end 20000");
    ASSERT_EQ(smooth.status, 0) << smooth.err;
    const auto d = nlohmann::json::parse(smooth.out);
    EXPECT_GT(d.at("steps").get<long>(), 10000);
    EXPECT_FALSE(d.contains("stiff_from"));
    EXPECT_FALSE(contains(smooth.err, "stiff")) << smooth.err;
}

// The certification says so too, run by run, and keeps its verdict; a system that is not stiff
// gets no such note.
TEST(SimulateCli, ACertificationOfAStiffSystemSaysWhichRunsAreStiff) {
    const Result stiff = secular_run("certify tests/specs/numerics/stiff_van_der_pol.yaml --eps 0.1,0.05");
    EXPECT_TRUE(stiff.status == 0 || stiff.status == 1) << stiff.err;
    EXPECT_TRUE(contains(stiff.out, "note: the full equations at eps = 0.1 seem stiff from t = ")) << stiff.out;
    EXPECT_TRUE(contains(stiff.out, "note: the full equations at eps = 0.05 seem stiff from t = ")) << stiff.out;
    const Result smooth = secular_run("certify derivations/parametric_duffing.yaml");
    ASSERT_EQ(smooth.status, 0) << smooth.err;
    EXPECT_FALSE(contains(smooth.out, "stiff")) << smooth.out;
}

TEST(SimulateCli, IntegratorFailureIsExitThreeWithTheTime) {
    // u'' = -u + u^3 from u = 2 at rest: beyond the barrier at u = 1, it blows up in finite time.
    const fs::path spec = fs::temp_directory_path() / "secular_test_blowup.yaml";
    std::ofstream(spec) << "name: blowup\ntime: t\nsmall: eps\nequations:\n  u: \"-u + u^3\"\n"
                           "expansion:\n  u: \"sqrt(eps)*(u0 + eps*u1)\"\ntimescales: [T0, T1]\n"
                           "leading:\n  u0: {oscillator: 1, amplitude: A}\n";
    const Result b = secular_run("simulate '" + spec.string() + "' --eps 0.1 --initial u=2 --initial 'diff(u,t)=0' --t-end 10");
    EXPECT_EQ(b.status, 3) << b.err << b.out;
    EXPECT_TRUE(contains(b.err, "integration failed at t = ")) << b.err;
    EXPECT_TRUE(b.out.empty()) << b.out;
}

}  // namespace

namespace {

TEST(SimulateCli, ACopyOfASpecIsCompiledIntoItsOwnLibraryWithTheSameResult) {
    // The same equations in another text (one comment more): another cache key, so its own
    // library, compiled at run time.
    const fs::path copy = fs::temp_directory_path() / "secular_test_simulate_dimer_well_copy.yaml";
    {
        std::ifstream in(source_dir / "derivations/dimer_well.yaml");
        std::ofstream out(copy);
        out << "# a copy\n" << in.rdbuf();
    }
    const Result original = secular_run("simulate derivations/dimer_well.yaml --t-end 1000");
    const Result copied = secular_run("simulate '" + copy.string() + "' --t-end 1000");
    ASSERT_EQ(original.status, 0) << original.err;
    ASSERT_EQ(copied.status, 0) << copied.err;
    const auto a = nlohmann::json::parse(original.out);
    const auto b = nlohmann::json::parse(copied.out);
    EXPECT_EQ(a.at("rhs_backend"), "compiled");
    EXPECT_EQ(b.at("rhs_backend"), "compiled");
    EXPECT_NE(a.at("compiled_code").at("library"), b.at("compiled_code").at("library"));
    // The original comes from the build's cache, generated by another process (GiNaC may order
    // the terms differently): the same equations, to rounding.
    for (const auto& [name, value] : a.at("final").items()) {
        EXPECT_NEAR(value.get<double>(), b.at("final").at(name).get<double>(), 1e-9) << name;
    }
    // Another method goes through integrate() on the generated rhs.
    const Result rkf = secular_run("simulate derivations/dimer_well.yaml --t-end 1000 --method rkf78");
    ASSERT_EQ(rkf.status, 0) << rkf.err;
    const auto r = nlohmann::json::parse(rkf.out);
    EXPECT_EQ(r.at("rhs_backend"), "compiled");
    EXPECT_EQ(r.at("compiled_code").at("integrator"), "through the generated rhs");
    EXPECT_TRUE(r.at("compiled_code").at("from_cache").get<bool>());
    // derivations/ is compiled at build time into the build's cache, searched first.
    EXPECT_TRUE(contains(r.at("compiled_code").at("library").get<std::string>(), "jit-cache")) << r.dump();
}

TEST(SimulateCli, ASpecEditedInPlaceAfterARunIntegratesItsNewEquations) {
    // Issue 13's reproducer: a copy of a shipped spec keeping its name is, at first, the same
    // text as the build's (its library comes from the build's cache); edited in place, the next
    // run must compile and integrate the edited equations, never the library of that name.
    const fs::path dir = fs::temp_directory_path() / ("secular_test_simulate_edited_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    const fs::path copy = dir / "parametric_duffing.yaml";
    fs::copy_file(source_dir / "derivations/parametric_duffing.yaml", copy);
    const std::string args = "simulate '" + copy.string() + "' --initial u=0.1 --t-end 50";
    const Result first = secular_run(args);
    ASSERT_EQ(first.status, 0) << first.err;
    std::string text;
    {
        std::ifstream in(copy);
        std::ostringstream os;
        os << in.rdbuf();
        text = os.str();
    }
    const auto at = text.find("+ u^3");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 5, "- 100*u^3");
    std::ofstream(copy) << text;
    const Result second = secular_run(args);
    unsetenv("XDG_CACHE_HOME");
    ASSERT_EQ(second.status, 0) << second.err;
    const auto a = nlohmann::json::parse(first.out);
    const auto b = nlohmann::json::parse(second.out);
    ASSERT_TRUE(b.contains("compiled_code")) << "the edited spec runs on its own compiled code: " << second.err;
    EXPECT_TRUE(contains(a.at("compiled_code").at("library").get<std::string>(), "jit-cache")) << a.dump();
    EXPECT_FALSE(b.at("compiled_code").at("from_cache").get<bool>()) << b.dump();
    EXPECT_NE(a.at("compiled_code").at("spec_hash"), b.at("compiled_code").at("spec_hash"));
    // -100 u^3 against +u^3 at u(0) = 0.1: another trajectory altogether.
    const double ua = a.at("final").at("u").get<double>();
    const double ub = b.at("final").at("u").get<double>();
    EXPECT_GT(std::abs(ua - ub), 1e-3) << ua << " " << ub;
    fs::remove_all(dir);
}

}  // namespace
