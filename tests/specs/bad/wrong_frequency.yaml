# Loads, but the leading frequency 2 does not solve the order-one equation u0'' + u0 = 0
# (its frequency is 1). The loader cannot see this; the engine must reject it.
name: parametric_duffing
parameters: [delta1]
equations:
  u: "-(1 + eps*delta1 - eps*cos(2*t))*u + u^3"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
timescales: [T0, T1]
leading:
  u0: {oscillator: 2, amplitude: A}
