# Damped, forced Duffing oscillator near primary resonance (Nayfeh & Mook 1979, sec. 4.1.4):
#   u'' + u = eps (-2 mu u' - alpha u^3 + k cos((1 + eps sigma) t)).
# Known answer: 2 I (dA/dT1 + mu A) + 3 alpha |A|^2 A - k/2 exp(I sigma T1) = 0.
name: forced_duffing
title: Forced Duffing oscillator, primary resonance
source: "Nayfeh & Mook 1979, sec. 4.1.4"
parameters: [mu, alpha, k, sigma]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos((1 + eps*sigma)*t))"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {mu: 0.5, alpha: 1, k: 1, sigma: 0.5}
  initial:
    u: {value: 0, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 6
