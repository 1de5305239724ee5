# Damped Duffing oscillator driven hard at three times its natural frequency: the subharmonic
# resonance of Nayfeh & Mook 1979, sec. 4.1.5,
#   u'' + u = -eps (2 mu u' + alpha u^3) + K cos(Omega t),  Omega = 3 + eps sigma.
# The forced response joins the leading order, u0 = A e^{i T0} + Lambda e^{i Omega T0} + c.c.
# with Lambda = K/(2 (1 - 9)) = -K/16 (the detuning a slow phase e^{i sigma T1}); conj(A)^2
# Lambda is resonant with the free oscillation. Known answer:
#   2 i (A' + mu A) + 6 alpha Lambda^2 A + 3 alpha A^2 conj(A) + 3 alpha conj(A)^2 Lambda e^{i sigma T1} = 0.
name: duffing_subharmonic
title: Duffing oscillator, subharmonic resonance (hard forcing)
source: "Nayfeh & Mook 1979, sec. 4.1.5"
parameters: [mu, alpha, K, sigma]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + alpha*u^3) + K*cos((3 + eps*sigma)*t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {mu: 0.2, alpha: 1, K: 1, sigma: 0.5}
  initial:
    u: {value: 0.5, rate: 0}
  eps: [0.05, 0.025, 0.0125]
  horizon: 6
