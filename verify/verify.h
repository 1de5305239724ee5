// `secular verify`: a verdict, computed on every run, for each claim of a claims file
// (symbolic/spec/claims.h) against the derivation and analysis of its spec.
//
// Verdicts: `holds` (the claim is what the engine derives), `equivalent` (it is, after a
// transformation that is reported: a constant phase rotation, a conjugation, a rescaling
// of time or amplitude, a sign convention for a constant of motion, a relabelling) or
// `fails` (with what the engine derived instead and where the two differ).
#pragma once

#include "symbolic/analysis/analysis.h"
#include "symbolic/spec/claims.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"

#include <string>
#include <string_view>
#include <vector>

namespace secular {

// The closed set of verdicts; text only where printed (to_string: the JSON and report name).
// The two `_uncertified` ones are given by apply_certification (verify/verdict_report.h) to a
// claim that holds, or is equivalent, on an expansion whose certification does not hold.
enum class Verdict { holds, equivalent, fails, holds_uncertified, equivalent_uncertified };
std::string_view to_string(Verdict verdict);

struct ClaimVerdict {
    std::string system;           // the spec's name
    std::string label;            // eq:formenormaleD
    std::string kind;             // amplitude_equation, ...
    Verdict verdict = Verdict::fails;
    std::string statement;        // the claim as written (GiNaC syntax; relations joined by "; ")
    std::string statement_latex;  // as printed in the paper
    std::string definitions;      // the claim's definitions, joined by "; "
    std::string derived;          // what the engine derived (GiNaC syntax)
    std::string derived_latex;
    std::string detail;           // how it was decided; the difference or the transformation
    std::string note;             // the claims file's note, if any
    std::vector<std::string> uses;  // the other labels the claim checks (its `uses`)
    SourceLocation location;      // the claim in the claims file
};

struct VerifyOptions {
    int sample_points = 5;  // numerical zero tests: points per identity
};

// One verdict per claim, in the order of the file. Throws InputError (bad claims: unknown
// names, wrong shapes), ExpansionError/EngineError from the engine.
std::vector<ClaimVerdict> verify_claims(const Spec& spec, const Derivation& derivation, const Analysis& analysis,
                                        const ClaimsFile& claims, const VerifyOptions& options = {});

// The same for one claim (tests).
ClaimVerdict verify_claim(const Spec& spec, const Derivation& derivation, const Analysis& analysis, const Claim& claim,
                          const VerifyOptions& options = {});

}  // namespace secular
