# Inertia of order one on the diagonal: the same pair of oscillators as inertial_coupling, with
# masses 4 and 2 written into the equations as they come from a Lagrangian,
#   4 u'' + 4 u + eps*(8*mu*u' + alpha*u^3 + beta*v'') = 0,  2 v'' + 8 v + eps*gamma*u'' = 0,
# each acceleration on the right-hand side of its own equation (4 u'' = u'' + 3 u''). The
# engine divides by the mass matrix exactly: u'' = -u - eps*(2*mu*u' + alpha/4*u^3 + beta/4*v''),
# v'' = -4*v - eps*gamma/2*u'', frequencies 1 and 2, no coupling at order one. The first-order
# amplitude equations are then those of the damped Duffing oscillator with cubic alpha/4
# (Nayfeh 1981, secs. 6.1.3 and 6.2.1) and a free second oscillator:
#   dA/dT1 = -mu A + 3/8 I alpha A^2 conj(A),  dB/dT1 = 0.
name: order_one_inertia
title: Two oscillators with order-one masses, coupled through their accelerations
source: "Nayfeh 1981, secs. 6.1.3 and 6.2.1 (damped Duffing), with the masses written in"
parameters: [mu, alpha, beta, gamma]
equations:
  u: "-4*u - 3*diff(u,t,2) - eps*(8*mu*diff(u,t) + alpha*u^3 + beta*diff(v,t,2))"
  v: "-8*v - diff(v,t,2) - eps*gamma*diff(diff(u,t),t)"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
certify:
  parameters: {mu: 0.1, alpha: 1, beta: 0.5, gamma: 1}
  initial:
    u: {value: 1, rate: 0}
    v: {value: 0.5, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
