# Parametrically forced Duffing oscillator (the paper, sec:duffing, eq:pendulum):
#   u'' + [1 + delta - eps cos(2t)] u - u^3 = 0,  delta = eps*delta1,
# expanded as in eq:devechmul, u = sqrt(eps)(u0 + eps u1), T1 = eps t.
# Known answer (eq:amplitudeparametric, after Kidachi & Ikeda 1997):
#   2 i dA/dT1 = -delta1 A + conj(A)/2 + 3 |A|^2 A;  tongue -1/2 < delta1 < 1/2.
name: parametric_duffing
title: Parametrically forced Duffing oscillator
source: "the paper, eq:pendulum"
time: t
small: eps
parameters: [delta1]
equations:
  u: "-(1 + eps*delta1 - eps*cos(2*t))*u + u^3"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
analysis:
  tongue: {parameter: delta1}
certify:
  parameters: {delta1: 0.25}
  initial:
    u: {value: "2*sqrt(eps)*0.00816", rate: 0}
  eps: [0.04, 0.02, 0.01]
  horizon: 20
