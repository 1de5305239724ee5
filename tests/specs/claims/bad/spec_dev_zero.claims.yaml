# spec: /dev/zero was read until memory ran out (issue 13's F_spec_dev_zero); the loader refuses a
# path that is not a regular file before it opens it, naming it: exit 2.
spec: /dev/zero
claims:
  - label: eq:one
    kind: identity
    statement: "delta1 = delta1"
