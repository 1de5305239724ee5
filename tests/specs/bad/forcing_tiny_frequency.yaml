# A forcing frequency of 1e-30: the base frequency (the gcd of the frequencies) is so small that
# u0's harmonic number overflowed CLN ("internal error: Not a 32-bit integer", issue 13's
# F_forcing_tiny_frequency_internal_error). Exit 2 at the leading entry of u0 (line 12).
name: forced_duffing
parameters: [mu, alpha, k, sigma]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos((1e-30 + eps*sigma)*t))"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
