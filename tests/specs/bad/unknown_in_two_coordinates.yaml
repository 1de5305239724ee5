# The unknown Y1 is used in the expansions of both x and y.
name: coupled
equations:
  x: "-x + y^2"
  y: "-y + x*y"
expansion:
  x: "eps*X1 + eps^2*Y1"
  y: "eps*Y1"
timescales: [T0, T1]
leading:
  X1: {oscillator: 1, amplitude: A}
  Y1: {oscillator: 1, amplitude: B}
