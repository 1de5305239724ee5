// Issue 21: one amplitude equation stated in complex, polar and Cartesian form gets the same
// verdict in each, for each change: as derived (holds), for the conjugate amplitude (the
// e^{-i w t} convention: equivalent, the conjugation named), time-reversed (fails, time reversal
// named) and with a coefficient off by 1e-6 (fails, the coefficient named).
//
// Before: a Cartesian flow (A = Ar + I*Ai) was not searched for conjugation (Ai -> -Ai), so its
// conjugated form failed, in the reversible flow "only under time reversal".
#include "symbolic/analysis/analysis.h"
#include "symbolic/spec/claims.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/spec/spec.h"
#include "verify/verify.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#ifndef SECULAR_SOURCE_DIR
#define SECULAR_SOURCE_DIR "."
#endif

namespace {

using namespace secular;

std::string source(const std::string& relative) { return std::string(SECULAR_SOURCE_DIR) + "/" + relative; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Every claim's verdict is its label's prefix (holds:..., fails:..., equivalent:...).
std::map<std::string, ClaimVerdict> check_prefixes(const std::string& relative) {
    const ClaimsFile claims = load_claims(source(relative));
    const Spec spec = load_spec(claims.spec);
    const Derivation derivation = derive(spec);
    const Analysis analysis = analyze(spec, derivation);
    std::map<std::string, ClaimVerdict> out;
    for (const auto& v : verify_claims(spec, derivation, analysis, claims)) {
        EXPECT_EQ(std::string(to_string(v.verdict)), v.label.substr(0, v.label.find(':'))) << v.label << ": " << v.detail;
        out[v.label] = v;
    }
    return out;
}

struct Form {
    const char* name;
    const char* conjugation;  // how the detail names it
    const char* coefficient;  // what the detail names of the misprinted coefficient
};

const std::vector<Form> forms{{"complex", "complex conjugation of the amplitude", "printed/derived = 3000001/3000000"},
                              {"polar", "complex conjugation (phi -> -phi)", "printed - derived = -1/2000000*R^2"},
                              {"cartesian", "complex conjugation (Ai -> -Ai)", "printed - derived = 1/2000000*Ai*(Ai^2+Ar^2)"}};

TEST(TrustForms, DampedFlowAgreesInEveryForm) {
    // Damped (2*eps*mu*u'), so that time reversal is not also the conjugation.
    const auto v = check_prefixes("tests/specs/trust/forms_damped.claims.yaml");
    ASSERT_EQ(v.size(), 12U);
    for (const Form& f : forms) {
        const std::string name = f.name;
        const std::string& conj = v.at("equivalent:" + name + "-conjugated").detail;
        EXPECT_TRUE(contains(conj, f.conjugation)) << name << ": " << conj;
        EXPECT_FALSE(contains(conj, "time reversal")) << name << ": " << conj;
        const std::string& reversed = v.at("fails:" + name + "-time-reversed").detail;
        EXPECT_TRUE(contains(reversed, "only under time reversal (T1 -> -T1)")) << name << ": " << reversed;
        const std::string& coefficient = v.at("fails:" + name + "-coefficient").detail;
        EXPECT_TRUE(contains(coefficient, f.coefficient)) << name << ": " << coefficient;
        EXPECT_FALSE(contains(coefficient, "equivalent under")) << name << ": " << coefficient;
    }
}

TEST(TrustForms, ReversibleFlowIsConjugatedNotTimeReversed) {
    // The paper's undamped equation: its time-reversed form is its conjugated one, and the
    // verdict names the conjugation (before, the Cartesian form failed "only under time reversal").
    const auto v = check_prefixes("tests/specs/trust/forms_conservative.claims.yaml");
    ASSERT_EQ(v.size(), 9U);
    for (const Form& f : forms) {
        const std::string name = f.name;
        const std::string& conj = v.at("equivalent:" + name + "-conjugated").detail;
        EXPECT_TRUE(contains(conj, f.conjugation)) << name << ": " << conj;
        EXPECT_FALSE(contains(conj, "time reversal")) << name << ": " << conj;
        EXPECT_TRUE(contains(v.at("fails:" + name + "-coefficient").detail, f.coefficient)) << name << ": " << v.at("fails:" + name + "-coefficient").detail;
    }
}

}  // namespace
