# k = 1/2: normal modes of frequencies 1 and sqrt(2), an irrational modal frequency.
name: pendula_sqrt2
equations:
  u: "-u - 1/2*(u - v) - eps*u^3"
  v: "-v - 1/2*(v - u) - eps*v^3"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading: {modes: [A, B]}
