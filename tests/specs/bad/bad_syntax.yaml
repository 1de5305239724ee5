# Syntax error in the right-hand side: two operators in a row.
name: duffing
equations:
  u: "-u +* u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
