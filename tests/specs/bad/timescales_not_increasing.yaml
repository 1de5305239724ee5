# The time scales are not strictly increasing (T2 before T1).
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2, T1]
leading:
  u1: {oscillator: 1, amplitude: A}
