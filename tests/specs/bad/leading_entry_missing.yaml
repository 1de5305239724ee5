# The leading unknown Y1 of y has no entry in `leading`.
name: coupled
equations:
  x: "-x + y^2"
  y: "-4*y + x*y"
expansion:
  x: "eps*X1"
  y: "eps*Y1"
timescales: [T0, T1]
leading:
  X1: {oscillator: 1, amplitude: A}
