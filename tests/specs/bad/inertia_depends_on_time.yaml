# (1 + cos(t)) u'' = -u: an order-one inertia that changes with the time (it also vanishes at
# t = pi) makes no oscillator of constant frequency at order one.
name: inertia_depends_on_time
parameters: []
equations:
  u: "-u - cos(t)*diff(u,t,2)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
