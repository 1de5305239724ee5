# u^-1e308: simulate crashed (SIGSEGV) printing it as C, derive printed a 300-digit number without
# a line (issue 13's F_simulate_huge_exponent_segv). Refused at its column, exit 2.
name: hugeexp
equations:
  u: "-u - eps*u^-1e308"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
