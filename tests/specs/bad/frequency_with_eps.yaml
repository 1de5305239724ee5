# A frequency with eps in it: the detuning belongs in the equations, not in `leading`.
name: oscillator
parameters: [w0, sigma]
equations:
  u: "-w0^2*u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: w0 + eps*sigma, amplitude: A}
