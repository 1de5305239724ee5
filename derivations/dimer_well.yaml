# Dimer trapped in a periodic potential, soft bond (the paper, sec:well, eq:FuscoExact):
#   x'' = -sin x cos y,  y'' = -2 K y - cos x sin y,  K = eps^2 Kt,
# x the centre of mass, y the relative motion; x = eps X1 + eps^3 X3, y alike,
# time scales T0, T2 (eq:defechmul).
# Known answer (eq:Amplitude):
#   2 i dA/dT2 = |A|^2 A/2 + |B|^2 A + B^2 conj(A)/2,
#   2 i dB/dT2 = -2 Kt B + |B|^2 B/2 + |A|^2 B + A^2 conj(B)/2;
# (A0, 0) is parametrically unstable for 0 < Kt < a0^2/2.
name: dimer_well
title: Dimer in a well of a periodic potential
source: "the paper, eq:FuscoExact"
time: t
small: eps
parameters: [Kt]
equations:
  x: "-sin(x)*cos(y)"
  y: "-2*eps^2*Kt*y - cos(x)*sin(y)"
expansion:
  x: "eps*X1 + eps^3*X3"
  y: "eps*Y1 + eps^3*Y3"
timescales: [T0, T2]
leading:
  X1: {oscillator: 1, amplitude: A}
  Y1: {oscillator: 1, amplitude: B}
analysis:
  tongue: {parameter: Kt, about: {B: 0}}
certify:
  parameters: {Kt: 0.158}
  initial:
    x: {value: 0, rate: "2*eps*sqrt(1 - 0.48)"}
    y: {value: 0, rate: "2*eps*sqrt(0.48)"}
  eps: [0.224, 0.16, 0.112]
  horizon: 20
