// Code generation: symbolic model (build_model) and C++ printing (emit).
#include "symbolic/codegen/codegen.h"

#include "io/digest.h"
#include "io/output_file.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/algebra/ginac_util.h"
#include "symbolic/engine/multiple_scales.h"
#include "symbolic/analysis/potential.h"
#include "symbolic/analysis/slow_flow.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace secular::codegen {

using GiNaC::ex;
using GiNaC::numeric;

const char* kind_name(Kind k) {
    switch (k) {
        case Kind::coordinate: return "coordinate";
        case Kind::velocity: return "velocity";
        case Kind::amplitude_re: return "amplitude_re";
        case Kind::amplitude_im: return "amplitude_im";
        case Kind::rate: return "rate";
        case Kind::radius: return "radius";
        case Kind::angle: return "angle";
        case Kind::fraction: return "fraction";
        case Kind::norm: return "norm";
    }
    return "?";
}

const Flow* Model::flow(const std::string& flow_name) const {
    for (const auto& f : flows) {
        if (f.name == flow_name) return &f;
    }
    return nullptr;
}

std::string hash_text(const std::string& text) { return io::sha256_hex(text); }

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
    nodes.assign(static_cast<std::size_t>(n), 0);
    weights.assign(static_cast<std::size_t>(n), 0);
    const long double pi = 3.141592653589793238462643383279502884L;
    for (int i = 0; i < n; ++i) {
        // Newton on P_n from the usual asymptotic guess; long double for the last bits.
        long double x = std::cos(pi * (i + 0.75L) / (n + 0.5L));
        long double dp = 0;
        for (int it = 0; it < 100; ++it) {
            long double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            const long double dx = p1 / dp;
            x -= dx;
            if (std::fabs(dx) < 1e-19L) break;
        }
        const long double w = 2 / ((1 - x * x) * dp * dp);
        nodes[static_cast<std::size_t>(i)] = static_cast<double>((1 + x) / 2);
        weights[static_cast<std::size_t>(i)] = static_cast<double>(w / 2);
    }
}

void write_if_changed(const std::filesystem::path& path, const std::string& content) {
    {
        std::ifstream in(path, std::ios::binary);
        if (in) {
            std::ostringstream old;
            old << in.rdbuf();
            if (old.str() == content) return;
        }
    }
    io::write_file(path, content);
}

namespace {

// Names a spec may use that the generated C++ cannot: the keywords of every standard (C++98 to
// C++26, with the alternative tokens), the macros of the headers the generated code includes
// (<cmath>, <cerrno>, <cstdio>, <cstdlib>, <climits>, <cassert>, ...), the names declared beside
// the generated namespace (numeric/generated_registry.h) and the names the generated code uses
// itself. A name that is only an identifier in one standard is still renamed: the rename is
// invisible outside the generated text (messages and descriptors keep the spec's name).
const std::set<std::string>& cxx_reserved() {
    static const std::set<std::string> names = {
        // keywords
        "alignas", "alignof", "and", "and_eq", "asm", "atomic_cancel", "atomic_commit", "atomic_noexcept", "auto",
        "bitand", "bitor", "bool", "break", "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class",
        "compl", "concept", "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "contract_assert",
        "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else",
        "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long",
        "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private",
        "protected", "public", "reflexpr", "register", "reinterpret_cast", "requires", "return", "short", "signed",
        "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "synchronized", "template", "this",
        "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
        "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
        // identifiers with a special meaning, and GNU spellings
        "final", "override", "import", "module", "transaction_safe", "transaction_safe_dynamic", "pre", "post",
        "typeof", "restrict", "linux", "unix", "i386",
        // lower-case macros of the C library
        "errno", "assert", "stdin", "stdout", "stderr", "math_errhandling", "offsetof", "setjmp", "va_arg",
        "va_start", "va_end", "va_copy", "alloca", "major", "minor", "makedev", "complex", "imaginary", "noreturn",
        // the generated code's own names, and those beside its namespace
        "p", "q", "t", "T", "x", "y", "a", "s", "std", "secular", "generated", "numeric", "erased", "Parameters",
        "parameters_from", "parameter_names", "descriptor", "flows", "rotor_rates", "rotor_rate_names",
        "initial_amplitudes", "reconstruct", "energy", "GeneratedSystem", "GeneratedFlow", "StateKind",
        "RhsFunction", "JacobianFunction", "IntegrateFunction", "generated_systems", "find_generated_system"};
    return names;
}

// Macro-like spellings no list can close: all capitals (EOF, NAN, HUGE_VAL, E2BIG, RAND_MAX,
// INT_MAX, ...) and the <cmath> constants M_PI, M_PIl, ....
bool macro_like(const std::string& name) {
    if (name.rfind("M_", 0) == 0) return true;
    if (name.size() < 2) return false;
    return std::none_of(name.begin(), name.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)) != 0; });
}

}  // namespace

// A C++ identifier from a spec name: invalid characters become '_', reserved names get a '_'
// (an 'r' after a final '_').
std::string identifier(const std::string& name) {
    std::string out;
    for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out.front()))) out = "_" + out;
    // A name that ends in '_' gets an 'r' (a second '_' would make a reserved identifier).
    if (cxx_reserved().count(out) != 0 || macro_like(out)) out += out.back() == '_' ? "r" : "_";
    return out;
}

namespace {

// identifier() of each name, made distinct (a renamed keyword may meet a name the spec spells so).
std::vector<std::string> identifiers(const std::vector<std::string>& names) {
    std::vector<std::string> out;
    std::set<std::string> used;
    for (const auto& name : names) {
        const std::string base = identifier(name);
        std::string id = base;
        for (int n = 2; !used.insert(id).second; ++n) id = base + (base.back() == '_' ? "" : "_") + std::to_string(n);  // decltype, decltype_
        out.push_back(id);
    }
    return out;
}

}  // namespace

namespace {

// A C++ string literal holding exactly the bytes of s: printable ASCII as is (but '"' and '\\'),
// everything else as a three-digit octal escape (a hex escape would swallow the digits after
// it). A spec's title is text from outside: nothing in it may end the literal.
std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c >= 0x20 && c < 0x7f) {
            out += ch;
        } else {
            const char octal[] = {'\\', static_cast<char>('0' + (c >> 6)), static_cast<char>('0' + ((c >> 3) & 7)),
                                  static_cast<char>('0' + (c & 7))};
            out.append(octal, sizeof octal);
        }
    }
    return out + "\"";
}

// Text for a // comment, on one line: no line ends (\n, \r, any control character) and no
// backslash, which would splice the next line into the comment. Unicode stays (a comment
// ends only at a new-line character).
std::string comment_text(const std::string& s) {
    std::string out;
    for (char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        out += (c < 0x20 || c == 0x7f || c == '\\') ? ' ' : ch;
    }
    return out;
}

// Whether the generated code can write n: GiNaC prints a rational p/q as the double p over the
// double q, so both must be doubles (10^-320 printed "1.0/inf"), a float must be finite.
bool fits_double(const numeric& n) {
    static const numeric largest = numeric(2).power(1024) - numeric(2).power(971);  // DBL_MAX, exactly
    const auto fits = [](const numeric& x) {
        if (x.is_rational()) return abs(x.numer()) <= largest && x.denom() <= largest;
        return std::isfinite(x.to_double());
    };
    return fits(n.real()) && fits(n.imag());
}

// Every number of e a double (fits_double): an EngineError naming `where` and the number, never
// a source that reads inf or nan.
void check_doubles(const ex& e, const std::string& where) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<numeric>(*it) && !fits_double(GiNaC::ex_to<numeric>(*it))) {
            std::string number = to_string(*it);
            if (number.size() > 40) number = number.substr(0, 20) + "..." + number.substr(number.size() - 12);
            throw EngineError("codegen: " + where + " holds the number " + number +
                              ", beyond the range of a double (the generated code computes in doubles)");
        }
    }
}

// Every symbol of e must be one of `allowed`; no I, no unevaluated conjugate/real_part.
void check_real_code(const ex& e, const GiNaC::lst& allowed, const std::string& where) {
    check_doubles(e, where);
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<GiNaC::symbol>(*it)) {
            bool ok = false;
            for (const auto& s : allowed) ok = ok || s.is_equal(*it);
            if (!ok) throw EngineError("codegen: " + where + " depends on `" + to_string(*it) + "`, which is neither the time, a state component nor a parameter: " + to_string(e));
        } else if (GiNaC::is_a<GiNaC::numeric>(*it) && !GiNaC::ex_to<numeric>(*it).is_real()) {
            throw EngineError("codegen: " + where + " is not real: " + to_string(e));
        } else if (is_function(*it, "conjugate") || is_function(*it, "real_part") || is_function(*it, "imag_part") || is_function(*it, "atan2")) {
            throw EngineError("codegen: " + where + " keeps " + to_string(*it) + ": " + to_string(e));
        }
    }
}

// Real and imaginary parts of an expression real in its symbols.
// An exponential that keeps a real factor, exp(3*I*t - 1/mu), stays one (exponentials_to_trig
// rewrites imaginary arguments only), and GiNaC's real and imaginary parts of it and of its
// conjugate give cos(3*t) and cos(-3*t), which do not cancel: trig arguments of the
// canonical sign (cos(-x) = cos(x), sin(-x) = -sin(x)) make the parts of a real expression zero.
ex even_trig(const ex& e) {
    struct Even : GiNaC::map_function {
        ex operator()(const ex& x) override {
            const ex y = x.map(*this);
            if ((is_function(y, "cos") || is_function(y, "sin")) && looks_negative(y.op(0))) {
                return is_function(y, "cos") ? cos(-y.op(0)) : -sin(-y.op(0));
            }
            return y;
        }
    } even;
    return even(e).expand();
}

// The symbols taken positive while the parts are split: the small parameter (so that sqrt(eps)
// is real) and the parameters under a radical of a frequency (sqrt(1 + 2*k) stays itself rather
// than gaining the argument of its base, atan2(0, 1 + 2*k), which no generated code can hold).
class RealParts {
public:
    RealParts(const Derivation& d, const GiNaC::realsymbol& eps) : positive_(with_small(d.positive.to_positive(), eps)) {}
    // x + I*y -> (x, y), exponentials as trig functions.
    [[nodiscard]] std::pair<ex, ex> operator()(const ex& e) const {
        const ex f = exponentials_to_trig(positive_.to(e).expand());
        return {positive_.back(even_trig(f.real_part().expand())), positive_.back(even_trig(f.imag_part().expand()))};
    }

private:
    static PositiveParameters with_small(GiNaC::exmap to, const GiNaC::realsymbol& eps) {
        to[eps] = GiNaC::possymbol(eps.get_name());
        return PositiveParameters(std::move(to));
    }
    PositiveParameters positive_;
};

// The machinery to turn the derivation's public form (complex symbol A, conjugate(A)) into
// independent real symbols a, ab (so that diff works), and back into Cartesian parts.
struct AmplitudeSymbols {
    const AmplitudeInfo* info = nullptr;
    GiNaC::realsymbol a, ab;  // A and conj(A), independent
    GiNaC::realsymbol re, im; // slow state components (oscillators)
    bool state = false;       // rotors: a state component (else a constant rate)
    ex rate;                  // rotors with a constant rate: its expansion
    std::vector<std::pair<int, ex>> rhs;  // (k, dA/dT_k) in internal symbols
};

class SlowSymbols {
public:
    explicit SlowSymbols(const Derivation& d) : d_(d) {
        for (const auto& info : d.amplitudes) {
            AmplitudeSymbols s;
            s.info = &info;
            if (info.rotor) {
                s.a = GiNaC::ex_to<GiNaC::realsymbol>(info.symbol);
                bool moving = false;
                for (const auto& eq : d.equations) moving = moving || (eq.amplitude == info.name && !eq.rhs.is_zero());
                const RotorRate* expansion = nullptr;
                for (const auto& r : d.rotor_rates) expansion = r.amplitude == info.name ? &r : expansion;
                s.state = moving || expansion == nullptr;
                if (!s.state) s.rate = expansion->expansion;
                s.re = s.a;
            } else {
                s.a = GiNaC::realsymbol(info.name);
                s.ab = GiNaC::realsymbol(info.name + "b");
                s.re = GiNaC::realsymbol("Re(" + info.name + ")");
                s.im = GiNaC::realsymbol("Im(" + info.name + ")");
                s.state = true;
            }
            amps_.push_back(s);
        }
        for (auto& s : amps_) {
            for (const auto& eq : d.equations) {
                if (eq.amplitude == s.info->name && !eq.rhs.is_zero()) s.rhs.emplace_back(eq.timescale, internal(eq.rhs));
            }
        }
    }

    [[nodiscard]] const std::vector<AmplitudeSymbols>& amps() const { return amps_; }

    // Public (A, conjugate(A)) -> internal (a, ab).
    [[nodiscard]] ex internal(const ex& e) const {
        GiNaC::exmap conj, plain;
        for (const auto& info : d_.amplitudes) {
            if (info.rotor) continue;
            const auto& s = find(info.name);
            conj[GiNaC::conjugate(info.symbol)] = s.ab;
            plain[info.symbol] = s.a;
        }
        return e.subs(conj, GiNaC::subs_options::no_pattern).subs(plain, GiNaC::subs_options::no_pattern);
    }
    // The conjugate of an internal expression: a <-> ab, I -> -I (everything else real).
    [[nodiscard]] ex conjugate(const ex& e) const {
        GiNaC::exmap swap;
        for (const auto& s : amps_) {
            if (s.info->rotor) continue;
            swap[s.a] = s.ab;
            swap[s.ab] = s.a;
        }
        return d_.positive.conjugate(e.subs(swap, GiNaC::subs_options::no_pattern));
    }
    // Internal -> Cartesian state symbols; constant rotor rates by their expansion.
    [[nodiscard]] GiNaC::exmap to_state() const {
        GiNaC::exmap m;
        for (const auto& s : amps_) {
            if (s.info->rotor) {
                if (!s.state) m[s.a] = s.rate;
                continue;
            }
            m[s.a] = s.re + GiNaC::I * s.im;
            m[s.ab] = s.re - GiNaC::I * s.im;
        }
        return m;
    }
    // d e / dT_k through the amplitudes (not the explicit dependence).
    [[nodiscard]] ex chain(const ex& e, int k) const {
        ex r = 0;
        for (const auto& s : amps_) {
            for (const auto& [kk, f] : s.rhs) {
                if (kk != k) continue;
                r += e.diff(s.a) * f;
                if (!s.info->rotor) r += e.diff(s.ab) * conjugate(f);
            }
        }
        return r;
    }

private:
    [[nodiscard]] const AmplitudeSymbols& find(const std::string& name) const {
        for (const auto& s : amps_) {
            if (s.info->name == name) return s;
        }
        throw EngineError("codegen: unknown amplitude " + name);
    }
    const Derivation& d_;
    std::vector<AmplitudeSymbols> amps_;
};

GiNaC::lst allowed_symbols(const Model& m, const ex& time, const std::vector<GiNaC::realsymbol>& state) {
    GiNaC::lst l;
    l.append(time);
    for (const auto& s : state) l.append(s);
    for (const auto& p : m.parameters) l.append(p);
    return l;
}

// What the sections of build_model share (the spec, its derivation, the real parts, the slow
// symbols and the time scales T_k -> eps^k t), with the sections that need them.
struct ModelParts {
    const Spec& spec;
    const Derivation& d;
    GiNaC::realsymbol eps, t;
    const RealParts& split;
    const SlowSymbols& slow;
    GiNaC::exmap to_state;                              // internal -> Cartesian state symbols
    GiNaC::exmap scales;                                // T_k -> eps^k t
    std::vector<std::pair<int, GiNaC::realsymbol>> T;  // (k, T_k)

    void add_slow_flow_in_t(Model& m) const;
    void add_reconstruction(Model& m) const;
    void add_initial_amplitudes(Model& m) const;
};

// The model's name, title and stamp.
Model model_header(const Spec& spec, const Options& options) {
    Model m;
    m.name = identifier(spec.name);
    m.title = spec.title;
    m.spec_file = spec.file;
    if (!spec.text.empty()) m.spec_hash = hash_text(spec.text);  // stamps the descriptor
    m.quadrature_points = options.quadrature_points;
    return m;
}

// The parameters of the code, the small parameter first.
void add_parameters(const Spec& spec, Model& m) {
    m.parameter_names.push_back(spec.small_name);
    m.parameters.push_back(spec.small());
    for (const auto& p : spec.parameters) {
        m.parameter_names.push_back(p);
        m.parameters.push_back(spec.symbols.at(p));
    }
}

// Full equations, first-order form.
void add_full_flow(const Spec& spec, const GiNaC::realsymbol& t, Model& m) {
    Flow f;
    f.name = "full";
    f.time_name = spec.time_name;
    f.time = t;
    f.description = "the equations of motion in first-order form, y = (q, dq/d" + spec.time_name + ", ...)";
    // The physical equations also with normal modes: the modal ones are the engine's.
    for (const auto& c : spec.physical_coordinates()) {
        f.state_names.push_back(c.name);
        f.state_names.push_back("diff(" + c.name + "," + spec.time_name + ")");
        f.kinds.push_back(Kind::coordinate);
        f.kinds.push_back(Kind::velocity);
        f.state.push_back(spec.symbols.at(c.name));
        f.state.push_back(spec.symbols.at(c.derivative_name));
        f.rhs.push_back(spec.symbols.at(c.derivative_name));
        f.rhs.push_back(c.rhs);
    }
    const auto allowed = allowed_symbols(m, t, f.state);
    for (std::size_t i = 0; i < f.rhs.size(); ++i) check_real_code(f.rhs[i], allowed, "d" + f.state_names[i] + "/dt");
    m.flows.push_back(std::move(f));
}

// Amplitude equations in the physical time: dA/dt = sum_k eps^k dA/dT_k (T_j = eps^j t).
void ModelParts::add_slow_flow_in_t(Model& m) const {
    Flow f;
    f.name = "slow";
    f.time_name = spec.time_name;
    f.time = t;
    f.description = "the amplitude equations in real Cartesian form, dA/dt = sum_k eps^k dA/dT_k at T_k = eps^k t";
    for (const auto& s : slow.amps()) {
        ex total = 0;
        for (const auto& [k, rhs] : s.rhs) total += pow(eps, k) * rhs;
        total = total.subs(scales, GiNaC::subs_options::no_pattern).subs(to_state, GiNaC::subs_options::no_pattern);
        if (s.info->rotor) {
            if (!s.state) {
                m.rate_names.push_back(s.info->name);
                m.rates.push_back(s.rate);
                continue;
            }
            const auto [re, im] = split(total);
            if (!im.is_zero()) throw EngineError("codegen: the equation of the rotor rate " + s.info->name + " is not real: " + to_string(total));
            f.state_names.push_back(s.info->name);
            f.kinds.push_back(Kind::rate);
            f.state.push_back(s.re);
            f.rhs.push_back(re);
            continue;
        }
        const auto [re, im] = split(total);
        f.state_names.push_back("Re(" + s.info->name + ")");
        f.state_names.push_back("Im(" + s.info->name + ")");
        f.kinds.push_back(Kind::amplitude_re);
        f.kinds.push_back(Kind::amplitude_im);
        f.state.push_back(s.re);
        f.state.push_back(s.im);
        f.rhs.push_back(re);
        f.rhs.push_back(im);
    }
    const auto allowed = allowed_symbols(m, t, f.state);
    for (std::size_t i = 0; i < f.rhs.size(); ++i) check_real_code(f.rhs[i], allowed, "d" + f.state_names[i] + "/dt");
    for (const auto& r : m.rates) check_real_code(r, allowed_symbols(m, t, {}), "a rotor rate");
    m.flows.push_back(std::move(f));
}

// Reconstruction: q = sum eps^p u_p, dq/dt = sum eps^p sum_k eps^k d u_p/dT_k (p + k up to
// the last power of the expansion: higher terms would be incomplete).
void ModelParts::add_reconstruction(Model& m) const {
    const Flow& full = m.flows[0];
    const Flow& slow_flow_t = m.flows[1];
    std::map<std::string, ex> unknowns;
    for (const auto& [name, value] : d.leading_solutions) unknowns[name] = slow.internal(value);
    for (const auto& c : d.corrections) unknowns[c.unknown] = slow.internal(c.value);
    const auto allowed = allowed_symbols(m, t, slow_flow_t.state);
    std::vector<ex> positions, velocities;  // of the spec's (the engine's) coordinates
    for (const auto& c : spec.coordinates) {
        // dq/dt to the order of the expansion: eps^(p+k) with p + k <= the last power.
        const numeric last = c.expansion.empty() ? numeric(0) : c.expansion.back().power;
        ex q = 0, v = 0;
        for (const auto& term : c.expansion) {
            auto it = unknowns.find(term.unknown);
            if (it == unknowns.end()) {
                m.notes.push_back("reconstruct: " + term.unknown + " is not solved by the derivation; taken as 0");
                continue;
            }
            const ex& u = it->second;
            ex du = 0;
            for (const auto& [k, Tk] : T) {
                if (term.power + k > last) continue;
                ex dk = u.diff(Tk);
                if (k > 0) dk += slow.chain(u, k);
                du += pow(eps, k) * dk;
            }
            q += pow(eps, term.power) * u;
            v += pow(eps, term.power) * du;
        }
        for (ex* e : {&q, &v}) {
            const ex physical = e->subs(scales, GiNaC::subs_options::no_pattern).subs(to_state, GiNaC::subs_options::no_pattern);
            const auto [re, im] = split(physical);
            if (!im.is_zero() && !im.normal().is_zero()) {
                throw EngineError("codegen: the reconstruction of " + c.name + " is not real: " + to_string(physical));
            }
            check_real_code(re, allowed, "the reconstruction of " + c.name);
            (e == &q ? positions : velocities).push_back(re);
        }
    }
    // Normal modes: the full state is physical, q = Phi eta.
    if (spec.normal_modes) {
        positions = spec.normal_modes->to_physical(positions);
        velocities = spec.normal_modes->to_physical(velocities);
        for (std::size_t i = 0; i < positions.size(); ++i) {
            positions[i] = positions[i].expand();
            velocities[i] = velocities[i].expand();
            check_real_code(positions[i], allowed, "the reconstruction of " + full.state_names[2 * i]);
            check_real_code(velocities[i], allowed, "the reconstruction of " + full.state_names[2 * i + 1]);
        }
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
        m.reconstruct.push_back(positions[i]);
        m.reconstruct.push_back(velocities[i]);
    }
}

// Initial amplitudes from the leading order at t = 0: q = eps^p u0, dq/dt = eps^p du0/dT0.
void ModelParts::add_initial_amplitudes(Model& m) const {
    const Flow& full = m.flows[0];
    const auto& T0 = T.front().second;
    std::map<std::string, std::size_t> coordinate_index;
    for (std::size_t i = 0; i < spec.coordinates.size(); ++i) coordinate_index[spec.coordinates[i].name] = i;
    GiNaC::exmap at_zero;
    for (const auto& [k, Tk] : T) at_zero[Tk] = 0;
    const auto allowed = allowed_symbols(m, t, full.state);
    // The spec's coordinates in the full state: with normal modes, the projection
    // eta = Phi^-1 q of the physical state.
    std::vector<ex> positions, velocities;
    for (std::size_t i = 0; 2 * i + 1 < full.state.size(); ++i) {
        positions.push_back(full.state[2 * i]);
        velocities.push_back(full.state[2 * i + 1]);
    }
    if (spec.normal_modes) {
        positions = spec.normal_modes->to_modal(positions);
        velocities = spec.normal_modes->to_modal(velocities);
    }
    for (const auto& s : slow.amps()) {
        if (!s.state) continue;
        const std::size_t ci = coordinate_index.at(s.info->coordinate);
        const Coordinate& c = spec.coordinates[ci];
        numeric power = 0;
        for (const auto& term : c.expansion) power = term.unknown == s.info->unknown ? term.power : power;
        const ex u = slow.internal(d.leading_solutions.at(s.info->unknown));
        const ex scale = pow(eps, power);
        const ex q0 = (scale * u.subs(at_zero, GiNaC::subs_options::no_pattern)).subs(to_state, GiNaC::subs_options::no_pattern);
        const ex v0 = (scale * u.diff(T0).subs(at_zero, GiNaC::subs_options::no_pattern)).subs(to_state, GiNaC::subs_options::no_pattern);
        const ex q = positions.at(ci), v = velocities.at(ci);
        GiNaC::lst eqs, unknowns;
        // A slow phase's rate starts where the rotor's initial velocity puts it.
        const RotorRate* start = nullptr;
        for (const auto& r : d.rotor_rates) start = r.amplitude == s.info->name + "(0)" ? &r : start;
        if (s.info->rotor && start) {
            m.initial_amplitudes.push_back(start->expansion);
            continue;
        }
        if (s.info->rotor && !v0.has(s.re)) {
            // A slow phase: X0 = r0*T0 + value + phase, fixed by the position.
            eqs.append(split(q0).first == q);
            unknowns.append(s.re);
        } else if (s.info->rotor) {
            eqs.append(split(v0).first == v);
            unknowns.append(s.re);
        } else {
            eqs.append(split(q0).first == q);
            eqs.append(split(v0).first == v);
            unknowns.append(s.re);
            unknowns.append(s.im);
        }
        ex sol;
        try {
            sol = GiNaC::lsolve(eqs, unknowns);
        } catch (const std::exception& e) {
            throw EngineError("codegen: cannot invert the leading order of " + c.name + " at t = 0: " + e.what());
        }
        if (sol.nops() != unknowns.nops()) throw EngineError("codegen: the leading order of " + c.name + " does not fix " + s.info->name + " at t = 0");
        for (std::size_t i = 0; i < sol.nops(); ++i) {
            const ex value = sol.op(i).rhs().expand();
            check_real_code(value, allowed, "the initial value of " + s.info->name);
            m.initial_amplitudes.push_back(value);
        }
    }
}

// Energy of a conservative system: q'' = f(q) with a symmetric Jacobian.
void add_energy(const Spec& spec, const GiNaC::realsymbol& t, Model& m) {
    const Flow& full = m.flows[0];
    std::vector<ex> f;
    std::vector<ex> q;
    bool conservative = true;
    std::string why;
    for (std::size_t i = 0; i < spec.physical_coordinates().size(); ++i) {
        f.push_back(full.rhs[2 * i + 1]);
        q.push_back(full.state[2 * i]);
        if (f.back().has(t)) conservative = false, why = "explicit time dependence";
        for (const auto& c : spec.physical_coordinates()) {
            if (f.back().has(spec.symbols.at(c.derivative_name))) conservative = false, why = "velocity dependence";
        }
    }
    for (std::size_t i = 0; conservative && i < f.size(); ++i) {
        for (std::size_t j = i + 1; conservative && j < f.size(); ++j) {
            const ex asym = (f[i].diff(GiNaC::ex_to<GiNaC::symbol>(q[j])) - f[j].diff(GiNaC::ex_to<GiNaC::symbol>(q[i]))).expand();
            if (!asym.is_zero() && !asym.normal().is_zero()) conservative = false, why = "the force is not a gradient";
        }
    }
    if (conservative) {
        m.force = f;
        m.potential = closed_form_potential(f, q);
        // Real code only: a potential left with complex exponentials (arguments not known
        // to be real) goes to the quadrature.
        const auto has_complex = [](const ex& e) {
            for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
                if (GiNaC::is_a<GiNaC::numeric>(*it) && !GiNaC::ex_to<GiNaC::numeric>(*it).is_real()) return true;
            }
            return false;
        };
        if (m.potential && has_complex(*m.potential)) m.potential.reset();
        if (!m.potential) m.notes.push_back("energy: no closed-form potential found, V(q) by Gauss-Legendre quadrature of the force");
    } else {
        m.notes.push_back("no energy: " + why);
    }
}

// A flow of the analysis' forms, left out with a note when an equation is no real code.
void add_checked_flow(Model& m, Flow f) {
    const auto allowed = allowed_symbols(m, f.time, f.state);
    for (std::size_t i = 0; i < f.rhs.size(); ++i) {
        try {
            check_real_code(f.rhs[i], allowed, "d" + f.state_names[i] + "/d" + f.time_name);
        } catch (const EngineError& e) {
            m.notes.push_back(f.name + " left out: " + e.what());
            return;
        }
    }
    m.flows.push_back(std::move(f));
}

// The slow flow in the frame that makes it autonomous, in real Cartesian form (none without one).
void add_slow_autonomous(const SlowFlow& flow, const SlowFlow& autonomous, const std::string& frame_text, const RealParts& split, Model& m) {
    const std::string Tname = GiNaC::ex_to<GiNaC::symbol>(flow.T).get_name();
    bool is_autonomous = true;
    for (const auto& a : autonomous.amps) is_autonomous = is_autonomous && !a.rhs.has(flow.T);
    if (!is_autonomous) {
        m.notes.push_back("no rotating frame makes the flow on " + Tname + " autonomous: no slow_autonomous");
        return;
    }
    Flow f;
    f.name = "slow_autonomous";
    f.time_name = Tname;
    f.time = flow.T;
    f.description = "d/d" + Tname + " of the amplitudes, real Cartesian form" +
                    (frame_text.empty() ? std::string(" (autonomous as derived)") : " in the rotating frame " + frame_text);
    GiNaC::exmap cart;
    for (const auto& a : autonomous.amps) {
        const GiNaC::realsymbol re("Re(" + a.name + ")"), im("Im(" + a.name + ")");
        f.state_names.push_back("Re(" + a.name + ")");
        f.state_names.push_back("Im(" + a.name + ")");
        f.kinds.push_back(Kind::amplitude_re);
        f.kinds.push_back(Kind::amplitude_im);
        f.state.push_back(re);
        f.state.push_back(im);
        cart[a.a] = re + GiNaC::I * im;
        cart[a.ab] = re - GiNaC::I * im;
    }
    for (const auto& a : autonomous.amps) {
        const auto [fr, fi] = split(a.rhs.subs(cart, GiNaC::subs_options::no_pattern));
        f.rhs.push_back(fr);
        f.rhs.push_back(fi);
    }
    add_checked_flow(m, std::move(f));
}

void add_slow_polar(const SlowFlow& flow, const PolarForm& polar, const std::string& frame_text, Model& m) {
    const std::string Tname = GiNaC::ex_to<GiNaC::symbol>(flow.T).get_name();
    Flow f;
    f.name = "slow_polar";
    f.time_name = Tname;
    f.time = flow.T;
    f.description = "polar form A = R*exp(I*phi) of the amplitude equations on " + Tname +
                    (frame_text.empty() ? std::string() : " in the rotating frame " + frame_text);
    for (std::size_t j = 0; j < polar.radius.size(); ++j) {
        f.state_names.push_back(polar.radius[j].get_name());
        f.state_names.push_back(polar.phase[j].get_name());
        f.kinds.push_back(Kind::radius);
        f.kinds.push_back(Kind::angle);
        f.state.push_back(polar.radius[j]);
        f.state.push_back(polar.phase[j]);
    }
    for (const auto& eq : polar.equations) f.rhs.push_back(eq.rhs);
    add_checked_flow(m, std::move(f));
}

// The radii and the reduced phase, and on the invariant N the share chi (when the phases reduce).
void add_slow_reduced(const SlowFlow& flow, const SlowFlow& autonomous, const PolarForm& polar, Model& m) {
    const ReducedForm reduced = reduce_phases(autonomous, polar);
    if (!reduced.found) return;
    const std::string Tname = GiNaC::ex_to<GiNaC::symbol>(flow.T).get_name();
    std::string theta = "theta = ";
    for (std::size_t j = 0; j < reduced.theta_coefficients.size(); ++j) {
        const int c = reduced.theta_coefficients[j];
        if (c == 0) continue;
        theta += (c < 0 ? "-" : (theta.back() == ' ' ? "" : "+")) + (std::abs(c) == 1 ? "" : std::to_string(std::abs(c)) + "*") +
                 polar.phase[j].get_name();
    }
    Flow f;
    f.name = "slow_reduced";
    f.time_name = Tname;
    f.time = flow.T;
    f.description = "radii and the reduced phase " + theta + " on " + Tname;
    for (const auto& eq : reduced.equations) {
        f.state_names.push_back(eq.variable);
        f.kinds.push_back(eq.symbol.is_equal(reduced.theta) ? Kind::angle : Kind::radius);
        f.state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(eq.symbol));
        f.rhs.push_back(eq.rhs);
    }
    add_checked_flow(m, std::move(f));
    if (!reduced.has_chi) return;
    Flow g;
    g.name = "slow_chi";
    g.time_name = Tname;
    g.time = flow.T;
    g.description = "chi = (share of the second amplitude in the conserved N) and " + theta + " on " + Tname + "; N constant";
    for (const auto& eq : reduced.chi_equations) {
        g.state_names.push_back(eq.variable);
        g.kinds.push_back(eq.symbol.is_equal(reduced.theta) ? Kind::angle : Kind::fraction);
        g.state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(eq.symbol));
        g.rhs.push_back(eq.rhs);
    }
    g.state_names.push_back("N");
    g.kinds.push_back(Kind::norm);
    g.state.push_back(reduced.norm);
    g.rhs.push_back(0);
    add_checked_flow(m, std::move(g));
}

// The analysis' forms, in the slow time of the flow: Cartesian in the rotating frame, polar, reduced.
void add_analysis_flows(const ModelParts& parts, Model& m) {
    const SlowFlow flow = slow_flow(parts.d);
    m.slow_timescale = flow.timescale;
    if (flow.amps.empty()) {
        m.notes.push_back("no oscillator amplitude: no polar form");
        return;
    }
    const RotatingFrame frame = find_rotating_frame(flow);
    SlowFlow autonomous = (frame.needed && frame.found) ? apply_frame(flow, frame) : flow;
    // Constant rotor rates by their value.
    GiNaC::exmap rates;
    for (const auto& s : parts.slow.amps()) {
        if (s.info->rotor && !s.state) rates[s.a] = s.rate;
    }
    for (auto& a : autonomous.amps) a.rhs = a.rhs.subs(rates, GiNaC::subs_options::no_pattern);
    std::string frame_text;
    if (frame.needed && frame.found) {
        for (std::size_t j = 0; j < flow.amps.size(); ++j) {
            if (frame.omega[j].is_zero()) continue;
            frame_text += (frame_text.empty() ? "" : ", ") + flow.amps[j].name + " = " + frame.new_names[j] + "*" +
                          to_string(exp(GiNaC::I * frame.omega[j] * flow.T));
        }
    }
    add_slow_autonomous(flow, autonomous, frame_text, parts.split, m);
    const PolarForm polar = polar_form(autonomous);
    add_slow_polar(flow, polar, frame_text, m);
    add_slow_reduced(flow, autonomous, polar, m);
    for (const auto& note : flow.notes) m.notes.push_back(note);
}

}  // namespace

Model build_model(const Spec& spec, const Derivation& d, const Options& options) {
    Model m = model_header(spec, options);
    const GiNaC::realsymbol eps = spec.small();
    const RealParts split(d, eps);
    add_parameters(spec, m);
    // The time scales: T_k -> eps^k t.
    const GiNaC::realsymbol t = spec.time();
    GiNaC::exmap scales;
    std::vector<std::pair<int, GiNaC::realsymbol>> T;  // (k, T_k)
    for (std::size_t i = 0; i < d.timescales.size() && i < spec.timescales.size(); ++i) {
        const auto& Tk = GiNaC::ex_to<GiNaC::realsymbol>(d.timescales[i]);
        T.emplace_back(spec.timescales[i], Tk);
        scales[Tk] = pow(eps, spec.timescales[i]) * t;
    }
    add_full_flow(spec, t, m);
    const SlowSymbols slow(d);
    const ModelParts parts{spec, d, eps, t, split, slow, slow.to_state(), scales, T};
    parts.add_slow_flow_in_t(m);
    parts.add_reconstruction(m);
    parts.add_initial_amplitudes(m);
    add_energy(spec, t, m);
    add_analysis_flows(parts, m);
    return m;
}

// ---------------------------------------------------------------------------------------
// Printing

namespace {

std::string csrc(const ex& e) {
    std::ostringstream os;
    os << GiNaC::csrc_double << e;
    std::string s = os.str();
    // GiNaC puts a blank before some operands ("pow( x,...)"); keep the code tidy.
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == ' ' && i > 0 && (s[i - 1] == '(' || s[i - 1] == ',')) continue;
        out += s[i];
    }
    if (!out.empty() && out.front() == ' ') out.erase(0, 1);
    return out;
}

const std::map<std::string, std::string>& c_functions() {
    static const std::map<std::string, std::string> m = {
        {"sin", "std::sin"},   {"cos", "std::cos"},   {"tan", "std::tan"},   {"exp", "std::exp"},
        {"log", "std::log"},   {"sinh", "std::sinh"}, {"cosh", "std::cosh"}, {"tanh", "std::tanh"},
        {"asin", "std::asin"}, {"acos", "std::acos"}, {"atan", "std::atan"}, {"abs", "std::abs"},
        {"asinh", "std::asinh"}, {"acosh", "std::acosh"}, {"atanh", "std::atanh"}};
    return m;
}

// Statements for a set of assignments, with every function call and every power of a
// compound base computed once, as a `const double` temporary (simple CSE).
class Block {
public:
    explicit Block(std::string prefix) : prefix_(std::move(prefix)) {}

    // Returns the C expression of e: its calls hoisted into temporaries, the polynomial left
    // in a greedy multivariate Horner form (the compiler does not reassociate floating point).
    std::string expression(const ex& e) {
        check_doubles(e, "an expression");
        return csrc(horner(hoist(e)));
    }
    [[nodiscard]] const std::vector<std::string>& temporaries() const { return lines_; }

private:
    // e = s * horner(terms with s, divided by s) + horner(the others), s the symbol found in
    // the most terms (at least two), recursively.
    static ex horner(const ex& e) {
        const ex x = e.expand();
        if (!GiNaC::is_a<GiNaC::add>(x)) return x;
        std::map<ex, int, GiNaC::ex_is_less> count;
        for (std::size_t i = 0; i < x.nops(); ++i) {
            std::set<ex, GiNaC::ex_is_less> seen;
            for (GiNaC::const_preorder_iterator it = x.op(i).preorder_begin(); it != x.op(i).preorder_end(); ++it) {
                if (GiNaC::is_a<GiNaC::symbol>(*it) && x.op(i).degree(*it) > 0 && seen.insert(*it).second) ++count[*it];
            }
        }
        ex best;
        int most = 1;
        for (const auto& [sym, n] : count) {  // ties by name, not by the map's hash order
            if (n > most || (n == most && most > 1 && canonical_compare(sym, best) < 0)) best = sym, most = n;
        }
        if (most < 2) return x;
        ex with = 0, without = 0;
        for (std::size_t i = 0; i < x.nops(); ++i) {
            if (x.op(i).degree(best) > 0) {
                with += x.op(i) / best;
            } else {
                without += x.op(i);
            }
        }
        return best * horner(with) + horner(without);
    }

    ex temp(const ex& key, const std::string& code) {
        if (auto it = memo_.find(key); it != memo_.end()) return it->second;
        const GiNaC::realsymbol s(prefix_ + std::to_string(lines_.size()));
        lines_.push_back("const double " + s.get_name() + " = " + code + ";");
        memo_[key] = s;
        return s;
    }

    ex hoist(const ex& e) {
        if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return e;
        if (GiNaC::is_a<GiNaC::constant>(e)) return e.evalf();
        if (auto it = memo_.find(e); it != memo_.end()) return it->second;
        if (GiNaC::is_a<GiNaC::function>(e)) {
            const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
            auto f = c_functions().find(name);
            if (f == c_functions().end() || e.nops() != 1) throw EngineError("codegen: no C++ function for " + to_string(e));
            return temp(e, f->second + "(" + csrc(hoist(e.op(0))) + ")");
        }
        if (GiNaC::is_a<GiNaC::power>(e)) {
            ex base = hoist(e.op(0));
            const ex x = e.op(1);
            if (!GiNaC::is_a<numeric>(x) || !GiNaC::ex_to<numeric>(x).is_rational()) {
                return temp(e, "std::pow(" + csrc(base) + ", " + csrc(hoist(x)) + ")");
            }
            const numeric n = GiNaC::ex_to<numeric>(x);
            if (n.is_integer()) {
                if (!GiNaC::is_a<GiNaC::symbol>(base)) base = temp(GiNaC::pow(e.op(0), 1), csrc(base));
                return pow(base, n);  // printed as products of the symbol
            }
            if (n.denom() == 2) {
                const ex root = temp(sqrt(e.op(0)), "std::sqrt(" + csrc(base) + ")");
                return pow(root, n.numer());
            }
            return temp(e, "std::pow(" + csrc(base) + ", " + csrc(x) + ")");
        }
        if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
            // Operands in canonical order, so that the temporaries are numbered the same on
            // every run (map() would take GiNaC's hash order).
            GiNaC::exvector hoisted;
            for (const ex& x : canonical_operands(e)) hoisted.push_back(hoist(x));
            return GiNaC::is_a<GiNaC::add>(e) ? ex(GiNaC::add(hoisted)) : ex(GiNaC::mul(hoisted));
        }
        return e.map(mapper_);
    }

    struct Mapper : GiNaC::map_function {
        Block* block;
        explicit Mapper(Block* b) : block(b) {}
        ex operator()(const ex& e) override { return block->hoist(e); }
    };

    std::string prefix_;
    std::vector<std::string> lines_;
    std::map<ex, ex, GiNaC::ex_is_less> memo_;
    Mapper mapper_{this};
};

// The body of a function: temporaries, then `targets[i] = value[i];`.
std::string body(const std::vector<std::pair<std::string, ex>>& assignments, const GiNaC::exmap& printing,
                 const std::string& indent = "    ", const std::string& prefix = "w") {
    Block block(prefix);
    std::vector<std::string> outputs;
    for (const auto& [target, value] : assignments) {
        outputs.push_back(target + " = " + block.expression(value.subs(printing, GiNaC::subs_options::no_pattern)) + ";");
    }
    std::string out;
    for (const auto& line : block.temporaries()) out += indent + line + "\n";
    for (const auto& line : outputs) out += indent + line + "\n";
    return out;
}

// Symbols as they are spelled in the generated code.
struct Spelling {
    GiNaC::exmap map;
    void parameters(const Model& m, const std::vector<std::string>& fields) {
        for (std::size_t i = 0; i < m.parameters.size(); ++i) map[m.parameters[i]] = GiNaC::realsymbol("p." + fields[i]);
    }
    void state(const std::vector<GiNaC::realsymbol>& symbols, const std::string& array) {
        for (std::size_t i = 0; i < symbols.size(); ++i) map[symbols[i]] = GiNaC::realsymbol(array + "[" + std::to_string(i) + "]");
    }
    void time(const ex& symbol, const std::string& name) { map[symbol] = GiNaC::realsymbol(name); }
};

// The recurrences of a flow's Taylor coefficients over its expression DAG (numeric/taylor.h
// drives them). Each non-constant subexpression is a node, a row of the workspace `w` (stride
// N = taylor_detail::coefficients) holding its coefficients 0..order; the states are the first
// rows, in order, so that the driver reads the jet there. The loop computes every node at
// order k from its operands' coefficients 0..k, then each state's coefficient k+1 as its
// right-hand side's k-th over k+1. Constants (no state, no time) are hoisted scalars. Node
// names are generated (u0, u1, ...), never taken from the spec (docs/trust.md).
class TaylorJet {
public:
    // variational: the jet of the extended system (y, Phi), y' = f(t, y), Phi' = J(t, y) Phi with
    // J = df/dy (the entries the Jacobian function has), Phi row-major after y (rows n..n+n^2-1
    // of w), for the monodromy of `secular floquet` (GeneratedFlow::integrate_variational_taylor).
    // J's entries are nodes of the same DAG as f's, so what they share with f (sin y, cos y, y^2)
    // is computed once; Phi's n columns are n linear systems with the same J, one loop over
    // the column in the generated code (its size grows with J's non-zero entries, not with n^3).
    TaylorJet(const Flow& f, const GiNaC::exmap& printing, bool variational = false)
        : flow_(f), printing_(printing), constants_("tc"), variational_(variational) {
        const std::size_t n = f.state.size();
        for (std::size_t i = 0; i < n; ++i) {
            memo_[f.state[i]] = static_cast<int>(i);
            ++nodes_;
        }
        if (variational) nodes_ += static_cast<int>(n * n);  // Phi's rows, after the states
        if (f.state.empty()) {
            why_ = "the flow has no state";
            return;
        }
        // The flows that simulate and certify integrate; the analysis' forms are integrated
        // by the figures through integrate() (each entry costs compile time, ~0.1 s a flow).
        if (f.name != "full" && f.name != "slow") {
            why_ = "Taylor recurrences are generated for the full and slow flows only";
            return;
        }
        if (variational && f.name != "full") {
            why_ = "the variational equations' Taylor recurrences are generated for the full flow only (floquet's)";
            return;
        }
        try {
            for (std::size_t i = 0; i < f.rhs.size(); ++i) {
                const ex r = f.rhs[i];
                const std::string target = row(static_cast<int>(i)) + "[k + 1]";
                if (constant(r)) {
                    finals_.push_back(target + " = (k == 0 ? " + scalar(r) + " : 0.0) / (k + 1);");
                } else {
                    finals_.push_back(target + " = " + row(node(r)) + "[k] / (k + 1);");
                }
            }
            if (variational) add_variational();
        } catch (const Unsupported& u) {
            why_ = u.what;
        }
    }
    // Empty when every operation has a recurrence here; otherwise the first that has none.
    [[nodiscard]] const std::string& unsupported() const { return why_; }
    [[nodiscard]] int nodes() const { return nodes_; }
    // The states the driver integrates: n, or n + n^2 for the variational jet.
    [[nodiscard]] std::size_t dimension() const {
        const std::size_t n = flow_.state.size();
        return variational_ ? n + n * n : n;
    }

    // The jet function's body: constants, rows, the loop.
    [[nodiscard]] std::string body(const std::string& in) const {
        std::ostringstream c;
        const int n = static_cast<int>(flow_.state.size());
        const int reserved = variational_ ? n * n : 0;
        c << "    constexpr int N = secular::numeric::taylor_detail::coefficients;\n";
        for (const auto& line : constants_.temporaries()) c << "    " << line << "\n";
        for (const auto& line : scalars_) c << "    " << line << "\n";
        for (int r = 0; r < nodes_; ++r) {
            if (r >= n && r < n + reserved) continue;  // Phi's rows: through phi0.. below
            c << "    double* const " << row(r) << " = w + " << r << " * N;\n";
        }
        for (int i = 0; i < (variational_ ? n : 0); ++i) c << "    double* const phi" << i << " = w + " << n + i * n << " * N;  // Phi(" << i << ", 0); column c at + c * N\n";
        for (std::size_t i = 0; i < flow_.state.size(); ++i) c << "    " << row(static_cast<int>(i)) << "[0] = " << in << "[" << i << "];\n";
        if (variational_) c << "    for (int r = 0; r < " << n * n << "; ++r) w[(" << n << " + r) * N] = " << in << "[" << n << " + r];\n";
        c << "    for (int k = 0; k < order; ++k) {\n";
        for (const auto& line : loop_) c << "        " << line << "\n";
        for (const auto& line : finals_) c << "        " << line << "\n";
        if (!phi_.empty()) {
            c << "        for (int o = 0; o < " << n << " * N; o += N) {\n";
            for (const auto& line : phi_) c << "            " << line << "\n";
            c << "        }\n";
        }
        c << "    }\n";
        return c.str();
    }

private:
    struct Unsupported {
        std::string what;
    };

    static std::string row(int n) { return "u" + std::to_string(n); }

    [[nodiscard]] bool constant(const ex& e) const {
        if (e.has(flow_.time)) return false;
        for (const auto& s : flow_.state) {
            if (e.has(s)) return false;
        }
        return true;
    }

    // A constant as a C expression: a literal, or a hoisted `const double`.
    std::string scalar(const ex& e) {
        if (GiNaC::is_a<numeric>(e)) {
            check_doubles(e, "a Taylor coefficient");
            return "(" + csrc(e) + ")";
        }
        if (auto it = scalar_memo_.find(e); it != scalar_memo_.end()) return it->second;
        const std::string name = "tk" + std::to_string(scalars_.size());
        scalars_.push_back("const double " + name + " = " + constants_.expression(e.subs(printing_, GiNaC::subs_options::no_pattern)) + ";");
        scalar_memo_[e] = name;
        return name;
    }

    int fresh(const ex& key, const std::string& line) {
        const int n = nodes_++;
        memo_[key] = n;
        std::string code = line;
        for (std::size_t pos = code.find('@'); pos != std::string::npos; pos = code.find('@', pos)) code.replace(pos, 1, row(n));
        loop_.push_back(code);
        return n;
    }

    // c * a and the sum of such, plus a constant at order 0.
    int linear(const ex& key, const std::vector<std::pair<std::string, int>>& terms, const std::string& offset) {
        std::string s;
        for (const auto& [c, n] : terms) s += (s.empty() ? "" : " + ") + (c == "1" ? "" : c + " * ") + row(n) + "[k]";
        if (!offset.empty()) s += (s.empty() ? "" : " + ") + std::string("(k == 0 ? ") + offset + " : 0.0)";
        return fresh(key, "@[k] = " + s + ";");
    }

    // The Cauchy product of two series, times a constant.
    int product(const ex& key, int a, int b, const std::string& c) {
        const std::string scale = c == "1" ? "" : c + " * ";
        if (a == b) {  // a square: half the terms
            return fresh(key, "{ double s = 0; for (int j = 0; j < (k + 1) / 2; ++j) s += " + row(a) + "[j] * " + row(a) +
                                  "[k - j]; s *= 2; if (k % 2 == 0) s += " + row(a) + "[k / 2] * " + row(a) + "[k / 2]; @[k] = " + scale + "s; }");
        }
        return fresh(key, "{ double s = 0; for (int j = 0; j <= k; ++j) s += " + row(a) + "[j] * " + row(b) + "[k - j]; @[k] = " + scale + "s; }");
    }

    // b = a^r, r constant: k a0 b_k = sum_{j<k} (r (k - j) - j) a_{k-j} b_j.
    int real_power(const ex& key, int a, const std::string& r, const std::string& first) {
        const std::string A = row(a);
        return fresh(key, "if (k == 0) { @[0] = " + first + "; } else { double s = 0; for (int j = 0; j < k; ++j) s += (" + r +
                              " * (k - j) - j) * " + A + "[k - j] * @[j]; @[k] = s / (k * " + A + "[0]); }");
    }

    int power(const ex& e) {
        const ex base = e.op(0), x = e.op(1);
        if (!constant(x)) throw Unsupported{"a power with a non-constant exponent, " + to_string(e)};
        const int a = node(base);
        if (GiNaC::is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_pos_integer()) {
            const long n = GiNaC::ex_to<numeric>(x).to_long();
            if (n == 1) return a;
            if (n % 2 == 0) {
                const int half = node(pow(base, n / 2));
                return product(e, half, half, "1");
            }
            return product(e, node(pow(base, n - 1)), a, "1");
        }
        const std::string r = scalar(x);
        std::string first = "std::pow(" + row(a) + "[0], " + r + ")";
        if (x == -1) first = "1.0 / " + row(a) + "[0]";
        if (x == GiNaC::numeric(1, 2)) first = "std::sqrt(" + row(a) + "[0])";
        return real_power(e, a, r, first);
    }

    // sin/cos (sign -1) or sinh/cosh (sign +1) of a, as a pair: s' = a' c, c' = -+ a' s.
    int trig(const ex& e, const std::string& name) {
        const ex arg = e.op(0);
        const bool hyperbolic = name == "sinh" || name == "cosh";
        const ex s_key = hyperbolic ? sinh(arg) : sin(arg), c_key = hyperbolic ? cosh(arg) : cos(arg);
        const int a = node(arg);
        const std::string A = row(a), S = row(nodes_), C = row(nodes_ + 1);
        const std::string sign = hyperbolic ? "" : "-";
        const std::string f0s = hyperbolic ? "std::sinh" : "std::sin", f0c = hyperbolic ? "std::cosh" : "std::cos";
        std::string line;
        if (constant(arg.diff(flow_.time)) && !arg.diff(flow_.time).is_zero()) {
            // A linear function of the time alone (a forcing): one term per order.
            line = "if (k == 0) { " + S + "[0] = " + f0s + "(" + A + "[0]); " + C + "[0] = " + f0c + "(" + A + "[0]); } else { " + S +
                   "[k] = " + A + "[1] * " + C + "[k - 1] / k; " + C + "[k] = " + sign + A + "[1] * " + S + "[k - 1] / k; }";
            bool state_free = true;
            for (const auto& st : flow_.state) state_free = state_free && !arg.has(st);
            if (!state_free) line.clear();
        }
        if (line.empty()) {
            line = "if (k == 0) { " + S + "[0] = " + f0s + "(" + A + "[0]); " + C + "[0] = " + f0c + "(" + A +
                   "[0]); } else { double s = 0, c = 0; for (int j = 1; j <= k; ++j) { s += j * " + A + "[j] * " + C +
                   "[k - j]; c += j * " + A + "[j] * " + S + "[k - j]; } " + S + "[k] = s / k; " + C + "[k] = " + sign + "c / k; }";
        }
        memo_[s_key] = nodes_;
        memo_[c_key] = nodes_ + 1;
        nodes_ += 2;
        loop_.push_back(line);
        return memo_.at(e);
    }

    int node(const ex& e) {
        if (auto it = memo_.find(e); it != memo_.end()) return it->second;
        if (constant(e)) throw Unsupported{"internal: a constant node " + to_string(e)};
        if (e == flow_.time) return fresh(e, "@[k] = k == 0 ? " + time_name() + " : (k == 1 ? 1.0 : 0.0);");
        if (GiNaC::is_a<GiNaC::add>(e)) {
            ex offset = 0;
            std::vector<std::pair<std::string, int>> terms;
            for (const ex& term : canonical_operands(e)) {
                if (constant(term)) {
                    offset += term;
                    continue;
                }
                auto [c, rest] = split_constant(term);
                terms.emplace_back(c.is_equal(1) ? "1" : scalar(c), node(rest));
            }
            return linear(e, terms, offset.is_zero() ? "" : scalar(offset));
        }
        if (GiNaC::is_a<GiNaC::mul>(e)) {
            auto [c, rest] = split_constant(e);
            const std::string scale = c.is_equal(1) ? "1" : scalar(c);
            if (!GiNaC::is_a<GiNaC::mul>(rest)) return linear(e, {{scale, node(rest)}}, "");
            // The variational jet meets one product under several constants (-eps^2 cos x cos y
            // in two entries of J, cos x cos y in a third): the product once, each multiple a term.
            if (variational_ && scale != "1") return linear(e, {{scale, node(rest)}}, "");
            const std::vector<ex> factors = canonical_operands(rest);
            ex partial = factors[0];
            int acc = node(partial);
            for (std::size_t i = 1; i < factors.size(); ++i) {
                const ex next = partial * factors[i];
                const bool final = i + 1 == factors.size();
                if (auto it = memo_.find(final ? e : next); it != memo_.end()) {
                    acc = it->second;
                } else {
                    acc = product(final ? e : next, acc, node(factors[i]), final ? scale : "1");
                }
                partial = next;
            }
            return acc;
        }
        if (GiNaC::is_a<GiNaC::power>(e)) return power(e);
        if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
            const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
            if (name == "sin" || name == "cos" || name == "sinh" || name == "cosh") return trig(e, name);
            const int a = node(e.op(0));
            const std::string A = row(a);
            if (name == "exp") {
                return fresh(e, "if (k == 0) { @[0] = std::exp(" + A + "[0]); } else { double s = 0; for (int j = 1; j <= k; ++j) s += j * " + A +
                                    "[j] * @[k - j]; @[k] = s / k; }");
            }
            if (name == "tanh") {
                // th' = a' (1 - th^2): th_k from v = 1 - th^2 up to k - 1, then v_k from th up to k.
                const std::string T = row(nodes_), V = row(nodes_ + 1);
                memo_[e] = nodes_;
                nodes_ += 2;
                loop_.push_back("if (k == 0) { " + T + "[0] = std::tanh(" + A + "[0]); } else { double s = 0; for (int j = 1; j <= k; ++j) s += j * " + A +
                                "[j] * " + V + "[k - j]; " + T + "[k] = s / k; }");
                loop_.push_back("{ double s = 0; for (int j = 0; j <= k; ++j) s += " + T + "[j] * " + T + "[k - j]; " + V + "[k] = (k == 0 ? 1.0 : 0.0) - s; }");
                return memo_.at(e);
            }
            if (name == "log") {
                return fresh(e, "if (k == 0) { @[0] = std::log(" + A + "[0]); } else { double s = 0; for (int j = 1; j < k; ++j) s += j * @[j] * " +
                                    A + "[k - j]; @[k] = (" + A + "[k] - s / k) / " + A + "[0]; }");
            }
            throw Unsupported{name + " (no Taylor recurrence here), in " + to_string(e)};
        }
        throw Unsupported{"no Taylor recurrence for " + to_string(e)};
    }

    // term = c * rest, c the product of the constant factors.
    [[nodiscard]] std::pair<ex, ex> split_constant(const ex& term) const {
        if (!GiNaC::is_a<GiNaC::mul>(term)) return {1, term};
        ex c = 1, rest = 1;
        for (const ex& f : canonical_operands(term)) {
            if (constant(f)) {
                c *= f;
            } else {
                rest *= f;
            }
        }
        return {c, rest};
    }

    [[nodiscard]] std::string time_name() const {
        const auto it = printing_.find(flow_.time);
        return it == printing_.end() ? flow_.time.get_name() : to_string(it->second);
    }

    // Phi(i, c)^[k+1] = sum_l (J_il Phi(l, c))^[k] / (k + 1): a constant J_il multiplies
    // Phi(l, c)^[k], another is a Cauchy product with J_il's node; zeros are dropped.
    void add_variational() {
        const std::size_t n = flow_.state.size();
        for (std::size_t i = 0; i < n; ++i) {
            std::string cauchy, scaled;
            for (std::size_t l = 0; l < n; ++l) {
                const ex e = flow_.rhs[i].diff(flow_.state[l]);
                if (e.is_zero()) continue;
                const std::string phi = "phi" + std::to_string(l);
                if (constant(e)) {
                    scaled += " + " + (e.is_equal(1) ? "" : scalar(e) + " * ") + phi + "[o + k]";
                } else {
                    cauchy += std::string(cauchy.empty() ? "" : " + ") + row(node(e)) + "[m] * " + phi + "[o + k - m]";
                }
            }
            const std::string target = "phi" + std::to_string(i) + "[o + k + 1]";
            if (cauchy.empty() && scaled.empty()) {
                phi_.push_back(target + " = 0.0;");
            } else if (cauchy.empty()) {
                phi_.push_back(target + " = (" + scaled.substr(3) + ") / (k + 1);");
            } else {
                phi_.push_back("{ double s = 0; for (int m = 0; m <= k; ++m) s += " + cauchy + "; " + target + " = (s" + scaled + ") / (k + 1); }");
            }
        }
    }

    const Flow& flow_;
    const GiNaC::exmap& printing_;
    Block constants_;
    bool variational_ = false;
    std::vector<std::string> phi_;
    std::vector<std::string> scalars_;
    std::map<ex, std::string, GiNaC::ex_is_less> scalar_memo_;
    std::map<ex, int, GiNaC::ex_is_less> memo_;
    std::vector<std::string> loop_;
    std::vector<std::string> finals_;
    int nodes_ = 0;
    std::string why_;
};

struct FlowNames {
    std::string time, in, out;
};
FlowNames flow_names(const Flow& f) {
    if (f.name == "full") return {"t", "y", "dydt"};
    if (f.name == "slow") return {"t", "a", "dadt"};
    return {"T", "x", "dxdT"};
}

std::string unused(const std::string& declaration) { return "[[maybe_unused]] " + declaration; }

std::string rhs_signature(const Flow& f, const std::string& suffix, const std::string& params, bool maybe_unused) {
    const FlowNames n = flow_names(f);
    auto arg = [&](const std::string& d) { return maybe_unused ? unused(d) : d; };
    const std::string out = suffix == "jacobian" ? "jacobian" : n.out;
    return "void " + f.name + "_" + suffix + "(" + arg("double " + n.time) + ", " + arg("const double* " + n.in) + ", " +
           arg("double* " + out) + ", " + arg(params) + ")";
}

// The flow's DOP853 entry (GeneratedFlow::integrate_dop853), in namespace erased.
std::string integrator_signature(const Flow& f) {
    return "secular::numeric::IntegrationStats " + f.name +
           "_integrate_dop853(const double* p, double t0, double t_end, std::vector<double>& y, "
           "const secular::numeric::IntegratorOptions& options, const std::vector<double>& times, "
           "const secular::numeric::Sampler& sampler)";
}

// The flow's Taylor entry (GeneratedFlow::integrate_taylor, numeric/taylor.h), in namespace erased.
std::string taylor_signature(const Flow& f) {
    return "secular::numeric::IntegrationStats " + f.name +
           "_integrate_taylor(const double* p, double t0, double t_end, std::vector<double>& y, "
           "const secular::numeric::IntegratorOptions& options, const std::vector<double>& times, "
           "const secular::numeric::Sampler& sampler)";
}

// The full flow's variational entry (GeneratedFlow::integrate_variational_taylor), in namespace erased.
std::string variational_signature(const Flow& f) {
    return "secular::numeric::IntegrationStats " + f.name +
           "_integrate_variational_taylor(const double* p, double t0, double t_end, std::vector<double>& y, "
           "const secular::numeric::IntegratorOptions& options, const std::vector<double>& times, "
           "const secular::numeric::Sampler& sampler)";
}

std::string rhs_comment(const Flow& f) {
    std::string s = "state (" + f.time_name + "): ";
    for (std::size_t i = 0; i < f.state_names.size(); ++i) s += (i ? ", " : "") + f.state_names[i];
    return "// " + comment_text(f.description) + ".\n// " + comment_text(s) + "\n";
}

std::string join_names(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + quoted(x);
    return s;
}

}  // namespace

Files emit(const Model& m, const std::string& basename) {
    Files files;
    const std::string base = basename.empty() ? m.name : basename;
    files.header_name = "generated_" + base + ".h";
    files.source_name = "generated_" + base + ".cpp";
    const std::vector<std::string> fields = identifiers(m.parameter_names);
    const std::vector<std::string> rate_ids = identifiers(m.rate_names);

    std::ostringstream banner;
    banner << "// Generated by secular codegen (symbolic/codegen/codegen.cpp) from " << comment_text(m.spec_file) << "\n"
           << "// (spec `" << m.name << "`" << (m.spec_hash.empty() ? "" : ", SHA-256 " + m.spec_hash) << "): " << comment_text(m.title) << ".\n"
           << "// DO NOT EDIT: regenerated from the spec at build time (numeric/generated.cmake).\n//\n";
    for (const auto& f : m.flows) {
        banner << "// " << f.name << "_rhs: d/d" << f.time_name << " (";
        for (std::size_t i = 0; i < f.state_names.size(); ++i) banner << (i ? ", " : "") << f.state_names[i];
        banner << ")\n";
        for (std::size_t i = 0; i < f.rhs.size(); ++i) banner << "//   " << f.state_names[i] << ": " << f.rhs[i] << "\n";
    }
    for (std::size_t i = 0; i < m.rate_names.size(); ++i) banner << "// rotor rate " << m.rate_names[i] << " = " << m.rates[i] << "\n";
    for (const auto& note : m.notes) banner << "// note: " << comment_text(note) << "\n";
    const std::string ns = "secular::generated::" + m.name;

    // ---- header
    std::ostringstream h;
    h << banner.str() << "#pragma once\n\n#include \"numeric/generated_registry.h\"\n\n#include <cstddef>\n#include <string_view>\n#include <vector>\n\n";
    h << "namespace " << ns << " {\n\n";
    h << "// The parameters, the small parameter first (all doubles).\nstruct Parameters {\n";
    for (const auto& f : fields) h << "    double " << f << " = 0;\n";
    h << "};\n";
    h << "inline constexpr std::string_view parameter_names[] = {" << join_names(m.parameter_names) << "};\n";
    h << "// From an array in the order of parameter_names.\n[[nodiscard]] constexpr Parameters parameters_from(const double* p) {\n    Parameters q;\n";
    for (std::size_t i = 0; i < fields.size(); ++i) h << "    q." << fields[i] << " = p[" << i << "];\n";
    h << "    return q;\n}\n\n";
    for (const auto& f : m.flows) {
        h << rhs_comment(f);
        h << "inline constexpr std::size_t " << f.name << "_dimension = " << f.state.size() << ";\n";
        h << rhs_signature(f, "rhs", "const Parameters& p", false) << ";\n";
        h << "// row-major " << f.state.size() << " x " << f.state.size() << "\n";
        h << rhs_signature(f, "jacobian", "const Parameters& p", false) << ";\n\n";
    }
    for (const auto& r : rate_ids) h << "// The constant rotor rate from its epsilon expansion.\ndouble rotor_rate_" << r << "(const Parameters& p);\n";
    h << "// The slow state at t = 0 from the full state y (leading order, the paper's App. B).\n"
         "void initial_amplitudes(const double* y, double* a, const Parameters& p);\n";
    h << "// The full state at time t from the slow state (leading order plus corrections).\n"
         "void reconstruct(double t, const double* a, double* y, const Parameters& p);\n";
    if (m.force && m.potential) {
        h << "// Kinetic plus potential energy, V(q) in closed form (-dV/dq = the force, V(0) = 0).\n"
             "double energy(const double* y, const Parameters& p);\n";
    } else if (m.force) {
        h << "// Kinetic plus potential energy, V(q) = -int_0^1 f(s q).q ds (composite Gauss-Legendre, " << m.quadrature_points
          << " nodes per panel).\n"
             "double energy(const double* y, const Parameters& p);\n";
    }
    h << "\n// The same with the parameters as an array (numeric/generated_registry.h).\nnamespace erased {\n";
    for (const auto& f : m.flows) {
        h << "void " << f.name << "_rhs(double time, const double* x, double* dxdt, const double* p);\n";
        h << "void " << f.name << "_jacobian(double time, const double* x, double* jacobian, const double* p);\n";
    }
    h << "// DOP853 (numeric/dop853.h) on each flow, its right-hand side inlined (generated_registry.h).\n";
    for (const auto& f : m.flows) h << integrator_signature(f) << ";\n";
    // Taylor's method (numeric/taylor.h) on the full and slow flows when their operations all have a recurrence.
    std::vector<std::string> taylor_refusals;
    for (const auto& f : m.flows) {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(f.state, flow_names(f).in);
        sp.time(f.time, flow_names(f).time);
        taylor_refusals.push_back(TaylorJet(f, sp.map).unsupported());
        if (taylor_refusals.back().empty()) h << taylor_signature(f) << ";\n";
    }
    // Taylor's method on the full flow's variational equations (y, Phi), for floquet.
    std::vector<std::string> variational_refusals;
    for (const auto& f : m.flows) {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(f.state, flow_names(f).in);
        sp.time(f.time, flow_names(f).time);
        variational_refusals.push_back(TaylorJet(f, sp.map, true).unsupported());
        if (variational_refusals.back().empty()) h << variational_signature(f) << ";\n";
    }
    if (!m.rate_names.empty()) h << "void rotor_rates(const double* p, double* rates);\n";
    h << "void initial_amplitudes(const double* y, double* a, const double* p);\n";
    h << "void reconstruct(double t, const double* a, double* y, const double* p);\n";
    if (m.force) h << "double energy(const double* y, const double* p);\n";
    h << "}  // namespace erased\n\n";
    for (const auto& f : m.flows) {
        if (f.state.empty()) {  // no zero-length arrays
            h << "inline constexpr std::span<const std::string_view> " << f.name << "_state{};\n";
            h << "inline constexpr std::span<const StateKind> " << f.name << "_kinds{};\n";
            continue;
        }
        h << "inline constexpr std::string_view " << f.name << "_state[] = {" << join_names(f.state_names) << "};\n";
        h << "inline constexpr StateKind " << f.name << "_kinds[] = {";
        for (std::size_t i = 0; i < f.kinds.size(); ++i) h << (i ? ", " : "") << "StateKind::" << kind_name(f.kinds[i]);
        h << "};\n";
    }
    if (!m.rate_names.empty()) h << "inline constexpr std::string_view rotor_rate_names[] = {" << join_names(m.rate_names) << "};\n";
    h << "inline constexpr GeneratedFlow flows[] = {\n";
    for (const auto& f : m.flows) {
        h << "    {.name = " << quoted(f.name) << ", .time = " << quoted(f.time_name) << ", .description = " << quoted(f.description)
          << ",\n     .state = " << f.name << "_state, .kinds = " << f.name << "_kinds, .rhs = &erased::" << f.name
          << "_rhs, .jacobian = &erased::" << f.name << "_jacobian,\n     .integrate_dop853 = &erased::" << f.name
          << "_integrate_dop853, .integrated_rhs = &erased::" << f.name << "_rhs,\n     .integrate_taylor = ";
        const std::size_t index = static_cast<std::size_t>(&f - m.flows.data());
        const std::string& refusal = taylor_refusals[index];
        if (refusal.empty()) {
            h << "&erased::" << f.name << "_integrate_taylor, .taylor_refusal = \"\",\n";
        } else {
            h << "nullptr, .taylor_refusal = " << quoted(refusal) << ",\n";
        }
        const std::string& variational = variational_refusals[index];
        h << "     .integrate_variational_taylor = ";
        if (variational.empty()) {
            h << "&erased::" << f.name << "_integrate_variational_taylor, .variational_refusal = \"\"},\n";
        } else {
            h << "nullptr, .variational_refusal = " << quoted(variational) << "},\n";
        }
    }
    h << "};\n";
    h << "inline constexpr GeneratedSystem descriptor{\n"
      << "    .name = " << quoted(m.name) << ",\n    .title = " << quoted(m.title) << ",\n    .spec_file = " << quoted(m.spec_file)
      << ",\n    .spec_hash = " << quoted(m.spec_hash) << ",\n    .slow_timescale = " << m.slow_timescale
      << ",\n    .parameters = parameter_names,\n    .flows = flows,\n"
      << "    .rotor_rate_names = " << (m.rate_names.empty() ? "{}" : "rotor_rate_names") << ",\n"
      << "    .rotor_rates = " << (m.rate_names.empty() ? "nullptr" : "&erased::rotor_rates") << ",\n"
      << "    .initial_amplitudes = &erased::initial_amplitudes,\n    .reconstruct = &erased::reconstruct,\n"
      << "    .energy = " << (m.force ? "&erased::energy" : "nullptr") << ",\n};\n\n";
    h << "}  // namespace " << ns << "\n";
    files.header = h.str();

    // ---- source
    std::ostringstream c;
    c << banner.str() << "#include \"" << files.header_name << "\"\n\n#include \"numeric/dop853.h\"\n#include \"numeric/taylor.h\"\n\n#include <algorithm>\n#include <cmath>\n#include <limits>\n#include <vector>\n\nnamespace " << ns << " {\n\n";
    for (const auto& f : m.flows) {
        const FlowNames n = flow_names(f);
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(f.state, n.in);
        sp.time(f.time, n.time);
        std::vector<std::pair<std::string, ex>> rhs, jac;
        const std::size_t dim = f.state.size();
        for (std::size_t i = 0; i < dim; ++i) {
            rhs.emplace_back(n.out + "[" + std::to_string(i) + "]", f.rhs[i]);
            for (std::size_t j = 0; j < dim; ++j) {
                jac.emplace_back("jacobian[" + std::to_string(i * dim + j) + "]", f.rhs[i].diff(f.state[j]));
            }
        }
        // The body once, inline in this translation unit, so that the integrator below (and
        // the compiler's inliner) sees it; the external function calls it.
        const std::string inline_name = f.name + "_rhs_inline";
        c << rhs_comment(f) << "namespace {\ninline " << rhs_signature(f, "rhs_inline", "const Parameters& p", true) << " {\n"
          << body(rhs, sp.map) << "}\n}  // namespace\n"
          << rhs_signature(f, "rhs", "const Parameters& p", false) << " {\n    " << inline_name << "(" << n.time << ", " << n.in
          << ", " << n.out << ", p);\n}\n\n";
        c << rhs_signature(f, "jacobian", "const Parameters& p", true) << " {\n" << body(jac, sp.map) << "}\n\n";
    }
    for (std::size_t i = 0; i < m.rate_names.size(); ++i) {
        Spelling sp;
        sp.parameters(m, fields);
        c << "double rotor_rate_" << rate_ids[i] << "([[maybe_unused]] const Parameters& p) {\n"
          << body({{"const double rate", m.rates[i]}}, sp.map) << "    return rate;\n}\n\n";
    }
    {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(m.flows[0].state, "y");
        std::vector<std::pair<std::string, ex>> a;
        for (std::size_t i = 0; i < m.initial_amplitudes.size(); ++i) a.emplace_back("a[" + std::to_string(i) + "]", m.initial_amplitudes[i]);
        c << "void initial_amplitudes([[maybe_unused]] const double* y, [[maybe_unused]] double* a, [[maybe_unused]] const Parameters& p) {\n" << body(a, sp.map) << "}\n\n";
    }
    {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(m.flows[1].state, "a");
        sp.time(m.flows[1].time, "t");
        std::vector<std::pair<std::string, ex>> y;
        for (std::size_t i = 0; i < m.reconstruct.size(); ++i) y.emplace_back("y[" + std::to_string(i) + "]", m.reconstruct[i]);
        c << "void reconstruct([[maybe_unused]] double t, [[maybe_unused]] const double* a, [[maybe_unused]] double* y, [[maybe_unused]] const Parameters& p) {\n"
          << body(y, sp.map) << "}\n\n";
    }
    if (m.force && m.potential) {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(m.flows[0].state, "y");
        ex kinetic = 0;
        for (std::size_t i = 0; i < m.force->size(); ++i) kinetic += pow(m.flows[0].state[2 * i + 1], 2) / 2;
        c << "// V(q) in closed form, found by symbolic/analysis/potential.cpp and checked there: -dV/dq = the force.\n"
          << "double energy(const double* y, [[maybe_unused]] const Parameters& p) {\n"
          << body({{"const double kinetic", kinetic}, {"const double potential", *m.potential}}, sp.map)
          << "    return kinetic + potential;\n}\n\n";
    } else if (m.force) {
        std::vector<double> nodes, weights;
        gauss_legendre(m.quadrature_points, nodes, weights);
        const GiNaC::realsymbol s("s");
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(m.flows[0].state, "y");
        GiNaC::exmap scaled;
        ex integrand = 0, kinetic = 0;
        for (std::size_t i = 0; i < m.force->size(); ++i) {
            scaled[m.flows[0].state[2 * i]] = s * m.flows[0].state[2 * i];
            kinetic += pow(m.flows[0].state[2 * i + 1], 2) / 2;
        }
        for (std::size_t i = 0; i < m.force->size(); ++i) integrand += (*m.force)[i].subs(scaled, GiNaC::subs_options::no_pattern) * m.flows[0].state[2 * i];
        sp.map[s] = GiNaC::realsymbol("s");
        std::ostringstream nw;
        nw << std::setprecision(17);
        nw << "    static constexpr double nodes[" << nodes.size() << "] = {";
        for (std::size_t i = 0; i < nodes.size(); ++i) nw << (i ? ", " : "") << nodes[i];
        nw << "};\n    static constexpr double weights[" << weights.size() << "] = {";
        for (std::size_t i = 0; i < weights.size(); ++i) nw << (i ? ", " : "") << weights[i];
        nw << "};\n";
        std::ostringstream extent;
        for (std::size_t i = 0; i < m.force->size(); ++i) extent << "    extent = std::max(extent, std::abs(y[" << 2 * i << "]));\n";
        c << "// V(q) = -int_0^1 f(s q).q ds: Gauss-Legendre on panels of [0, 1] narrow enough that each spans at\n"
          << "// most 2 in the arguments s*q_i (a coordinate that slides far makes the integrand oscillate).\n"
          << "double energy(const double* y, [[maybe_unused]] const Parameters& p) {\n"
          << nw.str() << "    double extent = 0;\n" << extent.str()
          << "    if (!(extent <= 1e7)) return std::numeric_limits<double>::quiet_NaN();\n"
          << "    const int panels = 1 + static_cast<int>(extent / 2);\n"
          << "    double potential = 0;\n    for (int k = 0; k < panels; ++k) {\n"
          << "        for (std::size_t n = 0; n < " << nodes.size() << "; ++n) {\n"
          << "            const double s = (k + nodes[n]) / panels;\n" << body({{"const double power", integrand}}, sp.map, "            ", "v")
          << "            potential -= weights[n] * power;\n        }\n    }\n    potential /= panels;\n"
          << body({{"const double kinetic", kinetic}}, sp.map) << "    return kinetic + potential;\n}\n\n";
    }
    c << "namespace erased {\n";
    for (const auto& f : m.flows) {
        c << "void " << f.name << "_rhs(double time, const double* x, double* dxdt, const double* p) {\n    "
          << ns << "::" << f.name << "_rhs(time, x, dxdt, parameters_from(p));\n}\n";
        c << "void " << f.name << "_jacobian(double time, const double* x, double* jacobian, const double* p) {\n    "
          << ns << "::" << f.name << "_jacobian(time, x, jacobian, parameters_from(p));\n}\n";
    }
    for (const auto& f : m.flows) {
        // One instantiation of the stepper per flow, at the flow's dimension, with the inline
        // right-hand side: the tool's default path for generated systems (numeric/generated_integrate.h).
        c << integrator_signature(f) << " {\n"
          << "    const Parameters q = parameters_from(p);\n"
          << "    auto rhs = [&q](double time, const double* x, double* dxdt) { " << f.name << "_rhs_inline(time, x, dxdt, q); };\n"
          << "    auto sample = [&sampler](double time, const double* x) {\n        if (sampler) sampler(time, x);\n    };\n"
          << "    return secular::numeric::integrate_dop853_fixed<" << f.state.size() << ">(rhs, t0, t_end, y, options, times, sample);\n}\n";
    }
    for (const auto& f : m.flows) {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(f.state, "x");
        sp.time(f.time, "time");
        const TaylorJet jet(f, sp.map);
        if (!jet.unsupported().empty()) {
            c << "// " << f.name << ": no Taylor entry: " << comment_text(jet.unsupported()) << "\n";
            continue;
        }
        // The jet inline (its rows in w, the states first), and the driver instantiated on it.
        c << "namespace {\ninline void " << f.name << "_taylor_jet([[maybe_unused]] double time, const double* x, int order, double* w, "
          << "[[maybe_unused]] const Parameters& p) {\n" << jet.body("x") << "}\n}  // namespace\n";
        c << taylor_signature(f) << " {\n"
          << "    const Parameters q = parameters_from(p);\n"
          << "    std::vector<double> work(" << jet.nodes() << " * secular::numeric::taylor_detail::coefficients);\n"
          << "    auto jet = [&q](double time, const double* x, int order, double* w) { " << f.name << "_taylor_jet(time, x, order, w, q); };\n"
          << "    auto sample = [&sampler](double time, const double* x) {\n        if (sampler) sampler(time, x);\n    };\n"
          << "    return secular::numeric::integrate_taylor_fixed<" << f.state.size() << ">(jet, t0, t_end, y, options, times, sample, work.data());\n}\n";
    }
    for (const auto& f : m.flows) {
        Spelling sp;
        sp.parameters(m, fields);
        sp.state(f.state, "x");
        sp.time(f.time, "time");
        const TaylorJet jet(f, sp.map, true);
        if (!jet.unsupported().empty()) {
            if (f.name == "full") c << "// " << f.name << ": no variational Taylor entry: " << comment_text(jet.unsupported()) << "\n";
            continue;
        }
        // y and Phi (row-major, after y) in one state of n + n^2: the driver's step control sees both.
        c << "namespace {\ninline void " << f.name << "_variational_jet([[maybe_unused]] double time, const double* x, int order, double* w, "
          << "[[maybe_unused]] const Parameters& p) {\n" << jet.body("x") << "}\n}  // namespace\n";
        c << variational_signature(f) << " {\n"
          << "    const Parameters q = parameters_from(p);\n"
          << "    std::vector<double> work(" << jet.nodes() << " * secular::numeric::taylor_detail::coefficients);\n"
          << "    auto jet = [&q](double time, const double* x, int order, double* w) { " << f.name << "_variational_jet(time, x, order, w, q); };\n"
          << "    auto sample = [&sampler](double time, const double* x) {\n        if (sampler) sampler(time, x);\n    };\n"
          << "    return secular::numeric::integrate_taylor_fixed<" << jet.dimension() << ">(jet, t0, t_end, y, options, times, sample, work.data());\n}\n";
    }
    if (!m.rate_names.empty()) {
        c << "void rotor_rates(const double* p, double* rates) {\n";
        for (std::size_t i = 0; i < m.rate_names.size(); ++i)
            c << "    rates[" << i << "] = " << ns << "::rotor_rate_" << rate_ids[i] << "(parameters_from(p));\n";
        c << "}\n";
    }
    c << "void initial_amplitudes(const double* y, double* a, const double* p) {\n    " << ns
      << "::initial_amplitudes(y, a, parameters_from(p));\n}\n";
    c << "void reconstruct(double t, const double* a, double* y, const double* p) {\n    " << ns
      << "::reconstruct(t, a, y, parameters_from(p));\n}\n";
    if (m.force) c << "double energy(const double* y, const double* p) {\n    return " << ns << "::energy(y, parameters_from(p));\n}\n";
    c << "}  // namespace erased\n\n}  // namespace " << ns << "\n";
    files.source = c.str();
    return files;
}

std::string emit_registry(const std::vector<RegistryEntry>& systems) {
    std::vector<RegistryEntry> entries;
    for (const auto& e : systems) entries.push_back({e.basename, identifier(e.name)});
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    for (std::size_t i = 1; i < entries.size(); ++i) {
        if (entries[i].name == entries[i - 1].name) {
            throw InputError({}, "two specs are named `" + entries[i].name + "`; spec names must be distinct");
        }
    }
    std::ostringstream c;
    c << "// Generated by secular codegen (symbolic/codegen/codegen.cpp): the table of generated systems.\n"
      << "// DO NOT EDIT: regenerated at build time (numeric/generated.cmake).\n\n";
    c << "#include \"numeric/generated_registry.h\"\n\n";
    for (const auto& e : entries) c << "#include \"generated_" << e.basename << ".h\"\n";
    c << "\nnamespace secular::generated {\n\nnamespace {\n";
    if (entries.empty()) {
        c << "constexpr std::span<const GeneratedSystem> table{};\n";
    } else {
        c << "constexpr GeneratedSystem table[] = {\n";
        for (const auto& e : entries) c << "    " << e.name << "::descriptor,\n";
        c << "};\n";
    }
    c << "}  // namespace\n\n"
      << "std::span<const GeneratedSystem> generated_systems() { return table; }\n\n"
      << "const GeneratedSystem* find_generated_system(std::string_view name) {\n"
      << "    for (const auto& s : generated_systems()) {\n        if (s.name == name) return &s;\n    }\n    return nullptr;\n}\n\n"
      << "}  // namespace secular::generated\n";
    return c.str();
}

}  // namespace secular::codegen
