# 1/u of a small coordinate: a pole on the leading-order solution; exit 2.
name: quotient_of_small
parameters: []
equations:
  u: "-u - eps^2/u"
expansion:
  u: "eps*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
