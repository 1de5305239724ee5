# The forced Duffing oscillator with its forcing frequency a free parameter Omega (no eps): the
# correction has the divisor 1 - Omega^2, zero at the primary resonance Omega = 1, where the
# derivation silently fails. The warning says so and gives the form for that resonance.
name: unscaled_frequency_parameter
parameters: [mu, alpha, k, Omega]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos(Omega*t))"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
