# The free Duffing oscillator u'' + u + eps u^3 = 0 (conservative: the energy
# u'^2/2 + u^2/2 + eps u^4/4 is constant), for bench/bench_anchor's energy drift over 1e6 periods.
name: free_duffing
title: Free Duffing oscillator
parameters: []
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
