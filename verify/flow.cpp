// Claims about the derived slow flow: amplitude equations, changes of variables,
// identities along the flow, constants of motion, Lagrangians, solutions.
#include "verify/internal.h"

#include "symbolic/analysis/polynomial_system.h"
#include "symbolic/analysis/slow_flow.h"

#include <algorithm>
#include <sstream>

namespace secular::verify_detail {

using GiNaC::ex;

namespace {

bool any_derived_name(const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name().rfind("derived_", 0) == 0) return true;
    }
    return false;
}

// Whether a claim's expressions must be read along the derived flow.
bool needs_flow(Context& c, const ex& e, const std::vector<ClaimDerivative>& d) {
    if (any_derived_name(e)) return true;
    // Derivatives along the slow time are along the flow; others (diff(F, chi), diff(x, tau))
    // differentiate definitions.
    std::string alias;
    if (const ClaimField* t = c.claim.field("time")) alias = t->scalar.text;
    for (const auto& x : d) {
        if (x.time == c.analysis.flow.T.get_name() || x.time == alias) return true;
    }
    if (c.claim.has("restrict") || c.claim.has("linearise") || c.claim.has("solve_flow")) return true;
    for (const auto& def : c.claim.where) {
        const std::string name = split_relation(def.text).parts.front();
        for (const auto& amp : c.analysis.flow.amps) {
            if (amp.name == name) return true;
        }
    }
    return false;
}

ex resolve(Context& c, const ex& e, const std::vector<ClaimDerivative>& d) {
    if (needs_flow(c, e, d)) return c.on_flow(e, d);
    return c.with_definitions(e);
}

// The placeholder symbol of a derivative.
ex placeholder(Context& c, const ClaimDerivative& d) { return c.pool.real(d.placeholder); }

ex variable_of(Context& c, const ClaimDerivative& d) {
    std::string var = d.variable;
    const bool conj = var.size() > 6 && var.compare(var.size() - 6, 6, "__conj") == 0;
    if (conj) var = var.substr(0, var.size() - 6);
    if (c.pool.is_complex(var)) return conj ? c.pool.zbar(var) : c.pool.z(var);
    return c.pool.real(var);
}

struct Rate {
    ex variable;     // pool symbol
    ex factor;       // the stated left-hand factor (2*I in 2*I*dA/dT)
    ex stated;       // the stated rate
    ex derived;      // the derived rate
    std::string lhs_text;
    std::string lhs_latex;
    std::string time;
    int timescale_of_statement = -1;
    SourceLocation where;
};

std::string rate_lhs_text(Context& c, const ex& factor, const ex& var, const std::string& time) {
    std::string f = c.text(factor);
    const std::string d = "diff(" + c.text(var) + "," + time + ")";
    if (factor.is_equal(1)) return d;
    if (factor.is_equal(-1)) return "-" + d;
    return (GiNaC::is_a<GiNaC::add>(factor) ? "(" + f + ")" : f) + "*" + d;
}

std::string rate_lhs_latex(Context& c, const ex& factor, const ex& var, const std::string& time) {
    const std::string d = "\\frac{d " + c.latex(var) + "}{d " + c.pool.tex(time) + "}";
    if (factor.is_equal(1)) return d;
    if (factor.is_equal(-1)) return "-" + d;
    return c.latex(factor) + " " + d;
}

// Reads "factor*diff(X,T) = rhs" statements and the derived rate of each X.
std::vector<Rate> read_rates(Context& c, bool allow_other_timescales) {
    std::vector<Rate> out;
    for (const auto& st : c.claim.statement) {
        auto rel = c.relation(st);
        if (rel.ops.size() != 1 || rel.ops.front() != "=") c.bad(st.where, "expected an equation 'factor*diff(X,T) = rhs', got '" + st.text + "'");
        if (rel.derivatives.size() != 1 || rel.derivatives.front().order != 1) {
            c.bad(st.where, "an equation of motion must contain exactly one first derivative diff(X,T), got '" + st.text + "'");
        }
        const ClaimDerivative& d = rel.derivatives.front();
        const ex p = placeholder(c, d);
        const ex eq = (rel.parts[0] - rel.parts[1]).expand();
        if (!eq.is_polynomial(p) || eq.degree(p) != 1) c.bad(st.where, "the equation must be linear in diff(" + d.variable + "," + d.time + ")");
        Rate r;
        r.where = st.where;
        r.variable = variable_of(c, d);
        r.factor = eq.coeff(p, 1);
        r.time = d.time;
        const ex rest = -eq.coeff(p, 0);
        Flow& f = c.flow();
        std::string alias;
        if (const ClaimField* t = c.claim.field("time")) alias = t->scalar.text;
        bool rotor = false;
        for (const auto& info : c.derivation.amplitudes) rotor = rotor || (info.rotor && info.name == d.variable);
        if ((d.time != f.time_name && d.time != alias) || rotor) {
            // Another time scale: compare with the derivation's equation there.
            if (!allow_other_timescales) c.bad(st.where, "the derived flow is on " + f.time_name + ", not " + d.time);
            const AmplitudeEquation* eqn = nullptr;
            for (const auto& e : c.derivation.equations) {
                if (e.amplitude == c.pool.base_name(r.variable) && "T" + std::to_string(e.timescale) == d.time) eqn = &e;
            }
            if (eqn == nullptr) c.bad(st.where, "no derived equation for d" + d.variable + "/d" + d.time);
            r.derived = c.pool.canon(eqn->rhs).expand();
            if (c.pool.is_bar(r.variable)) r.derived = c.pool.conj(r.derived);
            r.stated = c.with_definitions(divide(rest, r.factor));
            r.factor = c.with_definitions(r.factor);
        } else {
            r.stated = f.express(divide(rest, r.factor));
            r.factor = f.express(r.factor);
            if (f.is_var(r.variable)) {
                r.derived = f.rhs.at(r.variable);
            } else {
                r.derived = f.express(f.derivative(f.express(r.variable)));
            }
        }
        out.push_back(r);
    }
    return out;
}

bool is_complex_var(Context& c, const ex& v) { return c.pool.partner(v).has_value(); }

ex display_form(Context& c, const ex& e) {
    const ex x = combine_exponentials(e.expand());
    bool has_pairs = false;
    for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it) has_pairs = has_pairs || (GiNaC::is_a<GiNaC::symbol>(*it) && c.pool.partner(*it));
    return has_pairs ? x : tidy(x);
}

// Angle variables of the flow: those inside sin/cos.
std::vector<ex> angle_variables(Context& c) {
    std::vector<ex> out;
    Flow& f = c.flow();
    for (const auto& v : f.vars) {
        for (const auto& [k, r] : f.rhs) {
            bool inside = false;
            for (auto it = r.preorder_begin(); it != r.preorder_end(); ++it) {
                if (GiNaC::is_a<GiNaC::function>(*it)) {
                    const std::string n = GiNaC::ex_to<GiNaC::function>(*it).get_name();
                    if ((n == "sin" || n == "cos") && it->op(0).has(v)) inside = true;
                }
            }
            if (inside && std::none_of(out.begin(), out.end(), [&](const ex& o) { return o.is_equal(v); })) out.push_back(v);
        }
    }
    return out;
}

// For real equations: a shift of the angles by multiples of pi/4, and the complex conjugation of
// the amplitudes (the e^{-i w t} convention): the angles reflected (phi -> -phi of a polar form
// A = R*exp(I*phi)) with the variables the definitions make odd under it (Ai of A = Ar + I*Ai),
// their rates negated. Time reversal is searched only to say that it is what the claim would
// need (no equivalence): in a reversible flow it is the conjugation, found first.
EquivalenceSearch real_equivalence(Context& c, const std::vector<Rate>& rates) {
    EquivalenceSearch out;
    const std::vector<ex> angles = angle_variables(c);
    if (angles.size() > 2) return out;
    auto among = [](const std::vector<ex>& set, const ex& v) { return std::any_of(set.begin(), set.end(), [&](const ex& s) { return s.is_equal(v); }); };
    std::vector<ex> odd = angles;
    Flow& f = c.flow();
    for (const auto& v : f.conjugation_odd) {
        if (f.is_var(v) && !among(odd, v)) odd.push_back(v);
    }
    const int shifts = angles.empty() ? 1 : (angles.size() == 1 ? 8 : 64);
    const int reflections = odd.empty() ? 1 : 2;
    std::vector<std::string> reflected;
    for (const auto& a : odd) reflected.push_back(c.text(a) + " -> -" + c.text(a));
    for (int tau : {1, -1}) {
        for (int reflect = 0; reflect < reflections; ++reflect) {
            for (int code = 0; code < shifts; ++code) {
                int rest = code;
                GiNaC::exmap shift;
                std::vector<std::string> parts;
                if (reflect != 0) {
                    parts.push_back("complex conjugation (" + join(reflected, ", ") + ")");
                    for (const auto& v : odd) shift[v] = -v;
                }
                for (const auto& a : angles) {
                    const int k = rest % 8;
                    rest /= 8;
                    if (k == 0) continue;
                    shift[a] = (reflect != 0 ? -a : a) + GiNaC::numeric(k, 4) * GiNaC::Pi;
                    parts.push_back("angle shift " + c.text(a) + "_derived = " + std::string(reflect != 0 ? "-" : "") + c.text(a) + "_stated + " +
                                    c.text(GiNaC::numeric(k, 4) * GiNaC::Pi));
                }
                if (tau < 0) parts.push_back("time reversal (" + f.time_name + " -> -" + f.time_name + ")");
                if (parts.empty()) continue;
                bool all = true;
                for (const auto& r : rates) {
                    const int sign = tau * (reflect != 0 && among(odd, r.variable) ? -1 : 1);
                    const ex d = sign * r.derived.subs(shift, GiNaC::subs_options::no_pattern);
                    if (!test_equal(r.stated, d, c.pool, c.sampler).zero) {
                        all = false;
                        break;
                    }
                }
                if (!all) continue;
                if (tau < 0) {
                    out.refused = "not equivalent: these are the derived equations only under " + join(parts, "; ") +
                                  ", which is no change of convention (it turns decay into growth, a stable state into an unstable one)";
                    return out;
                }
                out.transformation = join(parts, "; ");
                return out;
            }
        }
    }
    return out;
}

ClaimVerdict compare_rates(Context& c, bool allow_other_timescales) {
    std::vector<Rate> rates = read_rates(c, allow_other_timescales);
    std::vector<std::string> derived_text, derived_latex, diffs;
    bool all = true;
    for (const auto& r : rates) {
        const ex shown = display_form(c, r.factor * r.derived);
        derived_text.push_back(rate_lhs_text(c, r.factor, r.variable, r.time) + " = " + c.text(shown));
        derived_latex.push_back(rate_lhs_latex(c, r.factor, r.variable, r.time) + " = " + c.latex(shown));
        const ZeroTest z = test_equal(r.stated, r.derived, c.pool, c.sampler);
        if (!z.zero) {
            all = false;
            const ex delta = display_form(c, r.factor * (r.stated - r.derived));
            diffs.push_back("for d" + c.text(r.variable) + "/d" + r.time + ": printed - derived = " + c.text(delta) + (z.note.empty() ? "" : " (" + z.note + ")"));
        }
    }
    Flow& f = c.flow();
    const std::string steps = f.steps.empty() ? "" : " Flow: " + join(f.steps, "; ") + ".";
    if (all) {
        return make_verdict(c, Verdict::holds, join(derived_text, "; "), join(derived_latex, " \\\\ "), "the printed equations are the derived ones." + steps);
    }
    // Equivalences.
    bool complex_only = true;
    std::vector<std::string> names;
    std::vector<ex> stated, derived;
    std::string refused;  // why the nearest transformation found is none
    for (const auto& r : rates) {
        if (!is_complex_var(c, r.variable) || c.pool.is_bar(r.variable)) complex_only = false;
    }
    if (complex_only) {
        for (const auto& r : rates) {
            names.push_back(c.pool.base_name(r.variable));
            stated.push_back(r.stated);
            derived.push_back(r.derived);
        }
        const EquivalenceSearch eq = complex_equivalence(c, names, stated, derived);
        if (eq.transformation) {
            return make_verdict(c, Verdict::equivalent, join(derived_text, "; "), join(derived_latex, " \\\\ "),
                                "equivalent under " + *eq.transformation + ". " + join(diffs, "; ") + "." + steps);
        }
        refused = eq.refused;
    } else {
        const EquivalenceSearch eq = real_equivalence(c, rates);
        if (eq.transformation) {
            return make_verdict(c, Verdict::equivalent, join(derived_text, "; "), join(derived_latex, " \\\\ "),
                                "equivalent under " + *eq.transformation + ". " + join(diffs, "; ") + "." + steps);
        }
        refused = eq.refused;
    }
    return make_verdict(c, Verdict::fails, join(derived_text, "; "), join(derived_latex, " \\\\ "),
                        (refused.empty() ? "" : refused + ". ") + join(diffs, "; ") + "." + steps);
}

}  // namespace

ClaimVerdict check_amplitude_equation(Context& c) { return compare_rates(c, true); }

ClaimVerdict check_change_of_variables(Context& c) { return compare_rates(c, false); }

ClaimVerdict check_identity(Context& c) {
    std::vector<std::string> derived, derived_latex, diffs;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        auto rel = c.relation(st);
        if (rel.ops.size() != 1 || rel.ops.front() != "=") c.bad(st.where, "an identity reads 'lhs = rhs'");
        const ex l = resolve(c, rel.parts[0], rel.derivatives);
        const ex r = resolve(c, rel.parts[1], rel.derivatives);
        const ZeroTest z = test_equal(l, r, c.pool, c.sampler);
        // Both sides after the definitions (and along the flow).
        const ex shown_l = display_form(c, l);
        const ex shown_r = display_form(c, r);
        derived.push_back(c.text(shown_l) + " = " + c.text(shown_r));
        derived_latex.push_back(c.latex(shown_l) + " = " + c.latex(shown_r));
        if (!z.zero) {
            all = false;
            diffs.push_back("left - right = " + c.text(display_form(c, l - r)) + (z.note.empty() ? "" : " (" + z.note + ")"));
        }
    }
    std::string how = "checked exactly or at random points";
    if (c.has_flow() && !c.flow().steps.empty()) how += "; flow: " + join(c.flow().steps, "; ");
    if (all) return make_verdict(c, Verdict::holds, join(derived, "; "), join(derived_latex, " \\\\ "), "identity holds (" + how + ").");
    return make_verdict(c, Verdict::fails, join(derived, "; "), join(derived_latex, " \\\\ "), join(diffs, "; ") + " (" + how + ").");
}

ClaimVerdict check_conserved(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    const ex q = c.on_flow(rel.parts.size() == 2 ? rel.parts[1] : rel.parts[0], rel.derivatives);
    Flow& f = c.flow();
    const ex rate = f.express(f.derivative(q));
    const ZeroTest z = test_zero(rate, c.pool, c.sampler);
    const std::string name = rel.parts.size() == 2 ? split_relation(st.text).parts[0] : "Q";
    const std::string steps = f.steps.empty() ? "" : " Flow: " + join(f.steps, "; ") + ".";
    if (!z.zero) {
        const ex shown = tidy(rate);
        return make_verdict(c, Verdict::fails, "diff(" + name + "," + f.time_name + ") = " + c.text(shown),
                            "\\frac{d " + name + "}{d " + c.pool.tex(f.time_name) + "} = " + c.latex(shown),
                            "not conserved: its derivative along the derived flow is " + c.text(shown) + "." + steps);
    }
    std::string detail = "conserved: d" + name + "/d" + f.time_name + " = 0 along the derived flow" +
                         (z.symbolic ? " (exactly)" : " (at " + std::to_string(z.points) + " random points)") + "." + steps;
    if (const ClaimField* cw = c.claim.field("compare_with")) {
        const auto h = c.derived_invariant(cw->scalar.text);
        if (!h) c.bad(cw->where, "compare_with: the analysis found no invariant named " + cw->scalar.text);
        const ex hx = f.express(*h);
        const std::vector<GiNaC::numeric> factors{1, -1, 2, -2, GiNaC::numeric(1, 2), GiNaC::numeric(-1, 2), 4, -4, GiNaC::numeric(1, 4), GiNaC::numeric(-1, 4)};
        for (const auto& k : factors) {
            const ex d = (q - k * hx).expand();
            bool constant = true;
            for (const auto& v : f.vars) constant = constant && test_zero(d.diff(GiNaC::ex_to<GiNaC::symbol>(v)), c.pool, c.sampler).zero;
            if (!constant) continue;
            const bool same = test_zero(d, c.pool, c.sampler).zero;
            const std::string derived_text = name + " = " + c.text(tidy(hx));
            const std::string derived_tex = name + " = " + c.latex(tidy(hx));
            if (k == 1 && same) return make_verdict(c, Verdict::holds, derived_text, derived_tex, detail + " It is the derived " + cw->scalar.text + ".");
            std::string rel_text = k == 1 ? "" : (k == -1 ? "-" : c.text(k) + "*");
            std::string what = "sign/normalisation convention: " + name + " = " + rel_text + cw->scalar.text + "_derived";
            if (!same) what += " + const (const = " + c.text(tidy(d)) + ")";
            return make_verdict(c, Verdict::equivalent, derived_text, derived_tex, detail + " Compared with the derived invariant: " + what + ".");
        }
        return make_verdict(c, Verdict::holds, c.text(tidy(q)), c.latex(tidy(q)),
                            detail + " (It is not a multiple of the derived " + cw->scalar.text + " plus a constant: an independent invariant.)");
    }
    const ex shown = tidy(q);
    return make_verdict(c, Verdict::holds, name + " = " + c.text(shown), name + " = " + c.latex(shown), detail);
}

namespace {

// Velocities of a first-order Lagrangian in the flow's variables: placeholder -> variable.
struct Velocities {
    std::vector<ex> vars;   // state variables (z, zbar, ...)
    std::vector<ex> vel;    // their velocity placeholders
};

Velocities velocities_of(Context& c, const std::vector<ClaimDerivative>& ds) {
    Velocities v;
    Flow& f = c.flow();
    for (const auto& var : f.vars) {
        v.vars.push_back(var);
        ex vel;
        bool found = false;
        for (const auto& d : ds) {
            if (variable_of(c, d).is_equal(var) && d.order == 1) {
                vel = placeholder(c, d);
                found = true;
            }
        }
        if (!found) vel = c.pool.real("VEL__" + c.text(var));
        v.vel.push_back(vel);
    }
    return v;
}

// Euler-Lagrange equations solved for the velocities.
std::optional<std::vector<ex>> euler_lagrange(Context& c, const ex& L, const Velocities& v, std::string& problem) {
    Flow& f = c.flow();
    const std::size_t n = v.vars.size();
    std::vector<ex> eqs;
    for (std::size_t i = 0; i < n; ++i) {
        const ex p = L.diff(GiNaC::ex_to<GiNaC::symbol>(v.vel[i]));
        ex dp = p.diff(GiNaC::ex_to<GiNaC::symbol>(f.T));
        for (std::size_t j = 0; j < n; ++j) {
            dp += p.diff(GiNaC::ex_to<GiNaC::symbol>(v.vars[j])) * v.vel[j];
            if (!p.diff(GiNaC::ex_to<GiNaC::symbol>(v.vel[j])).expand().is_zero()) {
                problem = "the Lagrangian is not linear in the velocities (second-order Euler-Lagrange equations)";
                return std::nullopt;
            }
        }
        eqs.push_back((dp - L.diff(GiNaC::ex_to<GiNaC::symbol>(v.vars[i]))).expand());
    }
    std::vector<std::vector<ex>> a(n, std::vector<ex>(n));
    std::vector<ex> b(n);
    GiNaC::exmap zero;
    for (const auto& vel : v.vel) zero[vel] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) a[i][j] = eqs[i].diff(GiNaC::ex_to<GiNaC::symbol>(v.vel[j]));
        b[i] = -eqs[i].subs(zero, GiNaC::subs_options::no_pattern);
    }
    auto sol = solve_linear(a, b, c.pool, c.sampler);
    if (!sol) problem = "the Euler-Lagrange equations do not determine the velocities";
    return sol;
}

}  // namespace

ClaimVerdict check_lagrangian(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2) c.bad(st.where, "a Lagrangian reads 'L = expr'");
    Flow& f = c.flow();
    const ex L = f.express(rel.parts[1]);
    const Velocities v = velocities_of(c, rel.derivatives);
    std::string problem;
    const auto rates = euler_lagrange(c, L, v, problem);
    if (!rates) return make_verdict(c, Verdict::fails, "", "", problem + ".");
    // Only the rates of A, B, ... are compared below: those of conjugate(A), ... must be their
    // conjugates, else the Lagrangian is not real (1/4*A^-1 for 1/4*A^2 leaves dA/dT1 alone).
    for (std::size_t i = 0; i < v.vars.size(); ++i) {
        if (!c.pool.is_bar(v.vars[i])) continue;
        const auto partner = c.pool.partner(v.vars[i]);
        for (std::size_t j = 0; partner && j < v.vars.size(); ++j) {
            if (!v.vars[j].is_equal(*partner) || test_equal((*rates)[i], c.pool.conj((*rates)[j]), c.pool, c.sampler).zero) continue;
            return make_verdict(c, Verdict::fails, "Euler-Lagrange: diff(" + c.text(v.vars[i]) + "," + f.time_name + ") = " + c.text(display_form(c, (*rates)[i])), "",
                                "its Euler-Lagrange equation for " + c.text(v.vars[i]) + " is not the conjugate of that for " + c.text(v.vars[j]) +
                                    " (the Lagrangian is not real): it generates no flow of the amplitudes.");
        }
    }
    std::vector<std::string> dtext, dlatex, diffs;
    bool all = true;
    std::vector<std::string> names;
    std::vector<ex> stated, derived;
    for (std::size_t i = 0; i < v.vars.size(); ++i) {
        if (c.pool.is_bar(v.vars[i])) continue;
        const ex el = display_form(c, (*rates)[i]);
        dtext.push_back("Euler-Lagrange: diff(" + c.text(v.vars[i]) + "," + f.time_name + ") = " + c.text(el));
        dlatex.push_back("\\frac{d " + c.latex(v.vars[i]) + "}{d " + c.pool.tex(f.time_name) + "} = " + c.latex(el));
        if (!test_equal((*rates)[i], f.rhs.at(v.vars[i]), c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back("d" + c.text(v.vars[i]) + ": Euler-Lagrange - derived = " + c.text(display_form(c, (*rates)[i] - f.rhs.at(v.vars[i]))));
        }
        if (c.pool.partner(v.vars[i])) {
            names.push_back(c.pool.base_name(v.vars[i]));
            stated.push_back((*rates)[i]);
            derived.push_back(f.rhs.at(v.vars[i]));
        }
    }
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "its Euler-Lagrange equations are the derived amplitude equations.");
    if (names.size() * 2 == v.vars.size()) {
        const EquivalenceSearch eq = complex_equivalence(c, names, stated, derived);
        if (eq.transformation) {
            return make_verdict(c, Verdict::equivalent, join(dtext, "; "), join(dlatex, " \\\\ "),
                                "its Euler-Lagrange equations are the derived ones under " + *eq.transformation + ". " + join(diffs, "; "));
        }
        if (!eq.refused.empty()) diffs.insert(diffs.begin(), eq.refused);
    }
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + ".");
}

ClaimVerdict check_lagrangian_quantity(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2) c.bad(st.where, "expected 'Q = expr'");
    Flow& f = c.flow();
    std::vector<ClaimDerivative> ld;
    const ex L = f.express(c.parse(c.claim.text("lagrangian"), &ld));
    const Velocities v = velocities_of(c, ld);
    const std::string quantity = c.claim.text("quantity").text;
    ex q = 0;
    std::string what;
    if (quantity == "energy") {
        for (std::size_t i = 0; i < v.vars.size(); ++i) q += v.vel[i] * L.diff(GiNaC::ex_to<GiNaC::symbol>(v.vel[i]));
        q = q - L;
        what = "sum of diff(q,T)*dL/d(diff(q,T)) - L";
    } else {
        const ClaimField* g = c.claim.field("generator");
        for (const auto& [name, value] : g->map) {
            if (!c.pool.is_complex(name) && !c.known(name)) c.bad(value.where, "generator: unknown variable " + name);
            const ex dz = f.express(c.parse(value));
            const ex z = c.pool.is_complex(name) ? c.pool.z(name) : c.pool.real(name);
            for (std::size_t i = 0; i < v.vars.size(); ++i) {
                if (v.vars[i].is_equal(z)) q += L.diff(GiNaC::ex_to<GiNaC::symbol>(v.vel[i])) * dz;
                if (c.pool.is_complex(name) && v.vars[i].is_equal(c.pool.zbar(name))) q += L.diff(GiNaC::ex_to<GiNaC::symbol>(v.vel[i])) * c.pool.conj(dz);
            }
        }
        what = "Noether charge sum of dL/d(diff(q,T))*delta q";
    }
    // On shell: velocities from the derived flow where they remain.
    GiNaC::exmap on_shell;
    for (std::size_t i = 0; i < v.vars.size(); ++i) on_shell[v.vel[i]] = f.rhs.at(v.vars[i]);
    q = q.subs(on_shell, GiNaC::subs_options::no_pattern).expand();
    int sign = 1;
    if (const ClaimField* s = c.claim.field("sign")) sign = s->scalar.text == "-1" ? -1 : 1;
    const ex defined = sign * q;
    const ex stated = f.express(rel.parts[1]);
    const std::string name = split_relation(st.text).parts[0];
    const ex shown = tidy(defined);
    const std::string dtext = name + " = " + c.text(shown);
    const std::string dlatex = name + " = " + c.latex(shown);
    const std::string conv = sign < 0 ? " with the stated convention -" + name + " = " + what : " (" + name + " = " + what + ")";
    if (test_equal(stated, defined, c.pool, c.sampler).zero) return make_verdict(c, Verdict::holds, dtext, dlatex, "computed from the Lagrangian" + conv + ".");
    if (test_equal(stated, -defined, c.pool, c.sampler).zero) {
        return make_verdict(c, Verdict::equivalent, dtext, dlatex,
                            "sign convention: the printed " + name + " is minus the quantity computed from the Lagrangian" + conv + " (both are conserved).");
    }
    for (const GiNaC::numeric& k : {GiNaC::numeric(2), GiNaC::numeric(1, 2), GiNaC::numeric(-2), GiNaC::numeric(-1, 2)}) {
        if (test_equal(stated, k * defined, c.pool, c.sampler).zero) {
            return make_verdict(c, Verdict::equivalent, dtext, dlatex, "normalisation: the printed " + name + " is " + c.text(k) + " times the computed one" + conv + ".");
        }
    }
    return make_verdict(c, Verdict::fails, dtext, dlatex, "printed - computed = " + c.text(tidy(stated - defined)) + conv + ".");
}

// ---------------------------------------------------------------------------------------
// Solutions

ClaimVerdict check_solution(Context& c) {
    const ClaimField* eqf = c.claim.field("equation");
    std::vector<ClaimDerivative> eq_derivs;
    Context::ParsedRelation eqrel;
    bool algebraic = false;
    if (eqf != nullptr) {
        eqrel = c.relation(eqf->scalar);
        if (eqrel.ops.size() != 1 || eqrel.ops.front() != "=") c.bad(eqf->scalar.where, "equation must read 'lhs = rhs'");
        algebraic = eqrel.derivatives.empty();
    }
    std::vector<std::string> dtext, dlatex, details;
    bool all = true;
    bool equivalent = false;
    std::string equivalence;
    for (const auto& st : c.claim.statement) {
        auto rel = c.relation(st);
        bool squared = false;
        if (rel.parts.size() == 2 && GiNaC::is_a<GiNaC::power>(rel.parts[0]) && GiNaC::is_a<GiNaC::symbol>(rel.parts[0].op(0)) && rel.parts[0].op(1).is_equal(2)) {
            squared = true;
        } else if (rel.parts.size() != 2 || !GiNaC::is_a<GiNaC::symbol>(rel.parts[0])) {
            c.bad(st.where, "a solution reads 'X = expr' or 'X^2 = expr'");
        }
        const ex X = squared ? rel.parts[0].op(0) : rel.parts[0];
        const bool complex = c.pool.partner(X).has_value();
        const std::string xname = c.pool.base_name(X);

        auto residual_of = [&](const ex& sol) -> ex {
            if (algebraic) {
                ex e = resolve(c, eqrel.parts[0] - eqrel.parts[1], eqrel.derivatives);
                GiNaC::exmap m{{X, sol}};
                if (complex) m[*c.pool.partner(X)] = c.pool.conj(sol);
                return e.subs(m, GiNaC::subs_options::no_pattern);
            }
            Flow& f = c.flow();
            GiNaC::exmap m{{X, sol}};
            if (complex) m[*c.pool.partner(X)] = c.pool.conj(sol);
            if (eqf != nullptr) {
                ex e = eqrel.parts[0] - eqrel.parts[1];
                GiNaC::exmap dm;
                for (const auto& d : eqrel.derivatives) {
                    const ex var = variable_of(c, d);
                    ex val = var.is_equal(X) ? sol : (complex && var.is_equal(*c.pool.partner(X)) ? c.pool.conj(sol) : var);
                    ex rate = val.diff(GiNaC::ex_to<GiNaC::symbol>(f.T));
                    if (d.order == 2) rate = rate.diff(GiNaC::ex_to<GiNaC::symbol>(f.T));
                    dm[placeholder(c, d)] = rate;
                }
                return c.with_definitions(e.subs(dm, GiNaC::subs_options::no_pattern)).subs(m, GiNaC::subs_options::no_pattern);
            }
            if (!f.is_var(X)) c.bad(st.where, xname + " is not a variable of the derived flow");
            ex rhs = f.rhs.at(X).subs(m, GiNaC::subs_options::no_pattern);
            for (const auto& v : f.vars) {
                if (!v.is_equal(X) && !(complex && v.is_equal(*c.pool.partner(X))) && rhs.has(v)) {
                    c.bad(st.where, "the equation of " + xname + " involves other variables; restrict the flow first");
                }
            }
            return sol.diff(GiNaC::ex_to<GiNaC::symbol>(f.T)) - rhs;
        };
        auto initial_ok = [&](const ex& sol) {
            const ClaimField* init = c.claim.field("initial");
            if (init == nullptr || algebraic) return true;
            std::vector<ClaimText> items = init->shape == ClaimField::Shape::list ? init->list : std::vector<ClaimText>{init->scalar};
            for (const auto& item : items) {
                auto ir = c.relation(item);
                if (!ir.parts[0].is_equal(X)) continue;
                const ex t0 = sol.subs(c.flow().T == 0);
                if (!test_equal(t0, ir.parts[1], c.pool, c.sampler).zero) return false;
            }
            return true;
        };
        const ex sol = squared ? sqrt(c.with_definitions(rel.parts[1])) : c.with_definitions(rel.parts[1]);
        const ex res = residual_of(sol);
        const bool ode_ok = test_zero(res, c.pool, c.sampler).zero;
        const bool init_ok = initial_ok(sol);
        if (ode_ok && init_ok) {
            dtext.push_back(st.text);
            dlatex.push_back(c.latex(X) + " = " + c.latex(sol));
            continue;
        }
        all = false;
        // Candidates: conjugate, time reversal, relabelled constants.
        struct Candidate {
            ex value;
            std::string what;
            bool relabel;
        };
        std::vector<Candidate> cands;
        if (complex) cands.push_back({c.pool.conj(sol), "the complex conjugate of the printed expression", false});
        if (!algebraic) cands.push_back({sol.subs(c.flow().T == -c.flow().T), "the printed expression with time reversed", false});
        for (const auto& k : c.claim.scope.constants) {
            const ex s = c.pool.real(k);
            if (sol.has(s)) cands.push_back({sol.subs(s == -s), "the relabelling " + k + " -> -" + k, true});
        }
        bool found = false;
        for (const auto& cand : cands) {
            if (test_zero(residual_of(cand.value), c.pool, c.sampler).zero && initial_ok(cand.value)) {
                dtext.push_back(c.text(X) + " = " + c.text(tidy(cand.value)));
                dlatex.push_back(c.latex(X) + " = " + c.latex(tidy(cand.value)));
                if (cand.relabel && ode_ok) {
                    equivalent = true;
                    equivalence = cand.what;
                    details.push_back(st.text + " solves the equation but not the initial condition; it does under " + cand.what);
                } else {
                    details.push_back(std::string(ode_ok ? "the initial condition fails" : "not a solution: residual " + c.text(tidy(res))) +
                                      "; a solution is " + cand.what);
                }
                found = true;
                break;
            }
        }
        if (!found) {
            if (algebraic) {
                // The roots of the equation, when it is polynomial in X.
                const ex e = c.with_definitions(eqrel.parts[0] - eqrel.parts[1]).normal().numer().expand();
                if (GiNaC::is_a<GiNaC::symbol>(X) && e.is_polynomial(X) && !complex) {
                    const auto roots = solve_polynomials({e}, {GiNaC::ex_to<GiNaC::realsymbol>(X)});
                    std::vector<std::string> rs, rl;
                    for (const auto& s : roots.solutions) {
                        rs.push_back(c.text(tidy(s.values.at(X))));
                        rl.push_back(c.latex(tidy(s.values.at(X))));
                    }
                    if (!rs.empty()) {
                        dtext.push_back(c.text(X) + " in {" + join(rs, ", ") + "}");
                        dlatex.push_back(c.latex(X) + " \\in \\{" + join(rl, ", ") + "\\}");
                    }
                }
            }
            details.push_back(std::string(ode_ok ? "initial condition not met" : "not a solution: residual " + c.text(tidy(res))));
        }
    }
    const std::string how = algebraic ? "substituted into the equation" : (eqf ? "substituted into the stated equation" : "substituted into the derived flow");
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "a solution (" + how + ").");
    if (equivalent) return make_verdict(c, Verdict::equivalent, join(dtext, "; "), join(dlatex, " \\\\ "), join(details, "; ") + ".");
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(details, "; ") + " (" + how + ").");
}

}  // namespace secular::verify_detail
