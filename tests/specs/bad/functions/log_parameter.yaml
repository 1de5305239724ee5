# log(alpha + u) is complex for alpha < 0 (parameters are real, of either sign); exit 2.
name: log_parameter
parameters: [alpha]
equations:
  u: "-u - eps*u*log(alpha + u)"
expansion:
  u: "eps*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
