# issue 13 (resources): horizon 1e4 at eps = 0.01 on T1 is t = 1e6, 159155 base periods kept at
# 32 samples each: 915 MB, 7 s. Refused before any work (exit 2 at certify.horizon, line 24)
# with the limit of numeric/certify.h (31250 periods per eps) and the largest horizon allowed.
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
  horizon: 1e4
