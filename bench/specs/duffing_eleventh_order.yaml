# Free Duffing oscillator to eleventh order (benchmark of the per-order times):
# u'' + u + eps u^3 = 0.
name: duffing_eleventh_order
title: Free Duffing oscillator, eleventh order
parameters: []
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps^1*u1 + eps^2*u2 + eps^3*u3 + eps^4*u4 + eps^5*u5 + eps^6*u6 + eps^7*u7 + eps^8*u8 + eps^9*u9 + eps^10*u10 + eps^11*u11"
timescales: [T0, T1, T2, T3, T4, T5, T6, T7, T8, T9, T10, T11]
leading:
  u0: {oscillator: 1, amplitude: A}
