# w0 - 1 is positive only for w0 > 1: a frequency must be positive for every positive value of
# its parameters (the engine's choice, docs/spec.md), so it is refused with a value where it is not.
name: oscillator
parameters: [w0]
equations:
  u: "-(w0 - 1)^2*u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: w0 - 1, amplitude: A}
