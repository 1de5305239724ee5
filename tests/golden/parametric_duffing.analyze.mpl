# Parametrically forced Duffing oscillator (parametric_duffing)
# Maple output of `secular analyze derivations/parametric_duffing.yaml --format maple` (secular 0.1.0)
real_symbols := [R, T1, a, delta1, eps, phi]:

flow := [
  Diff(A, T1) = -1/4*I*conjugate(A) + 1/2*I*A*delta1 - 3/2*I*A^2*conjugate(A)
]:

real_states := []:

autonomous := [
  Diff(A, T1) = -1/4*I*conjugate(A) + 1/2*I*A*delta1 - 3/2*I*A^2*conjugate(A)
]:

polar := [
  Diff(R, T1) = -1/4*R*sin(2*phi),
  Diff(phi, T1) = 1/2*delta1 - 1/4*cos(2*phi) - 3/2*R^2
]:

invariants := [
  H = 1/4*A^2 + 1/4*conjugate(A)^2 - A*delta1*conjugate(A) + 3/2*A^2*conjugate(A)^2
]:

fixed_points := [
  table(["x" = 0, "y" = 0, "trace" = 0, "determinant" = 1/16*(-1 + 2*delta1)*(1 + 2*delta1)]),
  table(["x" = 1/12*sqrt(-24 + 48*delta1), "y" = 0, "trace" = 0, "determinant" = 1/4 - 1/2*delta1]),
  table(["x" = -1/12*sqrt(-24 + 48*delta1), "y" = 0, "trace" = 0, "determinant" = 1/4 - 1/2*delta1]),
  table(["x" = 0, "y" = 1/12*sqrt(24 + 48*delta1), "trace" = 0, "determinant" = 1/4 + 1/2*delta1]),
  table(["x" = 0, "y" = -1/12*sqrt(24 + 48*delta1), "trace" = 0, "determinant" = 1/4 + 1/2*delta1])
]:

frequency_response := [
  -4/9*eps^2 - 8/3*a^2*delta1*eps + a^4 + 16/9*delta1^2*eps^2 = 0
]:

limit_cycles := []:

tongues := [
  And(-1/2 < delta1, delta1 < 1/2)
]:
