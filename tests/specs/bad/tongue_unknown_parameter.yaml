# The tongue is asked in `delta`, which is not a parameter (it is delta1).
name: parametric
parameters: [delta1]
equations:
  u: "-(1 + eps*delta1 - eps*cos(2*t))*u"
expansion:
  u: "eps*u1"
timescales: [T0, T1]
leading:
  u1: {oscillator: 1, amplitude: A}
analysis:
  tongue: {parameter: delta}
