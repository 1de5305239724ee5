# log of a small coordinate: log(u) has no Taylor series about u = 0; exit 2.
name: log_of_small
parameters: []
equations:
  u: "-u - eps*u^2*log(u)"
expansion:
  u: "eps*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
