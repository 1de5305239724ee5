# A power beyond 10000 in a claim: refused at its line (6), exit 2, before the verifier expands it.
spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:big
    kind: identity
    statement: "(1 + delta1)^1000000000 = 1"
