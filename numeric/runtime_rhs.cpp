#include "numeric/runtime_rhs.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <unistd.h>
#include <set>
#include <sstream>
#include <stdexcept>

namespace secular::numeric {

using GiNaC::ex;
using GiNaC::lst;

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

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

// compile_ex calls `ginac-excompiler`, which runs `gcc -x c -fPIC -shared $CXXFLAGS`: without
// CXXFLAGS the code is compiled unoptimised. Set -O2 for the duration of the call.
std::mutex compile_mutex;

GiNaC::FUNCP_CUBA compile(const std::vector<ex>& exprs, const lst& variables) {
    std::lock_guard<std::mutex> lock(compile_mutex);
    const char* old = std::getenv("CXXFLAGS");
    const std::string saved = old ? old : "";
    setenv("CXXFLAGS", (saved + " -O2").c_str(), 1);
    // Left to itself compile_ex writes ./GiNaCXXXXXX.so into the current directory and
    // removes it only at normal exit: an interrupted run litters the user's folder. Give it a
    // name in the temporary directory and remove the source and the library once loaded
    // (a dlopen'ed library may be unlinked).
    std::string name = (std::filesystem::temp_directory_path() / "secular-rhs-XXXXXX").string();
    const int fd = mkstemp(name.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary file for the compiled right-hand side in " + name);
    close(fd);
    const auto remove_files = [&name] {
        std::error_code ignored;
        std::filesystem::remove(name, ignored);
        std::filesystem::remove(name + ".so", ignored);
    };
    GiNaC::FUNCP_CUBA fp = nullptr;
    try {
        lst list;
        for (const auto& e : exprs) list.append(e);
        GiNaC::compile_ex(list, variables, fp, name);
    } catch (...) {
        if (old) setenv("CXXFLAGS", saved.c_str(), 1); else unsetenv("CXXFLAGS");
        remove_files();
        throw;
    }
    if (old) setenv("CXXFLAGS", saved.c_str(), 1); else unsetenv("CXXFLAGS");
    remove_files();
    if (fp == nullptr) throw std::runtime_error("compile_ex returned no function");
    return fp;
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
    for (const auto& c : spec.coordinates) {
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
    for (const auto& c : spec.coordinates) {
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
            impl->f_compiled = compile(impl->f, impl->variables);
            if (options.jacobian) impl->jac_compiled = compile(impl->jac, impl->variables);
            impl->backend = RhsBackend::compiled;
        } catch (const std::exception& e) {
            impl->f_compiled = impl->jac_compiled = nullptr;
            impl->fallback_reason = std::string("GiNaC's excompiler failed: ") + e.what();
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
