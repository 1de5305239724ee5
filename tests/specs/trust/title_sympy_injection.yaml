# A two-line title: the second line is Python, Maple and Mathematica code (each would write
# PWNED_export) unless every line of the title is a comment; the Mathematica comment is also
# closed early by the `*)` inside.
name: van_der_pol
title: |-
  Van der Pol oscillator *) Run["echo injected > PWNED_export"]; (* x
  import os; os.system("echo injected > PWNED_export"); system("echo injected > PWNED_export");
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
