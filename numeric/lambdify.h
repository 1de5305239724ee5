// Real expressions (GiNaC) turned into a small postfix program evaluated on doubles: an
// expression is flattened once over a list of variables and then evaluated at many points (the
// contour grids and flows of the figures, the Newton iterations of a continuation) at a few
// nanoseconds per operation, with no compiler at run time. The one evaluator of the tool: the
// figures (plot/) and the studies (study/response.cpp) both stand on it.
//
// Accepted: numbers (real), the listed symbols, +, *, ^ (any real exponent; integer and
// half-integer exponents are special-cased), sin, cos, tan, exp, log, sqrt, abs, sinh, cosh,
// tanh, atan. Anything else (a symbol not listed, I, conjugate, an unknown function) throws
// std::invalid_argument naming the offending piece. Sums and products are evaluated in canonical
// order (symbolic/algebra/canonical_order.h), so that the numbers are the same on every run.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <initializer_list>
#include <vector>

namespace secular::numeric {

// One expression. Evaluation is const and keeps its stack on the call's own frame: safe to call
// from several threads at once.
class LambdifiedExpr {
public:
    LambdifiedExpr() = default;
    // `variables` are the symbols in the order of the array given to operator().
    LambdifiedExpr(const GiNaC::ex& e, const std::vector<GiNaC::ex>& variables);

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

// Several expressions of the same inputs (a residual and its Jacobian): out[i] = outputs[i](in).
class Lambdified {
public:
    // outputs in the symbols `inputs` only; throws std::invalid_argument naming an expression
    // that is not real or uses a symbol or function it cannot evaluate.
    Lambdified(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::ex>& inputs);

    void operator()(const double* in, double* out) const;
    [[nodiscard]] std::size_t outputs() const { return outputs_.size(); }

private:
    std::vector<LambdifiedExpr> outputs_;
};

// A real system dx/dT = f(x; p) from expressions in the state and parameter symbols (and the
// time, when given: the variable array is time, state, then parameters).
class LambdifiedSystem {
public:
    LambdifiedSystem() = default;
    LambdifiedSystem(const std::vector<GiNaC::ex>& rhs, const std::vector<GiNaC::ex>& state, const std::vector<GiNaC::ex>& parameters,
                     const GiNaC::ex& time = GiNaC::ex());
    [[nodiscard]] int dim() const { return static_cast<int>(rhs_.size()); }
    // p: the parameter values, in the order given to the constructor.
    void operator()(double t, const double* x, double* dxdt, const std::vector<double>& p) const;

private:
    std::vector<LambdifiedExpr> rhs_;
    int nstate_ = 0;
    bool has_time_ = false;
};

}  // namespace secular::numeric
