# An order-one forcing resonant with the second coordinate's frequency 2 (sin, with a minus sign).
name: hard_forcing_resonant_sin
parameters: [K, G]
equations:
  u: "-u - eps*u^3 + K*cos(3*t)"
  v: "-4*v - eps*v^3 - G*sin(2*t)"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
