# An oscillator frequency of 0 (it must be a positive rational).
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 0, amplitude: A}
