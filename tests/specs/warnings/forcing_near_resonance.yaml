# A forcing at 1.000001 times the oscillator's frequency (issue 13's resources/forcing_near1.yaml):
# the correction u1 holds -500000000000/2000001*f*exp(1000001/1000000*I*T0), the forcing over the
# small divisor 1 - 1.000001^2 = -2.000001e-6, and derive printed it without a word. Now a warning
# names the harmonic and the divisor (text, JSON and stderr); the derivation itself is exact.
name: forcing_near1
parameters: [f]
equations:
  u: "-u - eps*u^3 + eps*f*cos(1000001/1000000*t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {f: 1}
  initial:
    u: {value: 0.1, rate: 0}
  eps: [0.04, 0.02, 0.01]
  horizon: 5
