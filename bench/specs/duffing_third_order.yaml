# Free Duffing oscillator to third order (bench/oscilate_inprocess.py, beside OSCILATE's
# derivation of the same equation to the same order): u'' + u + eps u^3 = 0.
name: duffing_third_order
title: Free Duffing oscillator, third order
parameters: []
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2 + eps^3*u3"
timescales: [T0, T1, T2, T3]
leading:
  u0: {oscillator: 1, amplitude: A}
