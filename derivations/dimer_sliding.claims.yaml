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

  # --- the equations and the expansion as printed, against the spec ---------------------
  - label: eq:eqmvyanhaadim#from-motiondim
    kind: full_equations
    uses: [eq:motiondim, eq:modes]
    time: t
    note: "eq:motiondim with the interaction potential of the distance r = x2 - x1 expanded to fourth order about its minimum r = a (U2, U3, U4 its second to fourth derivatives there), in the units of sec:well (a = 2 pi, U0 = 1, m = 1) and the normal modes eq:modes; K2, K3, K4 as the text defines them after the equation."
    variables: [x1, x2]
    constants: [K2, K3, K4]
    from:
      - "m*diff(x1,t,2) = U2*(x2 - x1 - a) + U3/2*(x2 - x1 - a)^2 + U4/6*(x2 - x1 - a)^3 - (2*Pi*U0/a)*sin(2*Pi*x1/a)"
      - "m*diff(x2,t,2) = -U2*(x2 - x1 - a) - U3/2*(x2 - x1 - a)^2 - U4/6*(x2 - x1 - a)^3 - (2*Pi*U0/a)*sin(2*Pi*x2/a)"
    where: ["m = 1", "U0 = 1", "a = 2*Pi", "U2 = K2*U0*(2*Pi/a)^2", "U3 = 2*U0*K3*(2*Pi/a)^3", "U4 = 6*U0*K4*(2*Pi/a)^4",
            "x = (x1 + x2)/2 - Pi", "y = (x2 - x1)/2 - Pi"]
    statement:
      - "diff(x,t,2) = -sin(x)*cos(y)"
      - "diff(y,t,2) = -K2*y + K3*y^2 - K4*y^3 - cos(x)*sin(y)"

  - label: eq:devpara
    kind: equations_of_motion
    uses: [eq:eqmvyanhaadim]
    note: "The rescaled form of eq:eqmvyanhaadim (tau = V0 t) under the parameter map eq:devpara and eps^2 = 1/V0^2, as the text after eq:echellesT sets it."
    where: ["K2 = V0^2*(1/4 - eta*eps^2)", "K3 = V0^2*kappa3", "K4 = V0^2*kappa4", "V0 = 1/eps"]
    statement:
      - "diff(x,tau,2) = -1/V0^2*sin(x)*cos(y)"
      - "diff(y,tau,2) = -K2/V0^2*y + K3/V0^2*y^2 - K4/V0^2*y^3 - 1/V0^2*cos(x)*sin(y)"

  - label: eq:echellesXY
    kind: expansion
    statement: ["x = X0 + eps*X1 + eps^2*X2", "y = eps*Y1 + eps^2*Y2 + eps^3*Y3"]

  - label: eq:echellesT
    kind: expansion
    note: "The time scales whose chain rule is the printed operator d/dtau = D0 + eps D1 + eps^2 D2."
    statement: ["T0 = tau", "T1 = eps*tau", "T2 = eps^2*tau"]

  # --- the equations order by order, against the spec's expanded here -------------------
  - label: eq:eqmvyanhaadimX
    kind: order_equation
    coordinate: x
    through: 2
    note: "The printed operator eq:echellesT applied to each term of eq:echellesXY, written out."
    statement: "diff(X0,T0,2) + 2*eps*diff(X0,T0,T1) + eps^2*(2*diff(X0,T0,T2) + diff(X0,T1,2)) + eps*(diff(X1,T0,2) + 2*eps*diff(X1,T0,T1) + eps^2*(2*diff(X1,T0,T2) + diff(X1,T1,2))) + eps^2*(diff(X2,T0,2) + 2*eps*diff(X2,T0,T1) + eps^2*(2*diff(X2,T0,T2) + diff(X2,T1,2))) = -eps^2*sin(X0 + eps*X1 + eps^2*X2)*cos(eps*Y1 + eps^2*Y2 + eps^3*Y3)"

  - label: eq:eqmvyanhaadimY
    kind: order_equation
    coordinate: y
    through: 3
    note: "The printed operator eq:echellesT applied to each term of eq:echellesXY, written out."
    statement: "eps*(diff(Y1,T0,2) + 2*eps*diff(Y1,T0,T1) + eps^2*(2*diff(Y1,T0,T2) + diff(Y1,T1,2))) + eps^2*(diff(Y2,T0,2) + 2*eps*diff(Y2,T0,T1) + eps^2*(2*diff(Y2,T0,T2) + diff(Y2,T1,2))) + eps^3*(diff(Y3,T0,2) + 2*eps*diff(Y3,T0,T1) + eps^2*(2*diff(Y3,T0,T2) + diff(Y3,T1,2))) = -(1/4 - eta*eps^2)*(eps*Y1 + eps^2*Y2 + eps^3*Y3) + kappa3*(eps*Y1 + eps^2*Y2 + eps^3*Y3)^2 - kappa4*(eps*Y1 + eps^2*Y2 + eps^3*Y3)^3 - eps^2*cos(X0 + eps*X1 + eps^2*X2)*sin(eps*Y1 + eps^2*Y2 + eps^3*Y3)"

  - label: eq:dimereO3brut
    kind: order_equation
    coordinate: y
    power: 3
    vanishing: ["diff(Y1,T1)", "diff(Y2,T1)"]
    note: "The eps^3 part of the y equation; its terms in d/dT1 vanish by eq:dimereO2Y (dB/dT1 = 0), through which alone Y1 and Y2 depend on T1."
    statement: "diff(Y3,T0,2) + 1/4*Y3 = -2*diff(Y1,T0,T2) + eta*Y1 + 2*kappa3*Y1*Y2 - kappa4*Y1^3 - Y1*cos(X0)"

