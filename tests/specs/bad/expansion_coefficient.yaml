# A numeric coefficient in the expansion (2*eps^3*u3): it belongs in the unknown.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1 + 2*eps^3*u3"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
