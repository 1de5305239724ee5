# The free Duffing oscillator carried to eps^25 (issue 13's resources/duffing_order25.yaml): 49 s of
# CPU, 4 minutes on a loaded machine, with no progress line; eps^30 did not end. With
# --max-order-seconds 1 the derivation stops at the first order that takes longer (exit 2 at the
# expansion, line 8, naming the order), with progress lines on stderr once it runs past a second.
name: duffing_order25
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2 + eps^3*u3 + eps^4*u4 + eps^5*u5 + eps^6*u6 + eps^7*u7 + eps^8*u8 + eps^9*u9 + eps^10*u10 + eps^11*u11 + eps^12*u12 + eps^13*u13 + eps^14*u14 + eps^15*u15 + eps^16*u16 + eps^17*u17 + eps^18*u18 + eps^19*u19 + eps^20*u20 + eps^21*u21 + eps^22*u22 + eps^23*u23 + eps^24*u24 + eps^25*u25"
timescales: [T0, T1, T2, T3, T4, T5, T6, T7, T8, T9, T10, T11, T12, T13, T14, T15, T16, T17, T18, T19, T20, T21, T22, T23, T24, T25]
leading:
  u0: {oscillator: 1, amplitude: A}
