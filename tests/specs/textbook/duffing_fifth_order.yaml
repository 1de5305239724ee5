# Free Duffing oscillator to fifth order (benchmark; the frequency expansion of
# Nayfeh 1981, sec. 6.2.1 continued): u'' + u + eps u^3 = 0.
name: duffing_fifth_order
title: Free Duffing oscillator, fifth order
source: "Nayfeh 1981, sec. 6.2.1"
parameters: []
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2 + eps^3*u3 + eps^4*u4 + eps^5*u5"
timescales: [T0, T1, T2, T3, T4, T5]
leading:
  u0: {oscillator: 1, amplitude: A}
