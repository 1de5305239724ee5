# The free Duffing oscillator carried to eps^2 with time scales [T0, T1]: the secular terms of
# order eps^2 have no T2 to absorb them. Exit 2 at the equation (line 6); the message had no line
# (issue 13's expansion_error_no_line).
name: duffing_second_order
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1 + eps^2*u2"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
