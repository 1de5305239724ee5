# sinh of an order-one coordinate: no expansion in powers of eps; exit 2.
name: sinh_of_coordinate
parameters: []
equations:
  u: "-u - eps*sinh(u)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
