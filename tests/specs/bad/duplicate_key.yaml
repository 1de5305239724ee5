# The coordinate u has two equations (a duplicated key).
name: duffing
equations:
  u: "-u - u^3"
  u: "-u + u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
