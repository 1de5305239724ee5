# Claims of the paper about the sliding dimer (sec:sliding), written as printed. The
# verdicts are computed by `secular verify`. Format: docs/claims.md.
spec: dimer_sliding.yaml
paper: "Maddi, Coste, Saint Jean, Parametric resonance in a conservative system of coupled nonlinear oscillators"
context:
  variables: [R, phi]
  complex: [D]
  constants: [kappa, K2, Ht, Y1, xs]
  ranges:
    eta: [0.1, 0.9]
claims:
  - label: eq:slidingYsolu0
    kind: correction
    statement: "X0 = A0*T0"

  - label: eq:ordre1X
    kind: amplitude_equation
    statement: "diff(A0,T1) = 0"

  - label: eq:ordre1X#X1
    kind: correction
    statement: "X1 = 0"

  - label: eq:dimereO1
    kind: correction
    statement: "Y1 = B*exp(I*T0/2) + conjugate(B)*exp(-I*T0/2)"

  - label: eq:dimereO2
    kind: amplitude_equation
    statement: "diff(A0,T2) = 0"

  - label: eq:dimereO2solu
    kind: correction
    statement:
      - "X0 = A0*T0"
      - "X2 = 1/A0^2*sin(A0*T0)"

  - label: eq:dimereO2Y
    kind: amplitude_equation
    statement: "diff(B,T1) = 0"

  - label: eq:dimereO2Ysolu
    kind: correction
    statement: "Y2 = 8*kappa3*abs(B)^2 - 4*kappa3/3*B^2*exp(I*T0) - 4*kappa3/3*conjugate(B)^2*exp(-I*T0)"

  - label: eq:dimereO3
    kind: amplitude_equation
    note: "The secular bracket set to zero, with A0 = 1 - eps^2 (T2 = eps^2 T0) as the text then injects."
    where: ["A0 = 1 - eps^2", "T0 = T2/eps^2"]
    statement: "-I*diff(B,T2) + eta*B - (3*kappa4 - 40*kappa3^2/3)*B^2*conjugate(B) - conjugate(B)/2*exp(I*(A0 - 1)*T0) = 0"

  - label: eq:dimereO3#coupling
    kind: identity
    where: ["Y1 = B*exp(I*T0/2) + conjugate(B)*exp(-I*T0/2)", "X0 = A0*T0"]
    statement: "2*Y1*cos(X0) = B*exp(I*(A0 + 1/2)*T0) + conjugate(B)*exp(I*(A0 - 1/2)*T0) + B*exp(-I*(A0 - 1/2)*T0) + conjugate(B)*exp(-I*(A0 + 1/2)*T0)"

  - label: sec:sliding#velocity
    kind: identity
    where: ["xs = A0*tau + eps^2/A0^2*sin(A0*tau)"]
    statement: "diff(xs,tau) = A0 + eps^2/A0*cos(A0*tau)"

  - label: sec:sliding#A0
    kind: rotor_rate
    order: 4
    statement: "A0 = 1 - eps^2"

  - label: eq:formenormaleB
    kind: amplitude_equation
    where: ["kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "diff(B,T2) = -I*eta*B + I*kappa*B^2*conjugate(B) + I*conjugate(B)/2*exp(-I*T2)"

  - label: eq:formenormaleD
    kind: change_of_variables
    where: ["B = exp(-I*T2/2)*D", "kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "diff(D,T2) = I*(1/2 - eta)*D + I*kappa*abs(D)^2*D + I*conjugate(D)/2"

  - label: eq:hamiltonianparametricmod
    kind: conserved
    where: ["B = exp(-I*T2/2)*D", "D = R*exp(I*phi)", "kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "Ht = -R^2*(1/2*kappa*R^2 + 1/2*cos(2*phi) + 1/2 - eta)"
    compare_with: H

  - label: eq:resparadim
    kind: tongue
    statement: "0 <= eta <= 1"

  - label: fig:DimereSlidingRP#spring-left
    kind: value
    where: ["K2 = 1/4 - eps^2*eta", "eps = 0.1", "eta = 1.25"]
    statement: "K2 = 0.2375"

  - label: fig:DimereSlidingRP#spring-centre
    kind: value
    where: ["K2 = 1/4 - eps^2*eta", "eps = 0.1", "eta = 0.5"]
    statement: "K2 = 0.245"

  - label: fig:DimereSlidingRP#spring-right
    kind: value
    where: ["K2 = 1/4 - eps^2*eta", "eps = 0.1", "eta = -0.5"]
    statement: "K2 = 0.255"

  - label: fig:DimereSliding#R0
    kind: reconstruction
    where: ["B = R*exp(I*phi)", "phi = 0"]
    at: ["tau = 0"]
    statement: "y = 2*eps*R"
