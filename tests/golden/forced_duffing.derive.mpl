# forced_duffing: Forced Duffing oscillator, primary resonance
# Maple output of `secular derive tests/specs/textbook/forced_duffing.yaml --format maple` (secular 0.1.0)
real_symbols := [T0, T1, alpha, k, mu, sigma]:

amplitude_equations := [
  Diff(A, T1) = -A*mu - 1/4*I*k*exp(I*T1*sigma) + 3/2*I*A^2*alpha*conjugate(A)
]:

rotor_rates := []:

corrections := [
  u1 = 1/8*A^3*alpha*exp(3*I*T0) + 1/8*alpha*conjugate(A)^3*exp(-3*I*T0)
]:

leading := [
  u0 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)
]:
