# Two YAML documents in one file: the second would be silently ignored.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
---
name: other
