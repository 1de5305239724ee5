# issue 13 (certify_internal_errors/horizon_1e9): std::bad_alloc reported as an internal error.
# Exit 2 at certify.horizon (line 23).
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
  horizon: 1e9
