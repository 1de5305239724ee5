spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: amplitudeparametric
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A"
