# Test claims on the sliding-dimer spec (see duffing.claims.yaml for the convention).
spec: ../../../derivations/dimer_sliding.yaml
context:
  variables: [R, phi]
  complex: [D]
  constants: [kappa]
claims:
  - label: test:holds-correction
    kind: correction
    statement: "Y2 = 8*kappa3*abs(B)^2 - 4*kappa3/3*B^2*exp(I*T0) - 4*kappa3/3*conjugate(B)^2*exp(-I*T0)"
  - label: test:fails-correction
    kind: correction
    statement: "Y2 = 4*kappa3*abs(B)^2 - 4*kappa3/3*B^2*exp(I*T0) - 4*kappa3/3*conjugate(B)^2*exp(-I*T0)"

  - label: test:holds-rotor_rate
    kind: rotor_rate
    order: 4
    statement: "A0 = 1 - eps^2"
  - label: test:fails-rotor_rate
    kind: rotor_rate
    order: 4
    statement: "A0 = 1 - eps^2/2"

  - label: test:holds-change_of_variables-frame
    kind: change_of_variables
    where: ["B = exp(-I*T2/2)*D", "kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "diff(D,T2) = I*(1/2 - eta)*D + I*kappa*abs(D)^2*D + I*conjugate(D)/2"
  - label: test:fails-change_of_variables-frame
    kind: change_of_variables
    where: ["B = exp(-I*T2/2)*D", "kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "diff(D,T2) = I*(1/2 + eta)*D + I*kappa*abs(D)^2*D + I*conjugate(D)/2"
