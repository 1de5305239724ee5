# The parametrically forced Duffing oscillator of derivations/parametric_duffing.yaml with a
# weak damping 2*eps*mu*u', so that its slow flow is not reversible: time reversal (which turns
# the decay -mu into growth) is then no longer the same equation as complex conjugation.
#   u'' + 2 eps mu u' + [1 + eps delta1 - eps cos(2t)] u - u^3 = 0,  u = sqrt(eps)(u0 + eps u1).
# Expected: 2 i dA/dT1 = -2 i mu A - delta1 A + conj(A)/2 + 3 |A|^2 A.
name: damped_parametric_duffing
title: Damped parametrically forced Duffing oscillator
time: t
small: eps
parameters: [mu, delta1]
equations:
  u: "-2*eps*mu*diff(u,t) - (1 + eps*delta1 - eps*cos(2*t))*u + u^3"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
