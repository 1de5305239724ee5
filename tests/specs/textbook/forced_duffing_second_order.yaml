# Damped, forced Duffing oscillator near primary resonance, carried to second order
# (Nayfeh & Mook 1979, sec. 4.1.4 for the first order):
#   u'' + u = eps (-2 mu u' - alpha u^3 + k cos((1 + eps sigma) t)),  u = u0 + eps u1 + eps^2 u2.
# dA/dT1 is N&M's first-order equation; dA/dT2 is the engine's own, held by its checks of each
# order. The reconstituted flow dA/dT1 = g1 + eps g2 gives the frequency response to second
# order: its peak moves towards the full equations' peak at eps^2 where the first order's
# moves at eps (tests/test_orders.cpp). The certify values keep the response single-valued
# (no folds), so that the full equations' peak is found by shooting without a jump.
name: forced_duffing_second_order
title: Forced Duffing oscillator, second order
source: "Nayfeh & Mook 1979, sec. 4.1.4 (first order)"
parameters: [mu, alpha, k, sigma]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos((1 + eps*sigma)*t))"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {mu: 0.5, alpha: 1, k: 1, sigma: 0.5}
  initial:
    u: {value: 0, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 6
