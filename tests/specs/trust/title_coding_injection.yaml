# A one-line title that declares the Python file's encoding (PEP 263 reads the first two
# lines): as UTF-7, "+AAo-" is a line end and the rest of the title Python code (it would
# write PWNED_coding).
name: van_der_pol
title: 'Van der Pol, coding: utf-7 +AAo-import os; os.system("echo injected > PWNED_coding")'
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
