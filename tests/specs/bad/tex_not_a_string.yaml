# A TeX name must be a string.
name: duffing
parameters: [Kt]
equations:
  u: "-u - Kt*u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
tex:
  Kt: [K]
