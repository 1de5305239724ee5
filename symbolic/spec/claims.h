// The claims of a paper, encoded literally as printed, one file per system:
// derivations/<name>.claims.yaml (the format is documented in docs/claims.md).
//
// A claim holds what the paper says (its statement, as GiNaC-parsable text, and the
// printed LaTeX), the definitions it is made under, and the kind of check that decides
// it. It never holds a verdict: `secular verify` computes one on every run
// (verify/verify.h). Loading checks the structure, the kinds and the syntax of every
// expression; a problem is an InputError naming the file and the line.
#pragma once

#include "symbolic/spec/spec.h"

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace secular {

// A piece of text from the claims file and where it was written.
struct ClaimText {
    std::string text;
    SourceLocation where;
};

// A kind-specific entry of a claim: a single value, a list or a map of name -> value.
struct ClaimField {
    enum class Shape { scalar, list, map };
    Shape shape = Shape::scalar;
    ClaimText scalar;
    std::vector<ClaimText> list;
    std::vector<std::pair<std::string, ClaimText>> map;
    SourceLocation where;
};

struct Range {
    double lower = 0;
    double upper = 1;
};

// Names a claim may use besides those of the spec; a file-level `context` gives
// defaults that every claim extends.
struct ClaimScope {
    std::vector<std::string> variables;  // real dynamical variables (R, phi, chi, theta...)
    std::vector<std::string> complex;    // complex dynamical variables (D, dA...)
    std::vector<std::string> constants;  // real constants (a0, H, J...)
    std::map<std::string, Range> ranges; // sampling ranges for numerical checks
};

struct Claim {
    std::string label;   // eq:formenormaleD, fig:evoltimedata#chi0-J
    std::string kind;    // amplitude_equation, identity, ... (see claim_kinds())
    std::string latex;   // as printed in the paper
    std::vector<ClaimText> statement;  // one or more relations, GiNaC syntax
    std::vector<ClaimText> where;      // definitions "X = expr", in order
    ClaimScope scope;                  // the file's context merged with the claim's own
    std::map<std::string, ClaimField> fields;  // kind-specific entries
    std::string note;
    // Other labels whose printed equations the claim takes as its `from` or `where` (eq:modes in
    // the change of coordinates of eq:FuscoExact): its verdict checks them too.
    std::vector<std::string> uses;
    SourceLocation location;           // the claim's first line

    [[nodiscard]] const ClaimField* field(const std::string& name) const;
    [[nodiscard]] bool has(const std::string& name) const { return field(name) != nullptr; }
    // The scalar text of a field; throws InputError (at the claim) if absent or not a scalar.
    [[nodiscard]] const ClaimText& text(const std::string& name) const;
};

struct ClaimsFile {
    std::string file;          // as given, for messages
    std::filesystem::path spec;  // the spec the claims are about (resolved)
    std::string paper;         // free text: which paper
    std::vector<Claim> claims;
};

// The kinds a claim may have, with a line of description each (for docs and messages).
const std::vector<std::pair<std::string, std::string>>& claim_kinds();

// Load and validate; throws InputError naming file, line and problem.
ClaimsFile load_claims(const std::filesystem::path& path);
ClaimsFile parse_claims(const std::string& yaml_text, const std::string& file,
                        const std::filesystem::path& directory = {});

// ---------------------------------------------------------------------------------------
// The expression syntax of claims (shared by the loader and the verifier).
//
// A claim expression is GiNaC text plus `diff(X, T)` and `diff(X, T, 2)` for the
// derivative of a variable X with respect to a time T (and `diff(X, T0, T2)`, the mixed second
// derivative of an unknown of the expansion, in order_equation claims), `conjugate(X)`, `abs(X)`, `Pi`,
// decimals (read as exact rationals). rewrite_claim_expression() turns the derivatives
// into placeholder identifiers and reports the identifiers used.

struct ClaimDerivative {
    std::string placeholder;  // identifier standing for the derivative in the rewritten text
    std::string variable;     // X
    std::string time;         // T
    int order = 1;
    // diff(X, T0, T2): the mixed second derivative in T and this time (order 2); empty otherwise.
    std::string second_time;
};

struct RewrittenExpression {
    std::string text;                         // GiNaC-parsable
    std::vector<ClaimDerivative> derivatives;
    std::set<std::string> identifiers;        // symbol names used (functions excluded)
};

// Throws std::invalid_argument with a message (no location) on a syntax problem.
RewrittenExpression rewrite_claim_expression(const std::string& text);

// A relation split at its top-level operators: "a <= x < b" -> {a, x, b}, {"<=", "<"}.
struct Relation {
    std::vector<std::string> parts;
    std::vector<std::string> ops;  // "=", "<", "<=", ">", ">="
};
Relation split_relation(const std::string& text);

// The functions a claim expression may call.
const std::set<std::string>& claim_functions();

}  // namespace secular
