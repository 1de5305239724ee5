# Parametrically forced Duffing oscillator (parametric_duffing)
# Maple output of `secular analyze derivations/parametric_duffing.yaml --format maple` (secular 0.1.0)
real_symbols := [R, T1, a, delta1, eps, phi]:

timescale := T1:

notes := []:

flow := [
  Diff(A, T1) = -1/4*I*conjugate(A) + 1/2*I*A*delta1 - 3/2*I*A^2*conjugate(A)
]:

real_states := []:

real_states_polar := []:

rotating_frame := []:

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

invariant_origins := [
  "H" = table(["origin" = "Hamiltonian of the amplitude equations", "conserved" = true])
]:

fixed_points := [
  table(["values" = table(["x" = 0, "y" = 0]), "conditions" = [], "jacobian" = [[0, -1/4 - 1/2*delta1], [-1/4 + 1/2*delta1, 0]], "trace" = 0, "determinant" = 1/16*(-1 + 2*delta1)*(1 + 2*delta1), "classification" = "saddle where det < 0, centre where det > 0 (det = 1/16*(-1+2*delta1)*(1+2*delta1))", "order" = 1, "type" = "undetermined", "stable" = FAIL, "eigenvalues" = [-1/4*sqrt(-(-1 + 2*delta1)*(1 + 2*delta1)), 1/4*sqrt(-(-1 + 2*delta1)*(1 + 2*delta1))]]),
  table(["values" = table(["x" = 1/12*sqrt(-24 + 48*delta1), "y" = 0]), "conditions" = [-24 + 48*delta1 >= 0], "jacobian" = [[0, -1/2], [1/2 - delta1, 0]], "trace" = 0, "determinant" = 1/4 - 1/2*delta1, "classification" = "saddle (wherever it exists)", "order" = 1, "type" = "saddle", "stable" = false, "eigenvalues" = [-sqrt(-1/4 + 1/2*delta1), sqrt(-1/4 + 1/2*delta1)]]),
  table(["values" = table(["x" = -1/12*sqrt(-24 + 48*delta1), "y" = 0]), "conditions" = [-24 + 48*delta1 >= 0], "jacobian" = [[0, -1/2], [1/2 - delta1, 0]], "trace" = 0, "determinant" = 1/4 - 1/2*delta1, "classification" = "saddle (wherever it exists)", "order" = 1, "type" = "saddle", "stable" = false, "eigenvalues" = [-sqrt(-1/4 + 1/2*delta1), sqrt(-1/4 + 1/2*delta1)]]),
  table(["values" = table(["x" = 0, "y" = 1/12*sqrt(24 + 48*delta1)]), "conditions" = [24 + 48*delta1 >= 0], "jacobian" = [[0, 1/2 + delta1], [-1/2, 0]], "trace" = 0, "determinant" = 1/4 + 1/2*delta1, "classification" = "centre (wherever it exists)", "order" = 1, "type" = "centre", "stable" = FAIL, "eigenvalues" = [-sqrt(-1/4 - 1/2*delta1), sqrt(-1/4 - 1/2*delta1)]]),
  table(["values" = table(["x" = 0, "y" = -1/12*sqrt(24 + 48*delta1)]), "conditions" = [24 + 48*delta1 >= 0], "jacobian" = [[0, 1/2 + delta1], [-1/2, 0]], "trace" = 0, "determinant" = 1/4 + 1/2*delta1, "classification" = "centre (wherever it exists)", "order" = 1, "type" = "centre", "stable" = FAIL, "eigenvalues" = [-sqrt(-1/4 - 1/2*delta1), sqrt(-1/4 - 1/2*delta1)]])
]:

frequency_response := [
  table(["parameter" = "delta1", "amplitude" = "a", "coordinate" = "u", "amplitude_scale" = 2*sqrt(eps), "relation" = -4/9*eps^2 - 8/3*a^2*delta1*eps + a^4 + 16/9*delta1^2*eps^2, "backbone" = 3/4*a^2/eps, "peak" = FAIL, "folds" = [], "at" = table(["eps" = 0.040000000000000001]), "note" = "no peak: the relation has no positive root on the backbone (an undamped response grows along it)", "order" = 1])
]:

limit_cycles := []:

unsolved := []:

tongues := [
  table(["parameter" = delta1, "about" = "trivial state", "lower" = -1/2, "upper" = 1/2, "interval" = And(-1/2 < delta1, delta1 < 1/2), "determinant" = -1/16 + 1/4*delta1^2, "trace" = 0, "steps" = []])
]:
