# Free oscillator with quadratic and cubic nonlinearities, at frequency w0 = 2
# (Nayfeh & Mook 1979, Nonlinear Oscillations, free oscillations of systems with
# quadratic and cubic nonlinearities, by the method of multiple scales):
#   u'' + w0^2 u + alpha2 u^2 + alpha3 u^3 = 0,  u = eps u1 + eps^2 u2 + eps^3 u3.
# Known answer: dA/dT1 = 0 and 2 I w0 dA/dT2 + (9 alpha3 w0^2 - 10 alpha2^2)/(3 w0^2) A^2 conj(A) = 0;
# the quadratic term only enters through u2 fed back at third order.
name: quadratic_cubic
title: Quadratic and cubic nonlinearities
source: "Nayfeh & Mook 1979, quadratic and cubic nonlinearities"
parameters: [alpha2, alpha3]
equations:
  u: "-4*u - alpha2*u^2 - alpha3*u^3"
expansion:
  u: "eps*u1 + eps^2*u2 + eps^3*u3"
timescales: [T0, T1, T2]
leading:
  u1: {oscillator: 2, amplitude: A}
