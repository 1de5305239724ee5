# tan is not one of the allowed functions (sqrt, sin, cos, exp, sinh, cosh, tanh, log).
name: pendulum
equations:
  u: "-tan(u)"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
