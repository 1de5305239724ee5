# An inverted pendulum beside an upright one: w^2 = -1 for one mode.
name: inverted_pair
equations:
  u: "-u - eps*u^3"
  v: "v - eps*v^3"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading: {modes: [A, B]}
