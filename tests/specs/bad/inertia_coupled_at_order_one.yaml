# An order-one mass matrix [[1, 1/2], [1/2, 1]] couples u and v at order one once it is
# inverted: the oscillators of `leading` are not the modes; normal modes are needed.
name: inertia_coupled_at_order_one
parameters: []
equations:
  u: "-u - 1/2*diff(v,t,2)"
  v: "-4*v - 1/2*diff(u,t,2)"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
