# Mathieu equation near its second resonance, a tongue that needs second order
# (Abramowitz & Stegun 1964, 20.2.25; Nayfeh & Mook 1979, sec. 5.3):
#   u'' + (delta + 2 eps cos 2t) u = 0,  delta = 4 + eps^2 delta2.
# Known answer: the characteristic values b2 = 4 - q^2/12 and a2 = 4 + 5 q^2/12 with
# q = eps bound the tongue: the trivial state is unstable for -1/12 < delta2 < 5/12
# (confirmed by Floquet multipliers in tests/test_analysis.cpp).
name: mathieu_second_tongue
title: Mathieu equation, second tongue
source: "Abramowitz & Stegun 1964, 20.2.25"
parameters: [delta2]
equations:
  u: "-(4 + eps^2*delta2 + 2*eps*cos(2*t))*u"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 2, amplitude: A}
analysis:
  tongue: {parameter: delta2}
certify:
  parameters: {delta2: 2}
  initial:
    u: {value: 1, rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 2
