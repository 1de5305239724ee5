spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: identity
    statement: "delta1 = delta1"
    ranges: {delta1: [1, 0]}
