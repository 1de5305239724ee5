# The reference for caret_minus.yaml: the same cubic written mu*u^3/2.
name: duffing_half
parameters: [mu]
equations:
  u: "-u - eps*mu*u^3/2"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
