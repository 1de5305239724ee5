// The study itself (study/study.h, study/numbers.h): loading a spec, its numbers at an eps
// (Study::at), the stages computed once and shared by copies, and errors that name where.
// Each check is also run on a wrong input, so that a Study that got it wrong would fail here.
#include "study/numbers.h"
#include "study/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using secular::Study;

const fs::path source_dir = SECULAR_SOURCE_DIR;

Study textbook(const std::string& name) { return Study::load(source_dir / "tests/specs/textbook" / (name + ".yaml")); }

// The InputError a call throws (its location and message); fails the test when it throws none.
template <class F>
secular::InputError input_error(F&& f) {
    try {
        f();
    } catch (const secular::InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return secular::InputError({}, "");
}

TEST(Study, LoadsASpecByItsPathAndNamesIt) {
    const Study s = textbook("forced_duffing");
    EXPECT_EQ(s.name(), "forced_duffing");
    EXPECT_EQ(fs::path(s.file()).filename(), "forced_duffing.yaml");
    EXPECT_EQ(s.spec().parameters, (std::vector<std::string>{"mu", "alpha", "k", "sigma"}));
    // Another file is another study.
    EXPECT_NE(textbook("van_der_pol").name(), s.name());
}

TEST(Study, ABadSpecIsRefusedAtLoadNamingTheFileAndTheLine) {
    const auto e = input_error([] { (void)Study::load(source_dir / "tests/specs/bad/certify_missing_parameter.yaml"); });
    EXPECT_EQ(fs::path(e.where().file).filename(), "certify_missing_parameter.yaml");
    EXPECT_EQ(e.where().line, 12);
    EXPECT_NE(std::string(e.what()).find("no value for 'k'"), std::string::npos) << e.what();
    // The good spec of the same system loads.
    EXPECT_NO_THROW((void)textbook("forced_duffing"));
}

TEST(StudyAt, ParametersInTheOrderOfTheGeneratedCode) {
    const Study s = textbook("forced_duffing");
    const std::vector<double> p = s.at(0.05).parameters();
    EXPECT_EQ(p, (std::vector<double>{0.05, 0.5, 1, 1, 0.5}));  // eps, mu, alpha, k, sigma
    // The order is the code's (codegen::Model::parameter_names), derived without compiling.
    EXPECT_EQ(s.model().parameter_names, (std::vector<std::string>{"eps", "mu", "alpha", "k", "sigma"}));
    // `over` replaces a certify value, and only that one.
    EXPECT_EQ(s.at(0.05).parameters({{"k", 2.0}}), (std::vector<double>{0.05, 0.5, 1, 2, 0.5}));
    EXPECT_NE(s.at(0.1).parameters(), p);  // eps moves the first entry
}

TEST(StudyAt, InitialStateAtEachEps) {
    const Study s = textbook("pendulum");  // u(0) = 2*eps
    EXPECT_EQ(s.at(0.1).initial_state(), (std::vector<double>{0.2, 0}));
    EXPECT_EQ(s.at(0.05).initial_state(), (std::vector<double>{0.1, 0}));
    // --initial over certify.initial, and an unknown name refused with the names it knows.
    const std::vector<double> given = s.at(0.1).initial_state({"diff(u,t)=3*eps"});
    ASSERT_EQ(given.size(), 2U);
    EXPECT_DOUBLE_EQ(given[0], 0.2);
    EXPECT_DOUBLE_EQ(given[1], 0.3);
    const auto e = input_error([&s] { (void)s.at(0.1).initial_state({"v=1"}); });
    EXPECT_NE(e.message().find("'v' is neither a coordinate nor the derivative of one (u, diff(u,t))"), std::string::npos) << e.message();
}

TEST(StudyAt, FrequenciesAndTheBasePeriod) {
    const Study rational = textbook("forced_duffing");
    EXPECT_EQ(rational.at(0.1).frequencies(), std::vector<double>{1});
    EXPECT_DOUBLE_EQ(rational.at(0.1).period(), 2 * std::numbers::pi);
    // A symbolic frequency takes its certify value (w0 = 1.5): no common period, the oscillator's.
    const Study symbolic = textbook("duffing_symbolic_w0");
    EXPECT_EQ(symbolic.at(0.1).frequencies(), std::vector<double>{1.5});
    EXPECT_DOUBLE_EQ(symbolic.at(0.1).period(), 2 * std::numbers::pi / 1.5);
    EXPECT_DOUBLE_EQ(symbolic.at(0.1).period({{"w0", 3.0}}), 2 * std::numbers::pi / 3);
}

TEST(StudyAt, AValueThatIsNoNumberIsTheCertifySectionsError) {
    secular::Spec spec = textbook("forced_duffing").spec();
    const auto line = spec.certify->where.line;
    ASSERT_GT(line, 0);
    spec.certify->parameters["k"] = GiNaC::sqrt(spec.small() - 1);  // imaginary for eps < 1
    const Study s = Study::from_spec(spec);
    const auto e = input_error([&s] { (void)s.at(0.1).parameters(); });
    EXPECT_EQ(e.where().line, line);
    EXPECT_EQ(e.message(), "the parameter k does not evaluate to a real number: sqrt(-1+eps)");
    EXPECT_DOUBLE_EQ(s.at(2).parameters().at(3), 1);  // real at eps = 2
    // Beyond a double: a number for GiNaC, none for the integrator.
    spec.certify->initial.at("u").rate = GiNaC::pow(GiNaC::numeric(10), 400) * spec.small();
    const auto big = input_error([&spec] { (void)Study::from_spec(spec).at(0.1).initial_state(); });
    EXPECT_NE(big.message().find("the initial rate of u is "), std::string::npos) << big.message();
    EXPECT_NE(big.message().find("beyond the range of a double"), std::string::npos) << big.message();
}

TEST(StudyAt, NoCertifySectionNoParameterValues) {
    secular::Spec spec = textbook("forced_duffing").spec();
    spec.certify.reset();
    const auto e = input_error([&spec] { (void)Study::from_spec(spec).at(0.1).parameters(); });
    EXPECT_EQ(e.message(), "no `certify` section: no parameter values");
    EXPECT_EQ(fs::path(e.where().file).filename(), "forced_duffing.yaml");
    // Without one the initial state is what the caller gives.
    EXPECT_EQ(Study::from_spec(spec).at(0.1).initial_state({}, 0.0), (std::vector<double>{0, 0}));
}

TEST(Study, EachStageOnceAndSharedByCopies) {
    const Study s = textbook("van_der_pol");
    const secular::Derivation* first = &s.derivation();
    EXPECT_EQ(&s.derivation(), first);
    const Study copy = s;  // NOLINT(performance-unnecessary-copy-initialization): the copy is the point
    EXPECT_EQ(&copy.derivation(), first);
    EXPECT_EQ(&copy.analysis(), &s.analysis());
    EXPECT_EQ(&copy.model(), &s.model());
    // The same file loaded again is a study of its own.
    EXPECT_NE(&textbook("van_der_pol").derivation(), first);
}

TEST(Study, CompiledOnceAndTheAmplitudesSlotsInItsSlowState) {
    // A spec whose code the build compiled into its cache (numeric/generated.cmake): loaded, not compiled, here.
    const Study s = Study::load(source_dir / "derivations/parametric_duffing.yaml");
    EXPECT_FALSE(s.has_compiled());
    const auto* code = &s.compiled();
    EXPECT_TRUE(s.has_compiled());
    EXPECT_EQ(&s.compiled(), code);
    EXPECT_EQ(&s.compiled_once(), code);  // no cluster: compiled() itself
    const Study copy = s;
    EXPECT_TRUE(copy.has_compiled());
    const secular::StudyNumbers at = s.at(0.1);
    const auto amplitudes = at.amplitudes(code->system(), at.frequencies());
    ASSERT_EQ(amplitudes.size(), 1U);
    EXPECT_EQ(amplitudes[0].name, "A");
    EXPECT_EQ(code->system().slow().state[static_cast<std::size_t>(amplitudes[0].slow_re)], "Re(A)");
    EXPECT_EQ(code->system().slow().state[static_cast<std::size_t>(amplitudes[0].slow_im)], "Im(A)");
    EXPECT_FALSE(Study::load(source_dir / "derivations/parametric_duffing.yaml").has_compiled());  // another study loads its own
}

TEST(Study, AStageThatFailsSaysWhereEachTimeItIsAsked) {
    const Study s = Study::load(source_dir / "tests/specs/bad/no_timescale_for_secular_terms.yaml");
    for (int attempt = 0; attempt < 2; ++attempt) {
        try {
            (void)s.derivation();
            ADD_FAILURE() << "derived";
        } catch (const secular::ExpansionError& e) {
            EXPECT_EQ(e.where().line, 6);
            EXPECT_NE(std::string(e.what()).find("need the slow time T2 = eps^2*t to absorb them"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW((void)s.analysis(), secular::ExpansionError);  // the stages above it too
    EXPECT_NO_THROW((void)textbook("duffing_second_order").derivation());  // with T2 it derives
}

}  // namespace
