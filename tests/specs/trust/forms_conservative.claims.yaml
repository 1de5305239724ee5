# The paper's parametric Duffing amplitude equation (undamped) in complex, polar and Cartesian
# form, each as derived, for the conjugate amplitude, and with the cubic coefficient 3 misprinted
# 3.000001. The flow is reversible: its time-reversed equations are its conjugated ones, so a
# "time-reversed" statement is one of the conjugated statements below, equivalent under
# conjugation (it is the damped flow, tests/specs/trust/forms_damped.claims.yaml, that tells the
# two apart).
# The label's prefix is the expected verdict (tests/test_trust_forms.cpp).
spec: ../../../derivations/parametric_duffing.yaml
context:
  variables: [R, phi, Ar, Ai]
  ranges:
    delta1: [-0.45, 0.45]
claims:
  - label: holds:complex
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: equivalent:complex-conjugated
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:complex-coefficient
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3.000001*abs(A)^2*A"
  - label: holds:polar
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3/2*R^2"
  - label: equivalent:polar-conjugated
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = R/4*sin(2*phi)"
      - "diff(phi,T1) = -delta1/2 + 1/4*cos(2*phi) + 3/2*R^2"
  - label: fails:polar-coefficient
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3.000001/2*R^2"
  - label: holds:cartesian
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = -delta1/2*Ai - Ai/4 + 3/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = delta1/2*Ar - Ar/4 - 3/2*(Ar^2 + Ai^2)*Ar"
  - label: equivalent:cartesian-conjugated
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = delta1/2*Ai + Ai/4 - 3/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = -delta1/2*Ar + Ar/4 + 3/2*(Ar^2 + Ai^2)*Ar"
  - label: fails:cartesian-coefficient
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = -delta1/2*Ai - Ai/4 + 3.000001/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = delta1/2*Ar - Ar/4 - 3.000001/2*(Ar^2 + Ai^2)*Ar"
