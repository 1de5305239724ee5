# A grid whose one point fails (tests/grid_workers.py --fail): the parametrically forced
# Duffing oscillator of derivations/parametric_duffing.yaml, started at u = 2 sqrt(eps). Below
# the barrier of the softening cubic (u = 1) the runs stay bounded; at eps = 0.3 the start,
# 1.1, is past it and the solution escapes to infinity in finite time: that run's integration
# fails, whichever worker or MPI rank computes it.
name: escaping_duffing
title: Parametrically forced Duffing oscillator started past its barrier at the largest eps
source: "tests: a grid point that fails"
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
certify:
  parameters: {delta1: 0.25}
  initial:
    u: {value: "2*sqrt(eps)", rate: 0}
  eps: [0.01, 0.02, 0.3, 0.04]
  horizon: 1
