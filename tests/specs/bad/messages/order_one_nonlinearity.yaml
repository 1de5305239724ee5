# The Duffing oscillator with its cubic spring at order one (no eps in front of u^3) and the
# expansion u = u0 + eps*u1: the order-one equation is not the linear oscillator of `leading`.
# The message said, at the line of `leading`, that "the linear operator acting on u0 is not
# d^2/dT0^2 + 1" and that "u0'' + (1)*u0 = 0" (issue 23); it names the term, at its equation,
# and says to scale it by eps.
name: order_one_nonlinearity
parameters: [mu]
equations:
  u: "-u - 2*eps*mu*diff(u,t) - u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
