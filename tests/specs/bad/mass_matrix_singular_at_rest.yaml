# (u - 2*eps) u'' = -u + ...: the mass u - 2*eps vanishes at u = 0, eps = 0, where the
# expansion starts, so the equation cannot be solved for u'' there.
name: mass_matrix_singular_at_rest
parameters: []
equations:
  u: "-u + (1 - u + 2*eps)*diff(u,t,2)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
