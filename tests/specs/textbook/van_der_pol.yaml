# Van der Pol oscillator (Nayfeh 1981, sec. 6.1.4):
#   u'' + u = eps (1 - u^2) u'.  Known answer: dA/dT1 = A/2 - |A|^2 A/2 (limit cycle a = 2).
name: van_der_pol
title: Van der Pol oscillator
source: "Nayfeh 1981, sec. 6.1.4"
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
