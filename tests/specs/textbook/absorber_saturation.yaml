# An autoparametric absorber: a forced mode y (frequency 2) coupled quadratically to an absorber
# mode x (frequency 1) in 2:1 internal resonance, as in Nayfeh & Mook 1979, sec. 6.5 (the
# saturation phenomenon), with damping and forcing of the second mode:
#   x'' + x = eps (-2 mu1 x' + a1 x y),  y'' + 4 y = eps (-2 mu2 y' + a2 x^2 + F cos((2 + eps sigma) t)).
# Known answer (worked by hand as in N&M):
#   2i dA/dT1 = -2i mu1 A + a1 conj(A) B,  4i dB/dT1 = -4i mu2 B + a2 A^2 + F/2 exp(i sigma T1).
# The semi-trivial state (x = 0, an invariant subspace of the full equations) has 2|B| = F/(4
# sqrt(sigma^2 + mu2^2)); it is unstable past the threshold 2|B| = 2 sqrt(sigma^2 + 4 mu1^2)/a1,
# beyond which y saturates at that amplitude and the energy goes into x.
name: absorber_saturation
title: Autoparametric absorber, saturation of the forced mode
source: "after Nayfeh & Mook 1979, sec. 6.5"
parameters: [mu1, mu2, a1, a2, F, sigma]
equations:
  x: "-x + eps*(-2*mu1*diff(x,t) + a1*x*y)"
  y: "-4*y + eps*(-2*mu2*diff(y,t) + a2*x^2 + F*cos((2 + eps*sigma)*t))"
expansion:
  x: "x1 + eps*x2"
  y: "y1 + eps*y2"
timescales: [T0, T1]
leading:
  x1: {oscillator: 1, amplitude: A}
  y1: {oscillator: 2, amplitude: B}
certify:
  parameters: {mu1: 0.1, mu2: 0.1, a1: 1, a2: 1, F: 1, sigma: 0.2}
  initial:
    x: {value: 0, rate: 0}
    y: {value: 0, rate: 0}
  eps: [0.05, 0.025]
  horizon: 100
