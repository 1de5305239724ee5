#include "symbolic/engine/stated_equations.h"

#include "symbolic/spec/claims.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/spec/yaml_source.h"

#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace secular {

namespace {

using GiNaC::ex;

// The exponents a stated equation may hold, as a spec's (ginac_util.h).
constexpr int max_stated_exponent = max_exponent;

class Reader : private yaml::Reader {
public:
    Reader(std::string text, std::string file, const Spec& spec, const Derivation& derived)
        : yaml::Reader(std::move(file), Found::unnamed), text_(std::move(text)), spec_(spec), derived_(derived) {
        for (std::size_t i = 0; i < derived.timescales.size() && i < spec.timescales.size(); ++i) {
            const std::string name = GiNaC::ex_to<GiNaC::symbol>(derived.timescales[i]).get_name();
            if (spec.timescales[i] > 0) {
                slow_times_[name] = spec.timescales[i];
                slow_names_.push_back(name);
                slow_scales_.push_back(spec.timescales[i]);
            }
            table_[name] = derived.timescales[i];
        }
        for (const auto& p : spec.parameters) table_[p] = spec.symbols.at(p);
        table_[spec.small_name] = spec.small();
        for (const auto& info : derived.amplitudes) {
            table_[info.name] = info.symbol;
            amplitude_names_.push_back(info.name);
        }
    }

    StatedEquations run() {
        StatedEquations out;
        out.file = file();
        const YAML::Node root = load_root();
        check_keys(root, {"amplitude_equations", "note"}, "an amplitude equations file");
        const auto list = find(root, "amplitude_equations");
        if (!list) fail(root, "missing key 'amplitude_equations' (a list of \"diff(A,T1) = ...\")");
        out.where = at(list->first);
        expect_list(*list, "amplitude_equations");
        std::set<std::pair<std::string, int>> seen;
        for (const auto& item : list->second) {
            AmplitudeEquation eq = read_equation(item);
            if (!seen.insert({eq.amplitude, eq.timescale}).second)
                fail(item, "a second equation for d" + eq.amplitude + "/dT" + std::to_string(eq.timescale));
            out.stated.push_back(std::move(eq));
        }
        if (out.stated.empty()) fail(list->first, "amplitude_equations is empty");
        out.derivation = replaced(out.stated, list->first);
        return out;
    }

private:
    YAML::Node load_root() {
        const YAML::Node root = load(text_, "more than one YAML document");
        if (root.IsNull()) throw InputError({file(), 1, 0}, "empty file: expected amplitude_equations: [\"diff(A,T1) = ...\"]");
        if (!root.IsMap()) fail(root, "an amplitude equations file is a map with the key amplitude_equations");
        check_duplicates(root);
        return root;
    }

    // One side of a statement as GiNaC text, its names checked against the spec.
    ex side(const std::string& text, const YAML::Node& node, std::vector<ClaimDerivative>& derivatives) const {
        RewrittenExpression r;
        try {
            r = rewrite_claim_expression(text);
        } catch (const std::invalid_argument& e) {
            fail(node, "in '" + text + "': " + e.what());
        }
        if (const int depth = expression_nesting(r.text); depth > max_expression_nesting)
            fail(node, "nested " + std::to_string(depth) + " deep (parentheses and signs); at most " + std::to_string(max_expression_nesting) + " are read");
        GiNaC::symtab table;
        for (const auto& name : r.identifiers) {
            auto it = table_.find(name);
            if (it == table_.end()) {
                fail(node, "unknown name '" + name + "' in '" + text + "' (the amplitudes " + yaml::join(amplitude_names_) + ", the parameters, " +
                               spec_.small_name + " and the slow times " + yaml::join(slow_names_) + " may appear)");
            }
            if (slow_times_.count(name) == 0 && std::find(amplitude_names_.begin(), amplitude_names_.end(), name) == amplitude_names_.end() &&
                name != spec_.small_name && std::find(spec_.parameters.begin(), spec_.parameters.end(), name) == spec_.parameters.end()) {
                fail(node, "'" + name + "' in '" + text + "': the slow flow cannot depend on the fast time");
            }
            table[name] = it->second;
        }
        for (const auto& d : r.derivatives) {
            table[d.placeholder] = placeholder(d.placeholder);
            derivatives.push_back(d);
        }
        try {
            GiNaC::parser reader(table, true);
            const ex e = reader(r.text);
            if (const auto p = oversized_power(e, max_stated_exponent))
                fail(node, "the power " + short_number(p->op(0)) + "^" + short_number(p->op(1)) + " is too large (exponents at most " +
                               std::to_string(max_stated_exponent) + " in size)");
            return e;
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            std::string msg = e.what();
            if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
            fail(node, "cannot read '" + text + "': " + msg);
        }
    }

    [[nodiscard]] GiNaC::realsymbol placeholder(const std::string& name) const {
        auto it = placeholders_.find(name);
        if (it == placeholders_.end()) it = placeholders_.emplace(name, GiNaC::realsymbol(name)).first;
        return it->second;
    }

    AmplitudeEquation read_equation(const YAML::Node& item) const {
        if (!item.IsScalar()) fail(item, "each amplitude equation is a string \"diff(A,T1) = ...\"");
        const std::string text = item.Scalar();
        const Relation rel = split_relation(text);
        if (rel.ops.size() != 1 || rel.ops.front() != "=") fail(item, "expected an equation 'factor*diff(A,T1) = rhs', got '" + text + "'");
        for (const auto& part : rel.parts) {
            if (part.find_first_not_of(" \t") == std::string::npos) fail(item, "empty side in '" + text + "'");
        }
        std::vector<ClaimDerivative> derivatives;
        const ex lhs = side(rel.parts[0], item, derivatives);
        const ex rhs = side(rel.parts[1], item, derivatives);
        std::set<std::string> distinct;
        for (const auto& d : derivatives) distinct.insert(d.placeholder);
        if (distinct.size() != 1 || derivatives.front().order != 1 || !derivatives.front().second_time.empty())
            fail(item, "an amplitude equation holds exactly one first derivative diff(A,Tk), got '" + text + "'");
        const ClaimDerivative& d = derivatives.front();
        if (d.variable.size() > 6 && d.variable.compare(d.variable.size() - 6, 6, "__conj") == 0)
            fail(item, "state the equation of the amplitude, not of its conjugate: diff(A,Tk), got '" + text + "'");
        const AmplitudeInfo* info = nullptr;
        for (const auto& a : derived_.amplitudes) info = a.name == d.variable ? &a : info;
        if (info == nullptr) fail(item, "'" + d.variable + "' is not an amplitude of the spec's leading order (" + yaml::join(amplitude_names_) + ")");
        auto k = slow_times_.find(d.time);
        if (k == slow_times_.end()) fail(item, "'" + d.time + "' is not a slow time scale of the spec (" + yaml::join(slow_names_) + ")");

        const GiNaC::realsymbol p = placeholder(d.placeholder);
        const ex eq = (lhs - rhs).expand();
        if (!eq.is_polynomial(p) || eq.degree(p) != 1) fail(item, "the equation must be linear in diff(" + d.variable + "," + d.time + ")");
        const ex factor = eq.coeff(p, 1);
        for (const auto& a : derived_.amplitudes) {
            if (factor.has(a.symbol)) fail(item, "the factor of diff(" + d.variable + "," + d.time + ") must not hold an amplitude, got " + to_string(factor));
        }
        if (factor.is_zero() || factor.normal().is_zero()) fail(item, "the factor of diff(" + d.variable + "," + d.time + ") vanishes");
        const ex value = (-eq.coeff(p, 0) / factor).expand();
        for (auto it = value.preorder_begin(); it != value.preorder_end(); ++it) {
            if (!GiNaC::is_a<GiNaC::function>(*it)) continue;
            const std::string f = GiNaC::ex_to<GiNaC::function>(*it).get_name();
            if (f == "conjugate" && !it->op(0).is_equal(it->op(0).conjugate())) {
                // conjugate(A) of an amplitude is the one complex function the slow flow takes.
                bool amplitude = false;
                for (const auto& a : derived_.amplitudes) amplitude = amplitude || it->op(0).is_equal(a.symbol);
                if (!amplitude) fail(item, "conjugate() of '" + to_string(it->op(0)) + "': take the conjugate of an amplitude only, conjugate(A)");
            }
            if (f == "abs" || f == "real_part" || f == "imag_part") {
                for (const auto& a : derived_.amplitudes) {
                    if (it->op(0).has(a.symbol)) fail(item, f + "() of an amplitude: write |A|^2 as A*conjugate(A)");
                }
            }
        }
        if (info->rotor && !value.is_equal(value.conjugate()))
            fail(item, "the rate " + info->name + " is real: its equation must be real, got " + to_string(value));
        AmplitudeEquation out;
        out.amplitude = info->name;
        out.timescale = k->second;
        out.rhs = value;
        out.natural_factor = info->rotor ? ex(1) : ex(2 * GiNaC::I * info->frequency);
        return out;
    }

    // The derivation with the stated equations: every equation of an amplitude named in the
    // file replaced (0 on the slow scales not stated), the others kept.
    Derivation replaced(const std::vector<AmplitudeEquation>& stated, const YAML::Node& key) const {
        std::set<std::string> named;
        for (const auto& eq : stated) named.insert(eq.amplitude);
        for (const auto& info : derived_.amplitudes) {
            if (!info.rotor && named.count(info.name) == 0)
                fail(key, "no equation for the amplitude " + info.name + ": state the equations of every amplitude (" + yaml::join(amplitude_names_) + ")");
        }
        Derivation d = derived_;
        d.equations.clear();
        for (const auto& info : derived_.amplitudes) {
            if (named.count(info.name) == 0) {
                for (const auto& eq : derived_.equations) {
                    if (eq.amplitude == info.name) d.equations.push_back(eq);
                }
                continue;
            }
            for (const int k : slow_scales_) {
                AmplitudeEquation eq;
                eq.amplitude = info.name;
                eq.timescale = k;
                eq.rhs = 0;
                eq.natural_factor = info.rotor ? ex(1) : ex(2 * GiNaC::I * info.frequency);
                for (const auto& s : stated) {
                    if (s.amplitude == info.name && s.timescale == k) eq = s;
                }
                d.equations.push_back(eq);
            }
        }
        return d;
    }

    std::string text_;
    const Spec& spec_;
    const Derivation& derived_;
    GiNaC::symtab table_;                   // every name a statement may use
    std::map<std::string, int> slow_times_;  // T1 -> 1, ...
    std::vector<std::string> slow_names_;
    std::vector<int> slow_scales_;           // 1, 2, ... in the spec's order (increasing)
    std::vector<std::string> amplitude_names_;
    mutable std::map<std::string, GiNaC::realsymbol> placeholders_;
};

}  // namespace

std::string StatedEquations::key_text() const {
    std::string out = "\n# stated amplitude equations\n";
    for (const auto& eq : derivation.equations) out += "d" + eq.amplitude + "/dT" + std::to_string(eq.timescale) + " = " + to_string(eq.rhs) + "\n";
    return out;
}

StatedEquations load_stated_equations(const std::filesystem::path& path, const Spec& spec, const Derivation& derived) {
    return parse_stated_equations(yaml::read_input(path, "an amplitude equations file"), path.string(), spec, derived);
}

StatedEquations parse_stated_equations(const std::string& text, const std::string& file, const Spec& spec, const Derivation& derived) {
    return Reader(text, file, spec, derived).run();
}

}  // namespace secular
