# A range of [-1e308, 1e308] overflowed the first evaluation in doubles ("internal error: floating
# point overflow", issue 13's claims_range_overflow); [1e-320, 2e-320] underflowed. Refused at the
# ranges (line 9), exit 2.
spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:big
    kind: sign
    statement: "delta1 > 0"
    ranges: {delta1: [-1e308, 1e308]}
