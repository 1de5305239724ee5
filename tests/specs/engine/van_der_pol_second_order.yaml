# Van der Pol oscillator to second order: u'' + u = eps (1 - u^2) u', u = u0 + eps u1 + eps^2 u2.
# Known answer: the limit cycle a = 2 (|A| = 1) with frequency omega = 1 - eps^2/16 + O(eps^4)
# (the classic result, e.g. Nayfeh, Perturbation Methods, 1973, the van der Pol oscillator),
# i.e. on |A| = 1: dA/dT1 = 0 and dA/dT2 = -I/16 A.
name: van_der_pol_second_order
title: Van der Pol oscillator, second order
source: "Nayfeh 1973, Perturbation Methods"
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
