name: pendula_damped_at_order_one
parameters: [mu]
equations:
  u: "-sin(u) - 4*(u - v) - 2*mu*diff(u,t)"
  v: "-sin(v) - 4*(v - u)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
  v: "sqrt(eps)*(v0 + eps*v1)"
timescales: [T0, T1]
leading: {modes: [A, B]}
