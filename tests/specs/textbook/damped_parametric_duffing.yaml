# Damped, parametrically excited Duffing oscillator: the damped Mathieu equation of
# Nayfeh & Mook 1979, sec. 5.4.2, with a hardening cubic term (their ch. 5 treats the
# parametrically excited Duffing equation the same way):
#   u'' + 2 eps mu u' + (1 + eps delta1 - eps F cos 2t) u + eps alpha u^3 = 0,  u = u0 + eps u1.
# Known answer (worked by hand, as for the damped Mathieu equation):
#   2i dA/dT1 = -2i mu A - delta1 A + F conj(A)/2 - 3 alpha |A|^2 A.
# The trivial state is unstable inside the tongue delta1^2 < F^2/4 - 4 mu^2. With A = a/2 e^{i b},
# the non-trivial fixed points satisfy (3/4) alpha a^2 = -delta1 +- sqrt(F^2/4 - 4 mu^2): inside
# the tongue only the + branch exists (stable); below it (delta1 < -sqrt(...)) both, the - one
# unstable, with the stable trivial state beside them.
name: damped_parametric_duffing
title: Damped parametrically excited Duffing oscillator
source: "Nayfeh & Mook 1979, sec. 5.4.2 with a cubic term"
parameters: [mu, delta1, F, alpha]
equations:
  u: "-2*eps*mu*diff(u,t) - (1 + eps*delta1 - eps*F*cos(2*t))*u - eps*alpha*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
analysis:
  tongue: {parameter: delta1}
certify:
  parameters: {mu: 0.1, delta1: 0, F: 1, alpha: 1}
  initial:
    u: {value: 0, rate: 0}
  eps: [0.05, 0.025]
  horizon: 100
