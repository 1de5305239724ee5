# sqrt of the order-one coordinate: no expansion in eps; exit 2 naming the term, not an internal error.
name: sqrt_coord
equations:
  u: "-u + eps*sqrt(u)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
