# A cubic coefficient of 1e-320: a subnormal double (the generated code printed 1/10^320 as
# 1.0/inf). Refused at the number (line 7).
name: duffing_tiny
title: Duffing with a tiny cubic
parameters: []
equations:
  u: "-u - eps*(1.0e-320)*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1, T2]
leading:
  u0: {oscillator: 1, amplitude: A}
