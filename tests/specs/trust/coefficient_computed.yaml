# A coefficient of 10^(-320) computed by the engine, not written as a number: the generated
# code cannot hold it; codegen says so (exit 3) rather than printing 1.0/inf.
name: duffing_computed
title: Duffing with a computed tiny cubic
parameters: []
equations:
  u: "-u - eps*10^(-100)*10^(-100)*10^(-100)*10^(-20)*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
