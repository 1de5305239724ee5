# The equation for y uses `w`, which is neither a coordinate nor a parameter.
name: coupled
parameters: [k]
equations:
  x: "-x + k*y^2"
  y: "-w^2*y + k*x*y"
expansion:
  x: "eps*X1"
  y: "eps*Y1"
timescales: [T0, T1]
leading:
  X1: {oscillator: 1, amplitude: A}
  Y1: {oscillator: 1, amplitude: B}
