# Test claims on the parametric Duffing spec: for every kind, one that holds (label
# test:holds-...), one deliberately corrupted (test:fails-...), and where a kind can
# find one, a transformation (test:equivalent-...). tests/test_verify.cpp reads the
# expected verdict from the label.
spec: ../../../derivations/parametric_duffing.yaml
context:
  variables: [R, phi, Ar, Ai, dAr, dAi]
  constants: [H, delta]
  ranges:
    delta1: [-0.45, 0.45]
claims:
  - label: test:holds-amplitude_equation
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: test:fails-amplitude_equation
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/3*conjugate(A) + 3*abs(A)^2*A"
  - label: test:equivalent-amplitude_equation-conjugate
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: test:equivalent-amplitude_equation-rotation
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A - 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: test:equivalent-amplitude_equation-scaling
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 12*abs(A)^2*A"

  - label: test:holds-change_of_variables
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement: ["diff(R,T1) = -R/4*sin(2*phi)", "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3/2*R^2"]
  - label: test:fails-change_of_variables
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement: ["diff(R,T1) = R/4*sin(2*phi)", "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3*R^2"]
  - label: test:equivalent-change_of_variables
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement: ["diff(R,T1) = R/4*sin(2*phi)", "diff(phi,T1) = delta1/2 + 1/4*cos(2*phi) - 3/2*R^2"]

  - label: test:holds-identity
    kind: identity
    where: ["A = R*exp(I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(3/2*R^2 + 1/2*cos(2*phi) - delta1)"
  - label: test:fails-identity
    kind: identity
    where: ["A = R*exp(I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(3/2*R^2 + 1/4*cos(2*phi) - delta1)"
  - label: test:fails-identity-degree-100
    kind: identity
    note: "issue 13 claims_factor_slow: GiNaC's factor() of the difference, for its display only, took minutes at degree 100; the display now factors only what is cheap to factor."
    statement: "(1+delta1)^100 - 1 = 0"

  - label: test:holds-conserved
    kind: conserved
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"
    compare_with: H
  - label: test:fails-conserved
    kind: conserved
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) + delta1*abs(A)^2"
  - label: test:equivalent-conserved
    kind: conserved
    statement: "H = -3/2*abs(A)^4 - 1/4*(A^2 + conjugate(A)^2) + delta1*abs(A)^2 + 7"
    compare_with: H

  - label: test:holds-lagrangian
    kind: lagrangian
    statement: "L = I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
  - label: test:fails-lagrangian
    kind: lagrangian
    statement: "L = I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) - delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
  - label: test:fails-lagrangian-not-polynomial
    kind: lagrangian
    note: "issue 13 claims_lagrangian_degree: GiNaC's parser read A^-1 + conjugate(A)^2 as A^(-1 + conjugate(A)^2), whose rate is no monomial; degree() threw (internal error, exit 3). Read as A^(-1) + conjugate(A)^2 since issue 21: a Lagrangian that is not real."
    statement: "L = I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^-1 + conjugate(A)^2) - 3/2*abs(A)^4"
  - label: test:fails-lagrangian-not-polynomial-exponent
    kind: lagrangian
    note: "issue 13 claims_lagrangian_degree, the exponent as GiNaC's parser had read it."
    statement: "L = I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*A^(-1 + conjugate(A)^2) - 3/2*abs(A)^4"
  - label: test:equivalent-lagrangian
    kind: lagrangian
    statement: "L = -I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"

  - label: test:holds-lagrangian_quantity
    kind: lagrangian_quantity
    lagrangian: "I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
    quantity: energy
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"
  - label: test:fails-lagrangian_quantity
    kind: lagrangian_quantity
    lagrangian: "I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
    quantity: energy
    statement: "H = 3/2*abs(A)^4 + 1/2*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"
  - label: test:equivalent-lagrangian_quantity
    kind: lagrangian_quantity
    lagrangian: "I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
    quantity: energy
    sign: -1
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"

  - label: test:holds-solution
    kind: solution
    where: ["A = R*exp(I*phi)"]
    equation: "derived_H = H"
    statement: "R^2 = 1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"
  - label: test:fails-solution
    kind: solution
    where: ["A = R*exp(I*phi)"]
    equation: "derived_H = H"
    statement: "R^2 = 1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 3*H)^(1/2))"

  - label: test:holds-fixed_point
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 - 1/2)/3)", "phi = 0"]
    system: [R, phi]
    type: saddle
    ranges: {delta1: [0.55, 2]}
  - label: test:fails-fixed_point
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 - 1/2)/2)", "phi = 0"]
    system: [R, phi]
    ranges: {delta1: [0.55, 2]}
  - label: test:fails-fixed_point-type
    kind: fixed_point
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    system: [R, phi]
    type: node

  - label: test:holds-linearisation
    kind: linearisation
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    perturbations: {dAr: Ar, dAi: Ai}
    statement: "diff(dAr,T1,2) = -(delta1^2 - 1/4)*dAr/4"
  - label: test:fails-linearisation
    kind: linearisation
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    perturbations: {dAr: Ar, dAi: Ai}
    statement: "diff(dAr,T1,2) = -(delta1^2 - 1/4)*dAr/2"

  - label: test:holds-tongue
    kind: tongue
    statement: "-1/2 < delta1 < 1/2"
  - label: test:fails-tongue
    kind: tongue
    statement: "-1 < delta1 < 1"

  - label: test:holds-energy_rate
    kind: energy_rate
    lagrangian: "diff(u,t)^2/2 - (1 + delta - eps*cos(2*t))*u^2/2 + u^4/4"
    where: ["delta = eps*delta1"]
    statement: "diff(calH,t) = eps*u^2*sin(2*t)"
  - label: test:fails-energy_rate
    kind: energy_rate
    lagrangian: "diff(u,t)^2/2 - (1 + delta - eps*cos(2*t))*u^2/2 + u^4/4"
    where: ["delta = eps*delta1"]
    statement: "diff(calH,t) = eps*u^2*cos(2*t)"

  - label: test:holds-average
    kind: average
    integrand: "2*eps^2*R^2*(sin(2*t) + 1/2*sin(4*t + 2*phi) - 1/2*sin(2*phi))"
    over: t
    statement: "average = -eps^2*R^2*sin(2*phi)"
  - label: test:fails-average
    kind: average
    integrand: "2*eps^2*R^2*(sin(2*t) + 1/2*sin(4*t + 2*phi) - 1/2*sin(2*phi))"
    over: t
    statement: "average = -eps^2*R^2*sin(2*phi)/2"
  - label: test:fails-average-numeric
    kind: average
    integrand: "-eps^2*R^2*cos(2*phi)"
    where: ["R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"]
    over: phi
    statement: "average = 0"

  - label: test:holds-value
    kind: value
    where: ["A = R*exp(I*phi)", "phi = 0", "delta1 = 0.25"]
    equation: "derived_H = 1e-4/6"
    unknown: R
    near: "0.008"
    statement: "R = 8.16e-3"
  - label: test:fails-value
    kind: value
    where: ["A = R*exp(I*phi)", "phi = 0", "delta1 = 0.25"]
    equation: "derived_H = 1e-4/6"
    unknown: R
    near: "0.008"
    statement: "R = 8.17e-3"

  - label: test:holds-sign
    kind: sign
    where: ["A = R*exp(I*phi)"]
    statement: "diff(R,T1) > 0"
    ranges: {phi: [1.5708, 3.14159], R: [0.01, 1]}
  - label: test:holds-sign-beyond-doubles
    kind: sign
    note: "issue 13 claims_sign_double: in doubles delta1^2000 and exp(-1000 delta1) underflow to 0 and 1 + 1e-20 delta1 rounds to 1, so these failed."
    statement: ["delta1^2000 > 0", "exp(-1000*delta1) > 0", "1 + 1e-20*delta1 > 1"]
    ranges: {delta1: [0.15, 0.85]}
  - label: test:fails-sign-beyond-doubles
    kind: sign
    statement: ["delta1^2000 > 0", "1 - 1e-20*delta1 > 1"]
    ranges: {delta1: [0.15, 0.85]}
  - label: test:fails-sign
    kind: sign
    where: ["A = R*exp(I*phi)"]
    statement: "diff(R,T1) > 0"
    ranges: {phi: [0.1, 3.1], R: [0.01, 1]}

  # A correction printed in polar variables: `where:` applies to the derived side as well.
  - label: test:holds-correction-polar
    kind: correction
    variables: [a, beta]
    where: ["A = a/2*exp(I*beta)"]
    statement: "u1 = -(a/32*exp(I*beta) + a^3/64*exp(3*I*beta))*exp(3*I*T0) - (a/32*exp(-I*beta) + a^3/64*exp(-3*I*beta))*exp(-3*I*T0)"
  - label: test:fails-correction-polar
    kind: correction
    variables: [a, beta]
    where: ["A = a/2*exp(I*beta)"]
    statement: "u1 = -(a/32*exp(I*beta) + a^3/32*exp(3*I*beta))*exp(3*I*T0) - (a/32*exp(-I*beta) + a^3/32*exp(-3*I*beta))*exp(-3*I*T0)"
