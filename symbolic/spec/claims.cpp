// Loading and validating a claims file (docs/claims.md). Every problem becomes an
// InputError naming the file, the line and what is wrong; GiNaC syntax is checked here,
// names are checked against the spec by the verifier (which knows the spec).
#include "symbolic/spec/claims.h"
#include "symbolic/algebra/expression_reader.h"
#include "symbolic/algebra/ginac_util.h"

#include "symbolic/spec/yaml_source.h"

#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace secular {

namespace {

// Limits of a claim's numbers (docs/claims.md): the sampling ranges, evaluated in doubles, and
// the order of an expansion the verifier carries out.
constexpr double max_range_bound = 1e100;
constexpr int max_claim_order = 100;
// Larger than a spec's (ginac_util.h): a paper states delta1^2000 > 0; but bounded, so that
// no claim asks for (1 + x)^(10^9).
constexpr int max_claim_exponent = 10000;

struct KindInfo {
    std::string name;
    std::string description;
    std::vector<std::string> required;  // kind-specific keys that must be present
    std::vector<std::string> optional;  // kind-specific keys that may be present
    bool needs_statement = true;
};

const std::vector<KindInfo>& kind_table() {
    static const std::vector<KindInfo> kinds{
        {"amplitude_equation", "an amplitude equation, compared with the derived one (up to a phase rotation, conjugation or rescaling)", {}, {}},
        {"change_of_variables", "equations in new variables (polar form, rotating frame, reduced phases): the stated transformation applied to the derived flow", {}, {}},
        {"identity", "an identity under stated definitions; diff(X,T) is taken along the derived flow", {}, {}},
        {"conserved", "a constant of motion, checked by its derivative along the derived flow", {}, {"compare_with"}},
        {"lagrangian", "a Lagrangian whose Euler-Lagrange equations must be the derived amplitude equations", {}, {}},
        {"lagrangian_quantity", "the energy function or a Noether charge computed from a stated Lagrangian", {"lagrangian", "quantity"}, {"generator", "sign"}},
        {"solution", "a stated solution of a stated (or the derived) equation", {}, {"equation", "initial"}},
        {"fixed_point", "a fixed point of the derived flow in the stated variables, and its type", {"point"}, {"type", "exists", "system"}, false},
        {"linearisation", "the linearisation of the derived flow at a point, first or second order", {"point", "perturbations"}, {"system"}},
        {"eigenvalue", "the eigenvalues (sigma^2) of the linearisation at a point", {"point"}, {"system"}},
        {"tongue", "an instability interval, compared with the computed tongue", {}, {"about"}},
        {"taylor", "the Taylor expansion of the spec's equations of motion to a stated order", {"order"}, {}},
        {"potential", "a potential whose gradient gives the spec's equations of motion", {}, {}},
        {"full_equations", "equations of motion obtained from stated equations by a change of coordinates, compared with the spec", {"from"}, {}},
        {"order_equation", "the equation at one power of eps (power) or the equations through one (through) with the expansion substituted, against the spec's", {"coordinate"}, {"power", "through", "vanishing"}},
        {"equations_of_motion", "the printed equations of motion, after the claim's definitions (parameter maps, units), against the spec's", {}, {}},
        {"expansion", "the printed expansion of a coordinate (q = eps^p*(q0 + eps*q1 + ...)) or a time scale (Tk = eps^k*t), against the spec's", {}, {}},
        {"energy_rate", "the time derivative of the energy of a stated Lagrangian along the spec's equations", {"lagrangian"}, {}},
        {"average", "the average of an expression over a fast or slow variable", {"integrand", "over"}, {}},
        {"value", "a number printed in the text or a caption, computed from a formula at printed precision", {}, {"equation", "unknown", "near"}},
        {"trajectory", "open or closed trajectory, from the invariant against its separatrix value", {"invariant", "at", "separatrix", "closed"}, {}},
        {"sign", "the sign of an expression over a domain (directions of motion)", {}, {}},
        {"implication", "a condition that is said to follow from another, over a domain", {"premise"}, {}},
        {"extremum", "a minimum, maximum or saddle of a function at a point", {"function", "point", "type", "system"}, {}, false},
        {"correction", "a correction of the expansion (u1, X2, Y2...), compared with the derived one", {}, {}},
        {"rotor_rate", "the epsilon expansion of a rotor rate (A0 = 1 - eps^2)", {}, {"order"}},
        {"reconstruction", "the physical solution at leading order from the amplitudes", {}, {"at"}},
        {"stability", "a fixed point (point) or limit cycle (cycle: a = amplitude) is stable or unstable", {}, {"point", "cycle", "coordinate"}},
        {"frequency_response", "a relation between the response amplitude and the detuning, against the derived one", {}, {"amplitude", "parameter"}},
        {"limit_cycle", "a limit cycle's amplitude (a = expr), and optionally its stability and frequency", {}, {"coordinate", "stable", "frequency"}},
    };
    return kinds;
}

const KindInfo* find_kind(const std::string& name) {
    for (const auto& k : kind_table()) {
        if (k.name == name) return &k;
    }
    return nullptr;
}

const std::vector<std::string>& common_keys() {
    static const std::vector<std::string> keys{"label", "kind", "latex", "statement", "where", "variables", "complex", "constants",
                                               "ranges", "note", "time", "restrict", "linearise", "solve_flow", "uses"};
    return keys;
}

using yaml::Entry;
using yaml::value_or_key;

bool is_name(const std::string& s) {
    if (s.empty() || (std::isalpha(static_cast<unsigned char>(s[0])) == 0)) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; });
}

class Loader : private yaml::Reader {
public:
    Loader(std::string text, std::string file, std::filesystem::path directory)
        : Reader(std::move(file), Found::unnamed), text_(std::move(text)), directory_(std::move(directory)) {}

    ClaimsFile run() {
        ClaimsFile out;
        out.file = file();
        const YAML::Node root = load_root();
        check_keys(root, {"spec", "paper", "context", "claims"}, "the claims file");
        if (auto s = find(root, "spec")) {
            const std::string name = scalar(*s, "spec");
            out.spec = directory_ / name;
        }
        if (auto p = find(root, "paper")) out.paper = scalar(*p, "paper");
        ClaimScope context;
        if (auto c = find(root, "context")) {
            if (!c->second.IsMap()) fail(c->second, "context must be a map (variables, complex, constants, ranges)");
            check_keys(c->second, {"variables", "complex", "constants", "ranges"}, "context");
            read_scope(c->second, context);
        }
        auto claims = find(root, "claims");
        if (!claims) fail(root, "missing key 'claims' (the list of claims)");
        expect_list(*claims, "claims");
        std::set<std::string> labels;
        for (const auto& node : claims->second) {
            Claim c = read_claim(node, context);
            if (!labels.insert(c.label).second) fail(node, "duplicate label '" + c.label + "' (add a #short-name to tell the claims apart)");
            out.claims.push_back(std::move(c));
        }
        if (out.claims.empty()) fail(claims->first, "no claims");
        return out;
    }


    YAML::Node load_root() {
        const YAML::Node root = load(text_, "more than one YAML document");
        if (root.IsNull()) throw InputError({file(), 1, 0}, "empty claims file");
        if (!root.IsMap()) fail(root, "a claims file must be a map with keys spec, paper, context, claims");
        check_duplicates(root);
        return root;
    }

    std::vector<std::string> names(const Entry& e, const std::string& what) const {
        std::vector<std::string> out;
        if (e.second.IsScalar()) {
            if (!is_name(e.second.Scalar())) fail(e.second, what + ": '" + e.second.Scalar() + "' is not a name");
            out.push_back(e.second.Scalar());
            return out;
        }
        if (!e.second.IsSequence()) fail(value_or_key(e), what + " must be a list of names");
        for (const auto& item : e.second) {
            if (!item.IsScalar() || !is_name(item.Scalar())) fail(item, what + ": expected a name");
            out.push_back(item.Scalar());
        }
        return out;
    }

    void read_scope(const YAML::Node& map, ClaimScope& scope) const {
        auto append = [](std::vector<std::string>& to, const std::vector<std::string>& more) {
            for (const auto& m : more) {
                if (std::find(to.begin(), to.end(), m) == to.end()) to.push_back(m);
            }
        };
        if (auto v = find(map, "variables")) append(scope.variables, names(*v, "variables"));
        if (auto v = find(map, "complex")) append(scope.complex, names(*v, "complex"));
        if (auto v = find(map, "constants")) append(scope.constants, names(*v, "constants"));
        if (auto r = find(map, "ranges")) {
            if (!r->second.IsMap()) fail(value_or_key(*r), "ranges must be a map name: [lower, upper]");
            for (const auto& entry : r->second) {
                const std::string& name = entry.first.Scalar();
                if (!is_name(name)) fail(entry.first, "ranges: '" + name + "' is not a name");
                if (!entry.second.IsSequence() || entry.second.size() != 2) fail(entry.second, "ranges." + name + " must be [lower, upper]");
                Range range;
                try {
                    range.lower = entry.second[0].as<double>();
                    range.upper = entry.second[1].as<double>();
                } catch (const YAML::Exception&) {
                    fail(entry.second, "ranges." + name + ": the bounds must be numbers");
                }
                // Samples are drawn and evaluated in doubles: bounds near the ends of that range
                // overflow (1e308) or underflow (1e-320) in the first evaluation.
                for (const double bound : {range.lower, range.upper}) {
                    if (!std::isfinite(bound) || std::abs(bound) > max_range_bound || (bound != 0 && std::abs(bound) < 1 / max_range_bound))
                        fail(entry.second, "ranges." + name + ": the bounds must be finite numbers, 0 or between 1e-100 and 1e100 in size");
                }
                if (!(range.lower < range.upper)) fail(entry.second, "ranges." + name + ": lower bound must be below the upper bound");
                scope.ranges[name] = range;
            }
        }
    }

    // An expression must at least be GiNaC-parsable (names are checked by the verifier).
    void check_expression(const std::string& text, const YAML::Node& node, const std::string& what) const {
        RewrittenExpression r;
        try {
            r = rewrite_claim_expression(text);
        } catch (const std::invalid_argument& e) {
            fail(node, what + ": " + e.what());
        }
        if (const int depth = expression_nesting(r.text); depth > max_expression_nesting)
            fail(node, what + ": nested " + std::to_string(depth) + " deep (parentheses and signs); at most " +
                           std::to_string(max_expression_nesting) + " are read");
        GiNaC::symtab table;
        for (const auto& name : r.identifiers) table[name] = GiNaC::symbol(name);
        for (const auto& d : r.derivatives) table[d.placeholder] = GiNaC::symbol(d.placeholder);
        try {
            if (const auto p = oversized_power(read_expression(r.text, table), max_claim_exponent))
                fail(node, what + ": the power " + short_number(p->op(0)) + "^" + short_number(p->op(1)) + " is too large (exponents at most " +
                               std::to_string(max_claim_exponent) + " in size)");
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            std::string msg = e.what();
            if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
            if (auto col = msg.find("column"); col != std::string::npos) {
                if (auto colon = msg.find(": ", col); colon != std::string::npos) msg = msg.substr(colon + 2);
            }
            fail(node, what + ": syntax error in '" + text + "': " + msg);
        }
    }

    void check_relation(const std::string& text, const YAML::Node& node, const std::string& what, bool need_relation) const {
        const Relation rel = split_relation(text);
        if (need_relation && rel.ops.empty()) fail(node, what + ": expected a relation ('lhs = rhs' or an inequality), got '" + text + "'");
        for (const auto& part : rel.parts) {
            if (part.find_first_not_of(" \t") == std::string::npos) fail(node, what + ": empty side in '" + text + "'");
            check_expression(part, node, what);
        }
    }

    ClaimText text_of(const YAML::Node& node) const { return {node.Scalar(), at(node)}; }

    Claim read_claim(const YAML::Node& node, const ClaimScope& context) {
        if (!node.IsMap()) fail(node, "a claim must be a map with label, kind, statement, ...");
        Claim c;
        c.location = at(node);
        auto label = find(node, "label");
        if (!label) fail(node, "claim without a label");
        c.label = scalar(*label, "label");
        const std::string base = c.label.substr(0, c.label.find('#'));
        const auto colon = base.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == base.size() || base.find(' ') != std::string::npos) {
            fail(label->second, "label '" + c.label + "' must be the paper's label (eq:..., fig:..., sec:..., App:...), optionally with #short-name");
        }
        if (c.label.find('#') != std::string::npos && c.label.find('#') + 1 == c.label.size()) {
            fail(label->second, "label '" + c.label + "': empty short name after '#'");
        }
        auto kind = find(node, "kind");
        if (!kind) fail(node, "claim " + c.label + ": missing key 'kind'");
        c.kind = scalar(*kind, "kind");
        const KindInfo* info = find_kind(c.kind);
        if (info == nullptr) {
            std::vector<std::string> all;
            for (const auto& k : kind_table()) all.push_back(k.name);
            fail(kind->second, "claim " + c.label + ": unknown kind '" + c.kind + "'" + yaml::suggestion(c.kind, all, 3, "kinds"));
        }
        std::vector<std::string> allowed = common_keys();
        allowed.insert(allowed.end(), info->required.begin(), info->required.end());
        allowed.insert(allowed.end(), info->optional.begin(), info->optional.end());
        check_keys(node, allowed, "claim " + c.label + " (kind " + c.kind + ")");
        for (const auto& key : info->required) {
            if (!find(node, key)) fail(node, "claim " + c.label + ": kind " + c.kind + " needs '" + key + "'");
        }
        if (auto l = find(node, "latex")) c.latex = scalar(*l, "latex");
        if (auto n = find(node, "note")) c.note = scalar(*n, "note");
        if (auto u = find(node, "uses")) {
            const YAML::Node& list = u->second;
            if (!list.IsSequence()) fail(value_or_key(*u), "claim " + c.label + ": uses must be a list of the paper's labels");
            for (const auto& item : list) {
                const std::string used = item.IsScalar() ? item.Scalar() : std::string();
                const auto used_colon = used.find(':');
                if (used_colon == std::string::npos || used_colon == 0 || used_colon + 1 == used.size() || used.find_first_of(" #") != std::string::npos) {
                    fail(item, "claim " + c.label + ": uses: '" + used + "' is not a label of the paper (eq:..., fig:...)");
                }
                if (used == c.label.substr(0, c.label.find('#'))) fail(item, "claim " + c.label + ": uses its own label");
                c.uses.push_back(used);
            }
        }

        // statement: one relation or a list of them
        auto st = find(node, "statement");
        if (!st && info->needs_statement) fail(node, "claim " + c.label + ": missing key 'statement'");
        if (st) {
            if (st->second.IsScalar()) {
                c.statement.push_back(text_of(st->second));
            } else if (st->second.IsSequence() && st->second.size() > 0) {
                for (const auto& item : st->second) {
                    if (!item.IsScalar()) fail(item, "claim " + c.label + ": a statement entry must be text");
                    c.statement.push_back(text_of(item));
                }
            } else {
                fail(value_or_key(*st), "claim " + c.label + ": statement must be text or a list of texts");
            }
        }
        const bool words = c.kind == "trajectory";  // statement is "open" or "closed"
        for (std::size_t i = 0; i < c.statement.size(); ++i) {
            const YAML::Node item = st->second.IsSequence() ? st->second[i] : st->second;
            if (words) {
                if (c.statement[i].text != "open" && c.statement[i].text != "closed") {
                    fail(item, "claim " + c.label + ": a trajectory statement is 'open' or 'closed', got '" + c.statement[i].text + "'");
                }
                continue;
            }
            if (c.kind == "stability") {  // statement is "stable" or "unstable"
                if (c.statement[i].text != "stable" && c.statement[i].text != "unstable") {
                    fail(item, "claim " + c.label + ": a stability statement is 'stable' or 'unstable', got '" + c.statement[i].text + "'");
                }
                continue;
            }
            if (c.kind == "value") {
                const Relation rel = split_relation(c.statement[i].text);
                std::istringstream is(rel.parts.size() == 2 ? rel.parts[1] : "");
                double v = 0;
                std::string rest;
                if (rel.ops.size() != 1 || rel.ops.front() != "=" || !(is >> v) || (is >> rest)) {
                    fail(item, "claim " + c.label + ": a value statement reads \"expr = number\" with the printed number on the right, got '" + c.statement[i].text + "'");
                }
            }
            const bool need_relation = c.kind != "conserved";
            check_relation(c.statement[i].text, item, "claim " + c.label + ": statement", need_relation);
        }

        if (auto w = find(node, "where")) {
            if (!w->second.IsSequence()) fail(value_or_key(*w), "claim " + c.label + ": where must be a list of definitions \"X = expr\"");
            for (const auto& item : w->second) {
                if (!item.IsScalar()) fail(item, "claim " + c.label + ": a definition must be text \"X = expr\"");
                const Relation rel = split_relation(item.Scalar());
                if (rel.ops.size() != 1 || rel.ops.front() != "=") fail(item, "claim " + c.label + ": a definition must read \"X = expr\", got '" + item.Scalar() + "'");
                check_expression(rel.parts[0], item, "claim " + c.label + ": definition");
                check_expression(rel.parts[1], item, "claim " + c.label + ": definition");
                c.where.push_back(text_of(item));
            }
        }
        c.scope = context;
        read_scope(node, c.scope);
        if (auto t = find(node, "time")) {
            ClaimField f;
            f.scalar = text_of(t->second);
            f.where = at(t->second);
            if (!is_name(f.scalar.text)) fail(t->second, "claim " + c.label + ": time must be a name");
            c.fields["time"] = f;
        }

        // Kind-specific and structural fields.
        for (const std::string key : {"restrict", "linearise", "solve_flow"}) {
            if (auto e = find(node, key)) c.fields[key] = read_field(*e, c.label);
        }
        for (const auto& key : info->required) c.fields[key] = read_field(*find(node, key), c.label);
        for (const auto& key : info->optional) {
            if (auto e = find(node, key)) c.fields[key] = read_field(*e, c.label);
        }
        validate_fields(c, node);
        return c;
    }

    ClaimField read_field(const Entry& e, const std::string& label) const {
        ClaimField f;
        f.where = at(value_or_key(e));
        if (e.second.IsScalar()) {
            f.shape = ClaimField::Shape::scalar;
            f.scalar = text_of(e.second);
        } else if (e.second.IsSequence()) {
            f.shape = ClaimField::Shape::list;
            for (const auto& item : e.second) {
                if (!item.IsScalar()) fail(item, "claim " + label + ": " + e.first.Scalar() + ": expected text entries");
                f.list.push_back(text_of(item));
            }
        } else if (e.second.IsMap()) {
            f.shape = ClaimField::Shape::map;
            for (const auto& entry : e.second) {
                if (!entry.second.IsScalar()) fail(entry.second, "claim " + label + ": " + e.first.Scalar() + "." + entry.first.Scalar() + ": expected text");
                f.map.emplace_back(entry.first.Scalar(), text_of(entry.second));
            }
        } else {
            fail(e.first, "claim " + label + ": " + e.first.Scalar() + " is empty");
        }
        return f;
    }

    void validate_fields(const Claim& c, const YAML::Node& node) const {
        auto node_of = [&](const std::string& key) {
            auto e = find(node, key);
            return e ? value_or_key(*e) : node;
        };
        auto want = [&](const std::string& key, ClaimField::Shape shape, const std::string& what) {
            const ClaimField* f = c.field(key);
            if (f == nullptr) return;
            if (f->shape != shape) fail(node_of(key), "claim " + c.label + ": " + key + " must be " + what);
        };
        auto expr_field = [&](const std::string& key) {
            const ClaimField* f = c.field(key);
            if (f == nullptr) return;
            if (f->shape != ClaimField::Shape::scalar) fail(node_of(key), "claim " + c.label + ": " + key + " must be an expression");
            check_relation(f->scalar.text, node_of(key), "claim " + c.label + ": " + key, false);
        };
        // The texts of a field that is a list or a single value; `what` says what the list holds.
        auto list_items = [&](const ClaimField& f, const std::string& key, const std::string& what) {
            if (f.shape == ClaimField::Shape::map) fail(node_of(key), "claim " + c.label + ": " + key + " must be a list of " + what);
            return f.shape == ClaimField::Shape::list ? f.list : std::vector<ClaimText>{f.scalar};
        };
        auto relations_field = [&](const std::string& key) {
            const ClaimField* f = c.field(key);
            if (f == nullptr) return;
            for (const auto& item : list_items(*f, key, "\"X = value\"")) {
                const Relation rel = split_relation(item.text);
                if (rel.ops.size() != 1 || rel.ops.front() != "=") fail(node_of(key), "claim " + c.label + ": " + key + ": expected \"X = value\", got '" + item.text + "'");
                check_relation(item.text, node_of(key), "claim " + c.label + ": " + key, true);
            }
        };
        auto names_map = [&](const std::string& key) {
            const ClaimField* f = c.field(key);
            if (f == nullptr) return;
            if (f->shape != ClaimField::Shape::map) fail(node_of(key), "claim " + c.label + ": " + key + " must be a map");
            for (const auto& [name, value] : f->map) {
                if (!is_name(name)) fail(node_of(key), "claim " + c.label + ": " + key + ": '" + name + "' is not a name");
                check_expression(value.text, node_of(key), "claim " + c.label + ": " + key + "." + name);
            }
        };
        auto names_list = [&](const std::string& key) {
            const ClaimField* f = c.field(key);
            if (f == nullptr) return;
            for (const auto& item : list_items(*f, key, "names")) {
                if (!is_name(item.text)) fail(node_of(key), "claim " + c.label + ": " + key + ": '" + item.text + "' is not a name");
            }
        };
        names_map("restrict");
        names_list("linearise");
        names_map("solve_flow");
        relations_field("point");
        relations_field("at");
        relations_field("from");
        relations_field("initial");
        names_map("perturbations");
        names_map("about");
        names_map("generator");
        names_list("system");
        expr_field("lagrangian");
        expr_field("integrand");
        expr_field("invariant");
        expr_field("separatrix");
        expr_field("function");
        expr_field("near");
        expr_field("exists");
        expr_field("premise");
        expr_field("equation");
        want("quantity", ClaimField::Shape::scalar, "'energy' or 'noether'");
        if (const ClaimField* q = c.field("quantity"); q && q->scalar.text != "energy" && q->scalar.text != "noether") {
            fail(node_of("quantity"), "claim " + c.label + ": quantity must be 'energy' or 'noether'");
        }
        if (c.kind == "lagrangian_quantity" && c.field("quantity")->scalar.text == "noether" && !c.has("generator")) {
            fail(node, "claim " + c.label + ": a Noether charge needs 'generator' (A: I*A, ...)");
        }
        if (const ClaimField* s = c.field("sign"); s && s->scalar.text != "1" && s->scalar.text != "-1") {
            fail(node_of("sign"), "claim " + c.label + ": sign must be 1 or -1");
        }
        want("over", ClaimField::Shape::scalar, "a name");
        want("unknown", ClaimField::Shape::scalar, "a name");
        want("compare_with", ClaimField::Shape::scalar, "a name");
        for (const std::string key : {"type", "closed", "order"}) want(key, ClaimField::Shape::scalar, "a single value");
        if (const ClaimField* t = c.field("type")) {
            static const std::set<std::string> types{"saddle", "centre", "center", "node", "focus", "minimum", "maximum"};
            if (types.count(t->scalar.text) == 0) fail(node_of("type"), "claim " + c.label + ": type must be saddle, centre, node, focus, minimum or maximum");
        }
        if (const ClaimField* t = c.field("closed"); t && t->scalar.text != "below" && t->scalar.text != "above") {
            fail(node_of("closed"), "claim " + c.label + ": closed must be 'below' or 'above' (trajectories are closed when the invariant is below/above the separatrix value)");
        }
        if (const ClaimField* t = c.field("order")) {
            const std::string& s = t->scalar.text;
            // The verifier reads it as an int and expands to that order: a bound keeps both finite.
            if (s.empty() || s.size() > 3 || !std::all_of(s.begin(), s.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; }) ||
                std::stoi(s) > max_claim_order) {
                fail(node_of("order"), "claim " + c.label + ": order must be a positive integer of at most " + std::to_string(max_claim_order) +
                                           ", got '" + s + "'");
            }
        }
        if (c.kind == "value" && c.has("unknown") != c.has("equation")) {
            fail(node, "claim " + c.label + ": 'unknown' and 'equation' go together (solve equation for unknown)");
        }
        if (c.kind == "value") {
            for (const auto& s : c.statement) {
                const Relation rel = split_relation(s.text);
                if (rel.ops.size() != 1 || rel.ops.front() != "=") fail(node_of("statement"), "claim " + c.label + ": a value statement reads \"expr = number\"");
                std::istringstream is(rel.parts[1]);
                double v = 0;
                std::string rest;
                if (!(is >> v) || (is >> rest)) fail(node_of("statement"), "claim " + c.label + ": the right side of a value statement must be the printed number, got '" + rel.parts[1] + "'");
            }
        }
    }

    std::string text_;
    std::filesystem::path directory_;
};

}  // namespace

const ClaimField* Claim::field(const std::string& name) const {
    auto it = fields.find(name);
    return it == fields.end() ? nullptr : &it->second;
}

const ClaimText& Claim::text(const std::string& name) const {
    const ClaimField* f = field(name);
    if (f == nullptr) throw InputError(location, "claim " + label + ": missing '" + name + "'");
    if (f->shape != ClaimField::Shape::scalar) throw InputError(f->where, "claim " + label + ": " + name + " must be a single value");
    return f->scalar;
}

const std::vector<std::pair<std::string, std::string>>& claim_kinds() {
    static const std::vector<std::pair<std::string, std::string>> out = [] {
        std::vector<std::pair<std::string, std::string>> v;
        for (const auto& k : kind_table()) v.emplace_back(k.name, k.description);
        return v;
    }();
    return out;
}

ClaimsFile load_claims(const std::filesystem::path& path) {
    const std::string file = path.string();
    if (!std::filesystem::exists(path)) throw InputError({file, 0, 0}, "no such file");
    if (std::filesystem::is_directory(path)) throw InputError({file, 0, 0}, "is a directory, expected a claims file");
    ClaimsFile out = parse_claims(yaml::read_input(path, "a claims file"), file, path.parent_path());
    if (out.spec.empty()) {
        std::string name = path.filename().string();
        const std::string suffix = ".claims.yaml";
        if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            name = name.substr(0, name.size() - suffix.size()) + ".yaml";
        }
        out.spec = path.parent_path() / name;
    }
    return out;
}

ClaimsFile parse_claims(const std::string& yaml_text, const std::string& file, const std::filesystem::path& directory) {
    try {
        return Loader(yaml_text, file, directory).run();
    } catch (const YAML::Exception& e) {
        throw InputError(yaml::location(file, e.mark), "YAML: " + e.msg);
    }
}

// ---------------------------------------------------------------------------------------
// Expression syntax

const std::set<std::string>& claim_functions() {
    static const std::set<std::string> f{"sin", "cos", "tan", "exp", "log", "sqrt", "abs", "conjugate", "acos", "asin", "atan",
                                         "sinh", "cosh", "tanh", "real_part", "imag_part"};
    return f;
}

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

// The argument list of a call starting at text[open] == '(': the arguments and the
// position after the closing parenthesis.
std::vector<std::string> call_arguments(const std::string& text, std::size_t open, std::size_t& end) {
    std::vector<std::string> args;
    int depth = 0;
    std::string current;
    for (std::size_t i = open; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch == '(') {
            if (depth++ > 0) current += ch;
            continue;
        }
        if (ch == ')') {
            if (--depth == 0) {
                args.push_back(trim(current));
                end = i + 1;
                return args;
            }
            current += ch;
            continue;
        }
        if (ch == ',' && depth == 1) {
            args.push_back(trim(current));
            current.clear();
            continue;
        }
        current += ch;
    }
    throw std::invalid_argument("unbalanced parentheses");
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

}  // namespace

RewrittenExpression rewrite_claim_expression(const std::string& text) {
    RewrittenExpression out;
    std::string& s = out.text;
    int depth = 0;
    for (std::size_t i = 0; i < text.size();) {
        const char ch = text[i];
        if (std::isalpha(static_cast<unsigned char>(ch)) != 0 || ch == '_') {
            std::size_t j = i;
            while (j < text.size() && word_char(text[j])) ++j;
            const std::string word = text.substr(i, j - i);
            std::size_t k = j;
            while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
            const bool call = k < text.size() && text[k] == '(';
            if (word == "diff") {
                if (!call) throw std::invalid_argument("diff must be called as diff(X, T) or diff(X, T, 2)");
                std::size_t end = 0;
                const auto args = call_arguments(text, k, end);
                if (args.size() != 2 && args.size() != 3) throw std::invalid_argument("diff takes (X, T) or (X, T, n)");
                std::string var = args[0];
                bool conj = false;
                if (var.rfind("conjugate(", 0) == 0 && var.back() == ')') {
                    conj = true;
                    var = trim(var.substr(10, var.size() - 11));
                }
                if (!is_name(var) || !is_name(args[1])) throw std::invalid_argument("diff(" + args[0] + ", " + args[1] + "): expected a variable and a time name");
                int order = 1;
                std::string second_time;
                if (args.size() == 3) {
                    if (is_name(args[2])) {  // diff(X, T0, T2)
                        order = 2;
                        if (args[2] != args[1]) second_time = args[2];
                    } else if (args[2] != "1" && args[2] != "2") {
                        throw std::invalid_argument("diff: only first and second derivatives are supported (diff(X, T, 2), diff(X, T0, T2))");
                    } else {
                        order = args[2] == "2" ? 2 : 1;
                    }
                }
                ClaimDerivative d;
                d.variable = conj ? var + "__conj" : var;
                d.time = args[1];
                d.order = order;
                d.second_time = second_time;
                d.placeholder = "DIFF" + std::to_string(order) + "__" + d.variable + "__" + d.time + (second_time.empty() ? "" : "__" + second_time);
                bool seen = false;
                for (const auto& other : out.derivatives) seen = seen || other.placeholder == d.placeholder;
                if (!seen) out.derivatives.push_back(d);
                s += d.placeholder;
                i = end;
                continue;
            }
            if (call) {
                if (claim_functions().count(word) == 0) throw std::invalid_argument("unknown function '" + word + "'");
                // Each takes one argument; GiNaC's parser accepts cos() and its eval then
                // dereferences the missing one (SIGSEGV in verify: found by scripts/fuzz).
                std::size_t call_end = 0;
                if (const auto args = call_arguments(text, k, call_end); args.size() != 1 || args.front().empty())
                    throw std::invalid_argument("'" + word + "' takes one argument, as in " + word + "(x)");
                s += word;
                i = j;
                continue;
            }
            if (word != "I" && word != "Pi") out.identifiers.insert(word);
            s += word;
            i = j;
            continue;
        }
        if (std::isdigit(static_cast<unsigned char>(ch)) != 0 || (ch == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])) != 0)) {
            // A number: decimals and exponents become exact rationals.
            std::size_t j = i;
            std::string digits;
            std::string frac;
            while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) != 0) digits += text[j++];
            bool decimal = false;
            if (j < text.size() && text[j] == '.') {
                decimal = true;
                ++j;
                while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) != 0) frac += text[j++];
            }
            long exponent = 0;
            if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
                std::size_t k = j + 1;
                int sign = 1;
                if (k < text.size() && (text[k] == '+' || text[k] == '-')) sign = text[k++] == '-' ? -1 : 1;
                std::string ed;
                while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])) != 0) ed += text[k++];
                if (!ed.empty()) {
                    decimal = true;
                    exponent = sign * std::stol(ed);
                    j = k;
                }
            }
            if (j < text.size() && word_char(text[j])) throw std::invalid_argument("malformed number near '" + text.substr(i, j - i + 1) + "'");
            if (!decimal) {
                s += digits;
            } else {
                std::string num = (digits.empty() ? "0" : digits) + frac;
                num.erase(0, std::min(num.find_first_not_of('0'), num.size() - 1));
                long shift = static_cast<long>(frac.size()) - exponent;
                std::string den = "1";
                if (shift > 0) {
                    den += std::string(static_cast<std::size_t>(shift), '0');
                } else if (shift < 0) {
                    num += std::string(static_cast<std::size_t>(-shift), '0');
                }
                s += "(" + num + "/" + den + ")";
            }
            i = j;
            continue;
        }
        if (ch == '(') ++depth;
        if (ch == ')' && --depth < 0) throw std::invalid_argument("unbalanced parentheses");
        if (ch == '=' || ch == '<' || ch == '>') throw std::invalid_argument("unexpected '" + std::string(1, ch) + "' inside an expression");
        if (ch == '$' || ch == '\\' || ch == '{' || ch == '}' || ch == ';' || ch == '&' || ch == '|') {
            throw std::invalid_argument("unexpected character '" + std::string(1, ch) + "' (statements are GiNaC text, LaTeX goes in 'latex')");
        }
        s += ch;
        ++i;
    }
    if (depth != 0) throw std::invalid_argument("unbalanced parentheses");
    return out;
}

Relation split_relation(const std::string& text) {
    Relation r;
    std::string current;
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch == '(') ++depth;
        if (ch == ')') --depth;
        if (depth == 0 && (ch == '=' || ch == '<' || ch == '>')) {
            std::string op(1, ch);
            if ((ch == '<' || ch == '>') && i + 1 < text.size() && text[i + 1] == '=') {
                op += '=';
                ++i;
            } else if (ch == '=' && i + 1 < text.size() && text[i + 1] == '=') {
                ++i;  // accept '==' as '='
            }
            r.parts.push_back(trim(current));
            r.ops.push_back(op);
            current.clear();
            continue;
        }
        current += ch;
    }
    r.parts.push_back(trim(current));
    return r;
}

}  // namespace secular
