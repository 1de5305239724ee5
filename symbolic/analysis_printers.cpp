#include "symbolic/analysis_printers.h"

#include "symbolic/printers.h"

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
    for (const auto& fp : a.fixed_points) {
        os << "  " << fixed_point_values(fp, false) << ": " << fp.classification << "; trace " << to_string(fp.trace)
           << ", det " << to_string(fp.determinant);
        for (const auto& c : fp.conditions) os << "; exists where " << to_string(c) << " >= 0";
        os << "\n";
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
        os << "\\frac{\\partial " << amp.name << "}{\\partial " << T << "} &= " << to_latex(pub(a.autonomous, amp.rhs)) << "\\\\\n";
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
    for (const auto& t : a.tongues) os << to_latex(t.lower) << " &< " << t.parameter << " < " << to_latex(t.upper) << "\\\\\n";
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
    for (const auto& fp : a.fixed_points) {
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
        j["fixed_points"].push_back({{"values", v},
                                     {"conditions", conds},
                                     {"jacobian", jac},
                                     {"trace", to_string(fp.trace)},
                                     {"determinant", to_string(fp.determinant)},
                                     {"classification", fp.classification}});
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

}  // namespace secular
