#include "numeric/runtime_rhs.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "io/text.h"
#include "io/process.h"

#include <dlfcn.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>
#include <system_error>
#include <unistd.h>
#include <set>
#include <sstream>
#include <stdexcept>

namespace secular::numeric {

using GiNaC::ex;
using GiNaC::lst;

namespace {
struct CompiledFunction {
    GiNaC::FUNCP_CUBA function = nullptr;
    std::shared_ptr<void> library;  // dlclose'd with the last copy
};
}  // namespace

struct RuntimeRhs::Impl {
    int dim = 0;
    std::vector<std::string> names;
    std::vector<std::string> coordinates;
    lst variables;                 // t, then the state
    std::vector<ex> f;             // dim entries
    std::vector<ex> jac;           // dim*dim entries, row-major (empty without jacobian)
    bool autonomous = true;
    RhsBackend backend = RhsBackend::evalf;
    std::string fallback_reason;
    GiNaC::FUNCP_CUBA f_compiled = nullptr;
    GiNaC::FUNCP_CUBA jac_compiled = nullptr;
    std::vector<std::shared_ptr<void>> libraries;  // keeps the compiled functions loaded

    void eval_compiled(GiNaC::FUNCP_CUBA fn, int n_out, double t, const double* y, double* out) const {
        constexpr int small = 32;
        double stack[small];
        std::vector<double> heap;
        double* in = stack;
        if (dim + 1 > small) {
            heap.resize(static_cast<std::size_t>(dim) + 1);
            in = heap.data();
        }
        in[0] = t;
        for (int i = 0; i < dim; ++i) in[i + 1] = y[i];
        const int n_in = dim + 1;
        fn(&n_in, in, &n_out, out);
    }

    void eval_evalf(const std::vector<ex>& exprs, double t, const double* y, double* out) const {
        GiNaC::exmap values;
        values[variables.op(0)] = GiNaC::numeric(t);
        for (int i = 0; i < dim; ++i) values[variables.op(static_cast<std::size_t>(i) + 1)] = GiNaC::numeric(y[i]);
        for (std::size_t k = 0; k < exprs.size(); ++k) {
            const ex v = exprs[k].subs(values, GiNaC::subs_options::no_pattern).evalf();
            if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
                std::ostringstream os;
                os << "the right-hand side is not a real number here: " << v;
                throw std::runtime_error(os.str());
            }
            out[k] = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        }
    }
};

namespace {

void collect_symbols(const ex& e, std::set<std::string>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        out.insert(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
        return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

using text::join;

// The C source of the right-hand side is bounded: u^1e30 would print without end.
constexpr std::size_t max_source_bytes = std::size_t{64} << 20;

struct SourceTooLarge : std::runtime_error {
    SourceTooLarge() : std::runtime_error("its C source is over " + std::to_string(max_source_bytes >> 20) + " MiB") {}
};

// A string that stops growing at max_source_bytes (and looks at the interrupt flag every MiB):
// GiNaC prints into it through an ostream whose badbit exceptions pass ours on.
class BoundedText : public std::streambuf {
public:
    std::string text;

protected:
    int_type overflow(int_type c) override {
        if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
        const char ch = traits_type::to_char_type(c);
        xsputn(&ch, 1);
        return c;
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        const std::size_t before = text.size() >> 20;
        text.append(s, static_cast<std::size_t>(n));
        if (text.size() > max_source_bytes) throw SourceTooLarge();
        if ((text.size() >> 20) != before) io::check_interrupted();
        return n;
    }
};

// A folder of our own in the temporary directory, removed with everything in it.
struct TemporaryFolder {
    std::filesystem::path path;
    TemporaryFolder() {
        std::string name = (std::filesystem::temp_directory_path() / "secular-rhs-XXXXXX").string();
        if (mkdtemp(name.data()) == nullptr)
            throw std::runtime_error("cannot create a temporary folder " + name + ": " + std::strerror(errno));
        path = name;
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    ~TemporaryFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

// `exprs` as a C function of `variables` (GiNaC's FUNCP_CUBA signature), compiled by gcc at
// -O2 into a library that is loaded, then deleted (a loaded library may be unlinked). This
// is what GiNaC's compile_ex does, but through io/process.h instead of std::system() (so a
// Ctrl-C stops the compiler and us), in a private folder that is removed whatever happens,
// and with a bound on the size of the source.
CompiledFunction compile(const std::vector<ex>& exprs, const lst& variables) {
    io::check_interrupted();
    // The variables as x0, x1, ...: their names in the spec ("diff(u,t)") are no C names.
    GiNaC::exmap rename;
    BoundedText buffer;
    std::ostream source(&buffer);
    source.exceptions(std::ios::badbit);  // rethrows what BoundedText throws
    source << "#include <math.h>\n\nvoid compiled_ex(const int* an, const double a[], const int* fn, double f[])\n{\n";
    for (std::size_t i = 0; i < variables.nops(); ++i) {
        rename[variables.op(i)] = GiNaC::symbol("x" + std::to_string(i));
        source << "    const double x" << i << " = a[" << i << "];\n";
    }
    for (std::size_t i = 0; i < exprs.size(); ++i) {
        source << "    f[" << i << "] = ";
        exprs[i].subs(rename, GiNaC::subs_options::no_pattern).print(GiNaC::print_csrc_double(source));
        source << ";\n";
    }
    source << "    (void)an; (void)fn;\n}\n";

    const TemporaryFolder folder;
    const std::filesystem::path c_file = folder.path / "rhs.c";
    const std::filesystem::path library = folder.path / "rhs.so";
    io::write_file(c_file, buffer.text);
    const io::ProcessResult r = io::run_process({"gcc", "-x", "c", "-fPIC", "-shared", "-O2", "-o", library.string(), c_file.string()});
    if (!r.succeeded()) throw std::runtime_error("gcc " + r.describe() + (r.output.empty() ? "" : ": " + r.output.substr(0, 2000)));
    void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* why = dlerror();
        throw std::runtime_error("cannot load " + library.string() + ": " + (why != nullptr ? why : "unknown error"));
    }
    CompiledFunction out;
    out.library = std::shared_ptr<void>(handle, [](void* h) { dlclose(h); });
    out.function = reinterpret_cast<GiNaC::FUNCP_CUBA>(dlsym(handle, "compiled_ex"));
    if (out.function == nullptr) throw std::runtime_error(library.string() + " has no compiled_ex");
    return out;
}

}  // namespace

RuntimeRhs::RuntimeRhs(const Spec& spec, double eps, const std::map<std::string, double>& parameters,
                       const RuntimeRhsOptions& options) {
    auto impl = std::make_shared<Impl>();
    const SourceLocation where{spec.file, 0, 0};

    // Numbers for epsilon and the parameters.
    GiNaC::exmap numbers;
    numbers[spec.small()] = GiNaC::numeric(eps);
    for (const auto& [name, value] : parameters) {
        if (std::find(spec.parameters.begin(), spec.parameters.end(), name) == spec.parameters.end())
            throw InputError(where, "unknown parameter '" + name + "' (the parameters are: " +
                                        (spec.parameters.empty() ? "none" : join(spec.parameters)) + ")");
        numbers[spec.symbols.at(name)] = GiNaC::numeric(value);
    }
    for (const auto& name : spec.parameters)
        if (parameters.count(name) == 0) throw InputError(where, "no value for the parameter '" + name + "'");

    const GiNaC::realsymbol t = spec.time();
    impl->variables.append(t);
    for (const auto& c : spec.physical_coordinates()) {
        impl->variables.append(spec.symbols.at(c.name));
        impl->variables.append(spec.symbols.at(c.derivative_name));
        impl->names.push_back(c.name);
        impl->names.push_back(c.derivative_name);
        impl->coordinates.push_back(c.name);
    }
    impl->dim = static_cast<int>(impl->names.size());

    std::set<std::string> allowed;
    for (std::size_t i = 0; i < impl->variables.nops(); ++i)
        allowed.insert(GiNaC::ex_to<GiNaC::symbol>(impl->variables.op(i)).get_name());
    for (const auto& c : spec.physical_coordinates()) {
        impl->f.push_back(spec.symbols.at(c.derivative_name));
        const ex rhs = c.rhs.subs(numbers, GiNaC::subs_options::no_pattern);
        std::set<std::string> used;
        collect_symbols(rhs, used);
        for (const auto& name : used)
            if (allowed.count(name) == 0)
                throw InputError(c.rhs_where, "the equation of '" + c.name + "' still contains '" + name +
                                                  "' after substituting epsilon and the parameters");
        if (rhs.has(t)) impl->autonomous = false;
        impl->f.push_back(rhs);
    }
    if (options.jacobian) {
        for (int i = 0; i < impl->dim; ++i)
            for (int j = 0; j < impl->dim; ++j)
                impl->jac.push_back(impl->f[static_cast<std::size_t>(i)].diff(
                    GiNaC::ex_to<GiNaC::symbol>(impl->variables.op(static_cast<std::size_t>(j) + 1))));
    }

    const char* no_compile = std::getenv("SECULAR_NO_EXCOMPILER");
    if (!options.allow_compile) {
        impl->fallback_reason = "compilation disabled by the caller";
    } else if (no_compile && std::string(no_compile) != "" && std::string(no_compile) != "0") {
        impl->fallback_reason = "compilation disabled by SECULAR_NO_EXCOMPILER";
    } else {
        try {
            CompiledFunction f = compile(impl->f, impl->variables);
            impl->f_compiled = f.function;
            impl->libraries.push_back(std::move(f.library));
            if (options.jacobian) {
                CompiledFunction jac = compile(impl->jac, impl->variables);
                impl->jac_compiled = jac.function;
                impl->libraries.push_back(std::move(jac.library));
            }
            impl->backend = RhsBackend::compiled;
        } catch (const std::exception& e) {
            impl->f_compiled = impl->jac_compiled = nullptr;
            impl->fallback_reason = std::string("the compilation of the right-hand side failed: ") + e.what();
        }
    }
    impl_ = std::move(impl);
}

int RuntimeRhs::dim() const { return impl_->dim; }
const std::vector<std::string>& RuntimeRhs::state_names() const { return impl_->names; }
const std::vector<std::string>& RuntimeRhs::coordinate_names() const { return impl_->coordinates; }
RhsBackend RuntimeRhs::backend() const { return impl_->backend; }
std::string RuntimeRhs::backend_name() const { return impl_->backend == RhsBackend::compiled ? "compiled" : "evalf"; }
const std::string& RuntimeRhs::fallback_reason() const { return impl_->fallback_reason; }
const std::vector<GiNaC::ex>& RuntimeRhs::expressions() const { return impl_->f; }
const GiNaC::lst& RuntimeRhs::variables() const { return impl_->variables; }
bool RuntimeRhs::autonomous() const { return impl_->autonomous; }

void RuntimeRhs::rhs(double t, const double* y, double* dydt) const {
    if (impl_->f_compiled) {
        impl_->eval_compiled(impl_->f_compiled, impl_->dim, t, y, dydt);
    } else {
        impl_->eval_evalf(impl_->f, t, y, dydt);
    }
}

void RuntimeRhs::jacobian(double t, const double* y, double* jac) const {
    if (impl_->jac.empty()) throw std::logic_error("RuntimeRhs: built without the Jacobian");
    if (impl_->jac_compiled) {
        impl_->eval_compiled(impl_->jac_compiled, impl_->dim * impl_->dim, t, y, jac);
    } else {
        impl_->eval_evalf(impl_->jac, t, y, jac);
    }
}

OdeSystem RuntimeRhs::system() const {
    OdeSystem s;
    s.dim = impl_->dim;
    std::shared_ptr<const Impl> impl = impl_;
    RuntimeRhs self = *this;
    s.rhs = [self](double t, const double* y, double* dydt) { self.rhs(t, y, dydt); };
    if (!impl->jac.empty()) s.jacobian = [self](double t, const double* y, double* jac) { self.jacobian(t, y, jac); };
    s.name = "runtime rhs";
    return s;
}

}  // namespace secular::numeric
