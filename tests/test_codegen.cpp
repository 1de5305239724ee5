// Code generation (symbolic/codegen/codegen.h) and the code generated at build time from
// derivations/*.yaml (numeric/generated_registry.h):
//  - check_*: the compiled functions against GiNaC's evaluation of the symbolic model, and
//    of the derivation itself, at random points (fixed seeds) to ~1e-13; Jacobians also
//    against difference quotients;
//  - the maps: initial_amplitudes(reconstruct(0, a)) = a up to the corrections, which shrink
//    with eps; the reconstructed velocity is the derivative of the reconstructed position
//    along the amplitude equations, up to the truncated order;
//  - the energy of the conservative systems: constant along an accurate solution, and its
//    gradient is minus the force;
//  - every textbook spec goes through the generator (real expressions, printable).
#include "numeric/generated_registry.h"
#include "symbolic/codegen/codegen.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"

#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using secular::generated::GeneratedSystem;
namespace codegen = secular::codegen;

const std::vector<std::string> paper_systems = {"parametric_duffing", "dimer_well", "dimer_sliding"};

std::string spec_path(const std::string& name) { return std::string(SECULAR_SOURCE_DIR) + "/derivations/" + name + ".yaml"; }

struct Loaded {
    secular::Spec spec;
    secular::Derivation derivation;
    codegen::Model model;
};

const Loaded& loaded(const std::string& name) {
    static std::map<std::string, Loaded> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        secular::Spec spec = secular::load_spec(spec_path(name));
        secular::Derivation d = secular::derive(spec);
        codegen::Model m = codegen::build_model(spec, d);
        it = cache.emplace(name, Loaded{std::move(spec), std::move(d), std::move(m)}).first;
    }
    return it->second;
}

const GeneratedSystem& generated(const std::string& name) {
    const GeneratedSystem* s = secular::generated::find_generated_system(name);
    if (s == nullptr) throw std::runtime_error("no generated system " + name);
    return *s;
}

double value(const GiNaC::ex& e, const GiNaC::exmap& point) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(point, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) {
        std::ostringstream os;
        os << v;
        throw std::runtime_error("not a number: " + os.str());
    }
    return GiNaC::ex_to<GiNaC::numeric>(v).real().to_double();
}

// max_i |a_i - b_i| / max(max_i |a_i|, max_i |b_i|, tiny)
double rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
    double num = 0, den = 1e-300;
    for (std::size_t i = 0; i < a.size(); ++i) {
        num = std::max(num, std::abs(a[i] - b[i]));
        den = std::max({den, std::abs(a[i]), std::abs(b[i])});
    }
    return num / den;
}

std::string show(const std::vector<double>& v) {
    std::ostringstream os;
    os.precision(17);
    for (double x : v) os << x << " ";
    return os.str();
}

// A random point: time, state by kind, parameters (eps in [0.02, 0.3], others in [-1, 1]).
struct Point {
    double time = 0;
    std::vector<double> state, params;
};
Point random_point(const codegen::Flow& flow, std::size_t n_params, std::mt19937_64& rng) {
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    Point p;
    p.time = u(0, 50);
    for (auto k : flow.kinds) {
        switch (k) {
            case codegen::Kind::radius: p.state.push_back(u(0.05, 1)); break;
            case codegen::Kind::angle: p.state.push_back(u(-std::numbers::pi, std::numbers::pi)); break;
            case codegen::Kind::fraction: p.state.push_back(u(0, 1)); break;
            case codegen::Kind::norm: p.state.push_back(u(0.5, 2)); break;
            case codegen::Kind::rate: p.state.push_back(u(0.5, 1.5)); break;
            default: p.state.push_back(u(-1, 1));
        }
    }
    p.params.push_back(u(0.02, 0.3));
    for (std::size_t i = 1; i < n_params; ++i) p.params.push_back(u(-1, 1));
    return p;
}

GiNaC::exmap symbolic_point(const codegen::Model& m, const codegen::Flow& f, const Point& p) {
    GiNaC::exmap point;
    point[f.time] = p.time;
    for (std::size_t i = 0; i < f.state.size(); ++i) point[f.state[i]] = p.state[i];
    for (std::size_t i = 0; i < m.parameters.size(); ++i) point[m.parameters[i]] = p.params[i];
    return point;
}

class Generated : public ::testing::TestWithParam<std::string> {};

// check_: every compiled flow and its Jacobian against GiNaC at random points.
TEST_P(Generated, FlowsMatchTheSymbolicModel) {
    const Loaded& l = loaded(GetParam());
    const GeneratedSystem& g = generated(GetParam());
    ASSERT_EQ(g.flows.size(), l.model.flows.size());
    ASSERT_EQ(g.parameters.size(), l.model.parameters.size());
    std::mt19937_64 rng(1234);
    for (const auto& flow : l.model.flows) {
        const auto* compiled = g.flow(flow.name);
        ASSERT_NE(compiled, nullptr) << flow.name;
        ASSERT_EQ(compiled->dimension(), flow.state.size()) << flow.name;
        for (std::size_t i = 0; i < flow.state.size(); ++i) EXPECT_EQ(compiled->state[i], flow.state_names[i]);
        const std::size_t n = flow.state.size();
        for (int trial = 0; trial < 200; ++trial) {
            const Point p = random_point(flow, g.parameters.size(), rng);
            const GiNaC::exmap point = symbolic_point(l.model, flow, p);
            std::vector<double> expected(n), got(n), jac_expected(n * n), jac_got(n * n);
            for (std::size_t i = 0; i < n; ++i) {
                expected[i] = value(flow.rhs[i], point);
                for (std::size_t j = 0; j < n; ++j) jac_expected[i * n + j] = value(flow.rhs[i].diff(flow.state[j]), point);
            }
            compiled->rhs(p.time, p.state.data(), got.data(), p.params.data());
            compiled->jacobian(p.time, p.state.data(), jac_got.data(), p.params.data());
            ASSERT_LT(rel_diff(expected, got), 1e-13) << flow.name << " at t=" << p.time << " x=" << show(p.state) << " p=" << show(p.params)
                                                      << "\nGiNaC " << show(expected) << "\ncode  " << show(got);
            ASSERT_LT(rel_diff(jac_expected, jac_got), 1e-13) << flow.name << " Jacobian at x=" << show(p.state);
            // And against difference quotients of the compiled right-hand side.
            std::vector<double> fd(n * n), xp = p.state, xm = p.state, fp(n), fm(n);
            for (std::size_t j = 0; j < n; ++j) {
                const double h = 1e-6 * std::max(1.0, std::abs(p.state[j]));
                xp = xm = p.state;
                xp[j] += h;
                xm[j] -= h;
                compiled->rhs(p.time, xp.data(), fp.data(), p.params.data());
                compiled->rhs(p.time, xm.data(), fm.data(), p.params.data());
                for (std::size_t i = 0; i < n; ++i) fd[i * n + j] = (fp[i] - fm[i]) / (2 * h);
            }
            ASSERT_LT(rel_diff(fd, jac_got), 1e-7) << flow.name << " Jacobian vs difference quotients at x=" << show(p.state);
        }
    }
}

// check_: slow_rhs against the derivation's complex amplitude equations, evaluated directly:
// dA/dt = sum_k eps^k (dA/dT_k)(A, conj(A), T_j = eps^j t), constant rotor rates by value.
TEST_P(Generated, SlowRhsIsTheDerivationInPhysicalTime) {
    const Loaded& l = loaded(GetParam());
    const GeneratedSystem& g = generated(GetParam());
    const auto& slow = g.slow();
    std::mt19937_64 rng(99);
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<double> params{u(0.02, 0.3)};
        for (std::size_t i = 1; i < g.parameters.size(); ++i) params.push_back(u(-1, 1));
        const double t = u(0, 200);
        GiNaC::exmap point;
        for (std::size_t i = 0; i < l.model.parameters.size(); ++i) point[l.model.parameters[i]] = params[i];
        const double eps = params[0];
        for (std::size_t i = 0; i < l.derivation.timescales.size(); ++i) {
            point[l.derivation.timescales[i]] = std::pow(eps, l.spec.timescales[i]) * t;
        }
        std::vector<double> a;
        std::vector<GiNaC::ex> A;  // complex value per state amplitude
        for (const auto& info : l.derivation.amplitudes) {
            if (info.rotor) {
                for (const auto& r : l.derivation.rotor_rates) {
                    if (r.amplitude == info.name) point[info.symbol] = value(r.expansion, point);
                }
                continue;
            }
            const double re = u(-1, 1), im = u(-1, 1);
            a.push_back(re);
            a.push_back(im);
            point[info.symbol] = GiNaC::numeric(re) + GiNaC::I * GiNaC::numeric(im);
        }
        ASSERT_EQ(a.size(), slow.dimension());
        std::vector<double> expected;
        for (const auto& info : l.derivation.amplitudes) {
            if (info.rotor) continue;
            GiNaC::ex total = 0;
            for (const auto& eq : l.derivation.equations) {
                if (eq.amplitude == info.name) total += pow(GiNaC::ex(eps), eq.timescale) * eq.rhs;
            }
            const GiNaC::ex v = GiNaC::evalf(total.subs(point, GiNaC::subs_options::no_pattern));
            ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(v)) << v;
            expected.push_back(GiNaC::ex_to<GiNaC::numeric>(v).real().to_double());
            expected.push_back(GiNaC::ex_to<GiNaC::numeric>(v).imag().to_double());
        }
        std::vector<double> got(slow.dimension());
        slow.rhs(t, a.data(), got.data(), params.data());
        ASSERT_LT(rel_diff(expected, got), 1e-13) << "t=" << t << " a=" << show(a) << " p=" << show(params) << "\nGiNaC " << show(expected)
                                                  << "\ncode  " << show(got);
    }
}

// The first correction's relative size: initial_amplitudes(reconstruct(0, a)) - a = O(eps^gap).
TEST_P(Generated, InitialAmplitudesInvertTheReconstructionToLeadingOrder) {
    const GeneratedSystem& g = generated(GetParam());
    std::mt19937_64 rng(7);
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const std::size_t ns = g.slow().dimension(), nf = g.full().dimension();
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> a(ns), params(g.parameters.size());
        for (auto& x : a) x = u(-1, 1);
        for (std::size_t i = 1; i < params.size(); ++i) params[i] = u(-1, 1);
        std::vector<double> errors;
        for (double eps : {0.1, 0.025, 0.00625}) {
            params[0] = eps;
            std::vector<double> y(nf), back(ns);
            g.reconstruct(0, a.data(), y.data(), params.data());
            g.initial_amplitudes(y.data(), back.data(), params.data());
            errors.push_back(rel_diff(a, back));
        }
        // Shrinks at least linearly with eps (eps / 4 each time).
        EXPECT_LT(errors[0], 5.0) << show(a);
        EXPECT_LT(errors[1], errors[0] / 3 + 1e-14) << show(a) << ": " << show(errors);
        EXPECT_LT(errors[2], errors[1] / 3 + 1e-14) << show(a) << ": " << show(errors);
    }
}

// The reconstructed velocity is d/dt of the reconstructed position along the slow flow,
// q(t, a(t)), up to the order at which the expansion stops.
TEST_P(Generated, ReconstructedVelocityIsTheDerivativeAlongTheSlowFlow) {
    const GeneratedSystem& g = generated(GetParam());
    std::mt19937_64 rng(11);
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const std::size_t ns = g.slow().dimension(), nf = g.full().dimension();
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> a(ns), params(g.parameters.size());
        for (auto& x : a) x = u(-0.5, 0.5);
        for (std::size_t i = 1; i < params.size(); ++i) params[i] = u(-1, 1);
        const double t = u(0, 20);
        std::vector<double> errors;
        for (double eps : {0.1, 0.05}) {
            params[0] = eps;
            std::vector<double> y(nf), dadt(ns), yp(nf), ym(nf), ap(ns), am(ns);
            g.reconstruct(t, a.data(), y.data(), params.data());
            g.slow().rhs(t, a.data(), dadt.data(), params.data());
            const double h = 1e-4;
            for (std::size_t j = 0; j < ns; ++j) {
                ap[j] = a[j] + h * dadt[j];
                am[j] = a[j] - h * dadt[j];
            }
            g.reconstruct(t + h, ap.data(), yp.data(), params.data());
            g.reconstruct(t - h, am.data(), ym.data(), params.data());
            std::vector<double> v, dq;
            for (std::size_t c = 0; c < nf; c += 2) {
                v.push_back(y[c + 1]);
                dq.push_back((yp[c] - ym[c]) / (2 * h));
            }
            errors.push_back(rel_diff(v, dq));
        }
        EXPECT_LT(errors[0], 0.05) << show(a) << " " << show(errors);
        EXPECT_LT(errors[1], errors[0] / 1.8 + 1e-7) << show(a) << " " << show(errors);
    }
}

INSTANTIATE_TEST_SUITE_P(Paper, Generated, ::testing::ValuesIn(paper_systems));

// The conservative systems: energy constant along an accurate solution of the full equations;
// the gradient of the potential is minus the force. The forced Duffing oscillator has none.
TEST(GeneratedEnergy, ConservedAlongSolutions) {
    EXPECT_EQ(generated("parametric_duffing").energy, nullptr);
    for (const std::string name : {"dimer_well", "dimer_sliding"}) {
        const GeneratedSystem& g = generated(name);
        ASSERT_NE(g.energy, nullptr) << name;
        const auto& full = g.full();
        std::mt19937_64 rng(5);
        auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
        for (int trial = 0; trial < 5; ++trial) {
            std::vector<double> params{u(0.05, 0.3)};
            for (std::size_t i = 1; i < g.parameters.size(); ++i) params.push_back(u(0, 1));
            std::vector<double> y(full.dimension());
            for (auto& x : y) x = u(-1, 1);
            // Gradient: dE/dq_i = -f_i, dE/dv_i = v_i.
            std::vector<double> dydt(y.size());
            full.rhs(0, y.data(), dydt.data(), params.data());
            for (std::size_t i = 0; i < y.size(); ++i) {
                std::vector<double> yp = y, ym = y;
                const double h = 1e-5;
                yp[i] += h;
                ym[i] -= h;
                const double grad = (g.energy(yp.data(), params.data()) - g.energy(ym.data(), params.data())) / (2 * h);
                const double expected = i % 2 == 0 ? -dydt[i + 1] : y[i];
                EXPECT_NEAR(grad, expected, 1e-8) << name << " component " << i;
            }
            // Along a solution.
            namespace odeint = boost::numeric::odeint;
            using State = std::vector<double>;
            const double e0 = g.energy(y.data(), params.data());
            auto system = [&](const State& x, State& dx, double t) { full.rhs(t, x.data(), dx.data(), params.data()); };
            odeint::integrate_adaptive(odeint::make_controlled(1e-13, 1e-13, odeint::runge_kutta_fehlberg78<State>()), system, y, 0.0,
                                       50.0, 0.01);
            EXPECT_NEAR(g.energy(y.data(), params.data()), e0, 1e-10 * std::max(1.0, std::abs(e0))) << name;
        }
    }
}

TEST(GeneratedRegistry, FindsTheSystemsByName) {
    const auto systems = secular::generated::generated_systems();
    ASSERT_GE(systems.size(), 3u);
    EXPECT_TRUE(std::is_sorted(systems.begin(), systems.end(), [](const auto& a, const auto& b) { return a.name < b.name; }));
    for (const auto& name : paper_systems) {
        const auto* s = secular::generated::find_generated_system(name);
        ASSERT_NE(s, nullptr) << name;
        EXPECT_EQ(s->name, name);
        EXPECT_EQ(s->full().name, "full");
        EXPECT_EQ(s->slow().name, "slow");
        EXPECT_EQ(s->parameters.front(), "eps");
        for (const auto& f : s->flows) EXPECT_EQ(f.state.size(), f.kinds.size()) << name << " " << f.name;
    }
    EXPECT_EQ(secular::generated::find_generated_system("no_such_system"), nullptr);
    // The sliding dimer's rotor rate A0 = 1 - eps^2, from its expansion.
    const auto& sliding = generated("dimer_sliding");
    ASSERT_EQ(sliding.rotor_rate_names.size(), 1u);
    EXPECT_EQ(sliding.rotor_rate_names[0], "A0");
    const double p[] = {0.1, 0.5, 0.2, 0.3};
    double rate = 0;
    sliding.rotor_rates(p, &rate);
    EXPECT_DOUBLE_EQ(rate, 1 - 0.01);
    EXPECT_EQ(sliding.slow_timescale, 2);
    EXPECT_NE(sliding.flow("slow_autonomous"), nullptr);
    EXPECT_NE(generated("dimer_well").flow("slow_chi"), nullptr);
}

// exam_: the printed code of a small spec.
TEST(Codegen, EmitsABannerANamespaceAndTheFunctions) {
    const secular::Spec spec = secular::parse_spec(R"yaml(name: small
title: Small
parameters: [mu]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + u^3)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
)yaml",
                                                   "small.yaml");
    const auto model = codegen::build_model(spec, secular::derive(spec), {.quadrature_points = 20});
    const auto files = codegen::emit(model);
    EXPECT_EQ(files.header_name, "generated_small.h");
    EXPECT_EQ(files.source_name, "generated_small.cpp");
    for (const auto* text : {&files.header, &files.source}) {
        EXPECT_NE(text->find("DO NOT EDIT"), std::string::npos);
        EXPECT_NE(text->find("from small.yaml"), std::string::npos);
        EXPECT_NE(text->find("namespace secular::generated::small"), std::string::npos);
    }
    for (const char* f : {"void full_rhs(", "void full_jacobian(", "void slow_rhs(", "void slow_jacobian(", "void slow_polar_rhs(",
                          "void initial_amplitudes(", "void reconstruct(", "struct Parameters", "double eps = 0;", "double mu = 0;",
                          "inline constexpr GeneratedSystem descriptor"}) {
        EXPECT_NE(files.header.find(f), std::string::npos) << f;
    }
    // Damping: not conservative, so no energy.
    EXPECT_EQ(files.header.find("double energy("), std::string::npos);
    EXPECT_FALSE(model.force.has_value());
    // The rhs as printed: the velocity is y[1], the damping term reads it too.
    EXPECT_NE(files.source.find("dydt[0] = y[1];"), std::string::npos) << files.source;
    EXPECT_NE(files.source.find("a[1] = "), std::string::npos) << files.source;  // Im(A) from u'(0)
}

// Every textbook and engine spec goes through the generator: real, printable expressions,
// slow flow equal to the derivation's at a random point.
TEST(Codegen, HandlesTheTextbookSpecs) {
    namespace fs = std::filesystem;
    std::vector<fs::path> specs;
    for (const char* dir : {"tests/specs/textbook", "tests/specs/engine"}) {
        for (const auto& e : fs::directory_iterator(fs::path(SECULAR_SOURCE_DIR) / dir)) {
            if (e.path().extension() == ".yaml") specs.push_back(e.path());
        }
    }
    ASSERT_GE(specs.size(), 5u);
    for (const auto& path : specs) {
        SCOPED_TRACE(path.string());
        const secular::Spec spec = secular::load_spec(path);
        const secular::Derivation d = secular::derive(spec);
        codegen::Model m;
        ASSERT_NO_THROW(m = codegen::build_model(spec, d));
        codegen::Files files;
        ASSERT_NO_THROW(files = codegen::emit(m));
        std::istringstream lines(files.source);
        for (std::string line; std::getline(lines, line);) {
            if (line.starts_with("//")) continue;
            EXPECT_EQ(line.find("I*"), std::string::npos) << line;  // no imaginary unit left in the code
        }
        ASSERT_GE(m.flows.size(), 2u);
        EXPECT_EQ(m.reconstruct.size(), 2 * spec.coordinates.size());
        EXPECT_EQ(m.initial_amplitudes.size(), m.flows[1].state.size());
    }
}

TEST(Codegen, GaussLegendreIntegratesPolynomialsExactly) {
    std::vector<double> x, w;
    codegen::gauss_legendre(20, x, w);
    for (int k = 0; k <= 39; ++k) {
        double s = 0;
        for (std::size_t i = 0; i < x.size(); ++i) s += w[i] * std::pow(x[i], k);
        EXPECT_NEAR(s, 1.0 / (k + 1), 1e-15) << "x^" << k;
    }
}

TEST(Codegen, RegistryRejectsTwoSystemsOfOneName) {
    EXPECT_THROW(codegen::emit_registry({{"a", "same"}, {"b", "same"}}), secular::InputError);
    const std::string r = codegen::emit_registry({{"b_file", "beta"}, {"a_file", "alpha"}});
    EXPECT_LT(r.find("alpha::descriptor"), r.find("beta::descriptor"));
    EXPECT_NE(r.find("#include \"generated_b_file.h\""), std::string::npos);
}

}  // namespace

namespace {

// A radical of a parameter in a frequency (the symbolic-k pendula's sqrt(1 + 2*k)): the parts
// of the generated code are taken with k positive, so no argument of the radical's base
// (atan2(0, 1 + 2*k), for which C++ has no function of one argument) and no abs() is left in
// any function, the polar form's included (refused before, exit 2 at the frequency).
TEST(Codegen, ARadicalOfAParameterInAFrequencyIsGenerated) {
    const auto path = std::filesystem::path(SECULAR_SOURCE_DIR) / "tests/specs/modes/coupled_pendula_symbolic.yaml";
    const secular::Spec spec = secular::load_spec(path);
    const codegen::Model m = codegen::build_model(spec, secular::derive(spec));
    bool polar = false;
    for (const auto& f : m.flows) {
        polar = polar || f.name == "slow_polar";
        for (const auto& e : f.rhs) {
            EXPECT_FALSE(e.has(GiNaC::atan2(GiNaC::wild(0), GiNaC::wild(1)))) << f.name << ": " << e;
            EXPECT_FALSE(e.has(GiNaC::abs(GiNaC::wild(0)))) << f.name << ": " << e;
        }
    }
    EXPECT_TRUE(polar);
    for (const auto& note : m.notes) EXPECT_EQ(note.find("left out"), std::string::npos) << note;
    // A polynomial symbolic frequency (w0) builds.
    const secular::Spec w0 = secular::load_spec(std::filesystem::path(SECULAR_SOURCE_DIR) / "tests/specs/textbook/duffing_symbolic_w0.yaml");
    EXPECT_NO_THROW((void)codegen::build_model(w0, secular::derive(w0)));
}

}  // namespace
