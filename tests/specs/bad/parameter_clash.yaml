# The parameter `u` has the name of the coordinate u.
name: duffing
parameters: [u]
equations:
  u: "-u - u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
