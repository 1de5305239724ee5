# A certify initial condition uses the parameter k; only eps and numbers are allowed.
name: duffing
parameters: [k]
equations:
  u: "-u - k*u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
certify:
  parameters: {k: 1}
  initial:
    u: {value: "k*eps", rate: 0}
  eps: [0.1, 0.05]
  horizon: 10
