# Damped Duffing oscillator of mass m and stiffness k, the natural frequency as written,
# sqrt(k/m) (Nayfeh & Mook 1979, sec. 4.1, with the mass kept):
#   u'' + (k/m) u = -eps (2 mu u' + alpha u^3).
# By hand, as for a symbolic w0 (duffing_symbolic_w0.yaml) with w = sqrt(k/m):
#   2 I w (A' + mu A) + 3 alpha A^2 conj(A) = 0.
# k and m are taken positive (they are under a radical of a frequency); the generated code
# evaluates sqrt(k/m) at the certify values, w = sqrt(2.25) = 1.5.
name: duffing_sqrt_km
title: Damped Duffing oscillator, natural frequency sqrt(k/m)
source: "Nayfeh & Mook 1979, sec. 4.1 (with mass and stiffness)"
parameters: [k, m, mu, alpha]
equations:
  u: "-k/m*u - eps*(2*mu*diff(u,t) + alpha*u^3)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: sqrt(k/m), amplitude: A}
certify:
  parameters: {k: 4.5, m: 2, mu: 0.2, alpha: 1}
  initial:
    u: {value: 1, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
