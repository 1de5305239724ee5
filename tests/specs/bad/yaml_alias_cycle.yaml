# An alias inside the list its own anchor names: yaml-cpp builds a list that contains itself,
# and the loader's walk over it recursed until the stack overflowed (SIGSEGV, exit 139).
# Found by scripts/fuzz.
name: cycle
equations:
  u: "-u"
expansion:
  u: "eps*u1"
timescales: [T0, T1]
leading:
  u1: {oscillator: 1, amplitude: A}
l: &a [x, *a]
