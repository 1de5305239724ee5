# An irrational oscillator frequency, sqrt(2) (it must be a positive rational).
name: oscillator
equations:
  u: "-2*u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: sqrt(2), amplitude: A}
