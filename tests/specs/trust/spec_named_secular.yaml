# A spec named as the tool's own namespace, with the small parameter named as a keyword.
name: secular
title: Damped linear oscillator
small: decltype
parameters: [mu]
equations:
  u: "-u - 2*decltype*mu*diff(u,t)"
expansion:
  u: "u0 + decltype*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
