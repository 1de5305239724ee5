#include "numeric/lambdify.h"

#include "symbolic/algebra/canonical_order.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace secular::numeric {

namespace {

std::string text(const GiNaC::ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
}

const std::map<std::string, Lambdified::Op>& functions() {
    static const std::map<std::string, Lambdified::Op> table{
        {"sin", Lambdified::Op::sin}, {"cos", Lambdified::Op::cos}, {"tan", Lambdified::Op::tan},   {"exp", Lambdified::Op::exp},
        {"log", Lambdified::Op::log}, {"sqrt", Lambdified::Op::sqrt}, {"abs", Lambdified::Op::abs}, {"tanh", Lambdified::Op::tanh},
        {"sinh", Lambdified::Op::sinh}, {"cosh", Lambdified::Op::cosh}};
    return table;
}

}  // namespace

Lambdified::Lambdified(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::ex>& inputs) {
    GiNaC::exmap index;
    for (std::size_t i = 0; i < inputs.size(); ++i) index[inputs[i]] = static_cast<int>(i);
    for (const auto& e : outputs) {
        starts_.push_back(code_.size());
        compile(e, index);
    }
}

void Lambdified::compile(const GiNaC::ex& e, const GiNaC::exmap& index) {
    using GiNaC::ex_to;
    using GiNaC::is_a;
    if (is_a<GiNaC::numeric>(e)) {
        const GiNaC::numeric n = ex_to<GiNaC::numeric>(e);
        if (!n.is_real()) throw std::invalid_argument("not a real expression: the number " + text(e));
        code_.push_back({Op::constant, 0, n.to_double()});
        return;
    }
    if (is_a<GiNaC::symbol>(e)) {
        const auto it = index.find(e);
        if (it == index.end()) throw std::invalid_argument("no value for the symbol " + text(e));
        code_.push_back({Op::input, ex_to<GiNaC::numeric>(it->second).to_int(), 0});
        return;
    }
    if (is_a<GiNaC::constant>(e)) {
        code_.push_back({Op::constant, 0, ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double()});
        return;
    }
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
        // In canonical order, not GiNaC's (which follows addresses, symbolic/algebra/canonical_order.h):
        // the rounding of a sum depends on its order, and must be the same on every run.
        const std::vector<GiNaC::ex> operands = canonical_operands(e);
        for (const auto& o : operands) compile(o, index);
        code_.push_back({is_a<GiNaC::add>(e) ? Op::add : Op::mul, static_cast<int>(operands.size()), 0});
        return;
    }
    if (is_a<GiNaC::power>(e)) {
        compile(e.op(0), index);
        const GiNaC::ex k = e.op(1);
        if (is_a<GiNaC::numeric>(k) && ex_to<GiNaC::numeric>(k).is_integer() && std::abs(ex_to<GiNaC::numeric>(k).to_int()) < 64) {
            code_.push_back({Op::powi, ex_to<GiNaC::numeric>(k).to_int(), 0});
            return;
        }
        compile(k, index);
        code_.push_back({Op::pow, 0, 0});
        return;
    }
    if (is_a<GiNaC::function>(e)) {
        const auto it = functions().find(ex_to<GiNaC::function>(e).get_name());
        if (it == functions().end() || e.nops() != 1) throw std::invalid_argument("cannot evaluate " + text(e));
        compile(e.op(0), index);
        code_.push_back({it->second, 0, 0});
        return;
    }
    throw std::invalid_argument("cannot evaluate " + text(e));
}

void Lambdified::operator()(const double* in, double* out) const {
    for (std::size_t o = 0; o < starts_.size(); ++o) {
        const std::size_t end = o + 1 < starts_.size() ? starts_[o + 1] : code_.size();
        stack_.clear();
        for (std::size_t i = starts_[o]; i < end; ++i) {
            const Instruction& c = code_[i];
            switch (c.op) {
                case Op::constant: stack_.push_back(c.value); break;
                case Op::input: stack_.push_back(in[c.arg]); break;
                case Op::add:
                case Op::mul: {
                    double acc = c.op == Op::add ? 0.0 : 1.0;
                    for (int k = 0; k < c.arg; ++k) {
                        acc = c.op == Op::add ? acc + stack_.back() : acc * stack_.back();
                        stack_.pop_back();
                    }
                    stack_.push_back(acc);
                    break;
                }
                case Op::powi: {
                    double& b = stack_.back();
                    const double base = b;
                    double r = 1;
                    for (int k = 0; k < std::abs(c.arg); ++k) r *= base;
                    b = c.arg < 0 ? 1 / r : r;
                    break;
                }
                case Op::pow: {
                    const double k = stack_.back();
                    stack_.pop_back();
                    stack_.back() = std::pow(stack_.back(), k);
                    break;
                }
                case Op::sin: stack_.back() = std::sin(stack_.back()); break;
                case Op::cos: stack_.back() = std::cos(stack_.back()); break;
                case Op::tan: stack_.back() = std::tan(stack_.back()); break;
                case Op::exp: stack_.back() = std::exp(stack_.back()); break;
                case Op::log: stack_.back() = std::log(stack_.back()); break;
                case Op::sqrt: stack_.back() = std::sqrt(stack_.back()); break;
                case Op::abs: stack_.back() = std::abs(stack_.back()); break;
                case Op::tanh: stack_.back() = std::tanh(stack_.back()); break;
                case Op::sinh: stack_.back() = std::sinh(stack_.back()); break;
                case Op::cosh: stack_.back() = std::cosh(stack_.back()); break;
            }
        }
        out[o] = stack_.back();
    }
}

}  // namespace secular::numeric
