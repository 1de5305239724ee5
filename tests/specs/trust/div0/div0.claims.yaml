# derivations/parametric_duffing.claims.yaml's nodal point at phi = pi/2 with a one-character
# typo, A = R-exp(I*phi) for A = R*exp(I*phi): evaluating it divides by zero. A wrong claim
# fails, with the reason; the file goes on to the claim as printed (issue 21, N24: an internal
# error stopped the file).
spec: parametric_duffing.yaml
context:
  variables: [R, phi]
claims:
  - label: t:minus
    kind: fixed_point
    where: ["A = R-exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    system: [R, phi]
    type: node
  - label: t:plus
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    system: [R, phi]
    type: node
