# Sliding dimer (the paper, sec:sliding, eq:eqmvyanhaadim in tau = V0 t, eps^2 = 1/V0^2):
#   x'' = -eps^2 sin x cos y,
#   y'' = -(1/4 - eta eps^2) y + kappa3 y^2 - kappa4 y^3 - eps^2 cos x sin y,
# x = X0 + eps X1 + eps^2 X2 with X0 = A0 T0 sliding at initial rate 1,
# y = eps Y1 + eps^2 Y2 + eps^3 Y3, time scales T0, T1, T2.
# Known answer (eq:formenormaleB): dB/dT1 = 0 and
#   dB/dT2 = -i eta B + i kappa |B|^2 B + i conj(B) exp(-i T2)/2,
#   kappa = 3 kappa4 - 40 kappa3^2/3, A0 = 1 - eps^2; tongue 0 < eta < 1.
name: dimer_sliding
title: Dimer sliding on a periodic potential
source: "the paper, eq:eqmvyanhaadim"
time: tau
small: eps
parameters: [eta, kappa3, kappa4]
equations:
  x: "-eps^2*sin(x)*cos(y)"
  y: "-(1/4 - eta*eps^2)*y + kappa3*y^2 - kappa4*y^3 - eps^2*cos(x)*sin(y)"
expansion:
  x: "X0 + eps*X1 + eps^2*X2"
  y: "eps*Y1 + eps^2*Y2 + eps^3*Y3"
timescales: [T0, T1, T2]
leading:
  X0: {rotor: A0, initial: {value: 0, rate: 1}}
  Y1: {oscillator: 1/2, amplitude: B}
analysis:
  tongue: {parameter: eta}
certify:
  parameters: {eta: 0.5, kappa3: 0, kappa4: "1/3"}
  initial:
    x: {value: 0, rate: 1}
    y: {value: "0.01*eps", rate: 0}
  eps: [0.2, 0.1, 0.05]
  horizon: 60
