# Test claims on the dimer-in-a-well spec (see duffing.claims.yaml for the convention).
spec: ../../../derivations/dimer_well.yaml
context:
  variables: [a, b, phi, psi, theta, chi, dAr, dAi, dchi, dtheta, x1, x2]
  complex: [D, dA]
  constants: [a0, b0, psi0, phi0, N, J, K, sigma]
  ranges:
    Kt: [0.05, 0.45]
    chi: [0, 1]
claims:
  - label: test:holds-eigenvalue
    kind: eigenvalue
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)", "dA = dAr + I*dAi"]
    system: [dAr, dAi]
    point: ["dAr = 0", "dAi = 0"]
    statement: "sigma^2 = -Kt*(b0^2/2 + Kt)"
  - label: test:fails-eigenvalue
    kind: eigenvalue
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)", "dA = dAr + I*dAi"]
    system: [dAr, dAi]
    point: ["dAr = 0", "dAi = 0"]
    statement: "sigma^2 = Kt*(b0^2/2 + Kt)"

  - label: test:holds-taylor
    kind: taylor
    order: 3
    where: ["K = eps^2*Kt"]
    statement: ["diff(x,t,2) = -x + 1/2*y^2*x + 1/6*x^3", "diff(y,t,2) = -(2*K + 1)*y + 1/6*y^3 + 1/2*y*x^2"]
  - label: test:fails-taylor
    kind: taylor
    order: 3
    where: ["K = eps^2*Kt"]
    statement: ["diff(x,t,2) = -x + 1/2*y^2*x + 1/3*x^3", "diff(y,t,2) = -(2*K + 1)*y + 1/6*y^3 + 1/2*y*x^2"]

  - label: test:holds-potential
    kind: potential
    where: ["K = eps^2*Kt"]
    statement: "U = 1 - cos(x)*cos(y) + K*y^2"
  - label: test:equivalent-potential
    kind: potential
    where: ["K = eps^2*Kt"]
    statement: "U = 2*(1 - cos(x)*cos(y) + K*y^2)"
  - label: test:fails-potential
    kind: potential
    where: ["K = eps^2*Kt"]
    statement: "U = 2*(1 - cos(x)*cos(y) + K*y^2/2)"

  - label: test:holds-full_equations
    kind: full_equations
    constants: [m, k, U0]
    from: ["diff(x1,t,2) = (k*(x2 - x1 - a) - (2*Pi*U0/a)*sin(2*Pi*x1/a))/m", "diff(x2,t,2) = (k*(x1 - x2 + a) - (2*Pi*U0/a)*sin(2*Pi*x2/a))/m"]
    where: ["m = 1", "U0 = 1", "a = 2*Pi", "k = K", "x = (x1 + x2)/2 - Pi", "y = (x2 - x1)/2 - Pi"]
    statement: ["diff(x,t,2) = -sin(x)*cos(y)", "diff(y,t,2) = -2*K*y - cos(x)*sin(y)"]
  - label: test:fails-full_equations
    kind: full_equations
    constants: [m, k, U0]
    from: ["diff(x1,t,2) = (k*(x2 - x1 - a) - (2*Pi*U0/a)*sin(2*Pi*x1/a))/m", "diff(x2,t,2) = (k*(x1 - x2 + a) - (2*Pi*U0/a)*sin(2*Pi*x2/a))/m"]
    where: ["m = 1", "U0 = 1", "a = 2*Pi", "k = K", "x = (x1 + x2)/2 - Pi", "y = (x2 - x1)/2"]
    statement: ["diff(x,t,2) = -sin(x)*cos(y)", "diff(y,t,2) = -2*K*y - cos(x)*sin(y)"]

  - label: test:holds-full_equations-linear-relation
    kind: full_equations
    note: "The original equations as printed, m x1'' = ..., solved for x1''."
    constants: [m, k, U0]
    from: ["m*diff(x1,t,2) = k*(x2 - x1 - a) - (2*Pi*U0/a)*sin(2*Pi*x1/a)", "m*diff(x2,t,2) - k*(x1 - x2 + a) + (2*Pi*U0/a)*sin(2*Pi*x2/a) = 0"]
    where: ["m = 1", "U0 = 1", "a = 2*Pi", "k = K", "x = (x1 + x2)/2 - Pi", "y = (x2 - x1)/2 - Pi"]
    statement: ["diff(x,t,2) + sin(x)*cos(y) = 0", "diff(y,t,2) = -2*K*y - cos(x)*sin(y)"]

  - label: test:holds-equations_of_motion
    kind: equations_of_motion
    where: ["K = eps^2*Kt"]
    statement: ["diff(x,t,2) + sin(x)*cos(y) = 0", "2*diff(y,t,2) = -4*K*y - 2*cos(x)*sin(y)"]
  - label: test:fails-equations_of_motion
    kind: equations_of_motion
    where: ["K = eps^2*Kt"]
    statement: ["diff(x,t,2) + sin(x)*cos(y) = 0", "diff(y,t,2) = -K*y - cos(x)*sin(y)"]

  - label: test:holds-expansion
    kind: expansion
    note: "The printed series stops at eps: the spec's eps^3 terms are beyond it."
    statement: ["x = eps*X1", "y = eps*Y1", "T2 = eps^2*t"]
  - label: test:fails-expansion
    kind: expansion
    statement: ["x = eps*X1 + eps^2*X3", "T2 = eps*t"]

  - label: test:holds-trajectory
    kind: trajectory
    invariant: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    separatrix: "1/8 - Kt"
    closed: below
    where: ["Kt = 0.158"]
    at: ["chi = 0.8", "theta = 0"]
    statement: open
  - label: test:fails-trajectory
    kind: trajectory
    invariant: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    separatrix: "1/8 - Kt"
    closed: below
    where: ["Kt = 0.158"]
    at: ["chi = 0.8", "theta = 0"]
    statement: closed

  - label: test:holds-implication
    kind: implication
    premise: "1/2 - Kt - sqrt((Kt + 1/2)^2 - 1/4 + 2*J) >= 0"
    statement: "J <= 1/8 - Kt"
    ranges: {Kt: [0.02, 0.48], J: [-0.15, 0.125]}
  - label: test:fails-implication
    kind: implication
    premise: "1/2 - Kt - sqrt((Kt + 1/2)^2 - 1/4 + 2*J) >= 0"
    statement: "J > 1/8 - Kt"
    ranges: {Kt: [0.02, 0.48], J: [-0.15, 0.125]}

  - label: test:holds-extremum
    kind: extremum
    function: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    type: minimum
  - label: test:fails-extremum
    kind: extremum
    function: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    type: maximum

  - label: test:holds-reconstruction
    kind: reconstruction
    restrict: {B: 0}
    solve_flow: {A: "a0*exp(I*phi0)"}
    statement: "x = 2*eps*a0*cos((1 - eps^2*a0^2/4)*t + phi0)"
  - label: test:fails-reconstruction
    kind: reconstruction
    restrict: {B: 0}
    solve_flow: {A: "a0*exp(I*phi0)"}
    statement: "x = 2*eps*a0*cos((1 + eps^2*a0^2/4)*t + phi0)"

  - label: test:holds-solution-ode
    kind: solution
    restrict: {A: 0}
    initial: ["B = b0*exp(I*psi0)"]
    statement: "B = b0*exp(I*((Kt - b0^2/4)*T2 + psi0))"
  - label: test:fails-solution-ode
    kind: solution
    restrict: {A: 0}
    initial: ["B = b0*exp(I*psi0)"]
    statement: "B = b0*exp(I*((Kt - b0^2/2)*T2 + psi0))"
