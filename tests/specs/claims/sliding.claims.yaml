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

  - label: test:holds-order_equation
    kind: order_equation
    coordinate: y
    power: 3
    vanishing: ["diff(Y1,T1)", "diff(Y2,T1)"]
    statement: "diff(Y3,T0,2) + 1/4*Y3 = -2*diff(Y1,T0,T2) + eta*Y1 + 2*kappa3*Y1*Y2 - kappa4*Y1^3 - Y1*cos(X0)"
  - label: test:fails-order_equation
    kind: order_equation
    coordinate: y
    power: 3
    vanishing: ["diff(Y1,T1)", "diff(Y2,T1)"]
    statement: "diff(Y3,T0,2) + 1/4*Y3 = -2*diff(Y1,T0,T2) + eta*Y1 + 3*kappa3*Y1*Y2 - kappa4*Y1^3 - Y1*cos(X0)"
  - label: test:fails-order_equation-without-the-earlier-orders
    kind: order_equation
    note: "The terms 2 diff(Y2,T0,T1) + diff(Y1,T1,2) are zero only once dB/dT1 = 0 is known."
    coordinate: y
    power: 3
    statement: "diff(Y3,T0,2) + 1/4*Y3 = -2*diff(Y1,T0,T2) + eta*Y1 + 2*kappa3*Y1*Y2 - kappa4*Y1^3 - Y1*cos(X0)"
  - label: test:holds-order_equation-sides-exchanged
    kind: order_equation
    coordinate: y
    power: 2
    statement: "kappa3*Y1^2 - 1/4*Y2 = diff(Y2,T0,2) + 2*diff(Y1,T1,T0)"
  - label: test:holds-order_equation-through
    kind: order_equation
    coordinate: x
    through: 1
    statement: "diff(X0,T0,2) + eps*(diff(X1,T0,2) + 2*diff(X0,T0,T1)) = 0"
  - label: test:fails-order_equation-through
    kind: order_equation
    coordinate: x
    through: 2
    statement: "diff(X0,T0,2) + eps*(diff(X1,T0,2) + 2*diff(X0,T0,T1)) + eps^2*diff(X2,T0,2) = -eps^2*sin(X0)"

