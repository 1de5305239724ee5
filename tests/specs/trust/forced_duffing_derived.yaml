# The derived amplitude equation of tests/specs/textbook/forced_duffing.yaml, in Nayfeh and
# Mook's form 2 I (A' + mu A) + 3 alpha |A|^2 A - k/2 exp(I sigma T1) = 0.
amplitude_equations:
  - "2*I*(diff(A,T1) + mu*A) + 3*alpha*A^2*conjugate(A) - k/2*exp(I*sigma*T1) = 0"
