# The right-hand side must be linear in the accelerations (the engine solves M*a = F).
name: acceleration_squared
parameters: [beta]
equations:
  u: "-u - eps*beta*diff(v,t,2)^2"
  v: "-4*v"
expansion:
  u: "u0 + eps*u1"
  v: "v0 + eps*v1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
  v0: {oscillator: 2, amplitude: B}
