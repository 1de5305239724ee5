# eps^(2^64+1): derive accepted it (beyond every order), codegen overflowed the stack of GiNaC's
# C printer (SIGSEGV, issue 13's F_codegen_huge_exponent_segv). Refused at its column, exit 2.
name: huge_exponent
equations:
  u: "-u - eps*u^3 - eps^18446744073709551617*u"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
