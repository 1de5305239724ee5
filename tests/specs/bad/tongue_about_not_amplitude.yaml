# analysis.tongue.about names C, which is not an amplitude of `leading`.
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
  tongue: {parameter: delta1, about: {C: 0}}
