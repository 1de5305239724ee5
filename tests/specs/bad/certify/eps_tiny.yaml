# issue 13 (certify_internal_errors/eps_tiny): eps = 1e-9 with horizon 60 on T1 is t = 6e10:
# std::bad_alloc, an internal error. Exit 2 at certify.horizon (line 23), naming the eps.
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
  eps: [1e-9, 2e-9]
  horizon: 60
