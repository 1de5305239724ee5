# The damped Mathieu equation pumped at 2.1, 0.1 from its principal parametric resonance at 2
# (Nayfeh & Mook 1979, sec. 5.7), the detuning written as a number: the warning says to write
# cos((2 + eps*sigma)*t), the resonant form of this spec (not 1 + eps*sigma).
name: unscaled_parametric_detuning
parameters: [mu]
equations:
  u: "-(1 + 2*eps*cos(2.1*t))*u - 2*eps*mu*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
