# Van der Pol with the damping coefficient exp(-1/mu), real for every real mu: the generated
# reconstruction is real (issue 21, N22: codegen's realness test failed on cos(-3*t) against
# cos(3*t) from exp(3*I*t - 1/mu)).
name: vdp_exp_parameter
parameters: [mu]
equations:
  u: "-u + eps*exp(-1/(mu))*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {mu: 10000}
  initial:
    u: {value: 2, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 1
