# The derived slow flow of tests/specs/textbook/duffing_second_order.yaml with the coefficient
# of the frequency correction on T1 off by 3 % (1.545 for 3/2): a typo of a hand derivation.
amplitude_equations:
  - "diff(A,T1) = 1.545*I*A^2*conjugate(A)"
  - "diff(A,T2) = -15/16*I*A^3*conjugate(A)^2"
