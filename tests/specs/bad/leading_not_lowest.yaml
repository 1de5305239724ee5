# The leading entry u3 is an unknown of u, but not its lowest-order one (u1).
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1 + eps^3*u3"
timescales: [T0, T2]
leading:
  u3: {oscillator: 1, amplitude: A}
