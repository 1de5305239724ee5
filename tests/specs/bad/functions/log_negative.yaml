# log(-1 + u) is complex where u is small; exit 2.
name: log_negative
parameters: []
equations:
  u: "-u - eps*u*log(-1 + u)"
expansion:
  u: "eps*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
