// Solving the equations of motion for the accelerations (a mass matrix on the right-hand side).
//
// A spec may write second derivatives of any coordinate on a right-hand side,
// q_i'' = rhs_i(q, q', q'', t, eps), as long as rhs_i is linear in the accelerations a = q''.
// Then rhs_i = F_i + sum_j C_ij a_j, and the system is M a = F with M = I - C, a function of
// the coordinates, their velocities, the time and eps. solve_accelerations() returns the exact
// a = M^{-1} F (the adjugate over the determinant), so that the rest of the engine sees
// q'' = rhs without accelerations, as for any other spec: the expansion takes it as a series
// in eps (det M is 1 + O(eps) where the coupling is small), codegen and the numerics integrate
// it as it is.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace secular {

// Why the accelerations cannot be solved for. `equation` is the index of the equation to
// point at; `acceleration` the acceleration whose first use there is the place, if any.
class AccelerationError : public std::runtime_error {
public:
    AccelerationError(std::size_t equation, std::optional<std::size_t> acceleration, const std::string& message)
        : std::runtime_error(message), equation_(equation), acceleration_(acceleration) {}
    [[nodiscard]] std::size_t equation() const { return equation_; }
    [[nodiscard]] std::optional<std::size_t> acceleration() const { return acceleration_; }

private:
    std::size_t equation_;
    std::optional<std::size_t> acceleration_;
};

struct AccelerationSystem {
    std::vector<GiNaC::ex> rhs;            // rhs_i, in the accelerations among other symbols
    std::vector<GiNaC::ex> accelerations;  // a_i, the acceleration of coordinate i: a symbol (or realsymbol)
    std::vector<std::string> names;        // how each rhs is named in messages ("u")
    // The state where the expansion starts (coordinates, velocities, eps -> 0), printed in the
    // message when M is singular there ("u = 0, diff(u,t) = 0, eps = 0").
    GiNaC::exmap origin;
    std::string origin_text;
};

// The mass matrix M = I - d rhs / d a (checked linear first).
[[nodiscard]] GiNaC::matrix mass_matrix(const AccelerationSystem& system);

// a = M^{-1} F, one entry per equation. Throws AccelerationError when some rhs_i is not
// linear in the accelerations (a power, a product of two, an acceleration inside a function),
// or when M is singular identically or at the origin.
[[nodiscard]] std::vector<GiNaC::ex> solve_accelerations(const AccelerationSystem& system);

// M at the origin (coordinates, velocities, eps at 0; the time kept): the order-one inertia.
[[nodiscard]] GiNaC::matrix mass_at_origin(const AccelerationSystem& system);

// Where an order-one mass matrix that is not diagonal (M at the origin) couples the solved
// equations at order one: the first equation i whose order-one linear part (at the origin, the
// time kept) has a term in another coordinate j or its velocity. `coordinates` and `velocities`
// are the symbols of q and q', in the order of the equations; `solved` is solve_accelerations'.
// The oscillators of one coordinate each are then not the modes: the caller refuses the spec
// unless it asks for normal modes. None when M at the origin is diagonal or nothing couples.
struct InertialCoupling {
    std::size_t equation;
    std::size_t other;       // the coordinate it is coupled to
    GiNaC::ex term;          // that coordinate's (or velocity's) order-one linear term
    GiNaC::matrix mass;      // M at the origin
};
[[nodiscard]] std::optional<InertialCoupling> order_one_coupling(const AccelerationSystem& system, const std::vector<GiNaC::ex>& solved,
                                                                 const std::vector<GiNaC::ex>& coordinates,
                                                                 const std::vector<GiNaC::ex>& velocities);

}  // namespace secular
