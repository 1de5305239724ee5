spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: amplitude_equation
    statement: {a: [1, 2}
