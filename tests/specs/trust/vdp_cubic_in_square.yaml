# A damping (1 - u^2 - u^6): dR/dT1 = R*mu/2 (1 - a R^2 - b R^6), a cubic in R^2 that the
# solver does not solve: the limit cycle is reported unsolved, with its equation (issue 21, N21).
name: vdp_cubic_in_square
parameters: [mu]
equations:
  u: "-u + eps*mu*(1 - u^2 - u^6)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
