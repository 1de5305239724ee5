# Test claims on the van der Pol oscillator to T2
# (tests/specs/textbook/van_der_pol_second_order.yaml; Nayfeh 1981, sec. 6.1.4): its limit cycle
# (amplitude 2, stable, frequency 1 - eps^2/16) and its unstable trivial state.
# tests/test_verify.cpp reads the expected verdict from the label.
spec: ../textbook/van_der_pol_second_order.yaml
claims:
  - label: test:holds-cycle
    kind: limit_cycle
    statement: "a = 2"
    stable: true
    frequency: "1 - eps^2/16"
  - label: test:holds-cycle-first-order-frequency
    kind: limit_cycle
    note: "A frequency stated to fewer orders than the spec carries is compared at its own order."
    statement: "a = 2"
    frequency: "1"
  - label: test:fails-cycle-amplitude
    kind: limit_cycle
    statement: "a = 1"
  - label: test:fails-cycle-frequency
    kind: limit_cycle
    statement: "a = 2"
    frequency: "1 - eps^2/8"
  - label: test:fails-cycle-stability
    kind: limit_cycle
    statement: "a = 2"
    stable: false
  - label: test:holds-stability-cycle
    kind: stability
    cycle: "a = 2"
    statement: stable
  - label: test:holds-stability-origin
    kind: stability
    point: ["x = 0", "y = 0"]
    statement: unstable
  - label: test:fails-stability-origin
    kind: stability
    point: ["x = 0", "y = 0"]
    statement: stable
