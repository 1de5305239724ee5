# Free pendulum, a non-polynomial nonlinearity (Nayfeh 1981, sec. 6.2.2):
#   u'' + sin u = 0, u = eps u1 + eps^3 u3.
# Known answer: omega = 1 - a^2/16 (a = 2 eps |A|), i.e. dA/dT2 = -I/4 |A|^2 A.
name: pendulum
title: Free pendulum
source: "Nayfeh 1981, sec. 6.2.2"
parameters: []
equations:
  u: "-sin(u)"
expansion:
  u: "eps*u1 + eps^3*u3"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: "2*eps", rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 2
