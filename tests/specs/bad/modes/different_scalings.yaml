name: pendula_scalings
parameters: [mu]
equations:
  u: "-sin(u) - 4*(u - v) - 2*eps*mu*diff(u,t)"
  v: "-sin(v) - 4*(v - u) - 2*eps*mu*diff(v,t)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
  v: "eps*(v0 + eps*v1)"
timescales: [T0, T1]
leading: {modes: [A, B]}
