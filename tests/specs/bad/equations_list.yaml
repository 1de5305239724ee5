# `equations` is given as a list instead of a map from coordinate to right-hand side.
name: duffing
equations:
  - "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
