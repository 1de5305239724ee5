#include "symbolic/print/analysis_printers.h"

#include "symbolic/algebra/ginac_util.h"
#include "symbolic/print/printers.h"

#include <cmath>
#include <sstream>

namespace secular {

using GiNaC::ex;
using nlohmann::json;

namespace {

std::string tname(const SlowFlow& flow) { return "T" + std::to_string(flow.timescale); }

std::string frame_text(const Analysis& a, std::size_t j) {
    return a.flow.amps[j].name + " = " + a.frame.new_names[j] + "*" +
           to_string(exp(GiNaC::I * a.frame.omega[j] * a.flow.T));
}

// Expressions of the flow print with public amplitude symbols (A, conjugate(A)).
ex pub(const SlowFlow& flow, const ex& e) { return flow.to_public(e); }

std::string fixed_point_values(const FixedPoint& fp, bool latex) {
    std::string s;
    for (const auto& [k, v] : fp.values) {
        if (!s.empty()) s += latex ? ",\\ " : ", ";
        s += k + " = " + (latex ? to_latex(v) : to_string(v));
    }
    return s.empty() ? "(any)" : s;
}

// Floating-point numbers (a point found numerically) print to 6 digits; exact ones as they are.
std::string number_or_expression(const ex& e) {
    if (!GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::ex_to<GiNaC::numeric>(e).is_rational()) return to_string(e);
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
    std::ostringstream os;
    os.precision(6);
    os << n.real().to_double();
    if (!n.imag().is_zero()) os << (n.imag() > 0 ? "+" : "-") << std::abs(n.imag().to_double()) << "*I";
    return os.str();
}

std::string stability_text(const std::optional<bool>& stable) {
    return !stable ? "stability undecided" : (*stable ? "stable" : "unstable");
}

json tristate(const std::optional<bool>& b) { return b ? json(*b) : json(nullptr); }

// The tongue's parameter as a symbol of the flow, so that it prints with its TeX name (the
// spec's `tex:`, else delta1 -> \delta_1) and in each export syntax; a real symbol of that
// name when the flow does not hold it.
ex parameter_symbol(const Analysis& a, const Tongue& t) {
    for (const ex& e : {t.determinant, t.lower, t.upper}) {
        if (auto s = symbol_named(e, t.parameter)) return *s;
    }
    for (const auto& amp : a.flow.amps) {
        if (auto s = symbol_named(amp.rhs, t.parameter)) return *s;
    }
    return GiNaC::realsymbol(t.parameter);
}

std::string at_text(const std::map<std::string, ex>& at) {
    std::string s;
    for (const auto& [k, v] : at) s += (s.empty() ? "" : ", ") + k + " = " + number_or_expression(v);
    return s;
}

void fixed_point_lines(std::ostream& os, const std::vector<FixedPoint>& points, const std::string& in) {
    if (!points.empty() && !points.front().at.empty()) {
        if (points.front().kind.empty()) {
            os << in << "(no closed form: the roots of the frequency-response relation at " << at_text(points.front().at) << ")\n";
        } else {
            os << in << "(numerical: Newton from 400 starts on the Cartesian slow flow at " << at_text(points.front().at) << ")\n";
        }
    }
    for (const auto& fp : points) {
        if (fp.at.empty()) {
            os << in << fixed_point_values(fp, false) << ": " << fp.classification << "; trace " << to_string(fp.trace) << ", det "
               << to_string(fp.determinant);
        } else {
            std::string values;
            for (const auto& [k, v] : fp.values) values += (values.empty() ? "" : ", ") + k + " = " + number_or_expression(v);
            os << in << values << ": " << fp.classification;
        }
        os << "; " << stability_text(fp.stable) << "; eigenvalues";
        for (const auto& e : fp.eigenvalues) os << " " << number_or_expression(e);
        for (const auto& c : fp.conditions) os << "; exists where " << to_string(c) << " >= 0";
        os << "\n";
        if (!fp.kind.empty()) os << in << "  " << fp.kind << (fp.note.empty() ? "" : "; " + fp.note) << "\n";
    }
}

std::string optional_number(const std::optional<double>& v) {
    if (!v) return "";
    std::ostringstream os;
    os.precision(7);
    os << *v;
    return os.str();
}

void pitchfork_lines(std::ostream& os, const Pitchfork& p, const std::string& in) {
    os << in << "semi-trivial state " << p.about << " (only " << p.excited << " excited): amplitude of " << p.coordinate << " " << to_string(p.semi_trivial) << "\n";
    os << in << "  the linearisation of " << p.about.substr(0, p.about.find(' ')) << " there: det " << to_string(p.condition) << ", trace " << to_string(p.trace)
       << "; the state loses stability to the coupled ones (a pitchfork) where det changes sign\n";
    if (!p.parameter.empty()) {
        os << in << "  pitchfork at " << p.parameter << " = ";
        if (!p.threshold.is_zero()) os << to_string(p.threshold) << (p.threshold_value ? " = " + optional_number(p.threshold_value) : "");
        else if (p.threshold_value) os << optional_number(p.threshold_value);
        else os << "(not found)";
        if (!p.at.empty()) os << " at " << at_text(p.at);
        os << "\n";
    }
    if (!p.saturation.is_zero()) {
        os << in << "  saturation: on every coupled state the amplitude of " << p.coordinate << " is " << to_string(p.saturation)
           << (p.saturation_value ? " = " + optional_number(p.saturation_value) : "") << ", whatever " << (p.parameter.empty() ? "the forcing" : p.parameter)
           << " (past the pitchfork the forced mode stays there and the other grows)\n";
    }
    if (!p.note.empty()) os << in << "  note: " << p.note << "\n";
}

json pitchfork_json(const Pitchfork& p) {
    json e = {{"about", p.about}, {"excited", p.excited}, {"coordinate", p.coordinate}, {"semi_trivial_amplitude", to_string(p.semi_trivial)},
              {"condition", to_string(p.condition)}, {"trace", to_string(p.trace)}};
    e["parameter"] = p.parameter.empty() ? json(nullptr) : json(p.parameter);
    e["threshold"] = p.threshold.is_zero() ? json(nullptr) : json(to_string(p.threshold));
    e["threshold_value"] = p.threshold_value ? json(*p.threshold_value) : json(nullptr);
    e["saturation"] = p.saturation.is_zero() ? json(nullptr) : json(to_string(p.saturation));
    e["saturation_value"] = p.saturation_value ? json(*p.saturation_value) : json(nullptr);
    e["at"] = json::object();
    for (const auto& [k, v] : p.at) e["at"][k] = to_string(v);
    if (!p.note.empty()) e["note"] = p.note;
    return e;
}

void response_lines(std::ostream& os, const FrequencyResponse& r, const std::string& in) {
    if (!r.relation.is_zero()) os << in << to_string(r.relation) << " = 0\n";
    if (!r.backbone.is_zero()) os << in << "backbone: " << r.parameter << " = " << to_string(r.backbone) << "\n";
    if (!r.peak_amplitude.is_zero()) {
        os << in << "peak: " << r.amplitude << " = " << number_or_expression(r.peak_amplitude) << " at " << r.parameter << " = "
           << number_or_expression(r.peak_parameter) << "\n";
    }
    if (!r.at.empty()) {
        os << in << "folds (saddle-nodes) at " << at_text(r.at) << ":";
        if (r.folds.empty()) os << " none";
        for (const auto& f : r.folds) os << " (" << r.parameter << " = " << f.parameter << ", " << r.amplitude << " = " << f.amplitude << ")";
        os << "\n";
    }
    if (!r.note.empty()) os << in << "note: " << r.note << "\n";
}

json fixed_point_json(const FixedPoint& fp, int order) {
    json v = json::object();
    for (const auto& [k, val] : fp.values) v[k] = to_string(val);
    json conds = json::array();
    for (const auto& c : fp.conditions) conds.push_back(to_string(c) + " >= 0");
    json jac = json::array();
    for (unsigned r = 0; r < fp.jacobian.rows(); ++r) {
        json row = json::array();
        for (unsigned c = 0; c < fp.jacobian.cols(); ++c) row.push_back(to_string(fp.jacobian(r, c)));
        jac.push_back(row);
    }
    json e = {{"values", v},
              {"conditions", conds},
              {"jacobian", jac},
              {"trace", to_string(fp.trace)},
              {"determinant", to_string(fp.determinant)},
              {"classification", fp.classification}};
    e["order"] = order;
    e["type"] = to_string(fp.type);
    e["stable"] = tristate(fp.stable);
    e["eigenvalues"] = json::array();
    for (const auto& ev : fp.eigenvalues) e["eigenvalues"].push_back(to_string(ev));
    if (!fp.at.empty()) {
        e["at"] = json::object();
        for (const auto& [k, value] : fp.at) e["at"][k] = to_string(value);
    }
    if (!fp.kind.empty()) {
        e["kind"] = fp.kind;
        e["copies"] = fp.copies;
        if (!fp.note.empty()) e["note"] = fp.note;
    }
    return e;
}

json response_json(const FrequencyResponse& r, int order) {
    json e = {{"parameter", r.parameter},
              {"amplitude", r.amplitude},
              {"coordinate", r.coordinate},
              {"amplitude_scale", to_string(r.amplitude_scale)},
              {"relation", to_string(r.relation)},
              {"backbone", r.backbone.is_zero() ? json(nullptr) : json(to_string(r.backbone))},
              {"peak", r.peak_amplitude.is_zero() ? json(nullptr)
                                                  : json{{"amplitude", to_string(r.peak_amplitude)}, {"parameter", to_string(r.peak_parameter)}}},
              {"folds", json::array()}};
    for (const auto& f : r.folds) e["folds"].push_back({{"parameter", f.parameter}, {"amplitude", f.amplitude}});
    e["at"] = json::object();
    for (const auto& [k, v] : r.at) e["at"][k] = to_string(v);
    if (!r.note.empty()) e["note"] = r.note;
    e["order"] = order;
    return e;
}

}  // namespace

std::string format_text(const Analysis& a, const std::string& title) {
    std::ostringstream os;
    os << title << ": analysis of the slow flow on " << tname(a.flow) << "\n";
    for (const auto& n : a.flow.notes) os << "  note: " << n << "\n";
    os << "\nAmplitude equations\n";
    for (const auto& amp : a.flow.amps) os << "  d" << amp.name << "/d" << tname(a.flow) << " = " << to_string(pub(a.flow, amp.rhs)) << "\n";
    for (const auto& st : a.flow.states) {
        os << "  d" << st.name << "/d" << tname(a.flow) << " = " << to_string(pub(a.flow, st.rhs)) << "   [real state]\n";
    }
    if (a.frame.needed) {
        os << "\nRotating frame (makes the flow autonomous)\n";
        if (!a.frame.found) os << "  none found\n";
        for (std::size_t j = 0; a.frame.found && j < a.frame.omega.size(); ++j) {
            if (!a.frame.omega[j].is_zero()) os << "  " << frame_text(a, j) << "\n";
        }
        for (const auto& amp : a.autonomous.amps) {
            os << "  d" << amp.name << "/d" << tname(a.flow) << " = " << to_string(pub(a.autonomous, amp.rhs)) << "\n";
        }
        for (const auto& st : a.autonomous.states) {
            os << "  d" << st.name << "/d" << tname(a.flow) << " = " << to_string(pub(a.autonomous, st.rhs)) << "\n";
        }
    }
    os << "\nPolar form";
    for (std::size_t j = 0; j < a.polar.radius.size(); ++j) {
        os << (j ? ", " : " ") << a.autonomous.amps[j].name << " = " << a.polar.radius[j] << "*exp(I*" << a.polar.phase[j] << ")";
    }
    os << "\n";
    for (const auto& eq : a.polar.equations) os << "  d" << eq.variable << "/d" << tname(a.flow) << " = " << to_string(eq.rhs) << "\n";
    for (const auto& eq : a.polar.states) os << "  d" << eq.variable << "/d" << tname(a.flow) << " = " << to_string(eq.rhs) << "\n";
    if (a.reduced.found) {
        os << "\nReduced phase: theta =";
        for (std::size_t j = 0; j < a.reduced.theta_coefficients.size(); ++j) {
            os << " " << (a.reduced.theta_coefficients[j] >= 0 ? "+" : "-") << std::abs(a.reduced.theta_coefficients[j]) << "*" << a.polar.phase[j];
        }
        os << "\n";
        for (const auto& eq : a.reduced.equations) os << "  d" << eq.variable << "/d" << tname(a.flow) << " = " << to_string(eq.rhs) << "\n";
        if (a.reduced.has_chi) {
            os << "  with N = " << a.polar.radius[0] << "^2 + ... conserved, chi = " << a.polar.radius[1] << "^2/N:\n";
            for (const auto& eq : a.reduced.chi_equations) os << "  d" << eq.variable << "/d" << tname(a.flow) << " = " << to_string(eq.rhs) << "\n";
        }
    }
    os << "\nConstants of motion (each checked: d/d" << tname(a.flow) << " = 0 along the flow)\n";
    if (a.invariants.empty()) os << "  none found\n";
    for (const auto& inv : a.invariants) {
        os << "  " << inv.name << " = " << to_string(pub(a.autonomous, inv.expression)) << "   [" << inv.origin
           << (inv.conserved ? ", conserved" : ", NOT conserved") << "]\n";
    }
    os << "\nFixed points";
    if (a.reduced.has_chi) os << " (of the (chi, theta) system with N = 1)";
    else if (a.autonomous.amps.size() == 1) os << " (" << a.autonomous.amps[0].name << " = x + I*y)";
    os << "\n";
    if (!a.fixed_points_skipped.empty()) {
        os << "  not computed: " << a.fixed_points_skipped << "\n";
    } else if (a.fixed_points.empty()) {
        os << "  none computed\n";
    }
    fixed_point_lines(os, a.fixed_points, "  ");
    if (!a.pitchforks.empty()) os << "\nPitchforks and saturation (closed form)\n";
    for (const auto& p : a.pitchforks) pitchfork_lines(os, p, "  ");
    for (const auto& r : a.frequency_response) {
        os << "\nFrequency response (the phase eliminated from the fixed points; " << r.amplitude << " = " << to_string(r.amplitude_scale) << "*"
           << a.polar.radius[0] << ", the amplitude of " << r.coordinate << ")\n";
        response_lines(os, r, "  ");
    }
    if (!a.limit_cycles.empty()) os << "\nLimit cycles (roots R > 0 of d" << a.polar.radius[0] << "/d" << tname(a.flow) << ")\n";
    for (const auto& c : a.limit_cycles) {
        os << "  " << a.polar.radius[0] << " = " << to_string(c.radius);
        for (const auto& [coord, amp] : c.amplitude) os << ", amplitude of " << coord << " " << to_string(amp);
        os << ": " << stability_text(c.stable) << " (exponent " << to_string(c.exponent) << " on " << tname(a.flow);
        if (c.orders > 1) os << "; through order " << c.orders << ": " << to_string(c.exponent_series);
        os << ")\n";
        os << "    frequency " << to_string(c.frequency) << " (" << c.orders << (c.orders == 1 ? " slow scale" : " slow scales") << ")";
        if (c.orders > 1 && !c.radius_series.is_equal(c.radius)) os << "; " << a.polar.radius[0] << " = " << to_string(c.radius_series);
        os << "\n";
        for (const auto& cond : c.conditions) os << "    exists where " << to_string(cond) << " >= 0\n";
    }
    if (!a.unsolved.empty()) os << "\nNot solved (reported, not dropped: the solver's bounds or its methods)\n";
    for (const auto& u : a.unsolved) os << "  " << u.stage << ": " << u.detail << "\n";
    if (a.reconstituted.orders > 1) {
        const auto& r = a.reconstituted;
        os << "\nReconstituted flow (" << r.orders << " slow scales as one flow on " << tname(a.flow) << "; docs/higher-orders.md)\n";
        for (const auto& amp : r.flow.amps) os << "  d" << amp.name << "/d" << tname(a.flow) << " = " << to_string(pub(r.flow, amp.rhs)) << "\n";
        for (const auto& eq : r.polar.equations) os << "  d" << eq.variable << "/d" << tname(a.flow) << " = " << to_string(eq.rhs) << "\n";
        if (!r.frequency.is_zero()) {
            os << "  frequency of the oscillation of amplitude " << to_string(r.amplitude_symbol) << " (of " << r.coordinate
               << "): " << to_string(r.frequency) << "\n";
        }
        if (!r.note.empty()) os << "  note: " << r.note << "\n";
        const std::string order = "order " + std::to_string(r.orders);
        if (!r.fixed_points.empty()) {
            os << "  fixed points through " << order << " (" << r.autonomous.amps[0].name << " = x + I*y)\n";
        }
        fixed_point_lines(os, r.fixed_points, "    ");
        for (const auto& fr : r.frequency_response) {
            os << "  frequency response through " << order << " (" << fr.amplitude << " = " << to_string(fr.amplitude_scale) << "*" << r.polar.radius[0]
               << ", the amplitude of " << fr.coordinate << ")\n";
            response_lines(os, fr, "    ");
        }
    }
    if (!a.tongues.empty()) os << "\nInstability tongues\n";
    for (const auto& t : a.tongues) {
        os << "  about the " << (t.about == "trivial state" ? t.about : "state " + t.about) << ": " << to_string(t.lower) << " < "
           << t.parameter << " < " << to_string(t.upper) << "   (det of the linearisation " << to_string(t.determinant) << " < 0)\n";
        for (const auto& s : t.steps) os << "    " << s << "\n";
        if (t.orders > 1) {
            os << "    to the order carried (the reconstituted flow, " << t.orders << " slow scales; docs/higher-orders.md):\n"
               << "      " << to_string(t.lower_series) << " < " << t.parameter << " < " << to_string(t.upper_series) << "\n";
        } else if (!t.series_note.empty()) {
            os << "    note: " << t.series_note << "\n";
        }
    }
    return os.str();
}

std::string format_latex(const Analysis& a, const std::string& title) {
    std::ostringstream os;
    const std::string T = "T_{" + std::to_string(a.flow.timescale) + "}";
    os << "% " << title << ": analysis of the slow flow (generated by secular)\n";
    os << "\\begin{align*}\n";
    for (const auto& amp : a.autonomous.amps) {
        // The amplitude as it prints in the right-hand side (A1 -> A_1, the spec's tex: name).
        os << "\\frac{\\partial " << to_latex(pub(a.autonomous, amp.a)) << "}{\\partial " << T << "} &= "
           << to_latex(pub(a.autonomous, amp.rhs)) << "\\\\\n";
    }
    for (const auto& st : a.autonomous.states) {
        os << "\\frac{\\partial " << to_latex(st.symbol) << "}{\\partial " << T << "} &= " << to_latex(pub(a.autonomous, st.rhs)) << "\\\\\n";
    }
    for (const auto& eq : a.polar.equations) {
        os << "\\frac{\\partial " << to_latex(eq.symbol) << "}{\\partial " << T << "} &= " << to_latex(eq.rhs) << "\\\\\n";
    }
    for (const auto& eq : a.polar.states) {
        os << "\\frac{\\partial " << to_latex(eq.symbol) << "}{\\partial " << T << "} &= " << to_latex(eq.rhs) << "\\\\\n";
    }
    if (a.reduced.has_chi) {
        for (const auto& eq : a.reduced.chi_equations) {
            os << "\\frac{\\partial " << to_latex(eq.symbol) << "}{\\partial " << T << "} &= " << to_latex(eq.rhs) << "\\\\\n";
        }
    }
    for (const auto& inv : a.invariants) os << inv.name << " &= " << to_latex(pub(a.autonomous, inv.expression)) << "\\\\\n";
    for (const auto& t : a.tongues) {
        os << to_latex(t.lower) << " &< " << to_latex(parameter_symbol(a, t)) << " < " << to_latex(t.upper) << "\\\\\n";
    }
    for (const auto& r : a.frequency_response) {
        if (!r.relation.is_zero()) os << to_latex(r.relation) << " &= 0 \\quad\\text{(frequency response)}\\\\\n";
    }
    for (const auto& c : a.limit_cycles) {
        for (const auto& [coord, amp] : c.amplitude) os << "a_{" << coord << "} &= " << to_latex(amp) << ",\\quad \\omega = " << to_latex(c.frequency) << "\\\\\n";
    }
    os << "\\end{align*}\n";
    return os.str();
}

json to_json(const Analysis& a) {
    json j;
    j["timescale"] = tname(a.flow);
    j["notes"] = a.flow.notes;
    j["flow"] = json::array();
    for (const auto& amp : a.flow.amps) j["flow"].push_back({{"amplitude", amp.name}, {"rhs", to_string(pub(a.flow, amp.rhs))}});
    j["real_states"] = json::array();
    for (std::size_t k = 0; k < a.autonomous.states.size(); ++k) {
        const auto& st = a.autonomous.states[k];
        json e = {{"state", st.name}, {"rhs", to_string(pub(a.autonomous, st.rhs))}};
        if (k < a.polar.states.size()) e["polar_rhs"] = to_string(a.polar.states[k].rhs);
        j["real_states"].push_back(e);
    }
    if (!a.fixed_points_skipped.empty()) j["fixed_points_skipped"] = a.fixed_points_skipped;
    j["rotating_frame"] = json::array();
    for (std::size_t k = 0; a.frame.found && k < a.frame.omega.size(); ++k) {
        if (a.frame.omega[k].is_zero()) continue;
        j["rotating_frame"].push_back({{"amplitude", a.flow.amps[k].name},
                                       {"new_amplitude", a.frame.new_names[k]},
                                       {"omega", to_string(a.frame.omega[k])},
                                       {"substitution", frame_text(a, k)}});
    }
    j["autonomous"] = json::array();
    for (const auto& amp : a.autonomous.amps) {
        j["autonomous"].push_back({{"amplitude", amp.name}, {"rhs", to_string(pub(a.autonomous, amp.rhs))}});
    }
    j["polar"] = json::array();
    for (const auto& eq : a.polar.equations) j["polar"].push_back({{"variable", eq.variable}, {"rhs", to_string(eq.rhs)}});
    if (a.reduced.found) {
        json r;
        r["theta_coefficients"] = a.reduced.theta_coefficients;
        r["equations"] = json::array();
        for (const auto& eq : a.reduced.equations) r["equations"].push_back({{"variable", eq.variable}, {"rhs", to_string(eq.rhs)}});
        if (a.reduced.has_chi) {
            r["chi_equations"] = json::array();
            for (const auto& eq : a.reduced.chi_equations) {
                r["chi_equations"].push_back({{"variable", eq.variable}, {"rhs", to_string(eq.rhs)}});
            }
        }
        j["reduced"] = r;
    }
    j["invariants"] = json::array();
    for (const auto& inv : a.invariants) {
        j["invariants"].push_back({{"name", inv.name},
                                   {"origin", inv.origin},
                                   {"expression", to_string(pub(a.autonomous, inv.expression))},
                                   {"conserved", inv.conserved}});
    }
    j["fixed_points"] = json::array();
    for (const auto& fp : a.fixed_points) j["fixed_points"].push_back(fixed_point_json(fp, 1));
    if (!a.pitchforks.empty()) {
        j["pitchforks"] = json::array();
        for (const auto& p : a.pitchforks) j["pitchforks"].push_back(pitchfork_json(p));
    }
    j["frequency_response"] = json::array();
    for (const auto& r : a.frequency_response) j["frequency_response"].push_back(response_json(r, 1));
    j["limit_cycles"] = json::array();
    for (const auto& c : a.limit_cycles) {
        json amp = json::object();
        for (const auto& [coord, v] : c.amplitude) amp[coord] = to_string(v);
        json conds = json::array();
        for (const auto& cond : c.conditions) conds.push_back(to_string(cond) + " >= 0");
        j["limit_cycles"].push_back({{"amplitude", amp},
                                     {"stable", tristate(c.stable)},
                                     {"frequency", to_string(c.frequency)},
                                     {"orders", c.orders},
                                     {"radius", to_string(c.radius)},
                                     {"radius_series", to_string(c.radius_series)},
                                     {"exponent", to_string(c.exponent)},
                                     {"exponent_series", to_string(c.exponent_series)},
                                     {"order", c.orders},
                                     {"conditions", conds}});
    }
    // What the solver left, by stage (key added in issue 21; absent keys unchanged).
    j["unsolved"] = json::array();
    for (const auto& u : a.unsolved) j["unsolved"].push_back({{"stage", u.stage}, {"detail", u.detail}});
    if (a.reconstituted.orders > 1) {
        const auto& r = a.reconstituted;
        json e = {{"orders", r.orders}, {"flow", json::array()}, {"polar", json::array()}};
        for (const auto& amp : r.flow.amps) e["flow"].push_back({{"amplitude", amp.name}, {"rhs", to_string(pub(r.flow, amp.rhs))}});
        for (const auto& eq : r.polar.equations) e["polar"].push_back({{"variable", eq.variable}, {"rhs", to_string(eq.rhs)}});
        if (!r.frequency.is_zero()) {
            e["frequency"] = {{"amplitude", to_string(r.amplitude_symbol)}, {"coordinate", r.coordinate}, {"expression", to_string(r.frequency)}};
        }
        if (!r.note.empty()) e["note"] = r.note;
        e["fixed_points"] = json::array();
        for (const auto& fp : r.fixed_points) e["fixed_points"].push_back(fixed_point_json(fp, r.orders));
        e["frequency_response"] = json::array();
        for (const auto& fr : r.frequency_response) e["frequency_response"].push_back(response_json(fr, r.orders));
        j["reconstituted"] = e;
    }
    j["tongues"] = json::array();
    for (const auto& t : a.tongues) {
        j["tongues"].push_back({{"parameter", t.parameter},
                                {"about", t.about},
                                {"lower", to_string(t.lower)},
                                {"upper", to_string(t.upper)},
                                {"determinant", to_string(t.determinant)},
                                {"trace", to_string(t.trace)},
                                {"steps", t.steps}});
        if (t.orders > 1) {
            j["tongues"].back()["reconstituted"] = {
                {"orders", t.orders}, {"lower", to_string(t.lower_series)}, {"upper", to_string(t.upper_series)}};
        } else if (!t.series_note.empty()) {
            j["tongues"].back()["reconstituted"] = {{"note", t.series_note}};
        }
    }
    return j;
}

namespace {

ExportEntry derivative_entry(const std::string& key, const ex& variable, const ex& time, const ex& rhs) {
    ExportEntry e;
    e.kind = ExportEntry::Kind::derivative;
    e.key = key;
    e.variable = variable;
    e.time = time;
    e.value = rhs;
    return e;
}

ExportSection amplitude_section(const std::string& name, const SlowFlow& flow) {
    ExportSection s{name, false, {}};
    for (const auto& amp : flow.amps) s.entries.push_back(derivative_entry(amp.name, pub(flow, amp.a), flow.T, pub(flow, amp.rhs)));
    return s;
}

ExportSection real_section(const std::string& name, const std::vector<RealEquation>& equations, const ex& T) {
    ExportSection s{name, false, {}};
    for (const auto& eq : equations) s.entries.push_back(derivative_entry(eq.variable, eq.symbol, T, eq.rhs));
    return s;
}

ExportEntry record(std::vector<std::pair<std::string, ExportValue>> fields) {
    ExportEntry e;
    e.kind = ExportEntry::Kind::record;
    e.fields = std::move(fields);
    return e;
}

ExportEntry value_entry(ExportValue v) {
    ExportEntry e;
    e.kind = ExportEntry::Kind::value;
    e.data = std::move(v);
    return e;
}

ExportSection single_section(const std::string& name, ExportValue v) {
    return ExportSection{name, false, {value_entry(std::move(v))}, true};
}

ExportValue text_list(const std::vector<std::string>& texts) {
    std::vector<ExportValue> items;
    for (const auto& t : texts) items.push_back(ExportValue::of_text(t));
    return ExportValue::list(std::move(items));
}

ExportValue expression_map(const std::map<std::string, ex>& values) {
    std::vector<std::pair<std::string, ExportValue>> items(values.begin(), values.end());
    return ExportValue::record(items);
}

ExportValue conditions_value(const std::vector<ex>& conditions) {
    std::vector<ExportValue> items;
    for (const auto& c : conditions) items.push_back(ExportValue::nonnegative_condition(c));
    return ExportValue::list(std::move(items));
}

// {amplitude, rhs} per amplitude, or {variable, rhs} per real equation: the JSON's records.
ExportValue flow_records(const SlowFlow& flow) {
    std::vector<ExportValue> items;
    for (const auto& amp : flow.amps) items.push_back(ExportValue::record({{"amplitude", ExportValue::of_text(amp.name)}, {"rhs", pub(flow, amp.rhs)}}));
    return ExportValue::list(std::move(items));
}

ExportValue equation_records(const std::vector<RealEquation>& equations) {
    std::vector<ExportValue> items;
    for (const auto& eq : equations) items.push_back(ExportValue::record({{"variable", ExportValue::of_text(eq.variable)}, {"rhs", eq.rhs}}));
    return ExportValue::list(std::move(items));
}

ExportValue number(double v) { return ExportValue(ex(GiNaC::numeric(v))); }

// The fields of a fixed point and of a frequency response, as the JSON's records, with the
// order of the flow they come from (1, or the reconstituted flow's).
std::vector<std::pair<std::string, ExportValue>> fixed_point_fields(const FixedPoint& fp, int order) {
    std::vector<ExportValue> rows;
    for (unsigned r = 0; r < fp.jacobian.rows(); ++r) {
        std::vector<ExportValue> row;
        for (unsigned c = 0; c < fp.jacobian.cols(); ++c) row.emplace_back(fp.jacobian(r, c));
        rows.push_back(ExportValue::list(std::move(row)));
    }
    std::vector<ExportValue> eigenvalues(fp.eigenvalues.begin(), fp.eigenvalues.end());
    std::vector<std::pair<std::string, ExportValue>> fields{{"values", expression_map(fp.values)},
                                                            {"conditions", conditions_value(fp.conditions)},
                                                            {"jacobian", ExportValue::list(std::move(rows))},
                                                            {"trace", fp.trace},
                                                            {"determinant", fp.determinant},
                                                            {"classification", ExportValue::of_text(fp.classification)},
                                                            {"order", ExportValue::of_integer(order)},
                                                            {"type", ExportValue::of_text(to_string(fp.type))},
                                                            {"stable", ExportValue::of_flag(fp.stable)},
                                                            {"eigenvalues", ExportValue::list(std::move(eigenvalues))}};
    if (!fp.at.empty()) fields.emplace_back("at", expression_map(fp.at));
    if (!fp.kind.empty()) {  // a flow of several amplitudes, as the JSON
        fields.emplace_back("kind", ExportValue::of_text(fp.kind));
        fields.emplace_back("copies", ExportValue::of_integer(fp.copies));
        if (!fp.note.empty()) fields.emplace_back("note", ExportValue::of_text(fp.note));
    }
    return fields;
}

std::vector<std::pair<std::string, ExportValue>> response_fields(const FrequencyResponse& r, int order) {
    std::vector<ExportValue> folds;
    for (const auto& f : r.folds) folds.push_back(ExportValue::record({{"parameter", number(f.parameter)}, {"amplitude", number(f.amplitude)}}));
    std::vector<std::pair<std::string, ExportValue>> fields{
        {"parameter", ExportValue::of_text(r.parameter)},
        {"amplitude", ExportValue::of_text(r.amplitude)},
        {"coordinate", ExportValue::of_text(r.coordinate)},
        {"amplitude_scale", r.amplitude_scale},
        {"relation", r.relation},
        {"backbone", r.backbone.is_zero() ? ExportValue::of_flag(std::nullopt) : ExportValue(r.backbone)},
        {"peak", r.peak_amplitude.is_zero() ? ExportValue::of_flag(std::nullopt)
                                            : ExportValue::record({{"amplitude", r.peak_amplitude}, {"parameter", r.peak_parameter}})},
        {"folds", ExportValue::list(std::move(folds))},
        {"at", expression_map(r.at)}};
    if (!r.note.empty()) fields.emplace_back("note", ExportValue::of_text(r.note));
    fields.emplace_back("order", ExportValue::of_integer(order));
    return fields;
}

}  // namespace

// Every key of to_json(Analysis): the sections of lists of equations as before (flow, polar,
// ...), the records (fixed points, limit cycles, frequency responses, tongues) with all their
// JSON keys, and the rest as sections of their own (timescale, notes, rotating_frame, ...).
ExportDocument export_document(const Analysis& a, const std::string& title) {
    ExportDocument doc;
    doc.title = title;
    doc.command = "secular analyze";
    doc.sections.push_back(single_section("timescale", ex(a.flow.T)));
    doc.sections.push_back(single_section("notes", text_list(a.flow.notes)));
    doc.sections.push_back(amplitude_section("flow", a.flow));
    ExportSection states{"real_states", false, {}};
    ExportSection states_polar{"real_states_polar", false, {}};
    for (std::size_t k = 0; k < a.autonomous.states.size(); ++k) {
        const auto& st = a.autonomous.states[k];
        states.entries.push_back(derivative_entry(st.name, st.symbol, a.flow.T, pub(a.autonomous, st.rhs)));
        if (k < a.polar.states.size()) states_polar.entries.push_back(derivative_entry(st.name, st.symbol, a.flow.T, a.polar.states[k].rhs));
    }
    doc.sections.push_back(states);
    doc.sections.push_back(states_polar);
    if (!a.fixed_points_skipped.empty()) doc.sections.push_back(single_section("fixed_points_skipped", ExportValue::of_text(a.fixed_points_skipped)));
    ExportSection frames{"rotating_frame", false, {}};
    for (std::size_t k = 0; a.frame.found && k < a.frame.omega.size(); ++k) {
        if (a.frame.omega[k].is_zero()) continue;
        frames.entries.push_back(record({{"amplitude", ExportValue::of_text(a.flow.amps[k].name)},
                                         {"new_amplitude", ExportValue::of_text(a.frame.new_names[k])},
                                         {"omega", a.frame.omega[k]},
                                         {"substitution", ExportValue::of_text(frame_text(a, k))}}));
    }
    doc.sections.push_back(frames);
    doc.sections.push_back(amplitude_section("autonomous", a.autonomous));
    doc.sections.push_back(real_section("polar", a.polar.equations, a.flow.T));
    if (a.reduced.found) {
        doc.sections.push_back(real_section("reduced", a.reduced.equations, a.flow.T));
        std::vector<ExportValue> k;
        for (const int c : a.reduced.theta_coefficients) k.push_back(ExportValue::of_integer(c));
        doc.sections.push_back(single_section("reduced_theta_coefficients", ExportValue::list(std::move(k))));
        if (a.reduced.has_chi) doc.sections.push_back(real_section("reduced_chi_equations", a.reduced.chi_equations, a.flow.T));
    }
    ExportSection invariants{"invariants", true, {}};
    ExportSection origins{"invariant_origins", true, {}};
    for (const auto& inv : a.invariants) {
        ExportEntry e;
        e.key = inv.name;
        e.variable = GiNaC::symbol(inv.name);
        e.value = pub(a.autonomous, inv.expression);
        invariants.entries.push_back(e);
        ExportEntry o = record({{"origin", ExportValue::of_text(inv.origin)}, {"conserved", ExportValue::of_flag(inv.conserved)}});
        o.key = inv.name;
        origins.entries.push_back(o);
    }
    doc.sections.push_back(invariants);
    doc.sections.push_back(origins);
    ExportSection points{"fixed_points", false, {}};
    for (const auto& fp : a.fixed_points) points.entries.push_back(record(fixed_point_fields(fp, 1)));
    doc.sections.push_back(points);
    if (!a.pitchforks.empty()) {
        ExportSection forks{"pitchforks", false, {}};
        const auto optional = [](const std::optional<double>& v) { return v ? number(*v) : ExportValue::of_flag(std::nullopt); };
        for (const auto& p : a.pitchforks) {
            std::vector<std::pair<std::string, ExportValue>> f{{"about", ExportValue::of_text(p.about)},
                                                               {"excited", ExportValue::of_text(p.excited)},
                                                               {"coordinate", ExportValue::of_text(p.coordinate)},
                                                               {"semi_trivial_amplitude", p.semi_trivial},
                                                               {"condition", p.condition},
                                                               {"trace", p.trace},
                                                               {"parameter", p.parameter.empty() ? ExportValue::of_flag(std::nullopt) : ExportValue::of_text(p.parameter)},
                                                               {"threshold", p.threshold.is_zero() ? ExportValue::of_flag(std::nullopt) : ExportValue(p.threshold)},
                                                               {"threshold_value", optional(p.threshold_value)},
                                                               {"saturation", p.saturation.is_zero() ? ExportValue::of_flag(std::nullopt) : ExportValue(p.saturation)},
                                                               {"saturation_value", optional(p.saturation_value)},
                                                               {"at", expression_map(p.at)}};
            forks.entries.push_back(record(f));
        }
        doc.sections.push_back(forks);
    }
    ExportSection responses{"frequency_response", false, {}};
    for (const auto& r : a.frequency_response) responses.entries.push_back(record(response_fields(r, 1)));
    doc.sections.push_back(responses);
    ExportSection cycles{"limit_cycles", false, {}};
    for (const auto& c : a.limit_cycles) {
        cycles.entries.push_back(record({{"amplitude", expression_map(c.amplitude)},
                                         {"stable", ExportValue::of_flag(c.stable)},
                                         {"frequency", c.frequency},
                                         {"orders", ExportValue::of_integer(c.orders)},
                                         {"radius", c.radius},
                                         {"radius_series", c.radius_series},
                                         {"exponent", c.exponent},
                                         {"exponent_series", c.exponent_series},
                                         {"order", ExportValue::of_integer(c.orders)},
                                         {"conditions", conditions_value(c.conditions)}}));
    }
    doc.sections.push_back(cycles);
    ExportSection unsolved{"unsolved", false, {}};
    for (const auto& u : a.unsolved) unsolved.entries.push_back(record({{"stage", ExportValue::of_text(u.stage)}, {"detail", ExportValue::of_text(u.detail)}}));
    doc.sections.push_back(unsolved);
    if (a.reconstituted.orders > 1) {
        const auto& r = a.reconstituted;
        std::vector<std::pair<std::string, ExportValue>> items{
            {"orders", ExportValue::of_integer(r.orders)}, {"flow", flow_records(r.flow)}, {"polar", equation_records(r.polar.equations)}};
        if (!r.frequency.is_zero()) {
            items.emplace_back("frequency", ExportValue::record({{"amplitude", r.amplitude_symbol},
                                                                 {"coordinate", ExportValue::of_text(r.coordinate)},
                                                                 {"expression", r.frequency}}));
        }
        if (!r.note.empty()) items.emplace_back("note", ExportValue::of_text(r.note));
        std::vector<ExportValue> points_n, responses_n;
        for (const auto& fp : r.fixed_points) points_n.push_back(ExportValue::record(fixed_point_fields(fp, r.orders)));
        for (const auto& fr : r.frequency_response) responses_n.push_back(ExportValue::record(response_fields(fr, r.orders)));
        items.emplace_back("fixed_points", ExportValue::list(std::move(points_n)));
        items.emplace_back("frequency_response", ExportValue::list(std::move(responses_n)));
        doc.sections.push_back(single_section("reconstituted", ExportValue::record(items)));
    }
    ExportSection tongues{"tongues", false, {}};
    for (const auto& t : a.tongues) {
        ExportEntry e;
        e.kind = ExportEntry::Kind::interval;
        e.key = t.about;
        e.variable = parameter_symbol(a, t);
        e.value = t.lower;
        e.upper = t.upper;
        e.fields = {{"determinant", t.determinant}, {"trace", t.trace}, {"steps", text_list(t.steps)}};
        if (t.orders > 1) {
            e.fields.emplace_back("reconstituted", ExportValue::record({{"orders", ExportValue::of_integer(t.orders)},
                                                                         {"lower", t.lower_series},
                                                                         {"upper", t.upper_series}}));
        } else if (!t.series_note.empty()) {
            e.fields.emplace_back("reconstituted", ExportValue::record({{"note", ExportValue::of_text(t.series_note)}}));
        }
        tongues.entries.push_back(e);
    }
    doc.sections.push_back(tongues);
    return doc;
}

}  // namespace secular
