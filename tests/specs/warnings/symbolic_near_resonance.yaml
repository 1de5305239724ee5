# A forcing cos(t) on an oscillator of symbolic frequency w0: exact and non-resonant for w0
# symbolic (the correction holds f/(w0^2 - 1)), but the certify value w0 = 1.004 makes the
# divisor w0^2 - 1 = 0.008 small: certify warns, as derive does for numeric frequencies.
name: symbolic_near1
parameters: [w0, f]
equations:
  u: "-w0^2*u + eps*(f*cos(t) - u^3)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: w0, amplitude: A}
certify:
  parameters: {w0: 1.004, f: 0.1}
  initial:
    u: {value: 0.5, rate: 0}
  eps: [0.1, 0.05]
  horizon: 1
