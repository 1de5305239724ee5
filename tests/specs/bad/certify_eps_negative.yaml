# A negative epsilon in certify.eps.
name: duffing
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
certify:
  initial:
    u: {value: eps, rate: 0}
  eps: [0.1, -0.05]
  horizon: 10
