# `timescales` is a number instead of a list such as [T0, T2].
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: 2
leading:
  u1: {oscillator: 1, amplitude: A}
