// Real expressions (GiNaC) turned into a small postfix program evaluated on doubles: fast
// enough for the many evaluations of a Newton iteration or a continuation, without compiling
// code. Sums, products, powers, numbers and sin, cos, tan, exp, log, sqrt, abs, tanh.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

namespace secular::numeric {

class Lambdified {
public:
    // outputs in the symbols `inputs` only; throws std::invalid_argument naming an expression
    // that is not real or uses a symbol or function it cannot evaluate.
    Lambdified(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::ex>& inputs);

    // out[i] = outputs[i](in). Not for concurrent calls on one object (a shared stack).
    void operator()(const double* in, double* out) const;
    [[nodiscard]] std::size_t outputs() const { return starts_.size(); }

    enum class Op : unsigned char { constant, input, add, mul, powi, pow, sin, cos, tan, exp, log, sqrt, abs, tanh, sinh, cosh };
    struct Instruction {
        Op op;
        int arg = 0;        // input index, operand count, or integer exponent
        double value = 0;   // constant
    };

private:
    void compile(const GiNaC::ex& e, const GiNaC::exmap& index);
    std::vector<Instruction> code_;
    std::vector<std::size_t> starts_;  // where each output's code begins
    mutable std::vector<double> stack_;
};

}  // namespace secular::numeric
