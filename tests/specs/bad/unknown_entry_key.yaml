# A typo inside a leading entry: `amplitud` for `amplitude`.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitud: A}
