# forced_duffing: Forced Duffing oscillator, primary resonance
# Maple output of `secular derive tests/specs/textbook/forced_duffing.yaml --format maple` (secular 0.1.0)
real_symbols := [T0, T1, alpha, k, mu, sigma]:

amplitude_equations := [
  Diff(A, T1) = 3/2*I*A^2*conjugate(A)*alpha - A*mu - 1/4*I*k*exp(I*T1*sigma)
]:

rotor_rates := []:

corrections := [
  u1 = 1/8*exp(3*I*T0)*A^3*alpha + 1/8*exp(-3*I*T0)*conjugate(A)^3*alpha
]:

leading := [
  u0 = exp(-I*T0)*conjugate(A) + A*exp(I*T0)
]:
