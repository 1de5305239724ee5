# A rotor rate 2e10 times the base frequency: harmonics that high are refused (exit 2), not an internal error.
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
  X0: {rotor: A0, phase: Theta, initial: {value: 0, rate: 1e10}}
  Y1: {oscillator: 1/2, amplitude: B}
certify:
  parameters: {eta: 0.5, kappa3: 0, kappa4: "1/3"}
  initial:
    x: {value: 0, rate: 1}
    y: {value: "0.01*eps", rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 60
