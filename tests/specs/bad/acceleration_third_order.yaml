# The equations are of second order: diff(q,t,3) is refused.
name: acceleration_third_order
parameters: []
equations:
  u: "-u - eps*diff(u,t,3)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
