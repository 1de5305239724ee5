# The coupled pendula of coupled_pendula.yaml (k = 8/9, frequencies 1 and 5/3) carried to the
# second order, u = sqrt(eps) (u0 + eps u1 + eps^2 u2). Checked in tests/test_normal_modes.cpp:
# the first order as in coupled_pendula.yaml, and each mode alone (B = 0, A = 0) equal to the
# single pendulum of its frequency (u'' = -sin u, and v'' = -sin v - 2k v, oscillator 5/3),
# derived from its one-coordinate spec, at T1 and at T2; the engine's self-checks of each order
# (conjugate symmetry, secular terms removed, the reconstituted equations of motion) pass.
name: coupled_pendula_second_order
title: Two pendula coupled by a spring, second order (normal modes)
source: "Nayfeh & Mook 1979, ch. 6"
parameters: [mu]
equations:
  u: "-sin(u) - 8/9*(u - v) - 2*eps*mu*diff(u,t)"
  v: "-sin(v) - 8/9*(v - u) - 2*eps*mu*diff(v,t)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1 + eps^2*u2)"
  v: "sqrt(eps)*(v0 + eps*v1 + eps^2*v2)"
timescales: [T0, T1, T2]
leading: {modes: [A, B]}
certify:
  parameters: {mu: 0.1}
  initial:
    u: {value: "2*sqrt(eps)*0.8", rate: 0}
    v: {value: "2*sqrt(eps)*0.2", rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 2
