// _secular: the extension under `import secular` (python/secular/__init__.py), thin over the
// library the CLI uses (study/). Expressions cross as SymPy source text from the sympy print
// context (symbolic/print/export_printers.h) with a table of their symbols, which the Python
// package sympifies; results the CLI prints as JSON cross as that JSON's text, so that the
// two never disagree.
#include "io/interrupt.h"
#include "study/certification.h"
#include "study/failure.h"
#include "study/handwritten_compare.h"
#include "study/response.h"
#include "study/simulation.h"
#include "study/study.h"
#include "symbolic/print/analysis_printers.h"
#include "symbolic/print/export_printers.h"
#include "symbolic/print/printers.h"

#include <cmath>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

using secular::ExportDocument;
using secular::ExportEntry;
using secular::ExportFormat;

// GiNaC and the engine are not thread-safe (reference counts without atomics, caches shared by
// all expressions): one thread at a time inside them, whatever Python does with the GIL (four
// threads deriving and analysing one study crashed the interpreter, 3 runs of 3). The module's one mutex,
// process-wide as GiNaC's state is, taken by every call that touches an expression (load,
// derive, analyze, certify, simulate, a Study's destruction) for the whole call. It is waited
// for with the GIL released: its holder may need the GIL to finish (the long computations run
// without it, so that other Python threads go on meanwhile).
std::mutex& engine_mutex() {
    static std::mutex mutex;
    return mutex;
}

class EngineLock {
public:
    EngineLock() {
        if (!engine_mutex().try_lock()) {
            py::gil_scoped_release unlocked;
            engine_mutex().lock();
        }
    }
    EngineLock(const EngineLock&) = delete;
    EngineLock& operator=(const EngineLock&) = delete;
    ~EngineLock() { engine_mutex().unlock(); }
};

// A Study's expressions are freed under the lock too (a Study dies when Python collects it,
// in any thread, maybe while another thread derives). At the interpreter's exit it is left to
// the process's end: a daemon thread may hold the lock and never return.
struct LockedDelete {
    void operator()(secular::Study* study) const {
#if PY_VERSION_HEX >= 0x030D0000
        if (Py_IsFinalizing()) return;
#else
        if (_Py_IsFinalizing()) return;
#endif
        const EngineLock lock;
        delete study;
    }
};

// Ctrl-C during a call. Python's own handler only marks SIGINT for the interpreter's loop,
// which does not run while the engine works: a compilation went on to its end and kept its
// library. While a call runs in the main thread (where Python raises KeyboardInterrupt), the
// handler is the CLI's (io/interrupt.h): the compiler is stopped within its 20 ms poll and its
// work folder removed on the way out (io::Interrupted, raised as KeyboardInterrupt); a signal
// received where the engine has no check point is handed back to Python when the call ends
// (PyErr_SetInterrupt: KeyboardInterrupt right after it). A second Ctrl-C ends the process,
// as in the CLI, for a computation that would not reach a check point.
class Interruptible {
public:
    Interruptible() {
        const auto main_ident = py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
        if (PyThread_get_thread_ident() != main_ident) return;
        secular::io::clear_interrupt();
        handler_.emplace(SIGINT);
    }
    Interruptible(const Interruptible&) = delete;
    Interruptible& operator=(const Interruptible&) = delete;
    ~Interruptible() {
        if (!handler_) return;
        handler_.reset();
        if (secular::io::interrupt_signal() != 0) {
            secular::io::clear_interrupt();
            PyErr_SetInterrupt();
        }
    }

private:
    std::optional<secular::io::ScopedInterruptHandler> handler_;
};

std::string sympy_text(const GiNaC::ex& e) { return secular::to_export_string(e, ExportFormat::sympy); }

const char* kind_name(ExportEntry::Kind kind) {
    switch (kind) {
        case ExportEntry::Kind::derivative: return "derivative";
        case ExportEntry::Kind::assignment: return "assignment";
        case ExportEntry::Kind::equation: return "equation";
        case ExportEntry::Kind::interval: return "interval";
        case ExportEntry::Kind::record: return "record";
        case ExportEntry::Kind::value: return "value";
    }
    return "";
}

// A record's value for the package: an expression as ("ex", SymPy text), a condition
// expression >= 0 as ("ge", text), the others as Python's own values (str, bool, None, int,
// list, dict in the JSON's order).
py::object value_data(const secular::ExportValue& v) {
    using K = secular::ExportValue::Kind;
    switch (v.kind) {
        case K::expression: return py::make_tuple("ex", sympy_text(v.expression));
        case K::nonnegative: return py::make_tuple("ge", sympy_text(v.expression));
        case K::text: return py::str(v.text);
        case K::boolean: return py::bool_(v.flag);
        case K::null: return py::none();
        case K::integer: return py::int_(v.integer);
        case K::list: {
            py::list out;
            for (const auto& item : v.items) out.append(value_data(item));
            return out;
        }
        case K::record: {
            py::dict out;
            for (std::size_t i = 0; i < v.items.size(); ++i) out[py::str(v.keys[i])] = value_data(v.items[i]);
            return out;
        }
    }
    return py::none();
}

// {"symbols": [(name, identifier, real)], "sections": [{"name", "keyed", "single", "entries": [...]}]},
// each entry with its kind, key and the SymPy text of its expressions.
py::dict document_data(const ExportDocument& d) {
    py::list symbols;
    for (const auto& s : secular::export_symbols(d, ExportFormat::sympy)) symbols.append(py::make_tuple(s.name, s.identifier, s.real));
    py::list sections;
    for (const auto& section : d.sections) {
        py::list entries;
        for (const auto& e : section.entries) {
            py::dict entry;
            entry["kind"] = kind_name(e.kind);
            entry["key"] = e.key;
            entry["variable"] = e.variable.is_zero() ? std::string() : sympy_text(e.variable);
            entry["time"] = e.time.is_zero() ? std::string() : sympy_text(e.time);
            entry["value"] = sympy_text(e.value);
            entry["upper"] = sympy_text(e.upper);
            py::list fields;
            for (const auto& [key, value] : e.fields) fields.append(py::make_tuple(key, value_data(value)));
            entry["fields"] = fields;
            entry["data"] = value_data(e.data);
            entries.append(entry);
        }
        py::dict s;
        s["name"] = section.name;
        s["keyed"] = section.keyed;
        s["single"] = section.single;
        s["entries"] = entries;
        sections.append(s);
    }
    py::dict out;
    out["title"] = d.title;
    out["symbols"] = symbols;
    out["sections"] = sections;
    return out;
}

std::string title_of(const secular::Study& s) {
    const auto& spec = s.spec();
    return spec.title.empty() ? spec.name : spec.title + " (" + spec.name + ")";
}

py::dict derive(const secular::Study& study) {
    const EngineLock lock;
    const Interruptible interruptible;
    const secular::Derivation* d = nullptr;
    {
        py::gil_scoped_release unlocked;
        d = &study.derivation();
    }
    py::dict out;
    out["document"] = document_data(secular::export_document(*d));
    out["json"] = secular::to_json(*d).dump();
    return out;
}

// The text and LaTeX of `secular derive`, asked for when the package's Derivation.text or .latex
// is first read (the study keeps its derivation): printing both with every derive was a sixth
// of secular.derive's time on the parametric Duffing to third order.
std::string derive_text(const secular::Study& study) {
    const EngineLock lock;
    return secular::format_text(study.derivation());
}

std::string derive_latex(const secular::Study& study) {
    const EngineLock lock;
    return secular::format_latex(study.derivation());
}

py::dict analyze(const secular::Study& study) {
    const EngineLock lock;
    const Interruptible interruptible;
    const secular::Analysis* a = nullptr;
    {
        py::gil_scoped_release unlocked;
        a = &study.analysis();
    }
    nlohmann::json j = secular::to_json(*a);
    j["name"] = study.name();
    py::dict out;
    out["document"] = document_data(secular::export_document(*a, title_of(study)));
    out["json"] = j.dump();
    out["text"] = secular::format_text(*a, title_of(study));
    return out;
}

// The JSON of `secular certify --json`, as text. eps follows the CLI's rules (check_certify_eps,
// in certify), named as this argument: ValueError.
std::string certify(const secular::Study& study, const std::vector<double>& eps) {
    const EngineLock lock;
    const Interruptible interruptible;
    secular::CertifyOptions options;
    options.eps = eps;
    options.eps_where = {"eps", 0, 0};
    py::gil_scoped_release unlocked;
    return secular::certify(study, options).json.dump();
}

// The trajectory as columns (t first, then the state's names as in the JSON: diff(u,t), where
// the CSV header says du_dt) and
// the run's statistics; the final state is the last row.
py::dict simulate(const secular::Study& study, std::optional<double> eps, const std::vector<std::string>& set,
                  const std::vector<std::string>& initial, std::optional<double> t_end, double rtol, double atol,
                  std::size_t samples, const std::string& method, std::optional<double> seed_amplitude,
                  std::optional<std::uint64_t> seed) {
    // The CLI's --method takes only these (numeric::method_names()); an unknown one is bad input.
    const auto& methods = secular::numeric::method_names();
    if (std::find(methods.begin(), methods.end(), method) == methods.end()) {
        std::string list;
        for (const auto& m : methods) list += (list.empty() ? "" : ", ") + std::string(m);
        throw py::value_error("method: unknown integration method '" + method + "' (one of: " + list + ")");
    }
    const EngineLock lock;
    const Interruptible interruptible;
    secular::SimulationRequest request;
    request.eps = eps;
    request.set = set;
    request.initial = initial;
    request.seed_amplitude = seed_amplitude;  // checked by simulate() as the CLI's --seed-amplitude and --seed
    request.seed = seed;
    request.t_end = t_end;
    request.rtol = rtol;
    request.atol = atol;
    request.samples = samples;
    request.method = method;
    request.format = "csv";
    secular::SimulationResult result;
    {
        py::gil_scoped_release unlocked;
        result = secular::simulate(study, request);
    }
    std::istringstream table(result.csv);
    std::string line;
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;
    if (std::getline(table, line)) {  // the header: the names are the result's
        names.push_back("t");
        names.insert(names.end(), result.names.begin(), result.names.end());
        columns.resize(names.size());
    }
    while (std::getline(table, line)) {
        std::istringstream row(line);
        std::size_t k = 0;
        for (std::string cell; std::getline(row, cell, ',') && k < columns.size(); ++k) columns[k].push_back(std::stod(cell));
    }
    py::dict out;
    out["names"] = names;
    out["columns"] = columns;
    py::dict stats;
    stats["method"] = result.stats.method;
    stats["rhs_evals"] = result.stats.rhs_evals;
    stats["steps"] = result.stats.steps;
    stats["failed_steps"] = result.stats.failed_steps;
    stats["wall_s"] = result.stats.wall_s;
    stats["t_reached"] = result.stats.t_reached;
    out["stats"] = stats;
    if (result.energy_drift) out["energy_drift"] = *result.energy_drift;
    return out;
}

// The value of an expression at the response's parameters and eps; none when it is not a real
// number there (a backbone through a parameter left symbolic).
std::optional<double> value_at(const GiNaC::ex& e, const GiNaC::exmap& numbers) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(numbers, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return std::nullopt;
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// `secular response ... --format json` as text, with (beside it) the backbone and the peak of
// analyze's frequency response in the same parameter and coordinate, evaluated at the
// response's values: the backbone sampled at amplitudes from 0 to 1.1 times the largest of the
// branches. Both use analyze's physical amplitude a (the expansion's eps scaling included), the
// amplitude of the branches.
py::dict response(const secular::Study& study, const std::string& parameter, double lo, double hi, const std::map<std::string, double>& set,
                  std::optional<double> eps, const std::string& coordinate, bool full, int points, int samples, const std::string& curve,
                  double curve_lo, double curve_hi) {
    const EngineLock lock;
    const Interruptible interruptible;
    secular::ResponseRequest request;
    request.parameter = parameter;
    request.lo = lo;
    request.hi = hi;
    request.set = set;
    request.eps = eps;
    request.coordinate = coordinate;
    request.full = full;
    request.points = points;
    request.samples = samples;
    request.curve = curve;  // the fold curves in (parameter, curve) over [curve_lo, curve_hi]; empty: none
    request.curve_lo = curve_lo;
    request.curve_hi = curve_hi;
    request.render = false;
    secular::ResponseOutcome outcome;
    {
        py::gil_scoped_release unlocked;
        outcome = secular::frequency_response(study, request);
    }
    py::dict out;
    out["json"] = outcome.json.dump();
    const secular::Spec& spec = study.spec();
    GiNaC::exmap numbers{{spec.small(), outcome.eps}};
    for (const auto& [name, value] : outcome.values) numbers[spec.symbols.at(name)] = value;
    double largest = 0;
    for (const auto& b : outcome.branches) {
        for (const auto& pt : b.points) largest = std::max(largest, pt.amplitude);
    }
    for (const auto& r : study.analysis().frequency_response) {
        if (r.parameter != outcome.parameter || r.coordinate != outcome.coordinate) continue;
        py::dict from;
        from["relation"] = secular::to_string(r.relation);
        from["amplitude"] = r.amplitude;
        if (!r.backbone.is_zero()) {
            from["backbone"] = secular::to_string(r.backbone);
            std::vector<double> amplitude, value;
            if (largest > 0) {
                for (const auto& [p, a] : secular::backbone_of(study.analysis(), numbers, r.parameter, r.coordinate, 1.1 * largest).points) {
                    amplitude.push_back(a);
                    value.push_back(p);
                }
            }
            from["backbone_amplitude"] = amplitude;
            from["backbone_parameter"] = value;
        }
        if (!r.peak_amplitude.is_zero()) {
            const auto a = value_at(r.peak_amplitude, numbers), p = value_at(r.peak_parameter, numbers);
            if (a && p) from["peak"] = py::make_tuple(*p, *a);
        }
        if (!r.note.empty()) from["note"] = r.note;
        out["analysis"] = from;
        break;
    }
    return out;
}

// `secular compare SPEC --handwritten FILE --format json` as text.
std::string compare(const secular::Study& study, const std::string& handwritten, const std::vector<std::string>& set,
                    std::optional<double> eps) {
    const EngineLock lock;
    const Interruptible interruptible;
    secular::HandwrittenRequest request;
    request.file = handwritten;
    request.set = set;
    request.eps = eps;
    py::gil_scoped_release unlocked;
    return secular::compare_handwritten(study, request).json.dump();
}

// What the CLI would exit with 2 for (bad input) is a ValueError, the rest a RuntimeError; the
// message is the CLI's (study/failure.h).
void translate(std::exception_ptr error) {
    if (!error) return;
    const secular::Failure f = secular::classify(error, "secular");
    if (f.status == secular::bad_input) throw py::value_error(f.message);
    throw std::runtime_error(f.message);
}

}  // namespace

PYBIND11_MODULE(_secular, m) {
    m.doc() = "secular's library (study/): load, derive, analyze, certify, simulate, response, compare. Use the `secular` package.";
    m.attr("version") = secular::version;
    py::register_exception_translator([](std::exception_ptr error) {
        try {
            if (error) std::rethrow_exception(error);
        } catch (const secular::io::Interrupted&) {
            // Handed back to Python as the signal it was (the Interruptible above): its handler
            // raises KeyboardInterrupt now.
            if (PyErr_CheckSignals() == 0) PyErr_SetNone(PyExc_KeyboardInterrupt);
        } catch (const py::builtin_exception&) {
            throw;
        } catch (const py::error_already_set&) {
            throw;
        } catch (...) {
            translate(std::current_exception());
        }
    });

    py::class_<secular::Study, std::shared_ptr<secular::Study>>(m, "Study")
        .def_property_readonly("name", &secular::Study::name)
        .def_property_readonly("file", &secular::Study::file)
        .def_property_readonly("title", [](const secular::Study& s) { return s.spec().title; })
        .def_property_readonly("parameters", [](const secular::Study& s) { return s.spec().parameters; })
        .def("__repr__", [](const secular::Study& s) { return "<secular.Study " + s.name() + " from " + s.file() + ">"; });

    m.def(
        "load",
        [](const std::string& path, double max_order_seconds) {
            if (!(max_order_seconds >= 0) || !std::isfinite(max_order_seconds)) {
                throw py::value_error("max_order_seconds must be 0 (no limit) or a positive number of seconds");
            }
            secular::StudyOptions options;
            options.derive.limits.max_order_seconds = max_order_seconds;
            const EngineLock lock;
            return std::shared_ptr<secular::Study>(new secular::Study(secular::Study::load(path, options)), LockedDelete{});
        },
        py::arg("path"), py::arg("max_order_seconds") = secular::default_max_order_seconds,
        "Load and validate a spec (YAML). A derivation of the study stops (ValueError) at an order that "
        "takes longer than max_order_seconds (0: no limit), as `secular --max-order-seconds` does.");
    m.def("derive", &derive, py::arg("study"));
    m.def("derive_text", &derive_text, py::arg("study"));
    m.def("derive_latex", &derive_latex, py::arg("study"));
    m.def("analyze", &analyze, py::arg("study"));
    m.def("certify", &certify, py::arg("study"), py::arg("eps") = std::vector<double>{});
    m.def("response", &response, py::arg("study"), py::arg("parameter"), py::arg("lo"), py::arg("hi"),
          py::arg("set") = std::map<std::string, double>{}, py::arg("eps") = py::none(), py::arg("coordinate") = "",
          py::arg("full") = false, py::arg("points") = 40, py::arg("samples") = 9, py::arg("curve") = "", py::arg("curve_lo") = 0.0,
          py::arg("curve_hi") = 1.0);
    m.def("compare", &compare, py::arg("study"), py::arg("handwritten"), py::arg("set") = std::vector<std::string>{},
          py::arg("eps") = py::none());
    m.def("simulate", &simulate, py::arg("study"), py::arg("eps") = py::none(), py::arg("set") = std::vector<std::string>{},
          py::arg("initial") = std::vector<std::string>{}, py::arg("t_end") = py::none(), py::arg("rtol") = 1e-10,
          py::arg("atol") = 1e-12, py::arg("samples") = 0, py::arg("method") = "auto", py::arg("seed_amplitude") = py::none(),
          py::arg("seed") = py::none());
}
