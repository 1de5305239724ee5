# Duffing with its cubic written u^3*2^-1*mu: the unary minus after ^ takes only the 1
# (mu*u^3/2, as SymPy, Mathematica and Maple read it). GiNaC's own parser read 2^(-mu).
# tests/test_trust_equiv.cpp derives it and caret_minus_reference.yaml, and compares.
name: duffing_half
parameters: [mu]
equations:
  u: "-u - eps*u^3*2^-1*mu"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
