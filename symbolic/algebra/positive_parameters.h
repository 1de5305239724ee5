// Parameters a derivation takes positive: those under a radical of a frequency (sqrt(1 + 2*k),
// sqrt(k/m)). The spec's symbols are GiNaC realsymbols, and for a real k GiNaC keeps the real
// part of sqrt(1 + 2*k) as abs(1 + 2*k)^(1/2)*cos(1/2*atan2(0, 1 + 2*k)) and its conjugate
// unevaluated; no generated code can hold those, and the polar form and the constants of
// motion come out wrong. The parts are taken with the parameters as possymbols and mapped
// back to the spec's symbols, so that everything downstream sees only the spec's symbols.
#pragma once

#include <ginac/ginac.h>

#include <utility>

namespace secular {

class PositiveParameters {
public:
    PositiveParameters() = default;
    // to: the spec's realsymbol -> a possymbol of the same name.
    explicit PositiveParameters(GiNaC::exmap to) : to_(std::move(to)) {
        for (const auto& [real, positive] : to_) back_[positive] = real;
    }
    [[nodiscard]] bool empty() const { return to_.empty(); }
    [[nodiscard]] const GiNaC::exmap& to_positive() const { return to_; }

    // The spec's symbols -> the positive ones, and back.
    [[nodiscard]] GiNaC::ex to(const GiNaC::ex& e) const { return to_.empty() ? e : e.subs(to_, GiNaC::subs_options::no_pattern); }
    [[nodiscard]] GiNaC::ex back(const GiNaC::ex& e) const { return back_.empty() ? e : e.subs(back_, GiNaC::subs_options::no_pattern); }

    // f(e) with the parameters positive, in the spec's symbols; f(e) itself when there are none
    // (the common path costs nothing).
    template <class F>
    [[nodiscard]] GiNaC::ex within(const GiNaC::ex& e, F f) const {
        if (to_.empty()) return f(e);
        return back(f(to(e)));
    }
    [[nodiscard]] GiNaC::ex real_part(const GiNaC::ex& e) const {
        return within(e, [](const GiNaC::ex& x) { return x.real_part(); });
    }
    [[nodiscard]] GiNaC::ex imag_part(const GiNaC::ex& e) const {
        return within(e, [](const GiNaC::ex& x) { return x.imag_part(); });
    }
    [[nodiscard]] GiNaC::ex conjugate(const GiNaC::ex& e) const {
        return within(e, [](const GiNaC::ex& x) { return x.conjugate(); });
    }

private:
    GiNaC::exmap to_, back_;
};

}  // namespace secular
