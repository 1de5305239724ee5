# Two oscillators coupled at order one through their inertia only, taken through normal modes:
#   u'' + b v'' + k1 u + eps (2 mu u' + u^3) = 0,   v'' + b u'' + k2 v + 2 eps mu v' = 0,
# with b = 1/5, k1 = 5/3, k2 = 5/2, so that the modal frequencies are rational (the engine's
# oscillators need them until symbolic frequencies are merged). The method is that of any
# vibrations text for a mass matrix M and stiffness K (Meirovitch, Elements of Vibration
# Analysis, ch. 4; Nayfeh & Mook 1979, ch. 6 for the multiple scales of the modal equations).
#
# The answer by hand. det(K - W M) = (5/3 - W)(5/2 - W) - W^2/25 = 0 at W = 25/16 and 25/9:
# w = 5/4, shape (1, 1/3), and w = 5/3, shape (1, -2); they are M-orthogonal, not orthogonal.
# With q = Phi eta the modal masses are m_A = 56/45 and m_B = 21/5, the modal dampings
# phi^T (2 mu I) phi = 20/9 mu and 10 mu, and eta_j'' + w_j^2 eta_j = -eps/m_j phi_j^T f with
# f = (2 mu u' + u^3, 2 mu v') and u = etaA + etaB (both shapes start with 1). 3:4 makes no
# internal resonance with a cubic, so the terms of e^{i w T0} at eps give
#   dA/dT1 = -25/28 mu A + 27/28 I A^2 conj(A) + 27/14 I A B conj(B),
#   dB/dT1 = -25/21 mu B + 3/14 I B^2 conj(B) + 3/7 I A conj(A) B.
name: modal_inertia
title: Two oscillators coupled by their inertia at order one (normal modes)
source: "Meirovitch, Elements of Vibration Analysis, ch. 4 (modes of M q'' + K q = 0); Nayfeh & Mook 1979, ch. 6"
parameters: [mu]
equations:
  u: "-5/3*u - 1/5*diff(v,t,2) - eps*(2*mu*diff(u,t) + u^3)"
  v: "-5/2*v - 1/5*diff(u,t,2) - 2*eps*mu*diff(v,t)"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading: {modes: [A, B]}
certify:
  parameters: {mu: 0.1}
  # etaA = (6 u + 3 v)/7 = 0.771, etaB = (u - 3 v)/7 = 0.229 at t = 0 (Phi^-1).
  initial:
    u: {value: 1, rate: 0}
    v: {value: -0.2, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 2
