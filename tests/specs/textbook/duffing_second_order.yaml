# Free Duffing oscillator to second order (Nayfeh, Introduction to Perturbation
# Techniques, 1981, sec. 6.2.1; Nayfeh & Mook, Nonlinear Oscillations, sec. 4.1):
#   u'' + u + eps u^3 = 0, u = u0 + eps u1 + eps^2 u2.
# Known answer: with A = a/2 exp(I beta), omega = 1 + 3/8 eps a^2 - 15/256 eps^2 a^4, i.e.
#   dA/dT1 = 3/2 I |A|^2 A,  dA/dT2 = -15/16 I |A|^4 A.
name: duffing_second_order
title: Free Duffing oscillator, second order
source: "Nayfeh 1981, sec. 6.2.1"
parameters: []
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: 1, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
