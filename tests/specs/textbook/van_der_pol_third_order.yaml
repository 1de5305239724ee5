# Van der Pol oscillator carried to third order: u'' + u = eps (1 - u^2) u'.
# The order-1 flow (growth to the cycle) and the order-2 one (a frequency shift that
# depends on the amplitude) do not commute. Known answers: the cycle's amplitude
# 2 + eps^2/96 + O(eps^4)... (Nayfeh 1981, sec. 6.1.4 continued), frequency 1 - eps^2/16 + O(eps^4).
name: van_der_pol_third_order
title: Van der Pol oscillator, third order
source: "Nayfeh 1981, sec. 6.1.4"
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps^1*u1 + eps^2*u2 + eps^3*u3"
timescales: [T0, T1, T2, T3]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: 0.4, rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 4
