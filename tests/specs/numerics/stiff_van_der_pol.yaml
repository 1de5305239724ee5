# Van der Pol with a large damping parameter: u'' = -u + eps*mu*(1 - u^2) u'. With eps*mu of
# a thousand its relaxation oscillation is stiff: an explicit method's step is held down by
# stability, and `secular simulate` says so (tests/test_simulate.cpp).
name: stiff_van_der_pol
parameters: [mu]
equations:
  u: "-u + eps*mu*(1 - u^2)*diff(u,t)"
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
