// Claims about the spec's full equations of motion (Taylor expansions, potentials,
// changes of coordinates, energy rates), about the expansion itself (corrections, rotor
// rates, reconstruction of the physical solution), averages and printed numbers.
#include "verify/internal.h"

#include "symbolic/analysis/slow_flow.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace secular::verify_detail {

using GiNaC::ex;

namespace {

std::string placeholder_name(const std::string& var, const std::string& time, int order) {
    return "DIFF" + std::to_string(order) + "__" + var + "__" + time;
}

// The spec's right-hand sides in pool symbols, velocities as diff(q,t) placeholders.
struct FullSystem {
    std::vector<ex> coords;
    std::vector<ex> velocities;
    std::vector<ex> rhs;
    std::vector<std::string> names;
    ex time;
};

FullSystem full_system(Context& c) {
    FullSystem s;
    s.time = c.pool.real(c.spec.time_name);
    GiNaC::exmap vel;
    for (const auto& q : c.spec.coordinates) {
        const std::string ph = placeholder_name(q.name, c.spec.time_name, 1);
        c.pool.set_display(ph, "diff(" + q.name + "," + c.spec.time_name + ")", "\\dot{" + c.pool.tex(q.name) + "}");
        vel[c.pool.canon(c.spec.symbols.at(q.derivative_name))] = c.pool.real(ph);
    }
    for (const auto& q : c.spec.coordinates) {
        s.names.push_back(q.name);
        s.coords.push_back(c.pool.real(q.name));
        s.velocities.push_back(c.pool.real(placeholder_name(q.name, c.spec.time_name, 1)));
        s.rhs.push_back(c.pool.canon(q.rhs).subs(vel, GiNaC::subs_options::no_pattern));
    }
    return s;
}

int coordinate_index(const FullSystem& s, const std::string& name) {
    for (std::size_t i = 0; i < s.names.size(); ++i) {
        if (s.names[i] == name) return static_cast<int>(i);
    }
    return -1;
}

// An equation of motion as printed, "diff(q,t,2) = rhs" or any relation linear in one second
// derivative ("diff(u,t,2) + (1 + delta)*u - u^3 = 0"): the coordinate and q'' solved for.
struct MotionEquation {
    std::string coordinate;
    ex rhs;
};

MotionEquation equation_of_motion(Context& c, const Context::ParsedRelation& rel, const SourceLocation& where) {
    const std::string form = "an equation of motion reads 'diff(q,t,2) = rhs', or a relation linear in one diff(q,t,2)";
    if (rel.parts.size() != 2 || rel.ops.front() != "=") c.bad(where, form);
    const ClaimDerivative* second = nullptr;
    for (const auto& d : rel.derivatives) {
        if (d.order != 2) continue;
        if (second != nullptr && second->placeholder != d.placeholder) c.bad(where, form + " (this one has two)");
        second = &d;
    }
    if (second == nullptr) c.bad(where, form);
    const ex p = c.pool.real(second->placeholder);
    if (c.pool.real(second->placeholder).is_equal(rel.parts[0]) && !rel.parts[1].has(p)) return {second->variable, rel.parts[1]};
    const ex d = (rel.parts[0] - rel.parts[1]).expand();
    const ex a = d.coeff(p, 1);
    if (d.degree(p) != 1 || a.has(p) || a.is_zero()) c.bad(where, form + ": not linear in diff(" + second->variable + ",t,2)");
    return {second->variable, divide(-d.coeff(p, 0), a)};
}

}  // namespace

ClaimVerdict check_taylor(Context& c) {
    const FullSystem s = full_system(c);
    const int order = std::stoi(c.claim.text("order").text);
    GiNaC::symbol h("h__taylor");
    GiNaC::exmap scale;
    for (std::size_t i = 0; i < s.coords.size(); ++i) {
        scale[s.coords[i]] = h * s.coords[i];
        scale[s.velocities[i]] = h * s.velocities[i];
    }
    std::vector<std::string> dtext, dlatex, diffs;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        const MotionEquation eq = equation_of_motion(c, c.relation(st), st.where);
        const std::string& q = eq.coordinate;
        const int i = coordinate_index(s, q);
        if (i < 0) c.bad(st.where, q + " is not a coordinate of the spec");
        const ex f = s.rhs[static_cast<std::size_t>(i)].subs(scale, GiNaC::subs_options::no_pattern);
        const ex series = GiNaC::series_to_poly(f.series(h == 0, order + 1)).subs(h == 1).expand();
        const ex stated = c.with_definitions(eq.rhs).expand();
        dtext.push_back("diff(" + q + "," + c.spec.time_name + ",2) = " + c.text(series));
        dlatex.push_back("\\ddot{" + c.pool.tex(q) + "} = " + c.latex(series));
        if (!test_equal(stated, series, c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back("for " + q + ": printed - Taylor = " + c.text((stated - series).expand()));
        }
    }
    const std::string how = "Taylor expansion of the spec's equations to order " + std::to_string(order) + " in the coordinates";
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), how + ".");
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + " (" + how + ").");
}

ClaimVerdict check_potential(Context& c) {
    const FullSystem s = full_system(c);
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2) c.bad(st.where, "a potential reads 'U = expr'");
    const ex U = c.with_definitions(rel.parts[1]);
    std::vector<std::string> forces, forces_tex;
    std::optional<std::complex<double>> ratio;
    bool constant_ratio = true;
    for (std::size_t i = 0; i < s.coords.size(); ++i) {
        const ex force = -U.diff(GiNaC::ex_to<GiNaC::symbol>(s.coords[i]));
        forces.push_back("-dU/d" + s.names[i] + " = " + c.text(tidy(force)));
        forces_tex.push_back("-\\frac{\\partial U}{\\partial " + c.pool.tex(s.names[i]) + "} = " + c.latex(tidy(force)));
        for (int k = 0; k < 5; ++k) {
            const GiNaC::exmap m = c.sampler.point(c.pool, GiNaC::lst{force, s.rhs[i]}, 20 + k);
            const auto a = evaluate(force, m);
            const auto b = evaluate(s.rhs[i], m);
            if (!a || !b || std::abs(*b) < 1e-14) continue;
            const std::complex<double> r = *a / *b;
            if (!ratio) ratio = r;
            else if (std::abs(r - *ratio) > 1e-9 * (1 + std::abs(*ratio))) constant_ratio = false;
        }
    }
    std::vector<std::string> spec_eqs;
    for (std::size_t i = 0; i < s.coords.size(); ++i) spec_eqs.push_back(s.names[i] + "'' = " + c.text(s.rhs[i]));
    if (ratio && constant_ratio && std::abs(ratio->imag()) < 1e-12) {
        const double k = ratio->real();
        if (std::abs(k - 1) < 1e-9) return make_verdict(c, Verdict::holds, join(forces, "; "), join(forces_tex, " \\\\ "), "q'' = -dU/dq gives the spec's equations (" + join(spec_eqs, "; ") + ").");
        const GiNaC::numeric kr = exact_number(GiNaC::numeric(k));
        return make_verdict(c, Verdict::equivalent, join(forces, "; "), join(forces_tex, " \\\\ "),
                            "-dU/dq = " + c.text(kr) + " q'' for every coordinate: the equations are " + c.text(kr) +
                                " q'' = -dU/dq (kinetic energy " + c.text(kr / 2) + " sum q'^2, i.e. mass " + c.text(kr) +
                                " per normal mode; equivalently a rescaling of time by sqrt(" + c.text(kr) + ")); spec: " + join(spec_eqs, "; ") + ".");
    }
    return make_verdict(c, Verdict::fails, join(forces, "; "), join(forces_tex, " \\\\ "), "the forces -dU/dq are not proportional to the spec's right-hand sides (" + join(spec_eqs, "; ") + ").");
}

ClaimVerdict check_full_equations(Context& c) {
    const FullSystem spec_sys = full_system(c);
    // Original equations: diff(q_i, t, 2) = f_i.
    const ClaimField* from = c.claim.field("from");
    std::vector<ClaimText> items = from->shape == ClaimField::Shape::list ? from->list : std::vector<ClaimText>{from->scalar};
    std::vector<ex> old_coords;
    std::vector<ex> old_rhs;
    for (const auto& it : items) {
        const MotionEquation eq = equation_of_motion(c, c.relation(it), it.where);
        old_coords.push_back(c.pool.real(eq.coordinate));
        old_rhs.push_back(eq.rhs);
    }
    // New coordinates: definitions whose left side is a coordinate of the spec.
    std::vector<ex> new_coords;
    std::vector<ex> new_defs;
    GiNaC::exmap named;
    for (const auto& def : c.claim.where) {
        const Relation r = split_relation(def.text);
        const ex value = c.parse(r.parts[1], def.where);
        if (coordinate_index(spec_sys, r.parts[0]) >= 0) {
            new_coords.push_back(c.pool.real(r.parts[0]));
            new_defs.push_back(value);
        } else {
            named[c.pool.real(r.parts[0])] = value;
        }
    }
    auto named_subs = [&](ex e) {
        for (int k = 0; k < 10; ++k) {
            const ex y = e.subs(named, GiNaC::subs_options::no_pattern);
            if (y.is_equal(e)) break;
            e = y;
        }
        return e;
    };
    if (new_coords.size() != old_coords.size()) c.bad(c.claim.location, "full_equations: define each new coordinate (" + std::to_string(old_coords.size()) + ") in where");
    // Old coordinates in terms of the new ones (linear definitions).
    GiNaC::lst eqs;
    GiNaC::lst unknowns;
    for (std::size_t k = 0; k < new_coords.size(); ++k) eqs.append(new_coords[k] == named_subs(new_defs[k]));
    for (const auto& q : old_coords) unknowns.append(q);
    GiNaC::ex sol;
    try {
        sol = GiNaC::lsolve(eqs, unknowns);
    } catch (const std::exception& e) {
        c.bad(c.claim.location, std::string("full_equations: the new coordinates must be linear in the old ones: ") + e.what());
    }
    if (sol.nops() != old_coords.size()) c.bad(c.claim.location, "full_equations: cannot invert the change of coordinates");
    GiNaC::exmap back;
    for (std::size_t i = 0; i < sol.nops(); ++i) back[sol.op(i).lhs()] = sol.op(i).rhs();
    std::vector<std::string> dtext, dlatex, diffs;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        const MotionEquation eq = equation_of_motion(c, c.relation(st), st.where);
        const std::string& q = eq.coordinate;
        std::size_t k = new_coords.size();
        for (std::size_t j = 0; j < new_coords.size(); ++j) {
            if (c.pool.base_name(new_coords[j]) == q) k = j;
        }
        if (k == new_coords.size()) c.bad(st.where, q + " is not one of the new coordinates");
        const ex def = named_subs(new_defs[k]);
        ex acc = 0;
        for (std::size_t i = 0; i < old_coords.size(); ++i) acc += def.diff(GiNaC::ex_to<GiNaC::symbol>(old_coords[i])) * named_subs(old_rhs[i]);
        const ex derived = named_subs(acc).subs(back, GiNaC::subs_options::no_pattern);
        const ex stated = named_subs(eq.rhs);
        const ex shown = tidy(derived);
        const ClaimField* own_time = c.claim.field("time");  // the printed equations' time, when not the spec's
        dtext.push_back("diff(" + q + "," + (own_time ? own_time->scalar.text : c.spec.time_name) + ",2) = " + c.text(shown));
        dlatex.push_back("\\ddot{" + c.pool.tex(q) + "} = " + c.latex(shown));
        if (!test_equal(stated, derived, c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back("for " + q + ": printed - derived = " + c.text(tidy(stated - derived)));
        }
        // And the spec's own equation, for the record.
        const int si = coordinate_index(spec_sys, q);
        if (si >= 0 && !test_equal(stated, named_subs(spec_sys.rhs[static_cast<std::size_t>(si)]), c.pool, c.sampler).zero) {
            diffs.push_back("(the spec writes " + q + "'' = " + c.text(spec_sys.rhs[static_cast<std::size_t>(si)]) + ")");
        }
    }
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "the stated equations follow from the original ones by the change of coordinates.");
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + ".");
}

ClaimVerdict check_equations_of_motion(Context& c) {
    const FullSystem s = full_system(c);
    std::vector<std::string> dtext, dlatex, diffs;
    std::set<std::string> seen;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        const MotionEquation eq = equation_of_motion(c, c.relation(st), st.where);
        const int i = coordinate_index(s, eq.coordinate);
        if (i < 0) c.bad(st.where, eq.coordinate + " is not a coordinate of the spec");
        if (!seen.insert(eq.coordinate).second) c.bad(st.where, "a second equation for " + eq.coordinate);
        const ex& spec_rhs = s.rhs[static_cast<std::size_t>(i)];
        const ex stated = c.with_definitions(eq.rhs);
        dtext.push_back("diff(" + eq.coordinate + "," + c.spec.time_name + ",2) = " + c.text(spec_rhs));
        dlatex.push_back("\\ddot{" + c.pool.tex(eq.coordinate) + "} = " + c.latex(spec_rhs));
        if (!test_equal(stated, spec_rhs, c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back("for " + eq.coordinate + ": printed - spec = " + c.text(tidy((stated - spec_rhs).expand())));
        }
    }
    std::vector<std::string> missing;
    for (const auto& name : s.names) {
        if (!seen.count(name)) missing.push_back(name);
    }
    const std::string rest = missing.empty() ? "" : " (the claim states no equation for " + join(missing, ", ") + ")";
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "the printed equations, after the claim's definitions, are the spec's" + rest + ".");
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + rest + ".");
}

ClaimVerdict check_expansion(Context& c) {
    const ex eps = c.pool.real(c.spec.small_name);
    const ex time = c.pool.real(c.spec.time_name);
    std::vector<std::string> dtext, dlatex, diffs;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        const Relation r = split_relation(st.text);
        auto rel = c.relation(st);
        if (rel.parts.size() != 2 || rel.ops.front() != "=") c.bad(st.where, "an expansion reads 'q = eps^p*(q0 + eps*q1 + ...)' or 'Tk = eps^k*t'");
        const std::string lhs = r.parts[0];
        const ex stated = c.with_definitions(rel.parts[1]).expand();
        const auto coordinate = std::find_if(c.spec.coordinates.begin(), c.spec.coordinates.end(), [&](const Coordinate& q) { return q.name == lhs; });
        if (coordinate != c.spec.coordinates.end()) {
            // The printed terms against the spec's, power by power: the printed series stops
            // where it writes "...", so the spec may carry more terms, not fewer or others.
            ex spec_sum = 0;
            for (const auto& term : coordinate->expansion) spec_sum += GiNaC::pow(eps, term.power) * c.pool.real(term.unknown);
            dtext.push_back(lhs + " = " + c.text(spec_sum));
            dlatex.push_back(c.pool.tex(lhs) + " = " + c.latex(spec_sum));
            ex printed_rest = stated;
            std::vector<std::string> unmatched;
            for (const auto& term : coordinate->expansion) {
                const ex u = c.pool.real(term.unknown);
                const ex coefficient = stated.coeff(u, 1);
                if (coefficient.is_zero()) continue;
                printed_rest = (printed_rest - coefficient * u).expand();
                if (!test_equal(coefficient, GiNaC::pow(eps, term.power), c.pool, c.sampler).zero) {
                    unmatched.push_back(term.unknown + " has the factor " + c.text(coefficient) + " where the spec has " + c.text(GiNaC::pow(eps, term.power)));
                }
            }
            if (!printed_rest.is_zero()) unmatched.push_back("the printed terms " + c.text(printed_rest) + " are not in the spec's expansion");
            const ex leading = c.pool.real(coordinate->expansion.front().unknown);
            if (stated.coeff(leading, 1).is_zero()) unmatched.push_back("the spec's leading term " + c.text(leading) + " is not printed");
            if (!unmatched.empty()) {
                all = false;
                diffs.push_back("for " + lhs + ": " + join(unmatched, "; "));
            }
            continue;
        }
        // A time scale: Tk = eps^k t.
        std::optional<int> k;
        for (std::size_t j = 0; j < c.derivation.timescales.size(); ++j) {
            if (GiNaC::ex_to<GiNaC::symbol>(c.derivation.timescales[j]).get_name() == lhs) k = c.spec.timescales.at(j);
        }
        if (!k) c.bad(st.where, "'" + lhs + "' is neither a coordinate nor a time scale of the spec");
        const ex spec_scale = GiNaC::pow(eps, *k) * time;
        dtext.push_back(lhs + " = " + c.text(spec_scale));
        dlatex.push_back(c.pool.tex(lhs) + " = " + c.latex(spec_scale));
        if (!test_equal(stated, spec_scale, c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back("for " + lhs + ": printed " + c.text(stated) + ", the spec's " + c.text(spec_scale));
        }
    }
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "the printed expansion is the spec's, term by term.");
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + ".");
}

ClaimVerdict check_energy_rate(Context& c) {
    const FullSystem s = full_system(c);
    const ex L = c.parse(c.claim.text("lagrangian"));
    ex E = -L;
    for (std::size_t i = 0; i < s.coords.size(); ++i) E += s.velocities[i] * L.diff(GiNaC::ex_to<GiNaC::symbol>(s.velocities[i]));
    ex rate = E.diff(GiNaC::ex_to<GiNaC::symbol>(s.time));
    for (std::size_t i = 0; i < s.coords.size(); ++i) {
        rate += E.diff(GiNaC::ex_to<GiNaC::symbol>(s.coords[i])) * s.velocities[i];
        rate += E.diff(GiNaC::ex_to<GiNaC::symbol>(s.velocities[i])) * s.rhs[i];
    }
    rate = c.with_definitions(rate).expand();
    // A coordinate defined in `where` (u = 2 R sqrt(eps) cos(t + phi)) gives its velocity too.
    GiNaC::exmap vel;
    for (std::size_t i = 0; i < s.coords.size(); ++i) {
        const ex def = c.with_definitions(s.coords[i]);
        if (!def.is_equal(s.coords[i])) vel[s.velocities[i]] = def.diff(GiNaC::ex_to<GiNaC::symbol>(s.time));
    }
    rate = rate.subs(vel, GiNaC::subs_options::no_pattern);
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2) c.bad(st.where, "expected 'diff(H,t) = expr'");
    const ex stated = c.with_definitions(rel.parts[1]).subs(vel, GiNaC::subs_options::no_pattern);
    const ex shown = tidy(rate);
    const std::string lhs = split_relation(st.text).parts[0];
    const std::string detail = "energy " + c.text(tidy(c.with_definitions(E))) + " of the stated Lagrangian, differentiated along the spec's equations";
    if (test_equal(stated, rate, c.pool, c.sampler).zero) return make_verdict(c, Verdict::holds, lhs + " = " + c.text(shown), "\\frac{d\\mathcal{H}}{dt} = " + c.latex(shown), detail + ".");
    return make_verdict(c, Verdict::fails, lhs + " = " + c.text(shown), "\\frac{d\\mathcal{H}}{dt} = " + c.latex(shown),
                        detail + "; printed - derived = " + c.text(tidy(stated - rate)) + ".");
}

ClaimVerdict check_average(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2) c.bad(st.where, "expected 'average = expr'");
    const std::string over_name = c.claim.text("over").text;
    if (!c.known(over_name)) c.bad(c.claim.text("over").where, "over: unknown name " + over_name);
    const ex over = c.pool.real(over_name);
    const ex g = c.with_definitions(c.parse(c.claim.text("integrand")));
    const ex stated = c.with_definitions(rel.parts[1]);
    // Symbolically: the terms of the Fourier polynomial free of `over`.
    std::optional<ex> symbolic;
    {
        const ex e = combine_exponentials(trig_to_exponentials(g).expand());
        const std::vector<ex> terms = GiNaC::is_a<GiNaC::add>(e) ? std::vector<ex>(e.begin(), e.end()) : std::vector<ex>{e};
        ex avg = 0;
        bool fourier = true;
        for (const auto& t : terms) {
            ex arg = 0;
            ex rest = 1;
            const std::vector<ex> fs = GiNaC::is_a<GiNaC::mul>(t) ? std::vector<ex>(t.begin(), t.end()) : std::vector<ex>{t};
            for (const auto& f : fs) {
                if (GiNaC::is_a<GiNaC::function>(f) && GiNaC::ex_to<GiNaC::function>(f).get_name() == "exp") arg += f.op(0);
                else rest *= f;
            }
            if (rest.has(over)) {
                fourier = false;
                break;
            }
            const ex k = (arg.diff(GiNaC::ex_to<GiNaC::symbol>(over)) / GiNaC::I).expand();
            if (k.has(over) || !GiNaC::is_a<GiNaC::numeric>(k) || !GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) {
                fourier = false;
                break;
            }
            if (k.is_zero()) avg += t;
        }
        if (fourier) symbolic = exponentials_to_trig(avg);
    }
    bool ok = true;
    std::string how;
    std::string numeric_mean;
    if (symbolic) {
        ok = test_equal(*symbolic, stated, c.pool, c.sampler).zero;
        how = "the mean of the Fourier polynomial in " + over_name + " over a period";
    } else {
        // Numerically: (1/2pi) int_{-pi}^{pi} g d(over), Simpson's rule.
        how = "numerical mean over " + over_name + " in [-pi, pi] (Simpson, 2000 intervals)";
        for (int k = 0; k < 3 && ok; ++k) {
            GiNaC::exmap m = c.sampler.point(c.pool, GiNaC::lst{g, stated}, 40 + k);
            m.erase(over);
            const int n = 2000;
            double sum = 0;
            bool fine = true;
            for (int j = 0; j <= n && fine; ++j) {
                const double x = -M_PI + 2 * M_PI * j / n;
                GiNaC::exmap mm = m;
                mm[over] = GiNaC::numeric(x);
                const auto v = evaluate(g, mm);
                if (!v) {
                    fine = false;
                    break;
                }
                const double w = (j == 0 || j == n) ? 1 : (j % 2 == 1 ? 4 : 2);
                sum += w * v->real();
            }
            const double mean = sum * (2 * M_PI / n) / 3 / (2 * M_PI);
            const auto sv = evaluate(stated, m);
            if (!fine || !sv) {
                ok = false;
                how += "; could not evaluate";
                break;
            }
            if (numeric_mean.empty()) numeric_mean = "average = " + number(mean, 6) + " (numerically, at a sample point)";
            if (std::abs(mean - sv->real()) > 1e-7 * (1 + std::abs(sv->real()))) {
                ok = false;
                how += "; at a sample point the mean is " + number(mean) + ", the printed value " + number(sv->real());
            }
        }
    }
    const std::string derived = symbolic ? "average = " + c.text(tidy(*symbolic)) : numeric_mean;
    const std::string derived_latex = symbolic ? "\\langle\\cdot\\rangle = " + c.latex(tidy(*symbolic)) : "";
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, derived, derived_latex, how + ".");
}

namespace {

// The tolerance of a printed number: half a unit of its last digit.
double printed_tolerance(const std::string& text) {
    std::string s = text;
    int exponent = 0;
    const auto e = s.find_first_of("eE");
    if (e != std::string::npos) {
        exponent = std::stoi(s.substr(e + 1));
        s = s.substr(0, e);
    }
    int decimals = 0;
    const auto dot = s.find('.');
    if (dot != std::string::npos) decimals = static_cast<int>(s.size() - dot - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

}  // namespace

ClaimVerdict check_value(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    const Relation text_rel = split_relation(st.text);
    auto rel = c.relation(st);
    const double printed = std::stod(text_rel.parts[1]);
    const double tol = printed_tolerance(text_rel.parts[1]);
    auto resolve = [&](const ex& e, const std::vector<ClaimDerivative>& d) {
        bool flow = !d.empty();
        for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
            if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name().rfind("derived_", 0) == 0) flow = true;
        }
        return flow ? c.on_flow(e, d) : c.with_definitions(e);
    };
    ex lhs = resolve(rel.parts[0], rel.derivatives);
    std::string how = "evaluated from the definitions";
    if (c.claim.has("unknown")) {
        const ClaimText& un = c.claim.text("unknown");
        if (!c.known(un.text)) c.bad(un.where, "unknown: " + un.text + " is not a declared name");
        const ex u = c.pool.real(un.text);
        auto er = c.relation(c.claim.text("equation"));
        const ex eq = resolve(er.parts[0] - er.parts[1], er.derivatives);
        double x = 1;
        if (c.claim.has("near")) {
            const auto nv = evaluate(c.with_definitions(c.parse(c.claim.text("near"))), {});
            if (!nv) c.bad(c.claim.text("near").where, "near must be a number");
            x = nv->real();
        }
        // Secant iterations on the real line.
        double x0 = x;
        double x1 = x * (1 + 1e-3) + 1e-6;
        auto f = [&](double v) -> std::optional<double> {
            const auto r = evaluate(eq, GiNaC::exmap{{u, GiNaC::numeric(v)}});
            if (!r) return std::nullopt;
            return r->real();
        };
        auto f0 = f(x0);
        auto f1 = f(x1);
        bool converged = false;
        for (int k = 0; k < 100 && f0 && f1; ++k) {
            if (*f1 == *f0) break;
            const double x2 = x1 - *f1 * (x1 - x0) / (*f1 - *f0);
            x0 = x1;
            f0 = f1;
            x1 = x2;
            f1 = f(x1);
            if (f1 && std::abs(x1 - x0) <= 1e-14 * (1 + std::abs(x1))) {
                converged = true;
                break;
            }
        }
        if (!converged) return make_verdict(c, Verdict::fails, "", "", "could not solve " + c.claim.text("equation").text + " for " + un.text);
        lhs = lhs.subs(u == GiNaC::numeric(x1));
        how = "with " + un.text + " = " + number(x1, 8) + " solving " + c.claim.text("equation").text;
    }
    const auto v = evaluate(lhs, {});
    if (!v) c.bad(st.where, "the left side does not evaluate to a number (define every name in where): " + c.text(lhs));
    if (std::abs(v->imag()) > 1e-12 * (1 + std::abs(v->real()))) {
        return make_verdict(c, Verdict::fails, number(v->real()) + " + " + number(v->imag()) + "*I", "", "the value is not real (" + how + ").");
    }
    const double value = v->real();
    // The computed value at the printed precision.
    std::ostringstream shown;
    {
        const std::string& p = text_rel.parts[1];
        const auto e = p.find_first_of("eE");
        const auto dot = p.find('.');
        const int decimals = dot == std::string::npos ? 0 : static_cast<int>((e == std::string::npos ? p.size() : e) - dot - 1);
        if (e != std::string::npos) {
            shown << std::scientific << std::setprecision(decimals) << value;
        } else {
            shown << std::fixed << std::setprecision(decimals) << value;
        }
    }
    const std::string lhs_text = text_rel.parts[0];
    const std::string derived = lhs_text + " = " + shown.str() + " (" + number(value, 8) + ")";
    const bool ok = std::abs(value - printed) <= tol * (1 + 1e-9);
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, derived, "", "computed " + number(value, 8) + ", printed " + text_rel.parts[1] +
                                                                   " (tolerance " + number(tol, 3) + ", half a unit of the last printed digit); " + how + ".");
}

ClaimVerdict check_correction(Context& c) {
    std::vector<std::string> dtext, dlatex, diffs;
    bool all = true;
    for (const auto& st : c.claim.statement) {
        auto rel = c.relation(st);
        if (rel.parts.size() != 2 || !GiNaC::is_a<GiNaC::symbol>(rel.parts[0])) c.bad(st.where, "a correction reads 'X2 = expr'");
        const std::string name = c.pool.base_name(rel.parts[0]);
        const Correction* corr = nullptr;
        for (const auto& k : c.derivation.corrections) {
            if (k.unknown == name) corr = &k;
        }
        ex derived;
        if (corr != nullptr) {
            derived = c.pool.canon(corr->value);
        } else {
            auto it = c.derivation.leading_solutions.find(name);
            if (it == c.derivation.leading_solutions.end()) c.bad(st.where, name + " is not a correction nor a leading solution of the derivation");
            derived = c.pool.canon(it->second);
        }
        // `where:` applies to both sides: a correction printed in a and beta under
        // A = a/2*exp(I*beta) is compared with the derived one in a and beta too (and printed so).
        const ex stated = c.with_definitions(rel.parts[1]);
        derived = c.with_definitions(derived);
        dtext.push_back(name + " = " + c.text(derived));
        dlatex.push_back(c.pool.tex(name) + " = " + c.latex(derived));
        if (!test_equal(stated, derived, c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back(name + ": printed - derived = " + c.text(tidy(stated - derived)));
        }
    }
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "the derived correction.");
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + ".");
}

ClaimVerdict check_rotor_rate(Context& c) {
    const ClaimText& st = c.claim.statement.front();
    auto rel = c.relation(st);
    if (rel.parts.size() != 2 || !GiNaC::is_a<GiNaC::symbol>(rel.parts[0])) c.bad(st.where, "expected 'A0 = expansion'");
    const std::string name = c.pool.base_name(rel.parts[0]);
    const RotorRate* rate = nullptr;
    for (const auto& r : c.derivation.rotor_rates) {
        if (r.amplitude == name) rate = &r;
    }
    if (rate == nullptr) c.bad(st.where, name + " is not a rotor rate of the derivation");
    const ex derived = c.pool.canon(rate->expansion);
    const ex stated = c.with_definitions(rel.parts[1]);
    const ex eps = c.pool.real(c.spec.small_name);
    ex diff = (stated - derived).expand();
    std::string how = "exactly";
    if (const ClaimField* o = c.claim.field("order")) {
        const int k = std::stoi(o->scalar.text);
        diff = GiNaC::series_to_poly(diff.series(eps == 0, k));
        how = "up to O(" + c.spec.small_name + "^" + o->scalar.text + ")";
    }
    const bool ok = test_zero(diff, c.pool, c.sampler).zero;
    return make_verdict(c, ok ? Verdict::holds : Verdict::fails, name + " = " + c.text(derived), c.pool.tex(name) + " = " + c.latex(derived),
                        std::string(ok ? "the derived rate, " : "differs from the derived rate, ") + how + (ok ? "." : ": " + c.text(diff) + "."));
}

ClaimVerdict check_reconstruction(Context& c) {
    const ex eps = c.pool.real(c.spec.small_name);
    const ex t = c.pool.real(c.spec.time_name);
    // Time scales: T0 -> t, Tk -> eps^k t.
    GiNaC::exmap times;
    for (const auto& T : c.derivation.timescales) {
        const std::string n = GiNaC::ex_to<GiNaC::symbol>(T).get_name();
        const int k = std::stoi(n.substr(1));
        times[c.pool.real(n)] = pow(eps, k) * t;
    }
    auto leading_of = [&](const std::string& coordinate, bool derivative) -> ex {
        const Coordinate* q = nullptr;
        for (const auto& k : c.spec.coordinates) {
            if (k.name == coordinate) q = &k;
        }
        if (q == nullptr) return ex(0);
        const ExpansionTerm& lead = q->expansion.front();
        ex u = c.pool.canon(c.derivation.leading_solutions.at(lead.unknown));
        if (derivative) u = u.diff(GiNaC::ex_to<GiNaC::symbol>(c.pool.real("T0")));
        ex value = pow(eps, lead.power) * u;
        // The amplitudes through the claim's definitions (and prescribed solutions).
        if (c.has_flow() || c.claim.has("solve_flow") || !c.claim.where.empty()) {
            Flow& f = c.flow();
            value = f.express(value);
        }
        return value.subs(times, GiNaC::subs_options::no_pattern);
    };
    std::vector<std::string> dtext, dlatex, diffs;
    std::vector<std::pair<ex, ex>> pairs;  // stated, derived
    bool all = true;
    GiNaC::exmap at;
    if (const ClaimField* a = c.claim.field("at")) {
        for (const auto& p : parse_points(c, *a)) at = p;
    }
    for (const auto& st : c.claim.statement) {
        auto rel = c.relation(st);
        if (rel.parts.size() != 2) c.bad(st.where, "expected 'x = expr' or 'diff(x,t) = expr'");
        std::string coordinate;
        bool derivative = false;
        if (GiNaC::is_a<GiNaC::symbol>(rel.parts[0]) && !rel.derivatives.empty() && c.pool.real(rel.derivatives.front().placeholder).is_equal(rel.parts[0])) {
            coordinate = rel.derivatives.front().variable;
            derivative = true;
        } else if (GiNaC::is_a<GiNaC::symbol>(rel.parts[0])) {
            coordinate = c.pool.base_name(rel.parts[0]);
        }
        bool is_coordinate = false;
        for (const auto& k : c.spec.coordinates) is_coordinate = is_coordinate || k.name == coordinate;
        if (!is_coordinate) c.bad(st.where, "the left side must be a coordinate of the spec or diff(coordinate, t)");
        const ex derived = leading_of(coordinate, derivative).subs(at, GiNaC::subs_options::no_pattern);
        const ex stated = c.has_flow() ? c.flow().express(c.with_definitions(rel.parts[1])) : c.with_definitions(rel.parts[1]);
        const ex shown = tidy(derived);
        const std::string lhs = derivative ? "diff(" + coordinate + "," + c.spec.time_name + ")" : coordinate;
        dtext.push_back(lhs + " = " + c.text(shown));
        dlatex.push_back((derivative ? "\\dot{" + c.pool.tex(coordinate) + "}" : c.pool.tex(coordinate)) + " = " + c.latex(shown));
        pairs.emplace_back(stated, derived);
        if (!test_equal(stated, derived, c.pool, c.sampler).zero) {
            all = false;
            diffs.push_back(lhs + ": printed - derived = " + c.text(tidy(stated - derived)));
        }
    }
    std::string steps;
    if (c.has_flow() && !c.flow().steps.empty()) steps = " Amplitudes: " + join(c.flow().steps, "; ") + ".";
    if (all) return make_verdict(c, Verdict::holds, join(dtext, "; "), join(dlatex, " \\\\ "), "the leading-order solution of the expansion." + steps);
    // A relabelling of the claim's own phases or constants: s -> s + k*Pi/2, s -> -s.
    std::vector<std::string> own = c.claim.scope.constants;
    own.insert(own.end(), c.claim.scope.variables.begin(), c.claim.scope.variables.end());
    for (const auto& name : own) {
        const ex sym = c.pool.real(name);
        bool present = false;
        for (const auto& [st, d] : pairs) present = present || st.has(sym);
        if (!present) continue;
        const std::vector<std::pair<ex, std::string>> maps{
            {sym + GiNaC::Pi / 2, name + "_stated = " + name + "_derived + Pi/2"},
            {sym + GiNaC::Pi, name + "_stated = " + name + "_derived + Pi"},
            {sym - GiNaC::Pi / 2, name + "_stated = " + name + "_derived - Pi/2"},
            {-sym, name + "_stated = -" + name + "_derived"}};
        for (const auto& [to, what] : maps) {
            bool ok = true;
            for (const auto& [st, d] : pairs) ok = ok && test_equal(st.subs(sym == to), d, c.pool, c.sampler).zero;
            if (ok) {
                return make_verdict(c, Verdict::equivalent, join(dtext, "; "), join(dlatex, " \\\\ "),
                                    "equivalent under the relabelling " + what + " (a different phase convention). " + join(diffs, "; ") + "." + steps);
            }
        }
    }
    return make_verdict(c, Verdict::fails, join(dtext, "; "), join(dlatex, " \\\\ "), join(diffs, "; ") + "." + steps);
}

}  // namespace secular::verify_detail
