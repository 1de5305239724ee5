// Certification that judges what it claims (issue 21, N11, N12): the verdict reads the error of
// the whole reconstruction, its phase included, bounds its size, and takes eps only where an
// expansion can be asymptotic. Wrong slow flows stated with --amplitude-equations (the sign of
// Duffing's flipped, van der Pol's frequency off by eps/2, a coefficient off by 3 %) are not
// certified; the same equations as derived, stated in a file, still are.
#include "numeric/certify.h"
#include "study/certification.h"
#include "study/study.h"
#include "symbolic/engine/stated_equations.h"

#include "shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace {

const std::string source_dir = SECULAR_SOURCE_DIR;
const std::string textbook = source_dir + "/tests/specs/textbook/";
const std::string trust = source_dir + "/tests/specs/trust/";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string notes_of(const secular::numeric::CertifyResult& r) { return testing::PrintToString(r.notes); }

// ---------------------------------------------------------------------------------------
// The rules on constructed runs (numeric::assess).

std::vector<secular::numeric::CertifyRun> runs(const std::vector<double>& eps, double scale, double order, double phase_scale, double phase_order) {
    std::vector<secular::numeric::CertifyRun> out;
    for (const double e : eps) {
        secular::numeric::CertifyRun r;
        r.eps = e;
        r.error = scale * std::pow(e, order);
        r.phase_error = phase_scale * std::pow(e, phase_order);
        r.amplitude_max = 1;
        r.t_peak = 0;
        r.t_end = 100 / e;
        r.peak_ratio = 1;
        out.push_back(r);
    }
    return out;
}

secular::numeric::CertifyCriteria expecting(double order) {
    secular::numeric::CertifyCriteria c;
    c.expected_order = order;
    c.amplitude_power = 0;
    return c;
}

TEST(TrustCertifyVerdict, AModulusAtTheNextOrderDoesNotCoverAPhaseThatDoesNotFall) {
    // N11's van der Pol: modulus order 2, the phase error 2.0 at every eps.
    const auto r = secular::numeric::assess(runs({0.1, 0.05, 0.025}, 0.5, 2, 2.0, 0), expecting(1));
    EXPECT_EQ(r.verdict, secular::numeric::Certification::not_certified) << notes_of(r);
    EXPECT_TRUE(contains(notes_of(r), "get the phase (a frequency) wrong")) << notes_of(r);
    EXPECT_FALSE(contains(notes_of(r), "vanishes")) << notes_of(r);
}

TEST(TrustCertifyVerdict, ALeadingTermSaidToVanishMustShowTheNextOrder) {
    // Both errors above the expected order 1: at the next order (2) the note says the leading
    // term vanishes; short of it (1.5) it says no such thing.
    const auto next = secular::numeric::assess(runs({0.1, 0.05, 0.025}, 0.1, 2, 0.1, 2), expecting(1));
    EXPECT_EQ(next.verdict, secular::numeric::Certification::certified) << notes_of(next);
    EXPECT_TRUE(contains(notes_of(next), "the leading error term vanishes for this system")) << notes_of(next);
    const auto between = secular::numeric::assess(runs({0.1, 0.05, 0.025}, 0.1, 1.5, 0.1, 1.5), expecting(1));
    EXPECT_EQ(between.verdict, secular::numeric::Certification::certified) << notes_of(between);
    EXPECT_FALSE(contains(notes_of(between), "vanishes")) << notes_of(between);
    EXPECT_TRUE(contains(notes_of(between), "short of the next order")) << notes_of(between);
}

TEST(TrustCertifyVerdict, LargeErrorsDoNotCertifyWhateverTheirSlope) {
    // N12: forced Duffing at eps = 0.95, 0.9, 0.85, errors 0.36 .. 0.33, order 0.83 (within
    // 0.35 of 1). The same slope on errors 100 times smaller certifies.
    const auto large = secular::numeric::assess(runs({0.4, 0.35, 0.3}, 0.6, 0.83, 0.65, 0.83), expecting(1));
    EXPECT_EQ(large.verdict, secular::numeric::Certification::not_certified) << notes_of(large);
    EXPECT_FALSE(large.errors_small);
    EXPECT_NEAR(large.largest_error, 0.65 * std::pow(0.4, 0.83), 1e-12);
    EXPECT_TRUE(contains(notes_of(large), "above the tolerance 0.1")) << notes_of(large);
    const auto small = secular::numeric::assess(runs({0.4, 0.35, 0.3}, 0.006, 0.83, 0.0065, 0.83), expecting(1));
    EXPECT_EQ(small.verdict, secular::numeric::Certification::certified) << notes_of(small);
    // The bound is the criteria's: a spec that sets it loose passes the large errors.
    auto loose = expecting(1);
    loose.max_error = 0.5;
    EXPECT_EQ(secular::numeric::assess(runs({0.4, 0.35, 0.3}, 0.6, 0.83, 0.65, 0.83), loose).verdict, secular::numeric::Certification::certified);
}

TEST(TrustCertifyVerdict, EachPairOfNeighbouringEpsMustFallAtTheOrder) {
    // A fit within the tolerance made of a flat first pair (not yet asymptotic) and a steep second.
    auto r = runs({0.1, 0.05, 0.025}, 0.01, 1, 0.01, 1);
    r[1].phase_error = r[0].phase_error * 0.8;  // order 0.32 from 0.1 to 0.05
    r[2].phase_error = r[1].phase_error / 8;    // order 3 from 0.05 to 0.025
    const auto out = secular::numeric::assess(r, expecting(1));
    ASSERT_EQ(out.phase_local_orders.size(), 2u);
    EXPECT_GT(out.phase_fitted_order, 0.65);
    EXPECT_EQ(out.verdict, secular::numeric::Certification::not_certified) << notes_of(out);
    EXPECT_TRUE(contains(notes_of(out), "between eps = 0.1 and 0.05")) << notes_of(out);
}

// ---------------------------------------------------------------------------------------
// Stated amplitude equations against the full equations (study/certification.h).

secular::CertifyOutcome certify_stated(const std::string& spec, const std::string& stated) {
    const auto study = secular::Study::load(textbook + spec + ".yaml");
    secular::CertifyOptions options;
    if (!stated.empty()) options.amplitude_equations = trust + stated + ".yaml";
    return secular::certify(study, options);
}

struct Case {
    const char* spec;
    const char* stated;
    bool certified;
};

TEST(TrustCertifyStated, WrongSlowFlowsAreNotCertifiedTheDerivedOnesStatedAre) {
    for (const Case& c : {Case{"duffing_second_order", "duffing_second_order_derived", true},
                          Case{"duffing_second_order", "duffing_second_order_sign_flipped", false},
                          Case{"duffing_second_order", "duffing_second_order_coefficient_3_percent", false},
                          Case{"van_der_pol", "van_der_pol_derived", true},
                          Case{"van_der_pol", "van_der_pol_frequency_shift", false},
                          Case{"van_der_pol", "van_der_pol_coefficient_3_percent", false}}) {
        const auto o = certify_stated(c.spec, c.stated);
        const auto& r = o.result;
        EXPECT_EQ(r.verdict == secular::numeric::Certification::certified, c.certified)
            << c.stated << ": fitted " << r.fitted_order << ", with the phase " << r.phase_fitted_order << ", largest " << r.largest_error << " "
            << notes_of(r);
        EXPECT_EQ(o.json.at("amplitude_equations").at("source"), "stated") << c.stated;
    }
}

TEST(TrustCertifyStated, TheStatedEquationsOfTheDerivedFlowGiveTheDerivedErrors) {
    // The same equations through the same generated path: the same numbers, in a cache folder
    // of their own (the stated code is keyed and stamped by its own text).
    const auto derived = certify_stated("duffing_second_order", "");
    const auto stated = certify_stated("duffing_second_order", "duffing_second_order_derived");
    ASSERT_EQ(derived.result.runs.size(), stated.result.runs.size());
    for (std::size_t i = 0; i < derived.result.runs.size(); ++i) {
        EXPECT_NEAR(stated.result.runs[i].phase_error, derived.result.runs[i].phase_error, 1e-9 * derived.result.runs[i].phase_error + 1e-15);
    }
    EXPECT_NE(derived.json.at("compiled_code").at("library"), stated.json.at("compiled_code").at("library"));
    EXPECT_EQ(derived.json.at("amplitude_equations").at("source"), "derived");
}

TEST(TrustCertifyStated, TheNaturalFormReadsAsTheDerivedEquation) {
    // Nayfeh and Mook's 2 I (A' + mu A) + 3 alpha |A|^2 A - k/2 exp(I sigma T1) = 0 is the derived
    // dA/dT1, term for term (certifying it would compile the same code again).
    const auto study = secular::Study::load(textbook + "forced_duffing.yaml");
    const auto stated = secular::load_stated_equations(trust + "forced_duffing_derived.yaml", study.spec(), study.derivation());
    ASSERT_EQ(stated.stated.size(), 1u);
    const auto* derived = study.derivation().equation("A", 1);
    ASSERT_NE(derived, nullptr);
    EXPECT_TRUE((stated.stated.front().rhs - derived->rhs).expand().is_zero()) << stated.stated.front().rhs << " against " << derived->rhs;
    EXPECT_EQ(stated.derivation.equations.size(), study.derivation().equations.size());
}

// A stated file's mistakes: InputError at the file and line.
TEST(TrustCertifyStated, MistakesInTheFileAreNamedByLine) {
    const auto study = secular::Study::load(textbook + "duffing_second_order.yaml");
    const auto& spec = study.spec();
    const auto& d = study.derivation();
    const std::pair<const char*, const char*> cases[] = {
        {"amplitude_equations:\n  - \"diff(A,T1) = 3/2*I*A^2*conjugate(A)*omega\"\n", "f.yaml:2:5: unknown name 'omega'"},
        {"amplitude_equations:\n  - \"diff(B,T1) = 0\"\n", "f.yaml:2:5: 'B' is not an amplitude"},
        {"amplitude_equations:\n  - \"diff(A,T3) = 0\"\n", "f.yaml:2:5: 'T3' is not a slow time scale of the spec (T1, T2)"},
        {"amplitude_equations:\n  - \"diff(A,T1) = A\"\n  - \"diff(A,T1) = 0\"\n", "f.yaml:3:5: a second equation for dA/dT1"},
        {"amplitude_equations:\n  - \"diff(A,T1) + diff(A,T2) = 0\"\n", "f.yaml:2:5: an amplitude equation holds exactly one"},
        {"amplitude_equations:\n  - \"diff(conjugate(A),T1) = 0\"\n", "f.yaml:2:5: state the equation of the amplitude"},
        {"amplitude_equations:\n  - \"diff(A,T1)^2 = A\"\n", "f.yaml:2:5: the equation must be linear"},
        {"amplitude_equations:\n  - \"A*diff(A,T1) = A\"\n", "f.yaml:2:5: the factor of diff(A,T1) must not hold an amplitude"},
        {"amplitude_equations:\n  - \"diff(A,T1) = A*T0\"\n", "f.yaml:2:5: 'T0' in 'A*T0': the slow flow cannot depend on the fast time"},
        {"amplitude_equations:\n  - \"diff(A,T1) < A\"\n", "f.yaml:2:5: expected an equation"},
        {"amplitude_equations:\n  - \"diff(A,T1) = abs(A)*A\"\n", "f.yaml:2:5: abs() of an amplitude"},
        {"amplitude_equations: []\n", "f.yaml:1:1: amplitude_equations is empty"},
        {"equations: []\n", "f.yaml:1:1: unknown key"},
        {"amplitude_equations:\n  - [1, 2]\n", "f.yaml:2:5: each amplitude equation is a string"},
    };
    for (const auto& [text, expected] : cases) {
        try {
            (void)secular::parse_stated_equations(text, "f.yaml", spec, d);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const secular::InputError& e) {
            EXPECT_TRUE(contains(e.what(), expected)) << expected << " not in: " << e.what();
        }
    }
}

// ---------------------------------------------------------------------------------------
// The command line: --amplitude-equations, --tolerance, the eps rule, the JSON.

using secular::test::quoted;
using secular::test::run_shell;

secular::test::ShellRun secular_cli(const std::string& args, const std::string& err_file) {
    return run_shell("cd " + quoted(source_dir) + " && " + quoted(SECULAR_EXE) + " " + args + " 2>" + quoted(err_file));
}

TEST(TrustCertifyCli, EpsTooLargeIsRefusedAndLargeErrorsAreNotCertified) {
    const std::string err = testing::TempDir() + "trust_certify_err.txt";
    // N12: eps 0.95 .. 0.85 certified before; now refused at --eps (exit 2), as Python's eps.
    const auto refused = secular_cli("certify tests/specs/textbook/forced_duffing.yaml --eps 0.95,0.9,0.85 --strict", err);
    EXPECT_EQ(refused.status, 2) << secular::test::slurp(err);
    EXPECT_TRUE(contains(secular::test::slurp(err), "--eps: eps must be a number in (0, 0.5], got 0.95")) << secular::test::slurp(err);
    // Within (0, 0.5] but errors of 17-21 %: not certified (exit 1 with --strict); the JSON says why.
    const std::string json = testing::TempDir() + "trust_certify.json";
    const auto large = secular_cli("certify tests/specs/textbook/forced_duffing_hysteresis.yaml --eps 0.5,0.45,0.4 --strict --json " + quoted(json), err);
    EXPECT_EQ(large.status, 1) << large.out << secular::test::slurp(err);
    EXPECT_TRUE(contains(large.out, "above the tolerance 0.1")) << large.out;
    const auto j = nlohmann::json::parse(secular::test::slurp(json));
    EXPECT_EQ(j.at("verdict"), "not certified");
    EXPECT_DOUBLE_EQ(j.at("tolerance").get<double>(), 0.1);
    EXPECT_GT(j.at("max_error").get<double>(), 0.1);
    EXPECT_FALSE(j.at("errors_small").get<bool>());
    for (const char* key : {"runs", "expected_order", "fitted_order", "phase_fitted_order", "phase_local_orders", "order_tolerance"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    // --tolerance is checked as the spec's: a number in (0, 1].
    const auto bad = secular_cli("certify tests/specs/textbook/forced_duffing.yaml --tolerance 0", err);
    EXPECT_EQ(bad.status, 2) << secular::test::slurp(err);
    EXPECT_TRUE(contains(secular::test::slurp(err), "--tolerance: ")) << secular::test::slurp(err);
}

TEST(TrustCertifyCli, StatedEquationsFromTheCommandLine) {
    const std::string err = testing::TempDir() + "trust_certify_err.txt";
    // N11's Duffing: the sign-flipped slow flow, certified before (exit 0 with --strict).
    const auto flipped = secular_cli("certify tests/specs/textbook/duffing_second_order.yaml --strict --amplitude-equations "
                                     "tests/specs/trust/duffing_second_order_sign_flipped.yaml", err);
    EXPECT_EQ(flipped.status, 1) << flipped.out << secular::test::slurp(err);
    EXPECT_TRUE(contains(flipped.out, "stated in tests/specs/trust/duffing_second_order_sign_flipped.yaml")) << flipped.out;
    EXPECT_TRUE(contains(flipped.out, "verdict: not certified")) << flipped.out;
    // A mistake in the file: exit 2, the file and the line, before anything is compiled.
    const std::string bad = testing::TempDir() + "trust_bad_stated.yaml";
    {
        std::ofstream out(bad);
        out << "amplitude_equations:\n  - \"diff(A,T1) = 3/2*I*A^2*conjugate(A)\"\n  - \"diff(A,T2) = kappa*A\"\n";
    }
    const auto wrong = secular_cli("certify tests/specs/textbook/duffing_second_order.yaml --amplitude-equations " + quoted(bad), err);
    EXPECT_EQ(wrong.status, 2) << secular::test::slurp(err);
    EXPECT_TRUE(contains(secular::test::slurp(err), bad + ":3:5: unknown name 'kappa'")) << secular::test::slurp(err);
    const auto missing = secular_cli("certify tests/specs/textbook/duffing_second_order.yaml --amplitude-equations /nonexistent/stated.yaml", err);
    EXPECT_EQ(missing.status, 2) << secular::test::slurp(err);
    EXPECT_TRUE(contains(secular::test::slurp(err), "/nonexistent/stated.yaml")) << secular::test::slurp(err);
}

TEST(TrustCertifySpec, ASpecMaySetItsTolerance) {
    // The paper's dimer in the well: over 60 in T2 the phase error is 0.33 at eps = 0.224,
    // falling at order 2; its spec says so (certify.tolerance), the default is 0.1.
    const auto study = secular::Study::load(source_dir + "/derivations/dimer_well.yaml");
    ASSERT_TRUE(study.spec().certify->tolerance.has_value());
    EXPECT_DOUBLE_EQ(*study.spec().certify->tolerance, 0.4);
    EXPECT_FALSE(secular::Study::load(textbook + "van_der_pol.yaml").spec().certify->tolerance.has_value());
}

}  // namespace
