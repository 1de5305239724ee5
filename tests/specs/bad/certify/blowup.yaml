# u'' = -u + eps u^3 from u(0) = 100 blows up at t = 0.093 (issue 13's numerics/blowup.yaml). certify:
# exit 3, a numerical failure naming the run (eps = 0.04, the full equations) and the time; it
# was "integration failed" then SIGSEGV (exit 139): the IntegrationError thrown in the code
# loaded at run time outlived its library.
name: blowup
equations:
  u: "-u + eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: 100, rate: 0}
  eps: [0.04, 0.02, 0.01]
  horizon: 10
