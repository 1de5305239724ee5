# Unbalanced parentheses in the right-hand side.
name: duffing
equations:
  u: "-(1 + eps*cos(2*t)*u"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
