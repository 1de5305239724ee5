# Coordinate v has an equation but no expansion.
name: two_modes
equations:
  u: "-u - u*v"
  v: "-4*v - u^2"
expansion:
  u: "eps*u1"
timescales: [T0, T1]
leading:
  u1: {oscillator: 1, amplitude: A}
