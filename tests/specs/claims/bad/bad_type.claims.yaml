spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: fixed_point
    point: ["R = 1"]
    type: nodal
