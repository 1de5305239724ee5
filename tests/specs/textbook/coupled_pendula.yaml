# Two identical pendula joined by a spring of stiffness k, lightly damped (Nayfeh & Mook 1979,
# ch. 6, two-degree-of-freedom systems; the linear modes as in any mechanics text):
#   u'' + sin u + k (u - v) + 2 eps mu u' = 0,  v'' + sin v + k (v - u) + 2 eps mu v' = 0,
# with k = 8/9 here, so that the frequencies are rational (the symbolic-k twin is
# tests/specs/modes/coupled_pendula_symbolic.yaml).
#
# The answer by hand. The stiffness at rest is S = [[1+k, -k], [-k, 1+k]]: w^2 = 1, shape (1, 1)
# (in phase) and w^2 = 1 + 2k, shape (1, -1) (in opposition); with k = 8/9 the frequencies are 1
# and 5/3. With u = a + b, v = a - b and sin u = u - u^3/6 + ...,
#   a'' + a = (a^3 + 3 a b^2)/6 - 2 eps mu a',  b'' + w^2 b = (3 a^2 b + b^3)/6 - 2 eps mu b'.
# With a = sqrt(eps) (A e^{i T0} + cc) + ..., b = sqrt(eps) (B e^{i w T0} + cc) + ..., the terms
# of e^{i T0} and e^{i w T0} at eps^{3/2} vanish when
#   -2i (A' + mu A) + (3 A^2 conj(A) + 6 A B conj(B))/6 = 0,
#   -2i w (B' + mu B) + (6 A conj(A) B + 3 B^2 conj(B))/6 = 0,
# that is dA/dT1 = -mu A - i/4 A^2 conj(A) - i/2 A B conj(B),
#         dB/dT1 = -mu B - i/(2w) A conj(A) B - i/(4w) B^2 conj(B)   (w = 5/3: -3i/10, -3i/20).
# No internal resonance: the symmetry u <-> v (a -> a, b -> -b) keeps the A equation even and
# the B equation odd in b, and 1 and 5/3 make no other resonant combination at this order.
name: coupled_pendula
title: Two pendula coupled by a spring (normal modes)
source: "Nayfeh & Mook 1979, ch. 6"
parameters: [mu]
equations:
  u: "-sin(u) - 8/9*(u - v) - 2*eps*mu*diff(u,t)"
  v: "-sin(v) - 8/9*(v - u) - 2*eps*mu*diff(v,t)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
  v: "sqrt(eps)*(v0 + eps*v1)"
timescales: [T0, T1]
leading: {modes: [A, B]}
certify:
  parameters: {mu: 0.1}
  # |A| = 1/2, |B| = 3/10 at t = 0: etaA = (u + v)/2, etaB = (u - v)/2.
  initial:
    u: {value: "2*sqrt(eps)*0.8", rate: 0}
    v: {value: "2*sqrt(eps)*0.2", rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 2
