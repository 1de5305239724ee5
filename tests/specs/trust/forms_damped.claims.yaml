# One amplitude equation, that of the damped parametric Duffing oscillator, stated in complex,
# polar (A = R*exp(I*phi)) and Cartesian (A = Ar + I*Ai) form, each (a) as derived, (b) for the
# conjugate amplitude (the e^{-i w t} convention: A -> conjugate(A), phi -> -phi, Ai -> -Ai),
# (c) time-reversed (T1 -> -T1: growth for the decay -mu), (d) with the cubic coefficient 3
# misprinted 3.000001. Every form must agree: holds, equivalent (conjugation), fails (time
# reversal named), fails (the coefficient named).
# The label's prefix is the expected verdict (tests/test_trust_forms.cpp).
spec: damped_parametric_duffing.yaml
context:
  variables: [R, phi, Ar, Ai]
  ranges:
    delta1: [-0.45, 0.45]
    mu: [0.05, 0.2]
claims:
  # --- complex
  - label: holds:complex
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -2*I*mu*A - delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: equivalent:complex-conjugated
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = 2*I*mu*A - delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:complex-time-reversed
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = -2*I*mu*A - delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"
  - label: fails:complex-coefficient
    kind: amplitude_equation
    statement: "2*I*diff(A,T1) = -2*I*mu*A - delta1*A + 1/2*conjugate(A) + 3.000001*abs(A)^2*A"
  # --- polar
  - label: holds:polar
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -mu*R - R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3/2*R^2"
  - label: equivalent:polar-conjugated
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -mu*R + R/4*sin(2*phi)"
      - "diff(phi,T1) = -delta1/2 + 1/4*cos(2*phi) + 3/2*R^2"
  - label: fails:polar-time-reversed
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = mu*R + R/4*sin(2*phi)"
      - "diff(phi,T1) = -delta1/2 + 1/4*cos(2*phi) + 3/2*R^2"
  - label: fails:polar-coefficient
    kind: change_of_variables
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -mu*R - R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3.000001/2*R^2"
  # --- Cartesian
  - label: holds:cartesian
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = -mu*Ar - delta1/2*Ai - Ai/4 + 3/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = -mu*Ai + delta1/2*Ar - Ar/4 - 3/2*(Ar^2 + Ai^2)*Ar"
  - label: equivalent:cartesian-conjugated
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = -mu*Ar + delta1/2*Ai + Ai/4 - 3/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = -mu*Ai - delta1/2*Ar + Ar/4 + 3/2*(Ar^2 + Ai^2)*Ar"
  - label: fails:cartesian-time-reversed
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = mu*Ar + delta1/2*Ai + Ai/4 - 3/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = mu*Ai - delta1/2*Ar + Ar/4 + 3/2*(Ar^2 + Ai^2)*Ar"
  - label: fails:cartesian-coefficient
    kind: change_of_variables
    where: ["A = Ar + I*Ai"]
    statement:
      - "diff(Ar,T1) = -mu*Ar - delta1/2*Ai - Ai/4 + 3.000001/2*(Ar^2 + Ai^2)*Ai"
      - "diff(Ai,T1) = -mu*Ai + delta1/2*Ar - Ar/4 - 3.000001/2*(Ar^2 + Ai^2)*Ar"
