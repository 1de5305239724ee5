// The spec loader: the paper's specs load with the fields the engine relies on, and each
// malformed spec in tests/specs/bad/ is rejected with its file, its line and a clear phrase.
#include "symbolic/spec/claims.h"
#include "symbolic/spec/spec.h"
#include "symbolic/spec/yaml_source.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

namespace {

namespace fs = std::filesystem;
using GiNaC::ex;
using GiNaC::numeric;
using secular::InputError;
using secular::ModeKind;
using secular::Spec;

fs::path source_dir() { return SECULAR_SOURCE_DIR; }
fs::path derivation(const std::string& name) { return source_dir() / "derivations" / (name + ".yaml"); }
fs::path bad_dir() { return source_dir() / "tests" / "specs" / "bad"; }

numeric q(int p, int r = 1) { return numeric(p, r); }

bool same(const ex& a, const ex& b) { return (a - b).expand().is_zero(); }

// The InputError of parsing `text`, or nullopt (with a test failure) if it loads.
std::optional<InputError> parse_error(const std::string& text) {
    try {
        secular::parse_spec(text, "inline.yaml");
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return std::nullopt;
}

// A small valid spec (Duffing, second order) with one line replaceable, to make variants.
std::string duffing(const std::string& equation = "u: \"-u - u^3\"", const std::string& expansion = "u: \"eps*u1 + eps^3*u3\"",
                    const std::string& leading = "u1: {oscillator: 1, amplitude: A}", const std::string& extra = "") {
    return "name: duffing\n"
           "parameters: [mu]\n"
           "equations:\n  " + equation + "\n"
           "expansion:\n  " + expansion + "\n"
           "timescales: [T0, T2]\n"
           "leading:\n  " + leading + "\n" + extra;
}

// --- the paper's specs

TEST(SpecLoaderPaper, ParametricDuffing) {
    const Spec spec = secular::load_spec(derivation("parametric_duffing"));
    EXPECT_EQ(spec.name, "parametric_duffing");
    EXPECT_EQ(spec.time_name, "t");
    EXPECT_EQ(spec.small_name, "eps");
    EXPECT_EQ(spec.parameters, std::vector<std::string>{"delta1"});
    EXPECT_EQ(spec.timescales, (std::vector<int>{0, 1}));
    ASSERT_EQ(spec.coordinates.size(), 1U);
    const auto& u = spec.coordinate("u");
    EXPECT_EQ(u.derivative_name, "diff(u,t)");
    ASSERT_EQ(u.expansion.size(), 2U);
    EXPECT_EQ(u.expansion[0].unknown, "u0");
    EXPECT_EQ(u.expansion[0].power, q(1, 2));
    EXPECT_EQ(u.expansion[1].unknown, "u1");
    EXPECT_EQ(u.expansion[1].power, q(3, 2));
    const ex t = spec.time(), eps = spec.small(), delta1 = spec.symbols.at("delta1"), uu = spec.symbols.at("u");
    EXPECT_TRUE(same(u.rhs, -(1 + eps * delta1 - eps * cos(2 * t)) * uu + pow(uu, 3))) << u.rhs;
    EXPECT_EQ(u.rhs_where.line, 13);
}

TEST(SpecLoaderPaper, ParametricDuffingLeadingAndCertify) {
    const Spec spec = secular::load_spec(derivation("parametric_duffing"));
    ASSERT_EQ(spec.leading.size(), 1U);
    const auto* mode = spec.leading_of("u0");
    ASSERT_NE(mode, nullptr);
    EXPECT_EQ(mode->kind, ModeKind::oscillator);
    EXPECT_EQ(mode->frequency, q(1));
    EXPECT_EQ(mode->amplitude, "A");
    EXPECT_EQ(mode->coordinate, "u");
    EXPECT_EQ(spec.leading_of("u1"), nullptr);
    ASSERT_EQ(spec.tongues.size(), 1U);
    EXPECT_EQ(spec.tongues[0].parameter, "delta1");
    EXPECT_TRUE(spec.tongues[0].about.empty());
    ASSERT_TRUE(spec.certify.has_value());
    EXPECT_EQ(spec.certify->eps, (std::vector<double>{0.04, 0.02, 0.01}));
    EXPECT_EQ(spec.certify->horizon, 60);
    EXPECT_TRUE(same(spec.certify->parameters.at("delta1"), q(1, 4)));
    // "2*sqrt(eps)*0.00816" read exactly: 0.00816 = 51/6250.
    EXPECT_TRUE(same(spec.certify->initial.at("u").value, q(51, 3125) * sqrt(spec.small())));
    EXPECT_TRUE(spec.certify->initial.at("u").rate.is_zero());
}

TEST(SpecLoaderPaper, DimerWell) {
    const Spec spec = secular::load_spec(derivation("dimer_well"));
    EXPECT_EQ(spec.timescales, (std::vector<int>{0, 2}));
    ASSERT_EQ(spec.coordinates.size(), 2U);
    EXPECT_EQ(spec.coordinates[0].name, "x");
    EXPECT_EQ(spec.coordinates[1].name, "y");
    const auto& y = spec.coordinate("y");
    ASSERT_EQ(y.expansion.size(), 2U);
    EXPECT_EQ(y.expansion[0].unknown, "Y1");
    EXPECT_EQ(y.expansion[1].unknown, "Y3");
    EXPECT_EQ(y.expansion[1].power, q(3));
    ASSERT_EQ(spec.leading.size(), 2U);
    EXPECT_EQ(spec.leading[0].amplitude, "A");
    EXPECT_EQ(spec.leading[1].amplitude, "B");
    EXPECT_EQ(spec.leading[1].frequency, q(1));
    ASSERT_EQ(spec.tongues.size(), 1U);
    EXPECT_EQ(spec.tongues[0].parameter, "Kt");
    ASSERT_EQ(spec.tongues[0].about.count("B"), 1U);
    EXPECT_TRUE(spec.tongues[0].about.at("B").is_zero());
    ASSERT_TRUE(spec.certify.has_value());
    EXPECT_TRUE(same(spec.certify->parameters.at("Kt"), q(79, 500)));
    EXPECT_EQ(spec.certify->eps, (std::vector<double>{0.224, 0.16, 0.112}));
}

TEST(SpecLoaderPaper, DimerSliding) {
    const Spec spec = secular::load_spec(derivation("dimer_sliding"));
    EXPECT_EQ(spec.time_name, "tau");
    EXPECT_EQ(spec.coordinate("x").derivative_name, "diff(x,tau)");
    EXPECT_TRUE(spec.symbols.contains("diff(y,tau)"));
    EXPECT_EQ(spec.timescales, (std::vector<int>{0, 1, 2}));
    const auto& x = spec.coordinate("x");
    ASSERT_EQ(x.expansion.size(), 3U);
    EXPECT_EQ(x.expansion[0].unknown, "X0");
    EXPECT_EQ(x.expansion[0].power, q(0));
    const auto* rotor = spec.leading_of("X0");
    ASSERT_NE(rotor, nullptr);
    EXPECT_EQ(rotor->kind, ModeKind::rotor);
    EXPECT_EQ(rotor->amplitude, "A0");
    EXPECT_EQ(rotor->coordinate, "x");
    ASSERT_TRUE(rotor->initial.has_value());
    EXPECT_TRUE(rotor->initial->value.is_zero());
    EXPECT_TRUE(same(rotor->initial->rate, 1));
    const auto* b = spec.leading_of("Y1");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->frequency, q(1, 2));
    EXPECT_EQ(b->amplitude, "B");
    ASSERT_TRUE(spec.certify.has_value());
    // y(0) = 0.01*eps: the amplitude scales with eps (R(0) = y(0)/(2 eps) = 1/200).
    EXPECT_TRUE(same(spec.certify->initial.at("y").value, q(1, 100) * spec.small()));
}

// --- details of the format, on inline variants

TEST(SpecLoaderFormat, DerivativeBecomesASymbol) {
    const Spec spec = secular::parse_spec(duffing("u: \"-u - eps*mu*diff( u , t ) - u^3\""), "inline.yaml");
    const auto& u = spec.coordinate("u");
    EXPECT_EQ(u.derivative_name, "diff(u,t)");
    const ex dot = spec.symbols.at("diff(u,t)");
    EXPECT_TRUE(same(u.rhs, -spec.symbols.at("u") - spec.small() * spec.symbols.at("mu") * dot - pow(spec.symbols.at("u"), 3)));
}

TEST(SpecLoaderFormat, DecimalsAreExact) {
    const Spec spec = secular::parse_spec(duffing("u: \"-0.158*u - 1e-3*u^3 + .5*u - 2.5E2*u\""), "inline.yaml");
    const ex u = spec.symbols.at("u");
    EXPECT_TRUE(same(spec.coordinate("u").rhs, -q(79, 500) * u - q(1, 1000) * pow(u, 3) + q(1, 2) * u - 250 * u));
}

TEST(SpecLoaderFormat, FrequencyForms) {
    for (const auto& [text, value] : std::vector<std::pair<std::string, numeric>>{
             {"1", 1}, {"2", 2}, {"1/2", q(1, 2)}, {"\"3/2\"", q(3, 2)}, {"0.5", q(1, 2)}}) {
        const Spec spec = secular::parse_spec(duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: {oscillator: " + text + ", amplitude: A}"), "inline.yaml");
        EXPECT_EQ(spec.leading.at(0).frequency, value) << text;
    }
}

TEST(SpecLoaderFormat, TongueList) {
    const Spec spec = secular::parse_spec(duffing("u: \"-u - mu*u^3\"", "u: \"eps*u1\"", "u1: {oscillator: 1, amplitude: A}",
                                                  "analysis:\n  tongue:\n    - {parameter: mu}\n    - {parameter: mu, about: {A: 0}}\n"),
                                          "inline.yaml");
    ASSERT_EQ(spec.tongues.size(), 2U);
    EXPECT_TRUE(spec.tongues[1].about.at("A").is_zero());
}

TEST(SpecLoaderFormat, ExpansionTermsSortedByPower) {
    const Spec spec = secular::parse_spec(duffing("u: \"-u\"", "u: \"eps^3*u3 + eps*u1\""), "inline.yaml");
    const auto& terms = spec.coordinate("u").expansion;
    ASSERT_EQ(terms.size(), 2U);
    EXPECT_EQ(terms[0].unknown, "u1");
    EXPECT_EQ(terms[1].unknown, "u3");
}

TEST(SpecLoaderFormat, MessageHasFileLineColumn) {
    const auto error = parse_error(duffing("u: \"-u - w*u^3\""));
    ASSERT_TRUE(error);
    // Line 4 is the equation; 'w' is at column 12 of `  u: "-u - w*u^3"`.
    EXPECT_STREQ(error->what(), "inline.yaml:4:12: unknown symbol 'w' in the equation for u");
    EXPECT_EQ(error->where().column, 12);
    EXPECT_EQ(error->message(), "unknown symbol 'w' in the equation for u");
}

TEST(SpecLoaderFormat, ColumnInPlainScalar) {
    const auto error = parse_error(duffing("u: -u - tan(u)"));
    ASSERT_TRUE(error);
    EXPECT_EQ(error->where().line, 4);
    EXPECT_EQ(error->where().column, 11);
}

TEST(SpecLoaderFormat, SourceLocationOmitsUnknownParts) {
    EXPECT_EQ((secular::SourceLocation{"a.yaml", 3, 7}).str(), "a.yaml:3:7");
    EXPECT_EQ((secular::SourceLocation{"a.yaml", 3, 0}).str(), "a.yaml:3");
    EXPECT_EQ((secular::SourceLocation{"a.yaml", 0, 0}).str(), "a.yaml");
    EXPECT_STREQ(InputError({"a.yaml", 0, 0}, "boom").what(), "a.yaml: boom");
}

TEST(SpecLoaderFormat, MissingFile) {
    try {
        secular::load_spec(bad_dir() / "no_such_file.yaml");
        FAIL() << "loaded a missing file";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_file.yaml"), std::string::npos) << e.what();
    }
}

// Inline errors too small to deserve a file each: (spec text, phrase).
TEST(SpecLoaderFormat, MoreInlineErrors) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {duffing("u: \"-u - diff(v,t)\""), "'v' is not a coordinate"},
        {duffing("u: \"-u - sqrt(-1)*u\""), "complex value"},
        {duffing("u: \"-u/0\""), "cannot evaluate"},
        {duffing("u: \"-sin()\""), "needs one argument"},
        {duffing("u: \"-u u\""), "missing operator"},
        {duffing("u: \"-2u\""), "malformed number"},
        {duffing("u: \"-u**3\""), "write ^ for powers"},
        {duffing("u: \"-u -\""), "incomplete expression"},
        {duffing("u: \"-u^3^2\""), "add parentheses"},
        {duffing("u: \"-u == 0\""), "unexpected character '='"},
        {duffing("u:"), "the equation for u must be a single value"},
        {duffing("u: \"-u\"", "u: \"eps*u + eps^3*u3\""), "'u' names both a coordinate and an unknown of u"},
        {duffing("u: \"-u\"", "u: \"eps*mu*u1\""), "must be a power of eps"},
        {duffing("u: \"-u\"", "u: \"eps*u1 + eps*u2\""), "both at order eps"},
        {duffing("u: \"-u\"", "u: \"eps*u1 + diff(u,t)\""), "derivatives are not allowed"},
        {duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: {oscillator: one, amplitude: A}"), "unknown symbol 'one' in the frequency of u1"},
        {duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: {oscillator: 1, rotor: A}"), "exactly one of oscillator"},
        {duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: {oscillator: 1, amplitude: I}"), "reserved"},
        {duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: {oscillator: 1, amplitude: T1}"), "looks like a time scale"},
        {duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: {oscillator: 1}"), "missing key 'amplitude'"},
        {duffing("u: \"-u\"", "u: \"eps*u1\"", "u1: 1"), "leading.u1 must be a map"},
        {duffing() + "certify: {eps: [0.1, 0.05], horizon: 1, parameters: {mu: 1}, initial: {u: {value: 0}}}\n", "missing key 'rate'"},
        {duffing() + "certify: {eps: [0.1], horizon: 1, parameters: {mu: 1}, initial: {u: {value: 0, rate: 0}}}\n", "at least two"},
        {duffing() + "extra:\n  a: 1\n  a: 2\n", "duplicate key 'a'"},
        {"name: [a]\n", "name must be a single value"},
    };
    for (const auto& [text, phrase] : cases) {
        const auto error = parse_error(text);
        if (!error) continue;
        EXPECT_NE(std::string(error->what()).find(phrase), std::string::npos) << "expected '" << phrase << "' in: " << error->what();
        EXPECT_GT(error->where().line, 0) << error->what();
    }
}

// --- the malformed specs of tests/specs/bad/

struct BadSpec {
    std::string file;
    int line;
    std::string phrase;
};

void PrintTo(const BadSpec& bad, std::ostream* out) { *out << bad.file; }

const std::vector<BadSpec>& bad_specs() {
    static const std::vector<BadSpec> specs{
        {"empty.yaml", 1, "empty spec"},
        {"binary.yaml", 2, "not a text file"},
        {"yaml_syntax.yaml", 8, "YAML syntax error"},
        {"yaml_stray_comma.yaml", 2, "YAML syntax error: unexpected ','"},
        {"not_a_map.yaml", 2, "must be a map of keys"},
        {"two_documents.yaml", 10, "more than one YAML document"},
        {"missing_name.yaml", 2, "missing key 'name'"},
        {"missing_leading.yaml", 2, "missing key 'leading'"},
        {"unknown_key.yaml", 7, "unknown key 'timescale' in the spec (did you mean 'timescales'?)"},
        {"unknown_entry_key.yaml", 9, "unknown key 'amplitud' in leading.u1"},
        {"equations_list.yaml", 4, "equations must be a map, got a list"},
        {"timescales_number.yaml", 7, "timescales must be a list"},
        {"duplicate_key.yaml", 5, "duplicate key 'u'"},
        {"no_expansion.yaml", 5, "coordinate 'v' has an equation but no expansion"},
        {"no_equation.yaml", 7, "expansion of 'v', which has no equation"},
        {"parameter_clash.yaml", 5, "'u' names both a parameter and a coordinate"},
        {"unknown_symbol.yaml", 6, "unknown symbol 'w' in the equation for y"},
        {"unknown_function.yaml", 4, "unknown function 'tan'"},
        {"misspelled_function.yaml", 4, "unknown function 'sinn'"},
        {"bad_syntax.yaml", 4, "unexpected '*' in the equation for u"},
        {"unmatched_paren.yaml", 4, "unmatched '('"},
        {"diff_wrong_time.yaml", 5, "derivatives are with respect to the time 't'"},
        {"complex_rhs.yaml", 4, "'I' is not allowed in the equation for u"},
        {"expansion_nonlinear.yaml", 6, "not linear in the unknowns"},
        {"expansion_coefficient.yaml", 6, "write the coefficient into the unknown"},
        {"expansion_remainder.yaml", 6, "term 'eps^2' has no unknown"},
        {"unknown_in_two_coordinates.yaml", 8, "'Y1' names both an unknown of x and an unknown of y"},
        {"leading_missing_unknown.yaml", 9, "leading unknown missing from the expansion"},
        {"leading_not_lowest.yaml", 9, "'u3' is not the leading unknown of u"},
        {"leading_entry_missing.yaml", 10, "no entry for Y1, the leading unknown of y"},
        {"frequency_zero.yaml", 9, "must be positive"},
        {"frequency_negative.yaml", 11, "the frequency of u0, -w0, is not positive for every positive value of its parameters (at w0 = 1/2 it is -1/2)"},
        {"frequency_maybe_negative.yaml", 11, "the frequency of u0, w0 - 1, is not positive for every positive value of its parameters (at w0 = 1/2 it is -1/2)"},
        {"frequency_with_eps.yaml", 10, "the frequency of u0, w0 + eps*sigma, depends on eps"},
        {"frequency_with_coordinate.yaml", 11, "the frequency of u0, w0*u, depends on the coordinate u"},
        {"amplitude_clash.yaml", 10, "'k' names both a parameter and the amplitude of u1"},
        {"rotor_rate_zero.yaml", 9, "initial.rate must be nonzero"},
        {"timescales_no_t0.yaml", 7, "must start with T0"},
        {"timescales_not_increasing.yaml", 7, "strictly increasing"},
        {"tongue_unknown_parameter.yaml", 12, "tongue parameter 'delta' is not one of the parameters"},
        {"tongue_about_not_amplitude.yaml", 12, "'C' in analysis.tongue.about is not an amplitude"},
        {"certify_eps_negative.yaml", 13, "must be a positive number, got '-0.05'"},
        {"certify_missing_parameter.yaml", 12, "no value for 'k'"},
        {"certify_initial_symbol.yaml", 14, "unknown symbol 'k' in certify.initial.u.value"},
        {"tex_unknown_name.yaml", 12, "tex: 'K' is not a name of the spec"},
        {"tex_not_a_string.yaml", 12, "the TeX name of 'Kt' must be a non-empty string"},
        {"yaml_alias_bomb.yaml", 15, "has more than a million nodes"},
        {"yaml_alias_cycle.yaml", 12, "a YAML alias inside the node its anchor names"},  // was SIGSEGV (scripts/fuzz)
        {"yaml_alias_many.yaml", 12, "unknown key 'l0' in the spec"},  // each aliased list walked once (scripts/fuzz)
        {"exponent_huge.yaml", 5, "the exponent 18446744073709551617 is too large (at most 100)"},
        {"exponent_huge_negative.yaml", 5, "the exponent 1e308 is too large"},
        {"title_invalid_utf8.yaml", 4, "not valid UTF-8 (byte 0xED)"},
        {"title_escaped_invalid_utf8.yaml", 4, "invalid unicode"},
        // Second derivatives on the right-hand side (tests/test_accelerations.cpp has the whole messages).
        {"acceleration_squared.yaml", 5, "not linear in the accelerations (in diff(v,t,2)^2)"},
        {"acceleration_in_function.yaml", 6, "not linear in the accelerations (in sin(diff(v,t,2)))"},
        {"acceleration_third_order.yaml", 5, "derivatives of order 3 are not allowed"},
        {"mass_matrix_singular.yaml", 6, "the mass matrix [[1,1],[1,1]] of (diff(u,t,2), diff(v,t,2)) is singular at every state"},
        {"mass_matrix_singular_at_rest.yaml", 6, "is singular at u = 0, diff(u,t) = 0, eps = 0"},
        {"inertia_coupled_at_order_one.yaml", 6, "expand in the normal modes with `leading: {modes: [...]}`"},
        {"inertia_depends_on_time.yaml", 6, "the mass matrix at order one, [[1+cos(t)]], depends on the time t"},
    };
    return specs;
}

// Files of bad/ that load: their error is the engine's to find.
const std::set<std::string>& engine_rejects() {
    static const std::set<std::string> files{"wrong_frequency.yaml",         "sqrt_of_coordinate.yaml", "rotor_rate_huge.yaml",
                                             "negative_power_small.yaml",    "forcing_tiny_frequency.yaml",
                                             "no_timescale_for_secular_terms.yaml", "expansion_gap_to_eps40.yaml",
                                             "frequency_undecidable.yaml", "hard_forcing_resonant.yaml",
                                             "hard_forcing_resonant_sin.yaml"};
    return files;
}

class SpecLoaderBad : public testing::TestWithParam<BadSpec> {};

TEST_P(SpecLoaderBad, RejectedWithFileLineAndReason) {
    const BadSpec& bad = GetParam();
    const fs::path path = bad_dir() / bad.file;
    ASSERT_TRUE(fs::exists(path)) << path;
    try {
        secular::load_spec(path);
        FAIL() << bad.file << " loaded without error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(bad.file), std::string::npos) << what;
        EXPECT_EQ(e.where().line, bad.line) << what;
        EXPECT_NE(what.find(bad.phrase), std::string::npos) << "expected '" << bad.phrase << "' in: " << what;
    } catch (const std::exception& e) {
        FAIL() << bad.file << ": not an InputError: " << e.what();
    }
}

std::string test_name(const testing::TestParamInfo<BadSpec>& info) {
    std::string name = fs::path(info.param.file).stem().string();
    std::replace_if(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Specs, SpecLoaderBad, testing::ValuesIn(bad_specs()), test_name);

TEST(SpecLoaderBadFiles, EveryFileHasAnExpectation) {
    std::set<std::string> covered = engine_rejects();
    for (const auto& bad : bad_specs()) covered.insert(bad.file);
    for (const auto& entry : fs::directory_iterator(bad_dir())) {
        // The subfolders hold specs that load and fail later (certify/, limits/: tests/test_cli.cpp).
        if (entry.is_directory()) continue;
        EXPECT_EQ(covered.count(entry.path().filename().string()), 1U) << entry.path() << " is not tested";
    }
}

TEST(SpecLoaderBadFiles, WrongFrequencyLoadsForTheEngine) {
    const Spec spec = secular::load_spec(bad_dir() / "wrong_frequency.yaml");
    ASSERT_EQ(spec.leading.size(), 1U);
    EXPECT_EQ(spec.leading[0].frequency, q(2));
}

}  // namespace

namespace {

// A one-coordinate spec with this right-hand side on line 3.
std::string spec_of(const std::string& rhs) {
    return "name: one\nequations:\n  u: \"" + rhs + "\"\nexpansion:\n  u: \"u0 + eps*u1\"\ntimescales: [T0, T1]\nleading:\n"
           "  u0: {oscillator: 1, amplitude: A}\n";
}

TEST(SpecLoaderLimits, WhatIsNotARegularFileIsRefusedBeforeItIsRead) {
    // /dev/zero never ends: read until memory ran out before (issue 13's F_spec_dev_zero); a
    // named pipe without a writer blocks in open(). Both are refused by their type, at once.
    const fs::path fifo = fs::temp_directory_path() / ("secular_test_fifo_" + std::to_string(getpid()));
    fs::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::pair<std::string, std::string> cases[] = {
        {"/dev/zero", "is a character device, not a spec file"},
        {fifo.string(), "is a named pipe, not a spec file"},
        {fs::temp_directory_path().string(), "is a directory, not a spec file"},
    };
    for (const auto& [path, phrase] : cases) {
        try {
            secular::load_spec(path);
            ADD_FAILURE() << path << " loaded";
        } catch (const secular::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
            EXPECT_EQ(e.where().file, path);
        }
    }
    try {
        secular::load_claims("/dev/zero");
        ADD_FAILURE() << "/dev/zero loaded as claims";
    } catch (const secular::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("is a character device, not a claims file"), std::string::npos) << e.what();
    }
    fs::remove(fifo);
}

TEST(SpecLoaderLimits, AFileLargerThanTheLimitIsRefusedBeforeItIsRead) {
    const fs::path big = fs::temp_directory_path() / ("secular_test_big_" + std::to_string(getpid()) + ".yaml");
    {
        std::ofstream out(big);
        out << "name: big\n";
        const std::string comment = "# " + std::string(1000, 'x') + "\n";
        for (std::size_t n = 0; n <= secular::yaml::input_limit / comment.size(); ++n) out << comment;
    }
    try {
        secular::load_spec(big);
        ADD_FAILURE() << "a file over 4 MiB loaded";
    } catch (const secular::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("larger than 4 MiB"), std::string::npos) << e.what();
    }
    fs::remove(big);
}

TEST(SpecLoaderLimits, APowerComputedBeyondTheLimitIsRefusedToo) {
    // u^(10^10): no literal exponent is large, the power GiNaC computes is.
    try {
        secular::parse_spec(spec_of("-u - eps*u^(10^10)"), "power.yaml");
        FAIL() << "u^(10^10) loaded";
    } catch (const secular::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("the power u^10000000000 is too large"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().line, 3);
    }
    // Exponents up to the limit are ordinary, a sign or parentheses before them too.
    EXPECT_NO_THROW(secular::parse_spec(spec_of("-u - eps*u^3 + eps^100*u^2 - eps*u^(+5)"), "power.yaml"));
}

}  // namespace

namespace {

TEST(SpecLoaderLimits, ModestAliasesStillLoad) {
    // An anchor used twice is ordinary YAML; only an explosive expansion is refused.
    const secular::Spec spec = secular::parse_spec(
        "name: aliased\nparameters: &p [mu]\nequations:\n  u: \"-u - eps*mu*u^3\"\nexpansion:\n  u: \"eps*u1\"\n"
        "timescales: [T0, T2]\nleading:\n  u1: {oscillator: 1, amplitude: A}\n"
        "certify:\n  parameters: {mu: 1}\n  initial: {u: {value: 0.1, rate: 0}}\n  eps: &e [0.1, 0.05]\n  horizon: 1\n",
        "aliased.yaml");
    EXPECT_EQ(spec.parameters, std::vector<std::string>{"mu"});
}

}  // namespace

namespace {

std::string nested(const std::string& open, const std::string& inner, const std::string& close, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += open;
    s += inner;
    for (int i = 0; i < n; ++i) s += close;
    return s;
}

std::string spec_with(const std::string& rhs) {
    return "name: deep\nequations:\n  u: \"" + rhs + "\"\nexpansion:\n  u: \"eps*u1\"\ntimescales: [T0, T2]\nleading:\n"
           "  u1: {oscillator: 1, amplitude: A}\n";
}

TEST(SpecLoaderLimits, DeepNestingIsRefusedBeforeTheParserOverflowsItsStack) {
    // 10000 levels crashed GiNaC's recursive parser (SIGSEGV, issue 13's F2_deep_nesting_segv).
    for (const std::string& rhs : {"-u - " + nested("(", "u", ")", 10000), "-u " + nested("-", "u", "", 10000),
                                   "-u + eps*" + nested("sin(", "u", ")", 10000)}) {
        try {
            secular::parse_spec(spec_with(rhs), "deep.yaml");
            FAIL() << "a 10000-deep expression loaded";
        } catch (const secular::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("deep (parentheses and signs)"), std::string::npos) << e.what();
            EXPECT_EQ(e.where().line, 3);
        }
    }
    // 300 levels are ordinary and load.
    EXPECT_NO_THROW(secular::parse_spec(spec_with("-u - " + nested("(", "u", ")", 300)), "deep.yaml"));
}

TEST(SpecLoaderLimits, DeepNestingInAClaimIsRefusedToo) {
    const std::string claims = "spec: ../../derivations/parametric_duffing.yaml\nclaims:\n  - label: eq:deep\n"
                               "    kind: identity\n    statement: \"" + nested("(", "x", ")", 10000) + " = x\"\n";
    EXPECT_THROW(secular::parse_claims(claims, "deep.claims.yaml", SECULAR_SOURCE_DIR "/tests/specs"), secular::InputError);
}

}  // namespace
