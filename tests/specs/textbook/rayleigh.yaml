# Rayleigh oscillator (Nayfeh & Mook 1979, sec. 3.3.4; Rayleigh 1883):
#   u'' + u = eps (u' - u'^3 / 3).
# Differentiating once gives van der Pol's equation for v = u', so the cycle is van der Pol's:
# u' of amplitude 2, hence u of amplitude 2 at leading order, stable, frequency 1 - eps^2/16.
name: rayleigh
title: Rayleigh oscillator
source: "Nayfeh & Mook 1979, sec. 3.3.4"
parameters: []
equations:
  u: "-u + eps*(diff(u,t) - diff(u,t)^3/3)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: 0.4, rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 4
