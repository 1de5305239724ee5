# Weakly damped linear oscillator (Nayfeh 1981, sec. 6.1.3):
#   u'' + 2 eps mu u' + u = 0.  Known answer: dA/dT1 = -mu A (a = a0 exp(-mu eps t)).
name: damped_linear
title: Weakly damped linear oscillator
source: "Nayfeh 1981, sec. 6.1.3"
parameters: [mu]
equations:
  u: "-u - 2*eps*mu*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
