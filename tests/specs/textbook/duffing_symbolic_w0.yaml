# Damped Duffing oscillator with a symbolic natural frequency w0 (Nayfeh & Mook 1979, sec. 4.1,
# in our own scaling):  u'' + w0^2 u = -eps (2 mu u' + alpha u^3).
# By hand: u0 = A exp(I w0 T0) + c.c.; at order eps,
#   D0^2 u1 + w0^2 u1 = -2 D0 D1 u0 - 2 mu D0 u0 - alpha u0^3,
# whose part in exp(I w0 T0) is -2 I w0 (A' + mu A) - 3 alpha A^2 conj(A) (u0^3 gives 3 A^2 conj(A)
# there and A^3 at exp(3 I w0 T0), non-resonant since 3 w0 = w0 nowhere for w0 > 0). The known
# answer is therefore 2 I w0 (A' + mu A) + 3 alpha A^2 conj(A) = 0; w0 = 1 is sec. 4.1's.
name: duffing_symbolic_w0
title: Damped Duffing oscillator, symbolic natural frequency
source: "Nayfeh & Mook 1979, sec. 4.1 (natural frequency w0)"
parameters: [w0, mu, alpha]
equations:
  u: "-w0^2*u - eps*(2*mu*diff(u,t) + alpha*u^3)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: w0, amplitude: A}
certify:
  parameters: {w0: 1.5, mu: 0.2, alpha: 1}
  initial:
    u: {value: 1, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 3
