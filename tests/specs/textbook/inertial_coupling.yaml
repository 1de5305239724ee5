# Two oscillators, of frequencies 1 and 2, coupled through their accelerations at order eps
# (inertial coupling: a mass matrix M = [[1, eps*beta], [eps*gamma, 1]]), the first with a
# cubic stiffness:
#   u'' + u + eps*(alpha*u^3 + beta*v'') = 0,  v'' + 4*v + eps*gamma*u'' = 0.
# The coupling is not resonant (1 and 2 are not in 1:1 nor, for these terms, in 1:2 internal
# resonance: u^3 makes no harmonic 2), so it first shows at eps^2, as the frequency shifts of
# the linear normal modes: det(K - w^2 M) = (1 - w^2)(4 - w^2) - eps^2*beta*gamma*w^4 = 0 gives
# w = 1 - eps^2*beta*gamma/6 and w = 2 + 4/3*eps^2*beta*gamma. With the free Duffing
# oscillator's known terms (Nayfeh 1981, sec. 6.2.1) the amplitude equations are then
#   dA/dT1 = 3/2 I alpha A^2 conj(A),
#   dA/dT2 = -15/16 I alpha^2 A^3 conj(A)^2 - I beta gamma/6 A,
#   dB/dT1 = 0,  dB/dT2 = 4/3 I beta gamma B
# (the cubic and the coupling do not meet at eps^2: u1's harmonic 2 times u0^2 makes no
# harmonic 1).
name: inertial_coupling
title: Two oscillators coupled through their accelerations
source: "the normal-mode frequencies of M and K; the Duffing terms: Nayfeh 1981, sec. 6.2.1"
parameters: [alpha, beta, gamma]
equations:
  u: "-u - eps*(alpha*u^3 + beta*diff(v,t,2))"
  v: "-4*v - eps*gamma*diff(u,t,2)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
  v: "v0 + eps*v1 + eps^2*v2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
certify:
  parameters: {alpha: 1, beta: 0.5, gamma: 1}
  initial:
    u: {value: 1, rate: 0}
    v: {value: 0.5, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
