# Two uncoupled oscillators of one frequency: w^2 = 1 twice, the mode shapes are not unique.
name: degenerate_pair
parameters: [alpha]
equations:
  u: "-u - eps*alpha*u*v^2"
  v: "-v - eps*alpha*v*u^2"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading: {modes: [A, B]}
