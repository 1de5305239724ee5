# Parametric Duffing: coefficients off by 1e-6 or 1e-12 (as rationals or decimals) fail, naming
# the coefficient; A = R*exp(-I*phi) is as good as exp(I*phi) in that identity; -2*I*dA/dT1 is the equation of the conjugate amplitude (equivalent), I/2 for
# 1/2 a phase rotation by Pi/4 (equivalent); the sign claim whose relation has no variable left
# names that instead of an empty point.
# The label's prefix is the expected verdict (tests/test_trust_equiv.cpp).
spec: ../../../derivations/parametric_duffing.yaml
context:
  variables: [R, phi, Ar, Ai, dAr, dAi]
  constants: [H]
  ranges:
    delta1: [-0.45, 0.45]
claims:
  - label: holds:amplitude
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:cubic+1e-6-rational
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3000001/1000000*abs(A)^2*A"
  - label: fails:half+1e-6-rational
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 500001/1000000*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:cubic+1e-12-rational
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3000000000001/1000000000000*abs(A)^2*A"
  - label: fails:cubic-float-3.000001
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3.000001*abs(A)^2*A"
  - label: fails:cubic-float-3.0000000000001
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3.0000000000001*abs(A)^2*A"
  - label: equivalent:sign-of-I
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: equivalent:conj-times-I
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + I/2*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:conj-instead-of-A
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*conjugate(A) + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:polar-phase-1e-6
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 1500001/1000000*R^2"
  - label: fails:polar-R-sign
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3/2*R^2"
  - label: fails:hamiltonian-1e-9
    kind: conserved
    statement: "H = 3/2*abs(A)^4 + 1000000001/4000000000*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"
  - label: fails:identity-polar-1e-6
    kind: identity
    where: ["A = R*exp(I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(1500001/1000000*R^2 + 1/2*cos(2*phi) - delta1)"
  - label: fails:identity-polar-I
    kind: identity
    where: ["A = R*exp(I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(3/2*R^2 + 1/2*cos(2*phi) - delta1) + I*1e-9"
  - label: fails:tongue-edge-1e-6
    kind: tongue
    statement: "-1/2 <= delta1 <= 500001/1000000"
  - label: fails:tongue-edge-1e-12
    kind: tongue
    statement: "-1/2 <= delta1 <= 500000000001/1000000000000"
  - label: holds:exp-sign-in-where
    kind: identity
    where: ["A = R*exp(-I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(3/2*R^2 + 1/2*cos(2*phi) - delta1)"
  - label: fails:sign-strict-zero
    kind: sign
    where: ["A = R*exp(I*phi)", "R = 0"]
    statement: "diff(phi,T1) - delta1/2 + 1/4*cos(2*phi) > 0"
    ranges: {delta1: [-1, 1], phi: [-3.14159, 3.14159]}
