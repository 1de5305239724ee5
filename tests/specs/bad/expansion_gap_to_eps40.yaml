# issue 13's resources/dsp_eps40.yaml: derivations/dimer_sliding_phase.yaml with x carried to eps^40*X4,
# so that x has no unknown at eps^4. The expansion of sin(x) to eps^40 by GiNaC's series() did not
# end in 15 minutes; with eps^6 the reconstitution check fired first and the omission was an
# "internal error". Now exit 2 within seconds at the equation for x (line 12): no unknown at eps^4.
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
  x: "X0 + eps^2*X2 + eps^40*X4"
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
