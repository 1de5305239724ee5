# Claims of the paper about the dimer trapped in a well (sec:well, App:Noether,
# App:constanteN), written as printed. The verdicts are computed by `secular verify`.
# Kt is the paper's \widetilde{K} (K = eps^2 Kt). Format: docs/claims.md.
spec: dimer_well.yaml
paper: "Maddi, Coste, Saint Jean, Parametric resonance in a conservative system of coupled nonlinear oscillators"
context:
  variables: [a, b, phi, psi, theta, chi, Ar, Ai, dAr, dAi, dchi, dtheta, x1, x2]
  complex: [D, dA, dAp]
  constants: [a0, phi0, b0, psi0, N, J, K, sigma, theta_s, chi0, omega, F, G, H, Q]
  ranges:
    Kt: [0.05, 0.45]
    chi: [0, 1]
claims:
  # --- the full equations -----------------------------------------------------------
  - label: eq:potadim
    kind: potential
    note: "The potential whose gradient gives eq:FuscoExact."
    where: ["K = eps^2*Kt"]
    statement: "U = 2*(1 - cos(x)*cos(y) + K*y^2)"

  - label: eq:potadim#from-potper
    kind: identity
    note: "eq:potper plus the harmonic bond, in the normal modes eq:modes (x1 = x - y, x2 = x + y + 2 pi)."
    where: ["x1 = x - y", "x2 = x + y + 2*Pi"]
    statement: "2 - cos(x1) - cos(x2) + K*(x2 - x1 - 2*Pi)^2/2 = 2*(1 - cos(x)*cos(y) + K*y^2)"

  - label: eq:FuscoExact
    kind: full_equations
    uses: [eq:motiondim, eq:modes]
    note: "From eq:motiondim (harmonic bond) in the units a/(2 pi), U0, sqrt(m a^2/(4 pi^2 U0)) and the normal modes eq:modes."
    constants: [m, k, U0]
    from:
      - "diff(x1,t,2) = (k*(x2 - x1 - a) - (2*Pi*U0/a)*sin(2*Pi*x1/a))/m"
      - "diff(x2,t,2) = (k*(x1 - x2 + a) - (2*Pi*U0/a)*sin(2*Pi*x2/a))/m"
    where: ["m = 1", "U0 = 1", "a = 2*Pi", "k = K", "K = eps^2*Kt", "x = (x1 + x2)/2 - Pi", "y = (x2 - x1)/2 - Pi"]
    statement:
      - "diff(x,t,2) = -sin(x)*cos(y)"
      - "diff(y,t,2) = -2*K*y - cos(x)*sin(y)"

  - label: eq:FuscoStiff
    kind: taylor
    order: 3
    where: ["K = eps^2*Kt"]
    statement:
      - "diff(x,t,2) = -x + 1/2*y^2*x + 1/6*x^3"
      - "diff(y,t,2) = -(2*K + 1)*y + 1/6*y^3 + 1/2*y*x^2"

  - label: eq:FuscoStiffApprox
    kind: identity
    note: "eq:FuscoStiff with y = 2 eps b cos(omega t + psi) in the coupling of the x equation, x = 2 eps a cos(t + phi) in that of the y equation (eq:heuristicbase), omega^2 = 1 + 2K."
    where: ["omega = sqrt(1 + 2*K)"]
    statement:
      - "1/2*(2*eps*b*cos(omega*t + psi))^2*x = (b^2*eps^2 + b^2*eps^2*cos(2*omega*t + 2*psi))*x"
      - "-(2*K + 1)*y + 1/2*y*(2*eps*a*cos(t + phi))^2 = -(omega^2 - a^2*eps^2 - a^2*eps^2*cos(2*t + 2*phi))*y"

  # --- the amplitude equations ------------------------------------------------------
  - label: eq:softorder1
    kind: correction
    statement:
      - "X1 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)"
      - "Y1 = B*exp(I*T0) + conjugate(B)*exp(-I*T0)"

  - label: eq:Amplitude
    kind: amplitude_equation
    statement:
      - "2*I*diff(A,T2) = 1/2*abs(A)^2*A + abs(B)^2*A + 1/2*B^2*conjugate(A)"
      - "2*I*diff(B,T2) = -2*Kt*B + 1/2*abs(B)^2*B + abs(A)^2*B + 1/2*A^2*conjugate(B)"

  # --- simple solutions (sec:wellparametric) -----------------------------------------
  - label: sec:wellparametric#zero-marginal
    kind: eigenvalue
    where: ["A = Ar + I*Ai"]
    system: [Ar, Ai]
    restrict: {B: 0}
    point: ["Ar = 0", "Ai = 0"]
    statement: "sigma = 0"

  - label: sec:wellparametric#A-alone
    kind: amplitude_equation
    restrict: {B: 0}
    statement: "4*I*diff(A,T2) = abs(A)^2*A"

  - label: sec:wellparametric#A-solution
    kind: solution
    restrict: {B: 0}
    initial: ["A = a0*exp(I*phi0)"]
    statement: "A = a0*exp(-I*(a0^2*T2/4 + phi0))"

  - label: eq:comRP
    kind: reconstruction
    restrict: {B: 0}
    solve_flow: {A: "a0*exp(I*phi0)"}
    statement: "x = 2*eps*a0*cos((1 - eps^2*a0^2/4)*t + phi0)"

  - label: sec:wellparametric#B-with-A0
    kind: change_of_variables
    where: ["A = a0*exp(-I*a0^2*T2/4)"]
    statement: "2*I*diff(B,T2) = -2*Kt*B + 1/2*abs(B)^2*B + a0^2*B + a0^2/2*exp(-I*a0^2*T2/2)*conjugate(B)"

  - label: eq:parametricD
    kind: change_of_variables
    where: ["A = a0*exp(-I*a0^2*T2/4)", "B = D*exp(-I*a0^2*T2/4)"]
    statement: "diff(D,T2) = I*(Kt - a0^2/4)*D + I*a0^2/4*conjugate(D) - I/4*abs(D)^2*D"

  - label: sec:wellparametric#AP-tongue
    kind: tongue
    about: {B: "0"}
    statement: "0 <= Kt <= a0^2/2"

  - label: sec:wellparametric#B-alone
    kind: amplitude_equation
    restrict: {A: 0}
    statement: "4*I*diff(B,T2) = -4*Kt*B + abs(B)^2*B"

  - label: sec:wellparametric#B-solution
    kind: solution
    restrict: {A: 0}
    initial: ["B = b0*exp(I*psi0)"]
    statement: "B = b0*exp(-I*((Kt - b0^2/4)*T2 + psi0))"

  - label: sec:wellparametric#dA-prime
    kind: change_of_variables
    note: "A = dAp small, B on its solution b0 exp(i psi) (psi its phase, from the flow)."
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dAp"]
    statement: "2*I*diff(dAp,T2) = b0^2/4*dAp + a*b0^2/2*exp(2*I*psi)*conjugate(dAp)"

  - label: sec:wellparametric#dA-autonomous
    kind: change_of_variables
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)"]
    statement: "I*diff(dA,T2) = (Kt + b0^2/4)*dA + b0^2/4*conjugate(dA)"

  - label: sec:wellparametric#dA-real
    kind: change_of_variables
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)", "dA = dAr + I*dAi"]
    statement:
      - "diff(dAr,T2) = Kt*dAi"
      - "diff(dAi,T2) = -(Kt + b0^2/2)*dAr"

  - label: sec:wellparametric#sigma
    kind: eigenvalue
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)", "dA = dAr + I*dAi"]
    system: [dAr, dAi]
    point: ["dAr = 0", "dAi = 0"]
    statement: "sigma^2 = -Kt*(b0^2/2 + Kt)"

  # --- constants of the motion and phase portrait (sec:wellportrait) -----------------
  - label: eq:equaampldim3
    kind: change_of_variables
    uses: [eq:chgtvarequaampl]
    note: "Under eq:chgtvarequaampl and theta = 2(psi - phi)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement:
      - "diff(a,T2) = b^2*a/4*sin(theta)"
      - "diff(b,T2) = -a^2*b/4*sin(theta)"
      - "diff(theta,T2) = 2*Kt + 1/2*(b^2 - a^2)*(1 + cos(theta))"

  - label: eq:phases
    kind: change_of_variables
    note: "The integral form, differentiated; psi = phi + theta/2 is the definition of theta."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "diff(phi,T2) = -(a^2/4 + b^2/2 + b^2/4*cos(theta))"

  - label: eq:norme
    kind: conserved
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "N = a^2 + b^2"

  - label: eq:norme#differential
    kind: identity
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "a*diff(a,T2) = -b*diff(b,T2)"

  - label: eq:Horak
    kind: conserved
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "J = a^4/8 + b^4/8 - Kt*a^2 - b^2*a^2/4*cos(theta)"

  - label: eq:Horak#first-line
    kind: identity
    note: "The differentials along a trajectory, divided by dT2."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "b^2*a^2/4*sin(theta)*diff(theta,T2) - b^2/2*cos(theta)*a*diff(a,T2) + a^2/2*cos(theta)*a*diff(a,T2) - 2*Kt*a*diff(a,T2) + a^3/2*diff(a,T2) - b^2/2*a*diff(a,T2) = 0"

  - label: eq:Horak#second-line
    kind: identity
    note: "The differentials along a trajectory, divided by dT2 (d(cos theta) = -sin theta dtheta, d(a^2/2) = a da, ...)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "b^2*a^2/4*sin(theta)*diff(theta,T2) - b^2/2*cos(theta)*a*diff(a,T2) - a^2/2*cos(theta)*b*diff(b,T2) - 2*Kt*a*diff(a,T2) + a^3/2*diff(a,T2) + b^3/2*diff(b,T2) = 0"

  - label: eq:equaamplchi
    kind: change_of_variables
    uses: [eq:chgtvarequaampl, eq:defxi]
    note: "Under eq:defxi with N = 1."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement:
      - "diff(chi,T2) = -1/2*chi*(1 - chi)*sin(theta)"
      - "diff(theta,T2) = 2*Kt + 1/2*(2*chi - 1)*(1 + cos(theta))"

  - label: eq:fpsepa
    kind: fixed_point
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    exists: "0 <= Kt <= 1/2"

  - label: eq:valJ
    kind: identity
    note: "eq:Horak with a^2 = 1 - chi, b^2 = chi (eq:defxi, N = 1)."
    where: ["J = a^4/8 + b^4/8 - Kt*a^2 - b^2*a^2/4*cos(theta)", "a = sqrt(1 - chi)", "b = sqrt(chi)"]
    statement: "J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"

  - label: eq:valJ#conserved
    kind: conserved
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"

  - label: eq:fpsepa#J
    kind: identity
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "chi = 0", "theta = acos(4*Kt - 1)"]
    statement: "J = 1/8 - Kt"

  - label: eq:stabfpsepa
    kind: linearisation
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1", "theta_s = theta"]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    perturbations: {dchi: chi, dtheta: theta}
    statement:
      - "diff(dchi,T2) = -1/2*sin(theta_s)*dchi"
      - "diff(dtheta,T2) = sin(theta_s)*dtheta"

  - label: eq:stabfpsepa#saddle
    kind: fixed_point
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    type: saddle

  - label: eq:fpnode
    kind: fixed_point
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    type: node

  - label: eq:fpnode#exists
    kind: fixed_point
    note: "For a positive stiffness Kt (the physical domain; for -1/2 < Kt < 0 it would exist as well)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    exists: "0 <= Kt <= 1/2"
    ranges: {Kt: [0, 1.2]}

  - label: eq:fpnode#J
    kind: identity
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "chi = 1/2 - Kt", "theta = 0"]
    statement: "J = -Kt*(1 + Kt)/2"

  - label: eq:fpnode#linearisation
    kind: linearisation
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    perturbations: {dchi: chi, dtheta: theta}
    statement: "diff(dchi,T2,2) = -(1/2 - Kt)*(1/2 + Kt)*dchi"

  - label: sec:wellportrait#J-local-minimum
    kind: extremum
    function: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    system: [chi, theta]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    type: minimum

  - label: sec:wellportrait#J-absolute-minimum
    kind: extremum
    function: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    type: minimum

  - label: eq:varJ
    kind: sign
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"]
    statement: "-Kt*(Kt + 1)/2 <= J <= 1/8"
    ranges: {Kt: [0, 0.5], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: eq:varJ#NR
    kind: sign
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"]
    statement: "1/8 - Kt <= J <= 1/8"
    ranges: {Kt: [0.5, 2], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: eq:Horakxi
    kind: identity
    note: "With J = J(chi, theta) of eq:valJ; the paper's t is the slow time T2 here."
    time: t
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1",
            "J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"]
    statement: "4*diff(chi,t)^2 = chi^2*(1 - chi)^2 - ((chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J)^2"

  - label: eq:solchiplusmoins
    kind: solution
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    equation: "F = G"
    statement:
      - "chi = 1/2 - Kt + sqrt((Kt + 1/2)^2 - 1/4 + 2*J)"
      - "chi = 1/2 - Kt - sqrt((Kt + 1/2)^2 - 1/4 + 2*J)"

  - label: eq:solchiplusmoins#condition
    kind: implication
    premise: "1/2 - Kt - sqrt((Kt + 1/2)^2 - 1/4 + 2*J) >= 0"
    statement: "J > 1/8 - Kt"
    ranges: {Kt: [0.02, 0.48], J: [-0.15, 0.125]}

  - label: eq:solchimoinsplus
    kind: solution
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    equation: "F = -G"
    statement: "chi = 1 - 1/Kt*(1/8 - J)"

  - label: eq:equaphase
    kind: identity
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    statement:
      - "cos(theta) = (chi^2 + (1 - chi)^2 - 8*Kt*(1 - chi) - 8*J)/(2*chi*(1 - chi))"
      - "cos(theta) = G/F"

  - label: eq:chistar
    kind: solution
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    equation: "diff(G,chi)*F - diff(F,chi)*G = 0"
    statement:
      - "chi = 1 - (1 - 8*J)/(8*Kt)*(1 + sqrt(1 - 8*Kt/(1 - 8*J)))"
      - "chi = 1 - (1 - 8*J)/(8*Kt)*(1 - sqrt(1 - 8*Kt/(1 - 8*J)))"

  - label: sec:wellportrait#limit-fpnode
    kind: identity
    where: ["J = -Kt*(Kt + 1)/2", "chi = 1/2 - Kt + sqrt((Kt + 1/2)^2 - 1/4 + 2*J)"]
    statement: "chi = 1/2 - Kt"

  - label: sec:wellportrait#separatrix-max
    kind: solution
    note: "On the separatrix J = 1/8 - Kt the largest chi is at theta = 0, where F = G."
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J", "J = 1/8 - Kt"]
    equation: "F = G"
    statement:
      - "chi = 0"
      - "chi = 1 - 2*Kt"

  - label: sec:wellportrait#theta-increases
    kind: sign
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "diff(theta,T2) > 0"
    ranges: {Kt: [0.02, 0.48], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: sec:wellportrait#theta-increases-open
    kind: implication
    note: "A reading of the sentence restricted to the open trajectories, where theta runs over [-pi, pi]."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    premise: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi) > 1/8 - Kt"
    statement: "diff(theta,T2) > 0"
    ranges: {Kt: [0.02, 0.48], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: sec:wellportrait#chi-increases
    kind: sign
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "diff(chi,T2) >= 0"
    ranges: {chi: [0, 1], theta: [-3.14159, 0]}

  - label: sec:wellportrait#chi-decreases
    kind: sign
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "diff(chi,T2) <= 0"
    ranges: {chi: [0, 1], theta: [0, 3.14159]}

  # --- numbers in the captions (Kt = 0.158, theta0 = 0, J from eq:valJ) --------------
  - label: fig:PortraitPhaseCalc#chi0-0.8-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.8"]
    statement: "J = 0.013"

  - label: fig:PortraitPhaseCalc#chi0-0.64-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.64"]
    statement: "J = -0.047"

  - label: fig:PortraitPhaseCalc#chi0-0.48-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.48"]
    statement: "J = -0.082"

  - label: fig:PortraitPhaseCalc#chi0-0.32-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.32"]
    statement: "J = -0.091"

  - label: fig:PortraitPhaseCalc#chi0-0.16-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.16"]
    statement: "J = -0.075"

  - label: fig:PortraitPhaseCalc#chi0-0.001-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.001"]
    statement: "J = -0.034"

  - label: fig:evoltimedata#chi0-J
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.52"]
    statement: "J = -0.082"

  - label: fig:evoltimedata#chi0-J-bottom
    kind: value
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.999"]
    statement: "J = -0.034"

  - label: fig:evoltimedata#open
    kind: trajectory
    invariant: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    separatrix: "1/8 - Kt"
    closed: below
    where: ["Kt = 0.158"]
    at: ["chi = 0.52", "theta = 0"]
    statement: open

  - label: fig:evoltimedata#closed
    kind: trajectory
    invariant: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    separatrix: "1/8 - Kt"
    closed: below
    where: ["Kt = 0.158"]
    at: ["chi = 0.999", "theta = 0"]
    statement: closed

  # --- App:Noether -------------------------------------------------------------------
  - label: eq:lagrangien
    kind: lagrangian
    statement: "L = I*(A*diff(conjugate(A),T2) - conjugate(A)*diff(A,T2)) + I*(B*diff(conjugate(B),T2) - conjugate(B)*diff(B,T2)) + (abs(A)^4 + abs(B)^4)/4 + abs(A)^2*abs(B)^2 - 2*Kt*abs(B)^2 + (B^2*conjugate(A)^2 + A^2*conjugate(B)^2)/4"

  - label: App:Noether#charge
    kind: lagrangian_quantity
    lagrangian: "I*(A*diff(conjugate(A),T2) - conjugate(A)*diff(A,T2)) + I*(B*diff(conjugate(B),T2) - conjugate(B)*diff(B,T2)) + (abs(A)^4 + abs(B)^4)/4 + abs(A)^2*abs(B)^2 - 2*Kt*abs(B)^2 + (B^2*conjugate(A)^2 + A^2*conjugate(B)^2)/4"
    quantity: noether
    generator: {A: "I*A", B: "I*B"}
    statement: "Q = 2*abs(A)^2 + 2*abs(B)^2"

  - label: eq:constW
    kind: conserved
    statement: "H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)"
    compare_with: H

  - label: eq:constW#from-lagrangian
    kind: lagrangian_quantity
    lagrangian: "I*(A*diff(conjugate(A),T2) - conjugate(A)*diff(A,T2)) + I*(B*diff(conjugate(B),T2) - conjugate(B)*diff(B,T2)) + (abs(A)^4 + abs(B)^4)/4 + abs(A)^2*abs(B)^2 - 2*Kt*abs(B)^2 + (B^2*conjugate(A)^2 + A^2*conjugate(B)^2)/4"
    quantity: energy
    sign: -1
    statement: "H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)"

  - label: App:Noether#H-polar
    kind: identity
    where: ["H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)",
            "A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "N = a^2 + b^2"]
    statement:
      - "H = 2*Kt*(N - a^2) + (a^4 + b^4)/4 - (a^2*b^2 + (a^4 + b^4)/2) - 1/2*a^2*b^2*cos(theta)"
      - "a^2*b^2 + (a^4 + b^4)/2 = N^2/2"

  - label: App:Noether#H-N-J
    kind: identity
    where: ["H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)",
            "A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "N = a^2 + b^2",
            "J = a^4/8 + b^4/8 - Kt*a^2 - b^2*a^2/4*cos(theta)"]
    statement:
      - "H - 2*Kt*N + N^2/2 = 2*((a^4 + b^4)/8 - Kt*a^2 - 1/4*a^2*b^2*cos(theta))"
      - "H - 2*Kt*N + N^2/2 = 2*J"

  # --- App:constanteN and sec:wellcompa ----------------------------------------------
  - label: eq:soluadim
    kind: reconstruction
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)"]
    statement:
      - "x = 2*eps*a*cos(t + phi)"
      - "y = 2*eps*b*cos(t + psi)"

  - label: eq:condinitadim
    kind: reconstruction
    where: ["A = sqrt(N*(1 - chi0))*exp(I*phi0)", "B = sqrt(N*chi0)*exp(I*psi0)"]
    at: ["t = 0"]
    statement:
      - "x = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)"
      - "diff(x,t) = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)"
      - "y = 2*eps*sqrt(N*chi0)*cos(psi0)"
      - "diff(y,t) = -2*eps*sqrt(N*chi0)*sin(psi0)"

  - label: eq:manip2
    kind: identity
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)"]
    statement: "xt^2 + dxt^2 + yt^2 + dyt^2 = 4*eps^2*N"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:valchi
    kind: identity
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)"]
    statement: "chi0 = (yt^2 + dyt^2)/(xt^2 + dxt^2 + yt^2 + dyt^2)"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:defesp
    kind: identity
    note: "Dimensionless (m = U0 = 1), with x1 = x - y, x2 = x + y + 2 pi."
    constants: [dx1, dx2, dx0, dy0]
    where: ["dx1 = dx0 - dy0", "dx2 = dx0 + dy0"]
    statement: "(dx1^2 + dx2^2)/8 = (dx0^2 + dy0^2)/4"

  - label: sec:wellcompa#sine-convention
    kind: reconstruction
    note: "The text's convention for the simulations, against eq:soluadim (cosines)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)"]
    statement:
      - "x = 2*eps*a*sin(t + phi)"

  # --- the encoding of the paper's definitions, checked against the spec -------------
  - label: eq:potper#with-bond
    kind: potential
    note: "eq:potper plus the harmonic bond of eq:motiondim in the units of sec:well (a = 2 pi, U0 = 1, k = K) and the normal modes eq:modes inverted. Each mode has the mass 2: (x1'^2 + x2'^2)/2 = x'^2 + y'^2."
    where: ["a = 2*Pi", "U0 = 1", "k = K", "K = eps^2*Kt", "x1 = x - y", "x2 = x + y + 2*Pi"]
    statement: "U = U0*(2 - cos(2*Pi*x1/a) - cos(2*Pi*x2/a)) + k/2*(x2 - x1 - a)^2"

  - label: eq:defechmul
    kind: expansion
    statement: ["x = eps*X1 + eps^3*X3", "y = eps*Y1 + eps^3*Y3", "T0 = t", "T2 = eps^2*t"]

  - label: eq:heuristicbase
    kind: reconstruction
    note: "The leading order of the expansion with the amplitudes in polar form. The heuristic y oscillates at omega = sqrt(1 + 2K); omega - 1 = O(eps^2), so the difference is a slow drift of the phase of B, written out here."
    constants: [a, b, phi, psi]
    where: ["A = a*exp(I*phi)", "B = b*exp(I*(psi + (omega - 1)*t))", "omega = sqrt(1 + 2*K)", "K = eps^2*Kt"]
    statement:
      - "x = 2*eps*a*cos(t + phi)"
      - "y = 2*eps*b*cos(omega*t + psi)"

  - label: eq:defcondinitadim
    kind: identity
    note: "The dimensionless initial positions and velocities in the units of sec:well: length a/(2 pi), time sqrt(m a^2/(4 pi^2 U0)), hence velocity sqrt(U0/m)."
    constants: [x0, y0, dx0, dy0, m, U0, a]
    where: ["length = a/(2*Pi)", "duration = sqrt(m*a^2/(4*Pi^2*U0))"]
    statement:
      - "2*Pi*x0/a = x0/length"
      - "2*Pi*y0/a = y0/length"
      - "sqrt(m/U0)*dx0 = dx0*duration/length"
      - "sqrt(m/U0)*dy0 = dy0*duration/length"

  - label: eq:manip1
    kind: identity
    uses: [eq:condinitadim]
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)"]
    statement:
      - "xt^2 + dxt^2 = 4*eps^2*N*(1 - chi0)"
      - "yt^2 + dyt^2 = 4*eps^2*N*chi0"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:valeps
    kind: identity
    note: "eps defined so that N = 1 in eq:manip2 (the normalisation of eq:equaamplchi)."
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)", "N = 1"]
    statement: "eps = sqrt(xt^2 + dxt^2 + yt^2 + dyt^2)/2"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:valchibis
    kind: identity
    note: "With eps from eq:valeps, that is N = 1."
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)", "N = 1"]
    statement:
      - "chi0 = (yt^2 + dyt^2)/(4*eps^2)"
      - "1 - chi0 = (xt^2 + dxt^2)/(4*eps^2)"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:dataana
    kind: reconstruction
    constants: [a, b, phi, psi]
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)"]
    statement:
      - "x = 2*eps*a*(cos(t)*cos(phi) - sin(t)*sin(phi))"
      - "y = 2*eps*b*(cos(t)*cos(psi) - sin(t)*sin(psi))"

  - label: eq:chinum
    kind: identity
    uses: [eq:defxi]
    constants: [a, b]
    where: ["a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)"]
    statement: "chi = b^2/(a^2 + b^2)"

  - label: eq:phinum
    kind: average
    constants: [a, phi]
    where: ["x = 2*eps*a*cos(t + phi)"]
    integrand: "x*cos(t)"
    over: t
    statement: "average = eps*a*cos(phi)"

  - label: eq:thetanum
    kind: identity
    note: "theta = 2(psi - phi) (sec:wellportrait); Arg(z) = theta is written exp(I*theta) = z, z of modulus one."
    constants: [phi, psi]
    where: ["Z_phi = cos(phi) + I*sin(phi)", "Z_psi = cos(psi) + I*sin(psi)", "theta = 2*(psi - phi)"]
    statement: "exp(I*theta) = Z_psi^2/Z_phi^2"
