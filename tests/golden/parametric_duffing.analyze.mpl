# Parametrically forced Duffing oscillator (parametric_duffing)
# Maple output of `secular analyze derivations/parametric_duffing.yaml --format maple` (secular 0.1.0)
real_symbols := [R, T1, a, delta1, eps, phi]:

flow := [
  Diff(A, T1) = -1/4*I*conjugate(A) + 1/2*I*A*delta1 - 3/2*I*conjugate(A)*A^2
]:

real_states := []:

autonomous := [
  Diff(A, T1) = 1/2*I*delta1*A - 3/2*I*conjugate(A)*A^2 - 1/4*I*conjugate(A)
]:

polar := [
  Diff(R, T1) = -1/4*sin(2*phi)*R,
  Diff(phi, T1) = -1/4*cos(2*phi) + 1/2*delta1 - 3/2*R^2
]:

invariants := [
  H = -conjugate(A)*delta1*A + 1/4*conjugate(A)^2 + 1/4*A^2 + 3/2*conjugate(A)^2*A^2
]:

fixed_points := [
  table(["x" = 1/12*sqrt(48*delta1 - 24), "y" = 0, "trace" = 0, "determinant" = -1/2*delta1 + 1/4]),
  table(["x" = -1/12*sqrt(48*delta1 - 24), "y" = 0, "trace" = 0, "determinant" = -1/2*delta1 + 1/4]),
  table(["x" = 0, "y" = 0, "trace" = 0, "determinant" = 1/16*(2*delta1 - 1)*(2*delta1 + 1)]),
  table(["x" = 0, "y" = 1/12*sqrt(48*delta1 + 24), "trace" = 0, "determinant" = 1/2*delta1 + 1/4]),
  table(["x" = 0, "y" = -1/12*sqrt(48*delta1 + 24), "trace" = 0, "determinant" = 1/2*delta1 + 1/4])
]:

frequency_response := [
  -8/3*eps*a^2*delta1 + a^4 - 4/9*eps^2 + 16/9*eps^2*delta1^2 = 0
]:

limit_cycles := []:

tongues := [
  And(-1/2 < delta1, delta1 < 1/2)
]:
