# A claim written with a^-b*c (delta1/eps^-1*u^3, the fuzzer's K4/V0^-1*y^3): read as
# delta1*eps*u^3, it is a wrong equation of motion and fails. The same with the exponent
# GiNaC's parser made of it, delta1/eps^(-u^3), stated explicitly: its display overflowed the
# stack in collect_common_factors (SIGSEGV); it fails too.
spec: ../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:t
    kind: equations_of_motion
    statement: "diff(u,t,2) = delta1/eps^-1*u^3"
  - label: eq:t#symbolic-exponent
    kind: equations_of_motion
    statement: "diff(u,t,2) = delta1/eps^(-u^3)"
