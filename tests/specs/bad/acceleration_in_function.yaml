# An acceleration inside a function is not linear in the accelerations.
name: acceleration_in_function
parameters: []
equations:
  u: "-u"
  v: "-4*v + eps*u*sin(diff(v,t,2))"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
