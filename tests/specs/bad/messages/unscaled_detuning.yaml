# The forced Duffing oscillator with its forcing at 1.1, a detuning of 0.1 from the primary
# resonance written as a number (no eps): the expansion treats it as non-resonant (the divisor
# 1 - 1.21) and the derivation went through without a word (issue 23). A warning names the
# resonance and the form the method expects, cos((1 + eps*sigma)*t).
name: unscaled_detuning
parameters: [mu, alpha, k]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos(1.1*t))"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
