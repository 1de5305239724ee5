# A mass that depends on the position: L = (1 + eps*u^2)*u'^2/2 - u^2/2 gives
#   (1 + eps*u^2) u'' + eps*u*u'^2 + u = 0,
# written with the acceleration on the right-hand side. The engine solves it exactly,
# u'' = -(u + eps*u*u'^2)/(1 + eps*u^2), and expands the quotient in eps. At first order
# (u0 = A e^{I T0} + c.c.: u0^2 u0'' + u0 u0'^2 has -2 A^2 conj(A) at the first harmonic)
#   dA/dT1 = -I A^2 conj(A),
# the frequency w = 1 - eps*a^2/4 of amplitude a = 2|A| (the softening of a growing inertia;
# derived here by hand, as the Duffing oscillator is in Nayfeh 1981, sec. 6.2.1). The second order is tested against the same system with
# the quotient expanded by hand to eps^2 (tests/test_accelerations.cpp).
name: nonlinear_inertia
title: An oscillator whose mass grows with its displacement
source: "the Lagrangian (1 + eps*u^2)*u'^2/2 - u^2/2; the first order by hand"
parameters: []
equations:
  u: "-u - eps*(u^2*diff(u,t,2) + u*diff(u,t)^2)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: 1, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
