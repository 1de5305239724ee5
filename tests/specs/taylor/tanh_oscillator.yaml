# u'' + u + tanh(u)^3 / (1 + u^2) = eps k cos(t) sqrt(1 + u'^2), u of order sqrt(eps): a test of the generated
# Taylor recurrences (docs/taylor.md) on tanh, a quotient, a square root and a forcing together,
# against dop853 (tests/test_taylor.cpp). Not a textbook system: no certify verdict is claimed.
name: tanh_oscillator
title: An oscillator exercising tanh, a quotient and a square root
parameters: [k]
equations:
  u: "-u - tanh(u)^3/(1 + u^2) + eps*k*cos(t)*sqrt(1 + diff(u,t)^2)*u"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {k: 0.1}
  initial:
    u: {value: "0.8*sqrt(eps)", rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
