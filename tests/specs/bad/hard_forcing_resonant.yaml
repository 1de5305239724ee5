# A forcing of order one at the natural frequency: its response would grow like t at the
# leading order, so no expansion holds; it must be weak (eps*K*cos(...), as forced_duffing.yaml).
name: hard_forcing_resonant
parameters: [mu, alpha, K, sigma]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + alpha*u^3) + K*cos((1 + eps*sigma)*t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
