# The paper's parametrically forced Duffing oscillator (eq:pendulum) carried to third
# order beyond the leading one (benchmark): u = sqrt(eps)(u0 + eps u1 + eps^2 u2 + eps^3 u3).
name: parametric_duffing_third_order
title: Parametrically forced Duffing oscillator, third order
source: "the paper, eq:pendulum"
parameters: [delta1]
equations:
  u: "-(1 + eps*delta1 - eps*cos(2*t))*u + u^3"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1 + eps^2*u2 + eps^3*u3)"
timescales: [T0, T1, T2, T3]
leading:
  u0: {oscillator: 1, amplitude: A}
