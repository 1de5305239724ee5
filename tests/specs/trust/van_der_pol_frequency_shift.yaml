# Van der Pol's slow flow with the frequency off by eps/2 (an extra 0.5*I*A on T1): the
# modulus is unchanged, the phase drifts by eps*t/2, O(1) over the horizon.
amplitude_equations:
  - "diff(A,T1) = 1/2*A - 1/2*A^2*conjugate(A) + 0.5*I*A"
