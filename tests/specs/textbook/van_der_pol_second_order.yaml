# Van der Pol oscillator to second order (Nayfeh 1981, sec. 6.1.4; Nayfeh & Mook 1979, 3.3.4):
#   u'' + u = eps (1 - u^2) u'.
# Known answers: dA/dT1 = A/2 - |A|^2 A/2, a limit cycle of amplitude 2, stable; on it the
# T2 equation turns the phase at -1/16, so the frequency is 1 - eps^2/16 + O(eps^3).
name: van_der_pol_second_order
title: Van der Pol oscillator, second order
source: "Nayfeh 1981, sec. 6.1.4"
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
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
