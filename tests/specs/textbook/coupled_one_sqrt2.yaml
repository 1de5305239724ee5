# Two oscillators of frequencies 1 and sqrt(2) with cubic coupling, not in internal resonance
# (the cross-Kerr case of Nayfeh & Mook 1979, ch. 6, with incommensurate frequencies):
#   x'' + x   = -eps x (alpha x^2 + beta y^2),
#   y'' + 2 y = -eps y (gamma y^2 + beta x^2).
# By hand: x0 = A exp(I T0) + c.c., y0 = B exp(I sqrt(2) T0) + c.c. At order eps the part of
# x x0^2... in exp(I T0) is 3 alpha A^2 conj(A) + 2 beta A B conj(B) (x0 y0^2 has 2 A B conj(B)
# there; its other harmonics, 2 sqrt(2) +- 1, are not 1: 1 and sqrt(2) are independent over the
# integers), and symmetrically for y, so that
#   2 I A' = -3 alpha A^2 conj(A) - 2 beta A B conj(B),
#   2 I sqrt(2) B' = -3 gamma B^2 conj(B) - 2 beta A conj(A) B.
name: coupled_one_sqrt2
title: Two oscillators of frequencies 1 and sqrt(2), cubic coupling
source: "Nayfeh & Mook 1979, ch. 6 (non-resonant cubic coupling)"
parameters: [alpha, beta, gamma]
equations:
  x: "-x - eps*x*(alpha*x^2 + beta*y^2)"
  y: "-2*y - eps*y*(gamma*y^2 + beta*x^2)"
expansion:
  x: "x0 + eps*x1"
  y: "y0 + eps*y1"
timescales: [T0, T1]
leading:
  x0: {oscillator: 1, amplitude: A}
  y0: {oscillator: sqrt(2), amplitude: B}
certify:
  parameters: {alpha: 1, beta: 0.5, gamma: 1}
  initial:
    x: {value: 1, rate: 0}
    y: {value: 0.5, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
