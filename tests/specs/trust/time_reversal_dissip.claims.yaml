# Van der Pol (derived dA/dT1 = A/2 - |A|^2*A/2): the time-reversed equation (origin stable,
# cycle unstable), also written through -2*I, fails; so does the cycle called unstable.
# The label's prefix is the expected verdict (tests/test_trust_equiv.cpp).
spec: ../textbook/van_der_pol.yaml
claims:
  - label: holds:vdp
    kind: amplitude_equation
    statement: "diff(A,T1) = A/2 - abs(A)^2*A/2"
  - label: fails:vdp-time-reversed
    kind: amplitude_equation
    note: "decay to zero instead of growth to the limit cycle"
    statement: "diff(A,T1) = -A/2 + abs(A)^2*A/2"
  - label: fails:vdp-sign-of-I
    kind: amplitude_equation
    statement: "-2*I*diff(A,T1) = I*A - I*abs(A)^2*A"
  - label: fails:vdp-cycle-unstable
    kind: limit_cycle
    statement: "a = 2"
    stable: false
