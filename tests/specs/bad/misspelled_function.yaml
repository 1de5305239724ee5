# `sinn` is a misspelling of sin.
name: pendulum
equations:
  u: "-sinn(u)"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
