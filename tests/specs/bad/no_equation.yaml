# Coordinate v has an expansion but no equation.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
  v: "eps*v1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
