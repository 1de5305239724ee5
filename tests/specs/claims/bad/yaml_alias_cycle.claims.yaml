# An alias inside the map its own anchor names: a claim that contains itself, which the
# loader's walk recursed into until the stack overflowed (SIGSEGV; found by scripts/fuzz).
spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - &c {label: "eq:x", kind: identity, statement: "x = x", self: *c}
