# A symbolic frequency that is negative: parameters inside a frequency are taken positive, so
# -w0 is negative for every value of w0.
name: oscillator
parameters: [w0]
equations:
  u: "-w0^2*u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: -w0, amplitude: A}
