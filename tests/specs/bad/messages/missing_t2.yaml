# A damped, forced oscillator with quadratic and cubic springs (Nayfeh & Mook 1979, sec. 4.1)
# carried to eps^2 with the time scales T0 and T1 only: the secular terms of order eps^2 need T2.
# The message named no time scale and printed the 300-character secular terms (issue 23); it
# names T2 and what to write.
name: missing_t2
parameters: [mu, alpha2, alpha3, k, sigma]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha2*u^2 - alpha3*u^3 + k*cos((1 + eps*sigma)*t))"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
