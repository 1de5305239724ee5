# Claims of the paper (sec:mathieu, the parametrically forced Duffing oscillator), written
# as printed. The verdicts are computed by `secular verify`; none is written here.
# Format: docs/claims.md.
spec: parametric_duffing.yaml
paper: "Maddi, Coste, Saint Jean, Parametric resonance in a conservative system of coupled nonlinear oscillators"
context:
  variables: [R, phi, Ar, Ai, dAr, dAi]
  constants: [H, average_value]
  ranges:
    delta1: [-0.45, 0.45]
claims:
  - label: eq:amplitudeparametric
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"

  - label: eq:stabAzero
    kind: linearisation
    statement: "diff(dAr,T1,2) = -(delta1^2 - 1/4)*dAr/4"
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    perturbations: {dAr: Ar, dAi: Ai}

  - label: eq:stabAzero#saddle
    kind: fixed_point
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: saddle
    ranges: {delta1: [-0.49, 0.49]}

  - label: eq:stabAzero#tongue
    kind: tongue
    statement: "-1/2 <= delta1 <= 1/2"

  - label: eq:equaparametric
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3/2*R^2"

  - label: eq:equaparametric#effective-detuning
    kind: identity
    note: "Formalised as: the phase equation is that of the linear problem with delta1 replaced by the effective detuning."
    where: ["A = R*exp(I*phi)", "delta_eff = delta1 - 3*R^2"]
    statement: "diff(phi,T1) = delta_eff/2 - 1/4*cos(2*phi)"

  - label: sec:mathieuamplitude#effective-detuning-half
    kind: identity
    note: "The same statement as eq:equaparametric#effective-detuning, printed a second time with R^2/2."
    where: ["A = R*exp(I*phi)", "delta_eff = delta1 - 3*R^2/2"]
    statement: "diff(phi,T1) = delta_eff/2 - 1/4*cos(2*phi)"

  - label: eq:lagrangianparametric
    kind: lagrangian
    statement: "L = I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"

  - label: eq:hamiltonianparametric
    kind: conserved
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"
    compare_with: H

  - label: eq:hamiltonianparametric#polar
    kind: identity
    where: ["A = R*exp(I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(3/2*R^2 + 1/2*cos(2*phi) - delta1)"

  - label: eq:hamiltonianparametric#from-lagrangian
    kind: lagrangian_quantity
    lagrangian: "I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
    quantity: energy
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"

  - label: eq:portraitparametric
    kind: solution
    note: "The contour lines H = const of the derived Hamiltonian, both branches."
    where: ["A = R*exp(I*phi)"]
    equation: "derived_H = H"
    statement:
      - "R^2 = 1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"
      - "R^2 = 1/3*(delta1 - cos(2*phi)/2 - ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"

  - label: eq:derivphi
    kind: identity
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) = -1/2*((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)"
    ranges: {H: [0.01, 0.3]}

  - label: eq:derivphi#minus
    kind: identity
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 - ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) = 1/2*((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)"
    ranges: {H: [-0.02, -0.001], delta1: [0.6, 1.2]}

  - label: eq:derivphi#sign-plus
    kind: sign
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) <= 0"
    ranges: {H: [-0.1, 0.3], delta1: [-1, 1], phi: [-3.14159, 3.14159]}

  - label: eq:derivphi#sign-minus
    kind: sign
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 - ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) >= 0"
    ranges: {H: [-0.1, 0.3], delta1: [-1, 1], phi: [-3.14159, 3.14159]}

  - label: fig:Tonguenonlin#decreasing-phi
    kind: sign
    note: "The trajectories R_+ through (R0 = 1e-4, phi0 = 0), for delta1 in the tongue."
    where:
      - "A = R*exp(I*phi)"
      - "H = 1e-8*(3/2*1e-8 + 1/2 - delta1)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) < 0"
    ranges: {delta1: [-0.49, 0.49], phi: [-3.14159, 3.14159]}

  - label: fig:Tonguenonlin#max-increasing
    kind: sign
    note: "R_+(pi/2)^2 on the trajectory through (R0 = 1e-4, phi0 = 0), differentiated in delta1."
    where:
      - "H = 1e-8*(3/2*1e-8 + 1/2 - delta1)"
      - "Rmax2 = 1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"
      - "phi = Pi/2"
    constants: [Rmax2]
    statement: "diff(Rmax2,delta1) > 0"
    ranges: {delta1: [-0.5, 0.5]}

  - label: sec:mathieuamplitude#A0-saddle
    kind: fixed_point
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: saddle
    ranges: {delta1: [-0.49, 0.49]}

  - label: sec:mathieuamplitude#A0-node-above
    kind: fixed_point
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: node
    ranges: {delta1: [0.51, 2]}

  - label: sec:mathieuamplitude#A0-node-below
    kind: fixed_point
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: node
    ranges: {delta1: [-2, -0.51]}

  - label: sec:mathieuamplitude#nodal-point-half-pi
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    system: [R, phi]
    type: node

  - label: sec:mathieuamplitude#nodal-point-three-half-pi
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = 3*Pi/2"]
    system: [R, phi]
    type: node

  - label: sec:mathieuamplitude#H-NP
    kind: identity
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    statement: "derived_H = -(delta1 + 1/2)^2/6"

  - label: sec:mathieuamplitude#saddle-point-zero
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 - 1/2)/3)", "phi = 0"]
    system: [R, phi]
    type: saddle
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#saddle-point-pi
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 - 1/2)/3)", "phi = Pi"]
    system: [R, phi]
    type: saddle
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#H-SP
    kind: identity
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 - 1/2)/3)", "phi = 0"]
    statement: "derived_H = -(delta1 - 1/2)^2/6"
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#effective-detuning-saddle
    kind: identity
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 - 1/2)/3)", "delta_eff = delta1 - 3*R^2"]
    statement: "delta_eff = 1/2"
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#effective-detuning-nodal
    kind: identity
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 + 1/2)/3)", "delta_eff = delta1 - 3*R^2"]
    statement: "delta_eff = -1/2"

  - label: fig:compaMathieu#R-max
    kind: solution
    note: "The separatrix is H = 0; its amplitude is largest at phi = pi/2."
    where: ["A = R*exp(I*phi)", "phi = Pi/2"]
    equation: "derived_H = 0"
    statement: "R = sqrt((2*delta1 + 1)/3)"

  - label: fig:compaMathieu#R0
    kind: value
    where: ["A = R*exp(I*phi)", "phi = 0", "delta1 = 0.25"]
    equation: "derived_H = 1e-4/6"
    unknown: R
    near: "0.008"
    statement: "R = 8.16e-3"

  - label: eq:lagrangienMathieuNL#dHdt
    kind: energy_rate
    lagrangian: "diff(u,t)^2/2 - (1 + delta - eps*cos(2*t))*u^2/2 + u^4/4"
    where: ["delta = eps*delta1"]
    constants: [delta, calH]
    statement: "diff(calH,t) = eps*u^2*sin(2*t)"

  - label: eq:derivHamMathieu
    kind: energy_rate
    lagrangian: "diff(u,t)^2/2 - (1 + delta - eps*cos(2*t))*u^2/2 + u^4/4"
    where: ["delta = eps*delta1", "u = 2*R*sqrt(eps)*cos(t + phi)"]
    constants: [delta, calH]
    statement: "diff(calH,t) = 2*eps^2*R^2*(sin(2*t) + 1/2*sin(4*t + 2*phi) - 1/2*sin(2*phi))"

  - label: eq:derivHamMathieumoy
    kind: average
    integrand: "2*eps^2*R^2*(sin(2*t) + 1/2*sin(4*t + 2*phi) - 1/2*sin(2*phi))"
    over: t
    statement: "average = -eps^2*R^2*sin(2*phi)"

  - label: eq:derivHamMathieumoy#slow-average
    kind: average
    note: "The paper labels this equation eq:derivHamMathieumoy as well (a duplicate label)."
    integrand: "-eps^2*R^2*sin(2*phi)"
    where: ["R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"]
    over: phi
    statement: "average = 0"

  - label: sec:mathieuenergy#gain
    kind: sign
    where: ["A = R*exp(I*phi)"]
    statement: "diff(R,T1) > 0"
    ranges: {phi: [1.5708, 3.14159], R: [0.01, 1]}

  - label: sec:mathieuenergy#restitution
    kind: sign
    where: ["A = R*exp(I*phi)"]
    statement: "diff(R,T1) < 0"
    ranges: {phi: [0.0001, 1.5707], R: [0.01, 1]}

  # --- the equation and the expansion as printed, against the spec ---------------------
  - label: eq:pendulum
    kind: equations_of_motion
    uses: [eq:devechmul]
    note: "With the detuning of eq:devechmul, delta = eps*delta1."
    where: ["delta = eps*delta1"]
    statement: "diff(u,t,2) + (1 + delta - eps*cos(2*t))*u - u^3 = 0"

  - label: eq:mathieu
    kind: taylor
    order: 1
    note: "The linear part of the spec's equation, for the main resonance n = 1."
    constants: [n]
    where: ["n = 1", "delta = eps*delta1"]
    statement: "diff(u,t,2) + (n^2 + delta - eps*cos(2*t))*u = 0"

  - label: eq:devechmul
    kind: expansion
    statement: ["u = sqrt(eps)*(u0 + eps*u1)", "T0 = t", "T1 = eps*t"]

  - label: eq:solu0pendulum
    kind: correction
    statement: "u0 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)"

