# A typo in a top-level key: `timescale` for `timescales`.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescale: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
