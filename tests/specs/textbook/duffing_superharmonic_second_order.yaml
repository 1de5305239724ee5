# The superharmonic resonance of duffing_superharmonic.yaml (Nayfeh & Mook 1979, sec. 4.1.4)
# carried to second order: u = u0 + eps u1 + eps^2 u2 on T0, T1, T2. The forced part of u0
# (9K/16 e^{i (T0 + sigma T1)/3} + c.c.) enters both higher orders, its slow phase differentiated
# along T1 with the amplitude; dA/dT1 is the first-order answer, dA/dT2 the engine's own (no
# textbook prints it), held by the engine's checks of each order and by the certification at
# order two.
name: duffing_superharmonic_second_order
title: Duffing oscillator, superharmonic resonance (hard forcing), second order
source: "Nayfeh & Mook 1979, sec. 4.1.4 (first order)"
parameters: [mu, alpha, K, sigma]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + alpha*u^3) + K*cos((1 + eps*sigma)/3*t)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {mu: 0.2, alpha: 1, K: 1, sigma: 0.5}
  initial:
    u: {value: 0.5, rate: 0}
  eps: [0.05, 0.025, 0.0125]
  horizon: 6
