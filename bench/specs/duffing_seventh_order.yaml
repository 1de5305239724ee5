# Free Duffing oscillator to seventh order (bench/oscilate_inprocess.py, beside OSCILATE's
# derivation of the same equation to the same order): u'' + u + eps u^3 = 0.
name: duffing_seventh_order
title: Free Duffing oscillator, seventh order
parameters: []
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2 + eps^3*u3 + eps^4*u4 + eps^5*u5 + eps^6*u6 + eps^7*u7"
timescales: [T0, T1, T2, T3, T4, T5, T6, T7]
leading:
  u0: {oscillator: 1, amplitude: A}
