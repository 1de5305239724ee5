spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:amplitudeparametric
    kind: amplitude_equaton
    statement: "2*I*diff(A,T1) = -delta1*A"
