# The sliding dimer (the paper's eq:eqmvyanhaadim) expanded consistently: the rotor phase
# is X0 = T0 + Theta(T2), a slow unknown, and x is carried to eps^4 so that the mean of its
# equation gives d2 Theta/dT2^2: the sliding rate changes as the relative motion takes
# energy (docs/findings.md). The paper's expansion (derivations/dimer_sliding.yaml) fixes
# the rate at 1 - eps^2 instead and does not certify; this one does (order 1.93, expected 2).
# Expected, from energy conservation: dTheta_T2/dT2 = -(1/2) d|B|^2/dT2, Theta_T2(0) = -1.
name: dimer_sliding_phase
title: Dimer sliding on a periodic potential, rotor phase as a slow unknown
source: "the paper, eq:eqmvyanhaadim"
time: tau
small: eps
parameters: [eta, kappa3, kappa4]
equations:
  x: "-eps^2*sin(x)*cos(y)"
  y: "-(1/4 - eta*eps^2)*y + kappa3*y^2 - kappa4*y^3 - eps^2*cos(x)*sin(y)"
expansion:
  x: "X0 + eps^2*X2 + eps^4*X4"
  y: "eps*Y1 + eps^2*Y2 + eps^3*Y3"
timescales: [T0, T2]
leading:
  X0: {rotor: A0, phase: Theta, initial: {value: 0, rate: 1}}
  Y1: {oscillator: 1/2, amplitude: B}
certify:
  parameters: {eta: 0.5, kappa3: 0, kappa4: "1/3"}
  initial:
    x: {value: 0, rate: 1}
    y: {value: "0.01*eps", rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 60
  # Over 60 in T2 (t = 1500 at eps = 0.2) the phase drifts by about a radian at the largest
  # eps: the error with the phase is 0.92 at eps = 0.2, 0.26, 0.066, falling at order 1.91 as
  # predicted (between each two eps too); smaller eps would need longer runs.
  tolerance: 1
