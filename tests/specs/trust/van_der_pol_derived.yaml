# The derived amplitude equation of tests/specs/textbook/van_der_pol.yaml, in the natural form
# 2*I*w*dA/dT1 (w = 1) that papers print.
amplitude_equations:
  - "2*I*diff(A,T1) = I*A - I*A^2*conjugate(A)"
