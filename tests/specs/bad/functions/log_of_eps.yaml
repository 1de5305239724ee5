# log of the small parameter itself: no expansion in powers of eps; exit 2.
name: log_of_eps
parameters: []
equations:
  u: "-u - eps*u*log(eps)"
expansion:
  u: "eps*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
