# The imaginary unit I in an equation of motion, which must be real.
name: duffing
equations:
  u: "-u - I*u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
