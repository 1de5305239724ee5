spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: value
    where: ["J = 1"]
    statement: "J = about 3"
