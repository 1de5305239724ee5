# Van der Pol with a damping (1 - u^6): dR/dT1 = R*mu/2 (1 - c R^6), a binomial, whose
# positive root is the limit cycle (issue 21: N21 dropped it silently; N23, u^100, took 24 GB in
# the fixed points' factoring of degree-101 polynomials).
name: vdp_u6
parameters: [mu]
equations:
  u: "-u + eps*mu*(1 - u^6)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
