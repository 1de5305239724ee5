spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: tongue
    statement: "-1/2 < delta1 < 1/2"
  - label: eq:one
    kind: tongue
    statement: "-1/2 < delta1 < 1/2"
