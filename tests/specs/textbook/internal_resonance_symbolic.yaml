# The 2:1 internal resonance of Nayfeh & Mook 1979, sec. 6.5, with a symbolic frequency w and
# the resonance written as a detuning in the equations (w2 = 2 w + eps sigma):
#   x'' + w^2 x = eps a1 x y,  y'' + (2 w + eps sigma)^2 y = eps a2 x^2.
# By hand: x1 = A exp(I w T0) + c.c., y1 = B exp(2 I w T0) + c.c.; at order eps the stiffness
# gives -4 w sigma y1 in y's equation, and the parts in exp(I w T0) and exp(2 I w T0) give
#   2 I w A' = a1 conj(A) B,  4 I w B' = -4 w sigma B + a2 A^2.
name: internal_resonance_symbolic
title: Two modes in 2:1 internal resonance, symbolic frequency, detuned
source: "Nayfeh & Mook 1979, sec. 6.5 (frequency w, detuning sigma)"
parameters: [w, sigma, a1, a2]
equations:
  x: "-w^2*x + eps*a1*x*y"
  y: "-(2*w + eps*sigma)^2*y + eps*a2*x^2"
expansion:
  x: "x1 + eps*x2"
  y: "y1 + eps*y2"
timescales: [T0, T1]
leading:
  x1: {oscillator: w, amplitude: A}
  y1: {oscillator: 2*w, amplitude: B}
