# u'' + v'' = -u and u'' + v'' = -v: the mass matrix [[1,1],[1,1]] has no inverse, the
# accelerations are not determined.
name: mass_matrix_singular
parameters: []
equations:
  u: "-u - diff(v,t,2)"
  v: "-v - diff(u,t,2)"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 1, amplitude: B}
