# Three masses in a chain, fixed at one end and free at the other: S = [[2,-1,0],[-1,2,-1],[0,-1,1]],
# whose characteristic polynomial w^6 - 5 w^4 + 6 w^2 - 1 has no rational root: no closed form.
name: chain_of_three
parameters: [mu]
equations:
  x: "-2*x + y - eps*x^3"
  y: "x - 2*y + z"
  z: "y - z - 2*eps*mu*diff(z,t)"
expansion:
  x: "sqrt(eps)*(x0 + eps*x1)"
  y: "sqrt(eps)*(y0 + eps*y1)"
  z: "sqrt(eps)*(z0 + eps*z1)"
timescales: [T0, T1]
leading: {modes: [A, B, C]}
