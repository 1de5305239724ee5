# An initial rate beyond the range of a double (1e308*1e308 is a CLN float, inf as a double):
# "internal error: integrate: the initial state is not finite" before (issue 13's certify_internal_errors/dimer_sliding).
# Exit 2 at the certify section (line 20).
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
    u: {value: "2*sqrt(eps)*0.00816", rate: "1e308*1e308"}
  eps: [0.04, 0.02, 0.01]
  horizon: 60
