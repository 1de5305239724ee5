# The time scales do not start with the fast time T0.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T1, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
