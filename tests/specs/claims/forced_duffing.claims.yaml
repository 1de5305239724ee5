# Test claims on the forced, damped Duffing oscillator
# (tests/specs/textbook/forced_duffing_hysteresis.yaml; Nayfeh & Mook 1979, sec. 4.1.4): its
# frequency response and the stability of its steady states. tests/test_verify.cpp reads the
# expected verdict from the label.
spec: ../textbook/forced_duffing_hysteresis.yaml
context:
  ranges:
    mu: [0.05, 0.3]
    alpha: [0.5, 2]
    k: [0.1, 1]
    sigma: [-1, 2]
    a: [0.1, 2]
claims:
  - label: test:holds-response-nm
    kind: frequency_response
    note: "N&M (4.1.21), a = 2|A| the amplitude of u."
    statement: "mu^2*a^2 + (sigma*a - 3/8*alpha*a^3)^2 = k^2/4"
  - label: test:holds-response-other-form
    kind: frequency_response
    note: "The relation times 1 + sigma^2: not a number times the derived one, but the same curve."
    statement: "(mu^2*a^2 + (sigma*a - 3/8*alpha*a^3)^2 - k^2/4)*(1 + sigma^2) = 0"
  - label: test:fails-response-coefficient
    kind: frequency_response
    note: "3/4 instead of 3/8: the backbone of the wrong stiffness."
    statement: "mu^2*a^2 + (sigma*a - 3/4*alpha*a^3)^2 = k^2/4"
  - label: test:fails-response-detuning
    kind: frequency_response
    parameter: k
    statement: "mu^2*a^2 + (sigma*a - 3/8*alpha*a^3)^2 = k^2/4"
  - label: test:holds-stability-response
    kind: stability
    note: "At the certify values (sigma = 1, beyond the upper fold) the one response is a stable focus."
    point: ["a = 0.150522"]
    statement: stable
  - label: test:fails-stability-response
    kind: stability
    point: ["a = 0.150522"]
    statement: unstable
  - label: test:holds-stability-response-printed
    kind: stability
    note: "The point as `secular analyze` prints it to 4 digits (0.150522...): matched at that precision."
    point: ["a = 0.1505"]
    statement: stable
  - label: test:fails-stability-response-nearest
    kind: stability
    note: "No fixed point has a = 0.16: the verdict names the nearest, a = 0.150522, 0.0095 away."
    point: ["a = 0.16"]
    statement: stable
