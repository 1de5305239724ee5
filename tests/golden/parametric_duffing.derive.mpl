# parametric_duffing: Parametrically forced Duffing oscillator
# Maple output of `secular derive derivations/parametric_duffing.yaml --format maple` (secular 0.1.0)
real_symbols := [T0, T1, delta1]:

amplitude_equations := [
  Diff(A, T1) = -1/4*I*conjugate(A) + 1/2*I*A*delta1 - 3/2*I*A^2*conjugate(A)
]:

rotor_rates := []:

corrections := [
  u1 = -1/16*(A + 2*A^3)*exp(3*I*T0) - 1/16*(conjugate(A) + 2*conjugate(A)^3)*exp(-3*I*T0)
]:

leading := [
  u0 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)
]:
