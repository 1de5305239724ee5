// Study::at(eps): one place that turns a study's certify section, frequencies and code layout
// into numbers at an eps (study/numbers.h says who used to do it, each their own way).
#include "study/numbers.h"

#include "io/text.h"
#include "symbolic/algebra/expression_reader.h"
#include "symbolic/algebra/frequencies.h"
#include "symbolic/engine/harmonics.h"
#include "symbolic/print/printers.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace secular {

namespace {

using text::join;

// Where a message about a value of the certify section points: the section, else the file.
SourceLocation certify_where(const Spec& spec) { return spec.certify ? spec.certify->where : SourceLocation{spec.file, 0, 0}; }

}  // namespace

GiNaC::ex amplitude_frequency(const Spec& spec, const AmplitudeInfo& info) {
    if (!info.rotor) return info.frequency;
    const auto* leading = spec.leading_of(info.unknown);
    return leading->initial ? leading->initial->rate : GiNaC::ex(0);
}

StudyNumbers Study::at(double eps) const { return StudyNumbers(*this, eps); }

std::pair<std::string, std::string> split_assignment(const std::string& text, const std::string& option, const Spec& spec) {
    const auto eq = text.rfind('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw InputError({spec.file, 0, 0}, option + " '" + text + "': expected NAME=VALUE");
    auto trim = [](std::string s) {
        const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
        return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    return {trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
}

std::pair<std::string, std::string> parameter_assignment(const std::string& text, const Spec& spec) {
    auto [name, value] = split_assignment(text, "--set", spec);
    if (std::find(spec.parameters.begin(), spec.parameters.end(), name) == spec.parameters.end())
        throw InputError({spec.file, 0, 0}, "--set " + text + ": unknown parameter '" + name + "' (the parameters are: " +
                                                (spec.parameters.empty() ? "none" : join(spec.parameters)) + ")");
    return {name, value};
}

double StudyNumbers::value(const GiNaC::ex& e, const std::string& what) const {
    const Spec& spec = study_.spec();
    const GiNaC::ex v = GiNaC::evalf(e.subs(spec.small() == eps_));
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
        throw InputError(certify_where(spec), what + " does not evaluate to a real number: " + to_string(e));
    }
    const double x = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    // 1e309 or 1e308*10 is a CLN float but no double: the integrator would fail at t = 0.
    if (!std::isfinite(x)) {
        std::ostringstream os;
        os << what << " is " << to_string(v) << " at eps = " << eps_ << ", beyond the range of a double";
        throw InputError(certify_where(spec), os.str());
    }
    return x;
}

double StudyNumbers::option_value(const std::string& text, const std::string& what) const {
    const Spec& spec = study_.spec();
    const SourceLocation where{spec.file, 0, 0};
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    GiNaC::ex e;
    try {
        GiNaC::symtab table;
        table[spec.small_name] = spec.small();
        table["Pi"] = GiNaC::Pi;
        table["pi"] = GiNaC::Pi;
        e = read_expression(text, table);  // strict: unknown names are errors
    } catch (const std::exception& ex) {
        throw InputError(where, what + ": cannot read '" + text + "' as a number or an expression in " + spec.small_name + " (" + ex.what() + ")");
    }
    const GiNaC::ex v = e.subs(spec.small() == GiNaC::numeric(eps_)).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        throw InputError(where, what + ": '" + text + "' is not a real number");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

std::map<std::string, double> StudyNumbers::known_values(const std::map<std::string, double>& over) const {
    const Spec& spec = study_.spec();
    std::map<std::string, double> values{{spec.small_name, eps_}};
    if (spec.certify) {
        for (const auto& [name, value] : spec.certify->parameters) {
            if (over.count(name) != 0) continue;
            if (const auto x = frequency_value(value.subs(spec.small() == eps_), values)) values[name] = *x;
        }
    }
    for (const auto& [name, value] : over) values[name] = value;
    return values;
}

std::vector<double> StudyNumbers::parameters(const std::map<std::string, double>& over) const {
    const Spec& spec = study_.spec();
    if (!spec.certify) throw InputError({spec.file, 0, 0}, "no `certify` section: no parameter values");
    const auto& certify = *spec.certify;
    std::vector<double> p{eps_};
    for (const auto& name : spec.parameters) {
        if (const auto o = over.find(name); o != over.end()) {
            p.push_back(o->second);
            continue;
        }
        const auto it = certify.parameters.find(name);
        if (it == certify.parameters.end()) throw InputError(certify.where, "no value for the parameter " + name);
        p.push_back(value(it->second, "the parameter " + name));
    }
    return p;
}

std::vector<double> StudyNumbers::initial_state(const std::vector<std::string>& initial, std::optional<double> missing) const {
    const Spec& spec = study_.spec();
    const SourceLocation where{spec.file, 0, 0};
    std::map<std::string, std::size_t> slot;  // state name -> index in y
    std::vector<std::string> names;
    for (const auto& coordinate : spec.physical_coordinates()) {  // the physical state also with normal modes
        slot[coordinate.name] = names.size();
        names.push_back(coordinate.name);
        slot[coordinate.derivative_name] = names.size();
        names.push_back(coordinate.derivative_name);
    }
    std::vector<std::optional<double>> y(names.size());
    if (spec.certify) {
        for (const auto& [name, ic] : spec.certify->initial) {
            y[slot.at(name)] = value(ic.value, "the initial value of " + name);
            y[slot.at(name) + 1] = value(ic.rate, "the initial rate of " + name);
        }
    }
    for (const auto& text : initial) {
        auto [name, text_value] = split_assignment(text, "--initial", spec);
        name.erase(std::remove(name.begin(), name.end(), ' '), name.end());
        const auto it = slot.find(name);
        if (it == slot.end())
            throw InputError(where, "--initial " + text + ": '" + name + "' is neither a coordinate nor the derivative of one (" + join(names) + ")");
        y[it->second] = option_value(text_value, "--initial " + name);
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (!y[i] && !missing) throw InputError(where, "no initial value for '" + names[i] + "': give --initial \"" + names[i] + "=V\"");
        out.push_back(y[i] ? *y[i] : *missing);
    }
    return out;
}

std::vector<double> StudyNumbers::projection(const std::map<std::string, double>& over) const {
    const Spec& spec = study_.spec();
    std::vector<double> out;
    if (!spec.normal_modes) return out;
    GiNaC::exmap values;
    if (spec.certify)
        for (const auto& [name, value] : spec.certify->parameters) values[spec.symbols.at(name)] = value;
    for (const auto& [name, value] : over) values[spec.symbols.at(name)] = value;
    for (const auto& row : spec.normal_modes->inverse)
        for (const auto& entry : row) out.push_back(value(entry.subs(values, GiNaC::subs_options::no_pattern), "the modal projection Phi^-1"));
    return out;
}

std::vector<double> StudyNumbers::frequencies(const std::map<std::string, double>& over) const {
    const Spec& spec = study_.spec();
    const std::map<std::string, double> values = known_values(over);
    std::vector<double> out;
    for (const auto& info : study_.derivation().amplitudes) {
        const GiNaC::ex f = amplitude_frequency(spec, info);
        const auto v = frequency_value(f, values);
        if (!v || !(*v >= 0))
            throw InputError(certify_where(spec), "the frequency " + to_string(f) + " of " + info.name + " does not evaluate to a positive number with the certify parameters");
        out.push_back(*v);
    }
    return out;
}

std::vector<double> StudyNumbers::forcing_frequencies(const std::map<std::string, double>& over) const {
    const Spec& spec = study_.spec();
    const std::map<std::string, double> values = known_values(over);
    std::vector<double> out;
    for (const auto& f : study_.derivation().forced) {
        const auto v = frequency_value(f.frequency, values);
        if (!v || !(*v > 0))
            throw InputError(certify_where(spec), "the forcing frequency " + to_string(f.frequency) + " of " + f.unknown +
                                                      " does not evaluate to a positive number with the certify parameters");
        out.push_back(*v);
    }
    return out;
}

double StudyNumbers::period(const std::map<std::string, double>& over) const {
    const Spec& spec = study_.spec();
    const Derivation& d = study_.derivation();
    const std::vector<double> amplitude_values = frequencies(over), forced_values = forcing_frequencies(over);
    std::vector<GiNaC::numeric> exact;
    bool rational = true;
    const auto add = [&](const GiNaC::ex& f) {
        rational = rational && GiNaC::is_a<GiNaC::numeric>(f) && GiNaC::ex_to<GiNaC::numeric>(f).is_rational();
        if (rational) exact.push_back(GiNaC::ex_to<GiNaC::numeric>(f));
    };
    for (const auto& info : d.amplitudes) add(amplitude_frequency(spec, info));
    for (const auto& f : d.forced) add(f.frequency);
    if (rational) return 2 * M_PI / rational_gcd(exact).to_double();
    // No common period: the window of the slowest oscillator serves (the full and the asymptotic
    // solutions are demodulated alike, so its bias cancels in their difference).
    double slowest = 0;
    for (const std::vector<double>* values : {&amplitude_values, &forced_values})
        for (const double w : *values)
            if (w > 0) slowest = slowest > 0 ? std::min(slowest, w) : w;
    return 2 * M_PI / (slowest > 0 ? slowest : 1.0);
}

std::vector<numeric::CertifiedAmplitude> StudyNumbers::amplitudes(const generated::GeneratedSystem& system, const std::vector<double>& frequencies) const {
    const Spec& spec = study_.spec();
    const Derivation& d = study_.derivation();
    std::vector<int> re_slots;
    std::vector<int> im_slots;
    const auto& slow = system.slow();
    for (std::size_t i = 0; i < slow.dimension(); ++i) {
        if (slow.kinds[i] == generated::StateKind::amplitude_re) re_slots.push_back(static_cast<int>(i));
        if (slow.kinds[i] == generated::StateKind::amplitude_im) im_slots.push_back(static_cast<int>(i));
    }
    std::vector<numeric::CertifiedAmplitude> out;
    std::size_t k = 0;
    for (std::size_t a = 0; a < d.amplitudes.size(); ++a) {
        const auto& info = d.amplitudes[a];
        if (info.rotor) continue;
        if (k >= re_slots.size() || k >= im_slots.size()) throw EngineError("certify: the slow state of " + spec.name + " has fewer amplitudes than the derivation");
        numeric::CertifiedAmplitude amp;
        amp.name = info.name;
        for (std::size_t c = 0; c < spec.coordinates.size(); ++c) {
            if (spec.coordinates[c].name == info.coordinate) {
                amp.coordinate = static_cast<int>(c);
                amp.power = GiNaC::ex_to<GiNaC::numeric>(spec.coordinates[c].expansion.front().power).to_double();
            }
        }
        amp.frequency = frequencies.at(a);
        amp.slow_re = re_slots[k];
        amp.slow_im = im_slots[k];
        ++k;
        out.push_back(amp);
    }
    return out;
}

}  // namespace secular
