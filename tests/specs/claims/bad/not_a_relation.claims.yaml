spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: identity
    statement: "delta1 + 1"
