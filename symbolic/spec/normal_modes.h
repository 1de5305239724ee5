// Normal modes: `leading: {modes: [A, B, ...]}` (docs/spec.md, "Normal modes").
//
// The order-one linear part of q'' = rhs may couple the coordinates. This module finds its
// normal modes (the stiffness S = -d rhs/dq at rest and eps = 0; its eigenvalues w_j^2 in
// closed form, increasing; each shape scaled so that its first non-zero component is 1) and
// rewrites the spec in the modal coordinates eta (q = Phi eta, eta'' = Phi^-1 rhs(Phi eta)),
// whose order-one linear part is diagonal: the engine then derives the modes' amplitude
// equations as for one oscillator per coordinate, internal resonances included. After the
// derivation, the physical unknowns (u0, u1, ...) are rebuilt as q_k = Phi eta_k. The numerics
// integrate the physical equations (Spec::physical_coordinates), and map the amplitude
// equations' solution to them by the same q = Phi eta (NormalModes::to_physical).
#pragma once

#include "symbolic/spec/spec.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace secular::normal_modes {

// The modes of a stiffness matrix, as found: frequencies increasing, shapes by column.
struct Modes {
    std::vector<GiNaC::ex> frequencies;           // w_j, exact (sqrt of the eigenvalue)
    std::vector<std::vector<GiNaC::ex>> shapes;   // shapes[j][i]: component i of mode j
};

// Why the modes cannot be had (no closed form, repeated, not positive): the message, without
// the location (the caller adds it).
class NoModes : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The normal modes of q'' = -S q. `parameters` are the symbols S may hold (taken as 1 to order
// symbolic frequencies, which the caller must refuse or check). Throws NoModes.
Modes find_modes(const GiNaC::matrix& S, const std::vector<GiNaC::ex>& parameters);

// What the loader read from `leading: {modes: [...]}`.
struct ModeRequest {
    std::vector<std::string> amplitudes;
    std::vector<SourceLocation> amplitude_where;
    SourceLocation where;  // the modes list
};

// The spec rewritten in modal coordinates (Spec::normal_modes records the physical system).
// Throws InputError at request.where: no closed form, repeated or non-positive frequencies,
// order-one damping, different expansions, a mode count that differs from the coordinates'.
Spec modal_spec(Spec physical, const ModeRequest& request);

}  // namespace secular::normal_modes
