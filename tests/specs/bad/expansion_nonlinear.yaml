# The expansion is not linear in the unknowns (u1*u3).
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1 + eps^3*u1*u3"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
