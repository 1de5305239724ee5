# A function called without its argument: GiNaC's parser read cos ( ) as a call with none,
# whose evaluation dereferenced it (SIGSEGV, exit 139, in secular verify; found by scripts/fuzz).
spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: "eq:x"
    kind: identity
    statement: "U = 2*(1 - cos(x)*cos ( ) + y)"
