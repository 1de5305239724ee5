# The leading entry v1 names an unknown that no expansion contains.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1 + eps^3*u3"
timescales: [T0, T2]
leading:
  v1: {oscillator: 1, amplitude: A}
