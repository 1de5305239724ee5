# A frequency that depends on the coordinate: a frequency is a number or an expression of the
# parameters.
name: oscillator
parameters: [w0]
equations:
  u: "-w0^2*u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: w0*u, amplitude: A}
