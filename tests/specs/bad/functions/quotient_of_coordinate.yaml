# 1/(1 + u^2) of an order-one coordinate: no expansion in powers of eps; exit 2.
name: quotient_of_coordinate
parameters: []
equations:
  u: "-u - eps*u/(1 + u^2)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
