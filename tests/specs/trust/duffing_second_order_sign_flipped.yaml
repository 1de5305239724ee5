# The same slow flow with its right-hand side negated: a softening spring for a hardening one.
# |A| is constant either way; only the phase of the reconstruction tells them apart.
amplitude_equations:
  - "diff(A,T1) = -3/2*I*A^2*conjugate(A)"
  - "diff(A,T2) = 15/16*I*A^3*conjugate(A)^2"
