# An oscillator with a hyperbolic-sine restoring force, u'' + sinh(u) = 0, at small amplitude:
# u = sqrt(eps)*(u0 + eps*u1 + eps^2*u2), so that sinh(u) = u + u^3/6 + u^5/120 + ... is a
# hardening Duffing oscillator (cubic coefficient 1/6, Nayfeh & Mook 1979, sec. 4.1.1) with a
# quintic term at the next order.
# Known answer: u = -i v turns the equation into the pendulum's, v'' + sin(v) = 0, whose
# frequency is omega = 1 - theta0^2/16 + theta0^4/3072 (from the period 4 K(sin(theta0/2)),
# Nayfeh 1981, sec. 6.2.2 to first order). With the amplitude a of the first harmonic
# (theta0 = a - a^3/192 for the pendulum) it is 1 - a^2/16 + a^4/1024, and for sinh
# omega = 1 + a^2/16 + a^4/1024; with a = 2 sqrt(eps) |A|:
#   dA/dT1 = I/4 |A|^2 A,  dA/dT2 = I/64 |A|^4 A.
name: sinh_oscillator
title: Hyperbolic-sine oscillator, second order
source: "Nayfeh & Mook 1979, sec. 4.1.1; Nayfeh 1981, sec. 6.2.2 (u -> i u)"
parameters: []
equations:
  u: "-sinh(u)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1 + eps^2*u2)"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: "2*sqrt(eps)", rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
