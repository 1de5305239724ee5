#include "numeric/figures_eval.h"

#include "symbolic/canonical_order.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace secular::figures {

namespace {

std::string show(const GiNaC::ex& e) {
    std::ostringstream os;
    os << e;
    return os.str();
}

bool is_function(const GiNaC::ex& e, const char* name) {
    if (!GiNaC::is_a<GiNaC::function>(e)) return false;
    return GiNaC::ex_to<GiNaC::function>(e).get_name() == name;
}

}  // namespace

CompiledExpr::CompiledExpr(const GiNaC::ex& e, const std::vector<GiNaC::ex>& variables) {
    int depth = 0;
    emit(e, variables, depth);
}

void CompiledExpr::emit(const GiNaC::ex& e, const std::vector<GiNaC::ex>& variables, int& depth) {
    auto push = [&](Instr in) {
        code_.push_back(in);
    };
    auto grow = [&](int by) {
        depth += by;
        if (depth > max_depth_) max_depth_ = depth;
    };
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
        const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(e);
        if (!n.is_real()) throw std::invalid_argument("figures: a complex number in a real expression: " + show(e));
        push({Op::constant, 0, n.to_double()});
        grow(1);
        return;
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        for (std::size_t i = 0; i < variables.size(); ++i) {
            if (variables[i].is_equal(e)) {
                push({Op::variable, static_cast<int>(i), 0});
                grow(1);
                return;
            }
        }
        throw std::invalid_argument("figures: the expression has a symbol with no value: " + show(e));
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
        const GiNaC::ex v = e.evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::invalid_argument("figures: constant without a value: " + show(e));
        emit(v, variables, depth);
        return;
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        // In canonical order, not GiNaC's (which follows addresses, symbolic/canonical_order.h):
        // the rounding of a sum depends on its order, and a figure's data must be the same on
        // every run, byte for byte.
        const std::vector<GiNaC::ex> operands = secular::canonical_operands(e);
        const int n = static_cast<int>(operands.size());
        for (const auto& o : operands) emit(o, variables, depth);
        push({GiNaC::is_a<GiNaC::add>(e) ? Op::add : Op::mul, n, 0});
        depth -= n - 1;
        return;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const GiNaC::ex expo = e.op(1);
        emit(e.op(0), variables, depth);
        if (GiNaC::is_a<GiNaC::numeric>(expo) && GiNaC::ex_to<GiNaC::numeric>(expo).is_real()) {
            const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(expo);
            if (k.is_integer()) {
                const int ik = k.to_int();
                if (ik == 2) {
                    push({Op::square, 0, 0});
                } else if (ik == 3) {
                    push({Op::cube, 0, 0});
                } else {
                    push({Op::ipow, ik, 0});
                }
                return;
            }
            if ((k * 2).is_integer()) {
                const int twice = (k * 2).to_int();
                if (twice == 1) {
                    push({Op::sqrt, 0, 0});
                    return;
                }
                if (twice == -1) {
                    push({Op::rsqrt, 0, 0});
                    return;
                }
            }
            push({Op::pow, 0, k.to_double()});
            return;
        }
        emit(expo, variables, depth);
        push({Op::pow, -1, 0});  // exponent on the stack
        depth -= 1;
        return;
    }
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
        static const std::array<std::pair<const char*, Op>, 11> table{{{"sin", Op::sin},
                                                                        {"cos", Op::cos},
                                                                        {"tan", Op::tan},
                                                                        {"exp", Op::exp},
                                                                        {"log", Op::log},
                                                                        {"abs", Op::abs},
                                                                        {"sinh", Op::sinh},
                                                                        {"cosh", Op::cosh},
                                                                        {"tanh", Op::tanh},
                                                                        {"atan", Op::atan},
                                                                        {"sqrt", Op::sqrt}}};
        for (const auto& [name, op] : table) {
            if (is_function(e, name)) {
                emit(e.op(0), variables, depth);
                push({op, 0, 0});
                return;
            }
        }
    }
    throw std::invalid_argument("figures: cannot evaluate numerically: " + show(e));
}

double CompiledExpr::operator()(const double* x) const {
    std::array<double, 64> small{};
    std::vector<double> big;
    double* s = small.data();
    if (max_depth_ > 64) {
        big.resize(static_cast<std::size_t>(max_depth_));
        s = big.data();
    }
    int top = -1;
    for (const Instr& in : code_) {
        switch (in.op) {
            case Op::constant: s[++top] = in.value; break;
            case Op::variable: s[++top] = x[in.arg]; break;
            case Op::add: {
                double acc = s[top];
                for (int k = 1; k < in.arg; ++k) acc += s[top - k];
                top -= in.arg - 1;
                s[top] = acc;
                break;
            }
            case Op::mul: {
                double acc = s[top];
                for (int k = 1; k < in.arg; ++k) acc *= s[top - k];
                top -= in.arg - 1;
                s[top] = acc;
                break;
            }
            case Op::square: s[top] *= s[top]; break;
            case Op::cube: s[top] = s[top] * s[top] * s[top]; break;
            case Op::ipow: {
                const double b = s[top];
                int k = in.arg;
                const bool inv = k < 0;
                if (inv) k = -k;
                double r = 1, p = b;
                while (k) {
                    if (k & 1) r *= p;
                    p *= p;
                    k >>= 1;
                }
                s[top] = inv ? 1.0 / r : r;
                break;
            }
            case Op::sqrt: s[top] = std::sqrt(s[top]); break;
            case Op::rsqrt: s[top] = 1.0 / std::sqrt(s[top]); break;
            case Op::pow:
                if (in.arg == -1) {
                    s[top - 1] = std::pow(s[top - 1], s[top]);
                    --top;
                } else {
                    s[top] = std::pow(s[top], in.value);
                }
                break;
            case Op::sin: s[top] = std::sin(s[top]); break;
            case Op::cos: s[top] = std::cos(s[top]); break;
            case Op::tan: s[top] = std::tan(s[top]); break;
            case Op::exp: s[top] = std::exp(s[top]); break;
            case Op::log: s[top] = std::log(s[top]); break;
            case Op::abs: s[top] = std::abs(s[top]); break;
            case Op::sinh: s[top] = std::sinh(s[top]); break;
            case Op::cosh: s[top] = std::cosh(s[top]); break;
            case Op::tanh: s[top] = std::tanh(s[top]); break;
            case Op::atan: s[top] = std::atan(s[top]); break;
        }
    }
    return top == 0 ? s[0] : std::nan("");
}

CompiledSystem::CompiledSystem(const std::vector<GiNaC::ex>& rhs, const std::vector<GiNaC::ex>& state,
                               const std::vector<GiNaC::ex>& parameters, const GiNaC::ex& time) {
    std::vector<GiNaC::ex> vars;
    has_time_ = !time.is_zero() && GiNaC::is_a<GiNaC::symbol>(time);
    if (has_time_) vars.push_back(time);
    vars.insert(vars.end(), state.begin(), state.end());
    vars.insert(vars.end(), parameters.begin(), parameters.end());
    nstate_ = static_cast<int>(state.size());
    for (const auto& e : rhs) rhs_.emplace_back(e, vars);
}

void CompiledSystem::operator()(double t, const double* x, double* dxdt, const std::vector<double>& p) const {
    std::array<double, 48> small{};
    std::vector<double> big;
    const std::size_t n = (has_time_ ? 1 : 0) + static_cast<std::size_t>(nstate_) + p.size();
    double* v = small.data();
    if (n > small.size()) {
        big.resize(n);
        v = big.data();
    }
    std::size_t k = 0;
    if (has_time_) v[k++] = t;
    for (int i = 0; i < nstate_; ++i) v[k++] = x[i];
    for (double q : p) v[k++] = q;
    for (std::size_t i = 0; i < rhs_.size(); ++i) dxdt[i] = rhs_[i](v);
}

}  // namespace secular::figures
