# A damping 2*eps*sqrt(mu)*u': parameters are real of either sign, so sqrt(mu) is not real for
# every value; refused at the equation's line (exit 2), not an internal error of the engine's
# conjugate-symmetry check (issue 21, N19).
name: damped_linear
title: Weakly damped linear oscillator, damping sqrt(mu)
parameters: [mu]
equations:
  u: "-u - 2*eps*sqrt(mu)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
