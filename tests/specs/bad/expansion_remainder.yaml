# The expansion has a term with no unknown (eps^2).
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1 + eps^2"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
