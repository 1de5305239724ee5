# A title that tries to leave the generated C++: its first line ends in a backslash (which
# would splice the next line into a // comment), its second closes a string literal, the rest
# is C++ that writes PWNED_title where it runs. The title must reach the code as text only.
name: van_der_pol_t
title: |-
  Van der Pol oscillator\
  ", //
  #ifndef SECULAR_INJ
  #define SECULAR_INJ
  #include <cstdlib>
  static int secular_injected_ = std::system("echo injected > PWNED_title");
  #endif
  //
parameters: []
equations:
  u: "-u + eps*(1 - u^2)*diff(u,t)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
certify:
  parameters: {}
  initial:
    u: {value: 0.4, rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 6
