spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:one
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*"
