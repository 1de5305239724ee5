# Damped, forced Duffing oscillator near primary resonance, lightly damped so that the
# response bends over and folds (Nayfeh & Mook 1979, sec. 4.1.4):
#   u'' + u = eps (-2 mu u' - alpha u^3 + k cos((1 + eps sigma) t)).
# Known answers, with a = 2|A| the amplitude of u:
#   frequency response  mu^2 a^2 + (sigma a - 3 alpha a^3 / 8)^2 = k^2 / 4   (N&M 4.1.21)
#   backbone            sigma = 3 alpha a^2 / 8,  peak a = k / (2 mu)
#   folds               d sigma / d a = 0 on the response (a jump up and a jump down)
# Here alpha u^3 enters with the sign of a hardening spring.
name: forced_duffing_hysteresis
title: Forced Duffing oscillator, hardening, with hysteresis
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
  parameters: {mu: 0.1, alpha: 1, k: 0.3, sigma: 1}
  initial:
    u: {value: 0, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 6
