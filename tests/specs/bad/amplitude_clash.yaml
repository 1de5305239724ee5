# The amplitude is named like the parameter k.
name: duffing
parameters: [k]
equations:
  u: "-u - k*u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: k}
