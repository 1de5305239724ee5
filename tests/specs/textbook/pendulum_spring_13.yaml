# A pendulum coupled by a spring of stiffness k = 4 to a linear oscillator of the same frequency
# (Nayfeh & Mook 1979, ch. 6, internal resonance of a system with cubic nonlinearities):
#   u'' + sin u + k (u - v) + 2 eps mu u' = 0,  v'' + v + k (v - u) + 2 eps mu v' = 0.
# The modes are those of coupled_pendula.yaml: w = 1, shape (1, 1); w = sqrt(1 + 2k) = 3, shape
# (1, -1): a 1:3 internal resonance. Only u is nonlinear, so the symmetry that hides it for two
# pendula is broken. With u = a + b, v = a - b, the modal equations get half of u's cubic term:
#   a'' + a = (a + b)^3/12 - 2 eps mu a',  b'' + 9 b = (a + b)^3/12 - 2 eps mu b'.
# In (a + b)^3 = a^3 + 3 a^2 b + 3 a b^2 + b^3, with a0 = A e^{i T0} + cc, b0 = B e^{3 i T0} + cc,
# the harmonic e^{i T0} has 3 A^2 conj(A) + 3 conj(A)^2 B + 6 A B conj(B) and e^{3 i T0} has
# A^3 + 6 A conj(A) B + 3 B^2 conj(B); the solvability conditions are
#   -2i (A' + mu A) + (A^2 conj(A) + conj(A)^2 B + 2 A B conj(B))/4 = 0,
#   -6i (B' + mu B) + (A^3 + 6 A conj(A) B + 3 B^2 conj(B))/12 = 0,
# i.e. dA/dT1 = -mu A - i/8 (A^2 conj(A) + conj(A)^2 B + 2 A B conj(B)),
#      dB/dT1 = -mu B - i/72 (A^3 + 6 A conj(A) B + 3 B^2 conj(B));
# conj(A)^2 B and A^3 are the resonant coupling of the 1:3 internal resonance.
name: pendulum_spring_13
title: Pendulum and spring in 1:3 internal resonance (normal modes)
source: "Nayfeh & Mook 1979, ch. 6"
parameters: [mu]
equations:
  u: "-sin(u) - 4*(u - v) - 2*eps*mu*diff(u,t)"
  v: "-v - 4*(v - u) - 2*eps*mu*diff(v,t)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
  v: "sqrt(eps)*(v0 + eps*v1)"
timescales: [T0, T1]
leading: {modes: [A, B]}
certify:
  parameters: {mu: 0.05}
  initial:
    u: {value: "2*sqrt(eps)*0.9", rate: 0}
    v: {value: "2*sqrt(eps)*0.5", rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 2
