#include "symbolic/spec/accelerations.h"

#include <sstream>

namespace secular {

using GiNaC::ex;

namespace {

std::string text_of(const ex& e) {
    std::ostringstream out;
    out << e;
    return out.str();
}

bool has_any(const ex& e, const std::vector<ex>& symbols) {
    for (const auto& s : symbols)
        if (e.has(s)) return true;
    return false;
}

// The smallest part of e that makes it nonlinear in the accelerations: a power of one (or a
// power with one in its exponent), a product of two, one inside a function. None: e is
// F + sum_j C_j a_j with nothing of a in the C_j.
std::optional<ex> nonlinear_part(const ex& e, const std::vector<ex>& a) {
    if (!has_any(e, a) || GiNaC::is_a<GiNaC::symbol>(e)) return std::nullopt;
    if (GiNaC::is_a<GiNaC::add>(e)) {
        for (std::size_t k = 0; k < e.nops(); ++k)
            if (auto part = nonlinear_part(e.op(k), a)) return part;
        return std::nullopt;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        std::size_t with = 0;
        std::size_t last = 0;
        for (std::size_t k = 0; k < e.nops(); ++k) {
            if (has_any(e.op(k), a)) ++with, last = k;
        }
        if (with >= 2) return e;
        return nonlinear_part(e.op(last), a);
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        if (has_any(e.op(1), a) || !e.op(1).is_equal(1)) return e;
        return nonlinear_part(e.op(0), a);
    }
    return e;  // sin(a), exp(a), ...: a function of an acceleration
}

// The first acceleration (in the order of the equations) that `e` contains.
std::optional<std::size_t> first_in(const ex& e, const std::vector<ex>& a) {
    for (std::size_t j = 0; j < a.size(); ++j)
        if (e.has(a[j])) return j;
    return std::nullopt;
}

// The equation to point at when M as a whole is at fault: the first with an acceleration.
AccelerationError singular(const AccelerationSystem& system, const std::string& message) {
    for (std::size_t i = 0; i < system.rhs.size(); ++i) {
        if (auto j = first_in(system.rhs[i], system.accelerations)) return {i, j, message};
    }
    return {0, std::nullopt, message};
}

void check_linear(const AccelerationSystem& system) {
    for (std::size_t i = 0; i < system.rhs.size(); ++i) {
        const auto part = nonlinear_part(system.rhs[i], system.accelerations);
        if (!part) continue;
        throw AccelerationError(i, first_in(*part, system.accelerations),
                                "the equation for " + system.names[i] + " is not linear in the accelerations (in " + text_of(*part) +
                                    "): the engine solves M*a = F for them, so each may appear only to the first power, "
                                    "times a factor free of accelerations");
    }
}

// The minor of m without row r and column c.
GiNaC::matrix minor_matrix(const GiNaC::matrix& m, unsigned r, unsigned c) {
    const unsigned n = m.rows();
    GiNaC::matrix out(n - 1, n - 1);
    for (unsigned i = 0, oi = 0; i < n; ++i) {
        if (i == r) continue;
        for (unsigned j = 0, oj = 0; j < n; ++j) {
            if (j == c) continue;
            out(oi, oj++) = m(i, j);
        }
        ++oi;
    }
    return out;
}

}  // namespace

GiNaC::matrix mass_matrix(const AccelerationSystem& system) {
    check_linear(system);
    const auto n = static_cast<unsigned>(system.rhs.size());
    GiNaC::matrix m(n, n);
    for (unsigned i = 0; i < n; ++i)
        for (unsigned j = 0; j < n; ++j) m(i, j) = (i == j ? ex(1) : ex(0)) - system.rhs[i].diff(GiNaC::ex_to<GiNaC::symbol>(system.accelerations[j])).expand();
    return m;
}

std::vector<ex> solve_accelerations(const AccelerationSystem& system) {
    const GiNaC::matrix m = mass_matrix(system);
    const unsigned n = m.rows();
    GiNaC::exmap none;
    for (const auto& a : system.accelerations) none[a] = 0;
    std::vector<ex> force;
    for (const auto& e : system.rhs) force.push_back(e.subs(none, GiNaC::subs_options::no_pattern));

    std::ostringstream accelerations;
    for (unsigned j = 0; j < n; ++j) accelerations << (j == 0 ? "" : ", ") << system.accelerations[j];
    const std::string matrix_text = "the mass matrix " + text_of(m) + " of (" + accelerations.str() + ")";
    const ex det = m.determinant();
    if (det.normal().is_zero())
        throw singular(system, "the accelerations cannot be solved for: " + matrix_text +
                                   " is singular at every state (its determinant vanishes identically)");
    const ex det0 = det.subs(system.origin, GiNaC::subs_options::no_pattern).normal();
    if (det0.is_zero())
        throw singular(system, "the accelerations cannot be solved for: " + matrix_text + " is singular at " + system.origin_text +
                                   ", where the expansion starts (its determinant " + text_of(det.expand()) + " vanishes there)");

    // a = adj(M) F / det M, each put over one denominator with the common factors cancelled
    // (normal()): an inertia that couples nothing divides by its own entry, not by det M.
    std::vector<ex> out;
    for (unsigned i = 0; i < n; ++i) {
        ex numerator = 0;
        for (unsigned j = 0; j < n; ++j) {
            // adj(M)_ij = (-1)^(i+j) det of M without row j and column i.
            const ex cofactor = n == 1 ? ex(1) : minor_matrix(m, j, i).determinant() * ((i + j) % 2 == 0 ? 1 : -1);
            if (!cofactor.is_zero()) numerator += cofactor * force[j];
        }
        out.push_back((numerator / det).normal());
    }
    return out;
}

GiNaC::matrix mass_at_origin(const AccelerationSystem& system) {
    GiNaC::matrix m = mass_matrix(system);
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = m(i, j).subs(system.origin, GiNaC::subs_options::no_pattern).normal();
    return m;
}

std::optional<InertialCoupling> order_one_coupling(const AccelerationSystem& system, const std::vector<ex>& solved,
                                                   const std::vector<ex>& coordinates, const std::vector<ex>& velocities) {
    const GiNaC::matrix m0 = mass_at_origin(system);
    bool diagonal = true;
    for (unsigned i = 0; i < m0.rows(); ++i)
        for (unsigned j = 0; j < m0.cols(); ++j) diagonal = diagonal && (i == j || m0(i, j).is_zero());
    if (diagonal) return std::nullopt;
    for (std::size_t i = 0; i < solved.size(); ++i) {
        for (std::size_t j = 0; j < solved.size(); ++j) {
            if (i == j) continue;
            for (const ex& x : {coordinates[j], velocities[j]}) {
                const ex k = solved[i].diff(GiNaC::ex_to<GiNaC::symbol>(x)).subs(system.origin, GiNaC::subs_options::no_pattern).normal();
                if (!k.is_zero()) return InertialCoupling{i, j, k * x, m0};
            }
        }
    }
    return std::nullopt;
}

}  // namespace secular
