# A damping term differentiates with respect to tau, but the time is t.
name: damped
parameters: [mu]
equations:
  u: "-u - eps*mu*diff(u,tau)"
expansion:
  u: "eps*u1"
timescales: [T0, T1]
leading:
  u1: {oscillator: 1, amplitude: A}
