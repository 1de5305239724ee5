# Two modes with quadratic coupling in 2:1 internal resonance (Nayfeh & Mook 1979, sec. 6.5):
#   x'' + x = eps a1 x y,  y'' + 4 y = eps a2 x^2.
# With x = x1 + eps x2 (amplitudes of order one), the known answer is
#   2 I dA/dT1 = a1 conj(A) B,  4 I dB/dT1 = a2 A^2.
name: internal_resonance
title: Two modes in 2:1 internal resonance
source: "Nayfeh & Mook 1979, sec. 6.5"
parameters: [a1, a2]
equations:
  x: "-x + eps*a1*x*y"
  y: "-4*y + eps*a2*x^2"
expansion:
  x: "x1 + eps*x2"
  y: "y1 + eps*y2"
timescales: [T0, T1]
leading:
  x1: {oscillator: 1, amplitude: A}
  y1: {oscillator: 2, amplitude: B}
