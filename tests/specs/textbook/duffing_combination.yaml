# Damped Duffing oscillator driven hard at two frequencies, Omega1 = 2/5 and Omega2 near 1/5,
# with 2 Omega1 + Omega2 = 1 + eps sigma: a combination resonance (Nayfeh & Mook 1979,
# sec. 4.1.6, the case 2 Omega1 + Omega2 ~ omega0),
#   u'' + u = -eps (2 mu u' + alpha u^3) + K1 cos(Omega1 t) + K2 cos(Omega2 t).
# Each forced response joins the leading order: Lambda1 = K1/(2 (1 - 4/25)) = 25 K1/42,
# Lambda2 = K2/(2 (1 - 1/25)) = 25 K2/48 (with the slow phase e^{i sigma T1}). Known answer:
#   2 i (A' + mu A) + 6 alpha (Lambda1^2 + Lambda2^2) A + 3 alpha A^2 conj(A)
#     + 3 alpha Lambda1^2 Lambda2 e^{i sigma T1} = 0.
name: duffing_combination
title: Duffing oscillator, combination resonance 2 Omega1 + Omega2 = omega0 (hard forcing)
source: "Nayfeh & Mook 1979, sec. 4.1.6"
parameters: [mu, alpha, K1, K2, sigma]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + alpha*u^3) + K1*cos(2/5*t) + K2*cos((1/5 + eps*sigma)*t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {mu: 0.2, alpha: 1, K1: 0.5, K2: 0.5, sigma: 0.5}
  initial:
    u: {value: 0.5, rate: 0}
  eps: [0.05, 0.025, 0.0125]
  horizon: 6
