# A denominator that is identically zero; exit 2.
name: quotient_of_zero
parameters: []
equations:
  u: "-u - eps*u/(u - u)"
expansion:
  u: "eps*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
