# Forced Duffing near primary resonance (tests/specs/textbook/forced_duffing.yaml) with the
# cubic coefficient 3/2*alpha off by 3 % (1.545*alpha): a typo of a hand derivation.
amplitude_equations:
  - "diff(A,T1) = 1.545*I*alpha*A^2*conjugate(A) - mu*A - 1/4*I*k*exp(I*sigma*T1)"
