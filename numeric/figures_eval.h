// Fast numerical evaluation of real GiNaC expressions for the figures (numeric/figures.h):
// an expression is flattened once into a small postfix program over a list of variables
// and then evaluated at many points (contour grids, right-hand sides of the derived flows)
// at a few nanoseconds per operation, with no compiler at run time.
//
// Accepted: numbers (real), the listed symbols, +, *, ^ (any real exponent; integer and
// half-integer exponents are special-cased), sin, cos, tan, exp, log, sqrt, abs, sinh,
// cosh, tanh, atan. Anything else (a symbol not listed, I, conjugate, an unknown function)
// throws std::invalid_argument naming the offending piece.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace secular::figures {

class CompiledExpr {
public:
    CompiledExpr() = default;
    // `variables` are the symbols in the order of the array given to operator().
    CompiledExpr(const GiNaC::ex& e, const std::vector<GiNaC::ex>& variables);

    [[nodiscard]] double operator()(const double* x) const;
    [[nodiscard]] double operator()(std::initializer_list<double> x) const { return (*this)(x.begin()); }
    [[nodiscard]] bool empty() const { return code_.empty(); }
    [[nodiscard]] std::size_t size() const { return code_.size(); }

    enum class Op : unsigned char { constant, variable, add, mul, square, cube, ipow, sqrt, rsqrt, pow, sin, cos, tan, exp, log, abs, sinh, cosh, tanh, atan };
    struct Instr {
        Op op;
        int arg;       // variable index, operand count (add, mul), integer exponent (ipow)
        double value;  // constant, real exponent (pow)
    };

private:
    void emit(const GiNaC::ex& e, const std::vector<GiNaC::ex>& variables, int& depth);
    std::vector<Instr> code_;
    int max_depth_ = 0;
};

// A real system dx/dT = f(x; p) compiled from expressions in the state and parameter
// symbols (the variable array is state then parameters).
class CompiledSystem {
public:
    CompiledSystem() = default;
    CompiledSystem(const std::vector<GiNaC::ex>& rhs, const std::vector<GiNaC::ex>& state,
                   const std::vector<GiNaC::ex>& parameters, const GiNaC::ex& time = GiNaC::ex());
    [[nodiscard]] int dim() const { return static_cast<int>(rhs_.size()); }
    // p: the parameter values, in the order given to the constructor.
    void operator()(double t, const double* x, double* dxdt, const std::vector<double>& p) const;

private:
    std::vector<CompiledExpr> rhs_;
    int nstate_ = 0;
    bool has_time_ = false;
};

}  // namespace secular::figures
