# The damped linear oscillator (derived dA/dT1 = -mu*A): growth in place of decay matches the
# derived equation only under time reversal, which is no change of convention: it fails.
# The label's prefix is the expected verdict (tests/test_trust_equiv.cpp).
spec: ../textbook/damped_linear.yaml
claims:
  - label: holds:damped
    kind: amplitude_equation
    statement: "diff(A,T1) = -mu*A"
  - label: fails:damped-grows
    kind: amplitude_equation
    note: "exponential growth instead of decay"
    statement: "diff(A,T1) = mu*A"
  - label: holds:damped-written-with-minus-2I
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = 2*I*mu*A"
