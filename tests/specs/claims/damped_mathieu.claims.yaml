# Test claims on the damped Mathieu equation (tests/specs/textbook/damped_mathieu.yaml), for
# the implication sampler: each side's variables are sampled, even one that cancels in the
# sum of both sides (mu below), and a premise that never holds is never `holds`.
# tests/test_verify.cpp reads the expected verdict from the label.
spec: ../textbook/damped_mathieu.yaml
context:
  ranges:
    delta1: [-1, 1]
    mu: [0, 0.5]
claims:
  - label: test:holds-implication-cancelling
    kind: implication
    note: "The sum of the four sides, 2*delta1^2, has no mu."
    premise: "delta1^2 < 1/4 - mu^2"
    statement: "delta1^2 + mu^2 - 1/4 < 0"
  - label: test:fails-implication-cancelling
    kind: implication
    premise: "delta1^2 < 1/4 - mu^2"
    statement: "delta1^2 + mu^2 - 1/8 < 0"
  - label: test:fails-implication-never
    kind: implication
    note: "A premise that no point satisfies supports nothing."
    premise: "delta1^2 < -mu^2 - 1"
    statement: "delta1^2 + mu^2 - 1/4 < 0"
