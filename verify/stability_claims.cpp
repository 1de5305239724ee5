// Claims about fixed points, linearisations, eigenvalues, tongues, extrema, signs and
// implications over a domain, and open/closed trajectories.
#include "verify/internal.h"

#include "symbolic/algebra/canonical_order.h"
#include "symbolic/analysis/slow_flow.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace secular::verify_detail {

using GiNaC::ex;

namespace {

std::vector<ex> system_vars(Context& c) {
    Flow& f = c.flow();
    std::vector<ex> vars;
    if (const ClaimField* s = c.claim.field("system")) {
        std::vector<ClaimText> items = s->shape == ClaimField::Shape::list ? s->list : std::vector<ClaimText>{s->scalar};
        for (const auto& it : items) {
            const ex v = c.pool.is_complex(it.text) ? c.pool.z(it.text) : c.pool.real(it.text);
            if (!f.is_var(v)) c.bad(it.where, "system: '" + it.text + "' is not a variable of the flow after the definitions (" + [&] {
                std::vector<std::string> n;
                for (const auto& x : f.vars) n.push_back(c.text(x));
                return join(n, ", ");
            }() + ")");
            vars.push_back(v);
        }
        return vars;
    }
    for (const auto& v : f.vars) vars.push_back(v);
    return vars;
}

// A display of an expression at a point where angles given through cos(x) = c stay
// symbolic: plain values substituted, cos(x) replaced by c.
ex at_display(Context& c, const ex& e, const ClaimField& point) {
    std::vector<ClaimText> items = point.shape == ClaimField::Shape::list ? point.list : std::vector<ClaimText>{point.scalar};
    GiNaC::exmap plain;
    GiNaC::exmap trig;
    for (const auto& item : items) {
        const Relation rel = split_relation(item.text);
        const ex l = c.parse(rel.parts[0], item.where);
        const ex v = c.parse(rel.parts[1], item.where);
        if (GiNaC::is_a<GiNaC::symbol>(l)) {
            plain[l] = v;
        } else {
            trig[l] = v;
        }
    }
    ex x = trig_canonical(e.subs(plain, GiNaC::subs_options::no_pattern));
    x = x.subs(trig, GiNaC::subs_options::no_pattern);
    return tidy(x);
}

// Samples of the parameters (and constants) of an expression: numeric values by name.
std::vector<GiNaC::exmap> samples(Context& c, const ex& e, int n) {
    std::vector<GiNaC::exmap> out;
    for (int k = 0; k < n; ++k) out.push_back(c.sampler.point(c.pool, e, 100 + k));
    return out;
}

std::string canonical_type(const std::string& t) { return t == "center" ? "centre" : t; }

}  // namespace

ClaimVerdict check_fixed_point(Context& c) {
    Flow& f = c.flow();
    const std::vector<ex> vars = system_vars(c);
    const auto points = parse_points(c, *c.claim.field("point"));
    std::vector<std::string> problems;
    for (const auto& p : points) {
        for (const auto& v : vars) {
            const ex r = f.rhs.at(v).subs(p, GiNaC::subs_options::no_pattern);
            if (!test_zero(r, c.pool, c.sampler).zero) {
                problems.push_back("d" + c.text(v) + "/d" + f.time_name + " = " + c.text(at_display(c, f.rhs.at(v), *c.claim.field("point"))) + " != 0 there");
            }
        }
    }
    const std::string steps = f.steps.empty() ? "" : " Flow: " + join(f.steps, "; ") + ".";
    if (!problems.empty()) {
        return make_verdict(c, Verdict::fails, "not a fixed point", "", join(problems, "; ") + "." + steps);
    }
    std::string detail = "a fixed point of the derived flow in (";
    {
        std::vector<std::string> n;
        for (const auto& v : vars) n.push_back(c.text(v));
        detail += join(n, ", ") + ")";
    }
    std::string derived = "fixed point";
    std::string derived_latex;
    bool ok = true;
    // Existence condition.
    if (const ClaimField* ex_f = c.claim.field("exists")) {
        const Relation rel = split_relation(ex_f->scalar.text);
        if (rel.parts.size() != 3) c.bad(ex_f->where, "exists reads 'lower <= p <= upper'");
        const ex p = c.parse(rel.parts[1], ex_f->where);
        const ex lo = c.parse(rel.parts[0], ex_f->where);
        const ex hi = c.parse(rel.parts[2], ex_f->where);
        if (!GiNaC::is_a<GiNaC::symbol>(p)) c.bad(ex_f->where, "exists: the middle of 'lower <= p <= upper' must be a parameter");
        const auto lov = evaluate(lo, {});
        const auto hiv = evaluate(hi, {});
        if (!lov || !hiv) c.bad(ex_f->where, "exists: the bounds must be numbers");
        const double a = lov->real();
        const double b = hiv->real();
        const double w = b - a;
        // Over the parameter's declared range, else around the stated interval.
        double from = a - 0.5 * w;
        double to = b + 0.5 * w;
        if (c.sampler.has_range(c.pool.base_name(p))) {
            const Range r = c.sampler.range(c.pool.base_name(p));
            // A declared range that covers the stated interval and more is the domain of the claim.
            if (r.lower <= a && r.upper >= b && (r.lower < a || r.upper > b)) {
                from = r.lower;
                to = r.upper;
            }
        }
        std::vector<std::string> bad_points;
        for (int k = 0; k <= 40; ++k) {
            const double pv = from + (to - from) * (k + 0.5) / 41.0;
            const bool inside = pv > a && pv < b;
            bool real = true;
            for (const auto& pt : points) {
                for (const auto& [s, val] : pt) {
                    GiNaC::exmap m = c.sampler.point(c.pool, val, 7);
                    m[p] = exact_number(GiNaC::numeric(pv));
                    const auto v = evaluate(val, m);
                    if (!v || std::abs(v->imag()) > 1e-12) real = false;
                    const std::string name = c.pool.base_name(s);
                    if (v && c.sampler.has_range(name)) {
                        const Range r = c.sampler.range(name);
                        if (v->real() < r.lower - 1e-12 || v->real() > r.upper + 1e-12) real = false;
                    }
                }
            }
            if (real != inside) bad_points.push_back(c.text(p) + " = " + number(pv, 4) + (real ? " (exists)" : " (does not exist)"));
        }
        if (!bad_points.empty()) {
            ok = false;
            detail += "; the existence condition " + ex_f->scalar.text + " is not right: " + join(bad_points, ", ");
        } else {
            detail += "; it exists exactly for " + ex_f->scalar.text;
        }
    }
    if (const ClaimField* t = c.claim.field("type")) {
        if (vars.size() != 2) c.bad(t->where, "type needs a planar system (2 variables), give 'system'");
        std::set<std::string> kinds;  // the claim's words, one per type found
        bool centre = true;
        std::string example;
        for (const auto& pt : points) {
            const GiNaC::matrix J = jacobian_at(c, vars, pt);
            const ex tr = J(0, 0) + J(1, 1);
            const ex det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
            for (const auto& s : samples(c, tr + det, 6)) {
                const auto tv = evaluate(tr, s);
                const auto dv = evaluate(det, s);
                if (!tv || !dv) continue;
                const FixedPointType found = planar_type(tv->real(), dv->real());
                kinds.insert(claim_word(found));
                centre = centre && found == FixedPointType::centre;
                if (example.empty()) example = "trace " + number(tv->real()) + ", det " + number(dv->real());
            }
        }
        const GiNaC::matrix J0 = jacobian_at(c, vars, GiNaC::exmap{});
        const ex tr = at_display(c, J0(0, 0) + J0(1, 1), *c.claim.field("point"));
        const ex det = at_display(c, J0(0, 0) * J0(1, 1) - J0(0, 1) * J0(1, 0), *c.claim.field("point"));
        std::string type = kinds.size() == 1 ? *kinds.begin() : "depends on the parameters";
        derived = type;
        derived_latex = "\\text{" + type + "}: \\operatorname{tr} J = " + c.latex(tr) + ",\\ \\det J = " + c.latex(det);
        detail += "; Jacobian trace " + c.text(tr) + ", determinant " + c.text(det) + " (e.g. " + example + ")";
        if (kinds.size() == 1 && centre) detail += ": purely imaginary eigenvalues +-I*sqrt(det), a centre (elliptic point), not a node";
        if (canonical_type(t->scalar.text) != type) {
            ok = false;
            detail += "; the claim says " + t->scalar.text + ", the linearisation gives " + type;
        } else {
            detail += "; it is a " + type + " as stated";
        }
    }
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, derived, derived_latex, detail + "." + steps);
}

namespace {

struct Perturbation {
    ex symbol;   // dchi
    ex variable; // chi
};

std::vector<Perturbation> perturbations(Context& c) {
    std::vector<Perturbation> out;
    Flow& f = c.flow();
    for (const auto& [name, value] : c.claim.field("perturbations")->map) {
        const ex v = c.parse(value);
        if (!f.is_var(v)) c.bad(value.where, "perturbations: " + value.text + " is not a variable of the flow");
        out.push_back({c.pool.real(name), v});
    }
    return out;
}

}  // namespace

ClaimVerdict check_linearisation(Context& c) {
    Flow& f = c.flow();
    const std::vector<Perturbation> ps = perturbations(c);
    std::vector<ex> vars;
    for (const auto& p : ps) vars.push_back(p.variable);
    const auto points = parse_points(c, *c.claim.field("point"));
    const GiNaC::matrix J0 = jacobian_at(c, vars, GiNaC::exmap{});
    std::vector<std::string> dtext, dlatex, diffs;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        auto rel = c.relation(st);
        if (rel.parts.size() != 2) c.bad(st.where, "a linearised equation reads 'diff(dx,T) = ...'");
        // The left side: diff(p_i, T) or diff(p_i, T, 2).
        const ex lhs = rel.parts[0];
        const ClaimDerivative* d = nullptr;
        for (const auto& dd : rel.derivatives) {
            if (c.pool.real(dd.placeholder).is_equal(lhs)) d = &dd;
        }
        if (d == nullptr) c.bad(st.where, "the left side must be diff(perturbation, T) or diff(perturbation, T, 2)");
        std::size_t i = ps.size();
        for (std::size_t k = 0; k < ps.size(); ++k) {
            if (c.pool.base_name(ps[k].symbol) == d->variable) i = k;
        }
        if (i == ps.size()) c.bad(st.where, "diff of " + d->variable + ", which is not a perturbation");
        const ex rhs = f.express(rel.parts[1]);
        if (d->order == 1) {
            ex derived_rhs = 0;
            for (std::size_t j = 0; j < ps.size(); ++j) derived_rhs += at_display(c, J0(static_cast<unsigned>(i), static_cast<unsigned>(j)), *c.claim.field("point")) * ps[j].symbol;
            dtext.push_back("diff(" + c.text(ps[i].symbol) + "," + d->time + ") = " + c.text(derived_rhs));
            dlatex.push_back("\\frac{d " + c.latex(ps[i].symbol) + "}{d " + tex_name(d->time) + "} = " + c.latex(derived_rhs));
            for (const auto& pt : points) {
                const GiNaC::matrix J = jacobian_at(c, vars, pt);
                for (std::size_t j = 0; j < ps.size(); ++j) {
                    const ex stated = rhs.expand().coeff(ps[j].symbol, 1).subs(pt, GiNaC::subs_options::no_pattern);
                    if (!test_equal(stated, J(static_cast<unsigned>(i), static_cast<unsigned>(j)), c.pool, c.sampler).zero) {
                        all = false;
                        const std::string msg = "coefficient of " + c.text(ps[j].symbol) + " in d" + c.text(ps[i].symbol) + ": printed " +
                                                c.text(tidy(rhs.expand().coeff(ps[j].symbol, 1))) + ", derived " +
                                                c.text(at_display(c, J0(static_cast<unsigned>(i), static_cast<unsigned>(j)), *c.claim.field("point")));
                        if (std::find(diffs.begin(), diffs.end(), msg) == diffs.end()) diffs.push_back(msg);
                    }
                }
            }
        } else {
            if (ps.size() != 2) c.bad(st.where, "a second-order statement needs exactly two perturbations (Cayley-Hamilton)");
            // x'' = tr(J) x' - det(J) x for a planar linear system.
            const ex tr0 = at_display(c, J0(0, 0) + J0(1, 1), *c.claim.field("point"));
            const ex det0 = at_display(c, J0(0, 0) * J0(1, 1) - J0(0, 1) * J0(1, 0), *c.claim.field("point"));
            ex vel = 0;
            for (const auto& dd : rel.derivatives) {
                if (dd.order == 1 && dd.variable == d->variable) vel = c.pool.real(dd.placeholder);
            }
            const ex derived_rhs = (tr0.is_zero() ? ex(0) : tr0 * (vel.is_zero() ? ex(c.pool.real("diff_" + c.text(ps[i].symbol))) : vel)) - det0 * ps[i].symbol;
            dtext.push_back("diff(" + c.text(ps[i].symbol) + "," + d->time + ",2) = " + c.text(derived_rhs));
            dlatex.push_back("\\frac{d^2 " + c.latex(ps[i].symbol) + "}{d " + tex_name(d->time) + "^2} = " + c.latex(derived_rhs));
            for (const auto& pt : points) {
                const GiNaC::matrix J = jacobian_at(c, vars, pt);
                const ex tr = J(0, 0) + J(1, 1);
                const ex det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
                const ex r = rhs.expand();
                const ex a = r.coeff(ps[i].symbol, 1).subs(pt, GiNaC::subs_options::no_pattern);
                const ex b = vel.is_zero() ? ex(0) : r.coeff(vel, 1).subs(pt, GiNaC::subs_options::no_pattern);
                if (!test_equal(a, -det, c.pool, c.sampler).zero || !test_equal(b, tr, c.pool, c.sampler).zero) {
                    all = false;
                    const std::string msg = "printed " + c.text(tidy(rhs)) + ", derived " + c.text(derived_rhs);
                    if (std::find(diffs.begin(), diffs.end(), msg) == diffs.end()) diffs.push_back(msg);
                }
            }
        }
    }
    const std::string steps = f.steps.empty() ? "" : " Flow: " + join(f.steps, "; ") + ".";
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "the linearisation of the derived flow at the point." + steps);
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + "." + steps);
}

ClaimVerdict check_eigenvalue(Context& c) {
    Flow& f = c.flow();
    const std::vector<ex> vars = system_vars(c);
    if (vars.size() != 2) c.bad(c.claim.location, "eigenvalue: needs a planar system (give 'system')");
    const auto points = parse_points(c, *c.claim.field("point"));
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2) c.bad(st.where, "expected 'sigma^2 = expr' or 'sigma = expr'");
    const ex lhs = rel.parts[0];
    const ex stated = f.express(rel.parts[1]);
    // sigma or sigma^2 on the left.
    ex sigma;
    int power = 1;
    if (GiNaC::is_a<GiNaC::symbol>(lhs)) {
        sigma = lhs;
    } else if (GiNaC::is_a<GiNaC::power>(lhs) && GiNaC::is_a<GiNaC::symbol>(lhs.op(0)) && lhs.op(1).is_equal(2)) {
        sigma = lhs.op(0);
        power = 2;
    } else {
        c.bad(st.where, "the left side must be sigma or sigma^2");
    }
    bool ok = true;
    std::string shown;
    for (const auto& pt : points) {
        const GiNaC::matrix J = jacobian_at(c, vars, pt);
        const ex tr = (J(0, 0) + J(1, 1)).expand();
        const ex det = (J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0)).expand();
        const ex disc = tr * tr / 4 - det;
        const ex s1 = tr / 2 + sqrt(disc);
        const ex s2 = tr / 2 - sqrt(disc);
        if (power == 2) {
            ok = ok && test_equal(pow(s1, 2), stated.subs(pt, GiNaC::subs_options::no_pattern), c.pool, c.sampler).zero &&
                 test_equal(pow(s2, 2), stated.subs(pt, GiNaC::subs_options::no_pattern), c.pool, c.sampler).zero;
        } else {
            ok = ok && (test_equal(s1, stated, c.pool, c.sampler).zero || test_equal(s2, stated, c.pool, c.sampler).zero);
        }
        if (shown.empty()) {
            const ex t = tidy(tr);
            const ex dd = tidy(det);
            if (t.is_zero()) {
                shown = c.text(sigma) + "^2 = " + c.text(tidy(-det));
            } else {
                shown = c.text(sigma) + " = " + c.text(tidy(s1)) + " or " + c.text(tidy(s2));
            }
            (void)dd;
        }
    }
    const std::string steps = f.steps.empty() ? "" : " Flow: " + join(f.steps, "; ") + ".";
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, shown, "", "eigenvalues of the Jacobian of the derived flow at the point." + steps);
}

ClaimVerdict check_tongue(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    const Relation rel = split_relation(st.text);
    if (rel.parts.size() != 3) c.bad(st.where, "a tongue reads 'lower <= p <= upper' (or with <)");
    const ex p = c.parse(rel.parts[1], st.where);
    if (!GiNaC::is_a<GiNaC::symbol>(p)) c.bad(st.where, "the middle of the tongue must be a parameter");
    const ex lo = c.with_definitions(c.parse(rel.parts[0], st.where));
    const ex hi = c.with_definitions(c.parse(rel.parts[2], st.where));
    TongueRequest req;
    req.parameter = c.pool.base_name(p);
    if (const ClaimField* a = c.claim.field("about")) {
        for (const auto& [name, value] : a->map) req.about[name] = c.parse(value);
    }
    Tongue t;
    try {
        t = find_tongue(c.analysis.flow, req);
    } catch (const ExpansionError& e) {
        return make_verdict(c, Verdict::fails, "", "", std::string("no tongue: ") + e.what());
    }
    const ex dl = c.pool.canon(t.lower);
    const ex du = c.pool.canon(t.upper);
    const std::string derived = c.text(dl) + " < " + req.parameter + " < " + c.text(du);
    const std::string derived_latex = c.latex(dl) + " < " + c.latex(p) + " < " + c.latex(du);
    const bool ok = test_equal(dl, lo, c.pool, c.sampler).zero && test_equal(du, hi, c.pool, c.sampler).zero;
    std::string detail = "computed tongue about the " + t.about;
    if (!t.steps.empty()) detail += " (" + join(t.steps, "; ") + ")";
    detail += "; determinant of the linearisation " + c.text(c.pool.canon(t.determinant)) + " < 0 inside";
    if (ok && (rel.ops[0] == "<=" || rel.ops[1] == "<=")) detail += "; at the end points the linearisation is degenerate (zero eigenvalues), not unstable";
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, derived, derived_latex, detail + ".");
}

namespace {

std::string flipped(const std::string& op) {
    if (op == "<") return ">=";
    if (op == "<=") return ">";
    if (op == ">") return "<=";
    if (op == ">=") return "<";
    return op;
}

// The claim's relation evaluated along the flow (or on definitions).
struct NumericRelation {
    std::vector<ex> parts;
    std::vector<std::string> ops;
};

NumericRelation numeric_relation(Context& c, const ClaimText& t, bool flow) {
    auto rel = c.relation(t);
    NumericRelation out;
    out.ops = rel.ops;
    for (const auto& p : rel.parts) out.parts.push_back(flow ? c.on_flow(p, rel.derivatives) : c.with_definitions(p));
    if (out.ops.empty()) c.bad(t.where, "expected an inequality, got '" + t.text + "'");
    return out;
}

// What a sample point must give values to: every part of the relations, each on its own.
// Their sum could cancel a variable (delta1^2 < 1/4 - mu^2 => delta1^2 + mu^2 - 1/4 < 0 sums
// to 2*delta1^2), which would then never be sampled and leave no point numeric.
ex sampled_parts(std::initializer_list<const NumericRelation*> relations) {
    GiNaC::lst parts;
    for (const NumericRelation* r : relations) {
        for (const auto& p : r->parts) parts.append(p);
    }
    return parts;
}

bool uses_flow(Context& c, const ClaimText& t) {
    std::string alias;
    if (const ClaimField* tf = c.claim.field("time")) alias = tf->scalar.text;
    for (const auto& part : split_relation(t.text).parts) {
        const RewrittenExpression r = rewrite_claim_expression(part);
        for (const auto& d : r.derivatives) {
            if (d.time == c.analysis.flow.T.get_name() || d.time == alias) return true;
        }
        for (const auto& id : r.identifiers) {
            if (id.rfind("derived_", 0) == 0) return true;
        }
    }
    for (const auto& def : c.claim.where) {
        const std::string name = split_relation(def.text).parts.front();
        for (const auto& amp : c.analysis.flow.amps) {
            if (amp.name == name) return true;
        }
    }
    return false;
}

// Evaluates a relation at a sample; nullopt when a side is not real there.
std::optional<bool> holds_at(Context& /*c*/, const NumericRelation& r, const GiNaC::exmap& m) {
    for (std::size_t i = 0; i < r.ops.size(); ++i) {
        const auto sign = compare_at(r.parts[i], r.parts[i + 1], m);
        if (!sign) return std::nullopt;
        const std::string& op = r.ops[i];
        const bool ok = op == "<" ? *sign < 0 : op == "<=" ? *sign <= 0 : op == ">" ? *sign > 0 : op == ">=" ? *sign >= 0 : *sign == 0;
        if (!ok) return false;
    }
    return true;
}

std::string point_text(Context& c, const GiNaC::exmap& m) {
    // The symbols by name: the map's own order is GiNaC's hash order.
    std::vector<ex> symbols;
    for (const auto& entry : m) symbols.push_back(entry.first);
    canonical_sort(symbols);
    std::vector<std::string> parts;
    for (const auto& s : symbols) {
        const ex& v = m.at(s);
        const auto x = evaluate(v, {});
        parts.push_back(c.text(s) + " = " + (x ? number(x->real(), 4) : c.text(v)));
    }
    return join(parts, ", ");
}

}  // namespace

ClaimVerdict check_sign(Context& c) {
    std::vector<std::string> details, derived;
    bool ok = true;
    int tested = 0;
    for (const auto& st : c.claim.statement) {
        const NumericRelation r = numeric_relation(c, st, uses_flow(c, st));
        const ex all = sampled_parts({&r});
        std::optional<std::string> counter;
        for (int k = 0; k < 400 && !counter; ++k) {
            const GiNaC::exmap m = c.sampler.point(c.pool, all, 1000 + k);
            const auto h = holds_at(c, r, m);
            if (!h) continue;
            ++tested;
            if (!*h) counter = point_text(c, m);
        }
        std::string expr = c.text(tidy(r.parts.front()));
        for (std::size_t i = 0; i < r.ops.size(); ++i) expr += " " + r.ops[i] + " " + c.text(tidy(r.parts[i + 1]));
        derived.push_back(expr);
        if (counter) {
            ok = false;
            // No variable left after the definitions (R = 0 in a relation of R): no point to name.
            details.push_back("'" + st.text + "' is violated " +
                              (counter->empty() ? "everywhere: after the definitions it reads " + expr + ", free of the variables" : "at " + *counter));
        }
    }
    if (tested == 0) return make_verdict(c, Verdict::fails, join(derived, "; "), "", "no sample point of the domain where both sides are real");
    std::string domain;
    {
        std::vector<std::string> ds;
        for (const auto& [name, r] : c.claim.scope.ranges) ds.push_back(name + " in [" + number(r.lower, 4) + ", " + number(r.upper, 4) + "]");
        domain = ds.empty() ? "(the default range [0.15, 0.85] of every name)" : join(ds, ", ");
    }
    if (ok) return make_verdict(c, Verdict::holds, join(derived, "; "), "", "holds at " + std::to_string(tested) + " sample points of the domain " + domain + ".");
    return make_verdict(c, Verdict::fails, join(derived, "; "), "", join(details, "; ") + " (domain " + domain + ").");
}

ClaimVerdict check_implication(Context& c) {
    const ClaimText& premise_text = c.claim.text("premise");
    const ClaimText& st = c.claim.statement.front();
    const bool flow = uses_flow(c, premise_text) || uses_flow(c, st);
    const NumericRelation premise = numeric_relation(c, premise_text, flow);
    const NumericRelation conclusion = numeric_relation(c, st, flow);
    if (conclusion.ops.size() != 1) c.bad(st.where, "the conclusion must be a single inequality");
    NumericRelation reversed = conclusion;
    reversed.ops[0] = flipped(conclusion.ops[0]);
    const ex all = sampled_parts({&premise, &conclusion});
    int premise_true = 0;
    int conclusion_true = 0;
    int reversed_true = 0;
    std::string counter;
    for (int k = 0; k < 2000; ++k) {
        const GiNaC::exmap m = c.sampler.point(c.pool, all, 5000 + k);
        const auto pr = holds_at(c, premise, m);
        if (!pr || !*pr) continue;
        const auto co = holds_at(c, conclusion, m);
        const auto re = holds_at(c, reversed, m);
        if (!co) continue;
        ++premise_true;
        if (*co) ++conclusion_true;
        else if (counter.empty()) counter = point_text(c, m);
        if (re && *re) ++reversed_true;
    }
    const std::string stated = split_relation(st.text).parts[0] + " " + conclusion.ops[0] + " " + split_relation(st.text).parts[1];
    const std::string rev = split_relation(st.text).parts[0] + " " + reversed.ops[0] + " " + split_relation(st.text).parts[1];
    // An implication whose premise is (almost) never met is not shown by the samples: never
    // `holds`, and the detail says it is inconclusive rather than false.
    if (premise_true == 0) {
        return make_verdict(c, Verdict::fails, "", "", "inconclusive: the premise '" + premise_text.text +
                                                    "' holds at none of the 2000 sample points of the domain: nothing supports the claim");
    }
    if (premise_true < 10) {
        return make_verdict(c, Verdict::fails, "", "", "inconclusive: the premise '" + premise_text.text + "' holds at only " +
                                                    std::to_string(premise_true) + " of the 2000 sample points of the domain: cannot support the claim");
    }
    if (conclusion_true == premise_true) {
        return make_verdict(c, Verdict::holds, stated, "", "wherever " + premise_text.text + " (" + std::to_string(premise_true) + " sample points), " + stated + ".");
    }
    if (reversed_true == premise_true) {
        return make_verdict(c, Verdict::fails, rev, "", "the premise " + premise_text.text + " implies the opposite, " + rev + " (at all " +
                                                     std::to_string(premise_true) + " sample points; counterexample to the claim: " + counter + ").");
    }
    return make_verdict(c, Verdict::fails, "", "", "counterexample: " + counter + " (" + std::to_string(premise_true - conclusion_true) + " of " +
                                                std::to_string(premise_true) + " sample points).");
}

ClaimVerdict check_extremum(Context& c) {
    const ex fn = c.with_definitions(c.parse(c.claim.text("function")));
    std::vector<ex> vars;
    const ClaimField* s = c.claim.field("system");
    std::vector<ClaimText> items = s->shape == ClaimField::Shape::list ? s->list : std::vector<ClaimText>{s->scalar};
    for (const auto& it : items) vars.push_back(c.pool.real(it.text));
    const auto points = parse_points(c, *c.claim.field("point"));
    const std::string stated = c.claim.text("type").text;
    std::set<std::string> kinds;
    bool critical = true;
    for (const auto& pt : points) {
        for (const auto& v : vars) {
            if (!test_zero(fn.diff(GiNaC::ex_to<GiNaC::symbol>(v)).subs(pt, GiNaC::subs_options::no_pattern), c.pool, c.sampler).zero) critical = false;
        }
        if (vars.size() != 2) c.bad(c.claim.location, "extremum: give two variables in 'system'");
        const ex fxx = fn.diff(GiNaC::ex_to<GiNaC::symbol>(vars[0]), 2).subs(pt, GiNaC::subs_options::no_pattern);
        const ex fyy = fn.diff(GiNaC::ex_to<GiNaC::symbol>(vars[1]), 2).subs(pt, GiNaC::subs_options::no_pattern);
        const ex fxy = fn.diff(GiNaC::ex_to<GiNaC::symbol>(vars[0])).diff(GiNaC::ex_to<GiNaC::symbol>(vars[1])).subs(pt, GiNaC::subs_options::no_pattern);
        for (int k = 0; k < 6; ++k) {
            const GiNaC::exmap m = c.sampler.point(c.pool, GiNaC::lst{fxx, fyy, fxy}, 300 + k);
            const auto a = evaluate(fxx, m);
            const auto b = evaluate(fyy, m);
            const auto h = evaluate(fxy, m);
            if (!a || !b || !h) continue;
            const double det = a->real() * b->real() - h->real() * h->real();
            const double scale = 1e-10 * (1 + std::abs(a->real() * b->real()) + h->real() * h->real());
            if (det < -scale) kinds.insert("saddle");
            else if (det > scale) kinds.insert(a->real() > 0 ? "minimum" : "maximum");
            else kinds.insert("degenerate");
        }
    }
    std::string detail;
    bool ok = critical;
    std::string type = kinds.size() == 1 ? *kinds.begin() : "depends on the parameters";
    if (!critical) {
        detail = "not a critical point of the function";
        type = "not critical";
    } else {
        detail = "critical point; the Hessian gives a " + type;
        if (type == "saddle") detail += " of the function (indefinite Hessian)";
        ok = type == stated;
    }
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, type, "", detail + (ok ? "" : "; the claim says " + stated) + ".");
}

ClaimVerdict check_trajectory(Context& c) {
    const ex inv = c.with_definitions(c.parse(c.claim.text("invariant")));
    const ex sep = c.with_definitions(c.parse(c.claim.text("separatrix")));
    const auto points = parse_points(c, *c.claim.field("at"));
    const std::string closed_when = c.claim.text("closed").text;
    const std::string stated = c.claim.statement.front().text;
    const GiNaC::exmap pt = points.front();
    const ex iv = inv.subs(pt, GiNaC::subs_options::no_pattern);
    const auto I = evaluate(iv, {});
    const auto S = evaluate(sep.subs(pt, GiNaC::subs_options::no_pattern), {});
    if (!I || !S) c.bad(c.claim.location, "trajectory: the invariant and the separatrix must evaluate to numbers at the point (define every parameter in where)");
    const bool closed = closed_when == "below" ? I->real() < S->real() : I->real() > S->real();
    const std::string type = closed ? "closed" : "open";
    const std::string detail = "invariant " + number(I->real(), 6) + " at the initial point, separatrix value " + number(S->real(), 6) + ": " +
                               (closed ? "inside" : "outside") + " the separatrix, a " + type + " trajectory";
    return make_verdict(c, type == stated ? Verdict::holds : Verdict::fails, type, "", detail + (type == stated ? "." : "; the claim says " + stated + "."));
}

}  // namespace secular::verify_detail
