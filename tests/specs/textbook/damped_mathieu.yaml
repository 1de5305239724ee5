# Damped Mathieu equation (Nayfeh & Mook 1979, sec. 5.4.2):
#   u'' + 2 eps mu u' + (1 + eps delta1 - eps F cos 2t) u = 0.
# Known answer: 2i dA/dT1 = -2i mu A - delta1 A + F conj(A)/2; the trivial state is unstable
# where delta1^2 < F^2/4 - 4 mu^2 (the tongue closes for mu > F/4).
name: damped_mathieu
title: Damped Mathieu equation
source: "Nayfeh & Mook 1979, sec. 5.4.2"
parameters: [mu, delta1, F]
equations:
  u: "-2*eps*mu*diff(u,t) - (1 + eps*delta1 - eps*F*cos(2*t))*u"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
analysis:
  tongue: {parameter: delta1}
