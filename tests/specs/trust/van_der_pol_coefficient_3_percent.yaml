# Van der Pol's slow flow with the linear growth rate off by 3 % (0.515 for 1/2): the limit
# cycle moves from |A| = 1 to sqrt(1.03).
amplitude_equations:
  - "diff(A,T1) = 0.515*A - 1/2*A^2*conjugate(A)"
