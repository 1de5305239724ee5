(* Parametrically forced Duffing oscillator (parametric_duffing) *)
(* Mathematica output of `secular analyze derivations/parametric_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {R, T1, a, delta1, eps, phi};

timescale = T1;

notes = {};

flow = {
  Dt[A, T1] == -1/4 I Conjugate[A] + 1/2 I A delta1 - 3/2 I A^2 Conjugate[A]
};

realStates = {};

realStatesPolar = {};

rotatingFrame = {};

autonomous = {
  Dt[A, T1] == -1/4 I Conjugate[A] + 1/2 I A delta1 - 3/2 I A^2 Conjugate[A]
};

polar = {
  Dt[R, T1] == -1/4 R Sin[2 phi],
  Dt[phi, T1] == 1/2 delta1 - 1/4 Cos[2 phi] - 3/2 R^2
};

invariants = {
  H -> 1/4 A^2 + 1/4 Conjugate[A]^2 - A delta1 Conjugate[A] + 3/2 A^2 Conjugate[A]^2
};

invariantOrigins = {
  "H" -> <|"origin" -> "Hamiltonian of the amplitude equations", "conserved" -> True|>
};

fixedPoints = {
  <|"values" -> <|"x" -> 0, "y" -> 0|>, "conditions" -> {}, "jacobian" -> {{0, -1/4 - 1/2 delta1}, {-1/4 + 1/2 delta1, 0}}, "trace" -> 0, "determinant" -> 1/16 (-1 + 2 delta1) (1 + 2 delta1), "classification" -> "saddle where det < 0, centre where det > 0 (det = 1/16*(-1+2*delta1)*(1+2*delta1))", "order" -> 1, "type" -> "undetermined", "stable" -> Null, "eigenvalues" -> {-1/4 Sqrt[-(-1 + 2 delta1) (1 + 2 delta1)], 1/4 Sqrt[-(-1 + 2 delta1) (1 + 2 delta1)]}|>,
  <|"values" -> <|"x" -> 1/12 Sqrt[-24 + 48 delta1], "y" -> 0|>, "conditions" -> {-24 + 48 delta1 >= 0}, "jacobian" -> {{0, -1/2}, {1/2 - delta1, 0}}, "trace" -> 0, "determinant" -> 1/4 - 1/2 delta1, "classification" -> "saddle (wherever it exists)", "order" -> 1, "type" -> "saddle", "stable" -> False, "eigenvalues" -> {-Sqrt[-1/4 + 1/2 delta1], Sqrt[-1/4 + 1/2 delta1]}|>,
  <|"values" -> <|"x" -> -1/12 Sqrt[-24 + 48 delta1], "y" -> 0|>, "conditions" -> {-24 + 48 delta1 >= 0}, "jacobian" -> {{0, -1/2}, {1/2 - delta1, 0}}, "trace" -> 0, "determinant" -> 1/4 - 1/2 delta1, "classification" -> "saddle (wherever it exists)", "order" -> 1, "type" -> "saddle", "stable" -> False, "eigenvalues" -> {-Sqrt[-1/4 + 1/2 delta1], Sqrt[-1/4 + 1/2 delta1]}|>,
  <|"values" -> <|"x" -> 0, "y" -> 1/12 Sqrt[24 + 48 delta1]|>, "conditions" -> {24 + 48 delta1 >= 0}, "jacobian" -> {{0, 1/2 + delta1}, {-1/2, 0}}, "trace" -> 0, "determinant" -> 1/4 + 1/2 delta1, "classification" -> "centre (wherever it exists)", "order" -> 1, "type" -> "centre", "stable" -> Null, "eigenvalues" -> {-Sqrt[-1/4 - 1/2 delta1], Sqrt[-1/4 - 1/2 delta1]}|>,
  <|"values" -> <|"x" -> 0, "y" -> -1/12 Sqrt[24 + 48 delta1]|>, "conditions" -> {24 + 48 delta1 >= 0}, "jacobian" -> {{0, 1/2 + delta1}, {-1/2, 0}}, "trace" -> 0, "determinant" -> 1/4 + 1/2 delta1, "classification" -> "centre (wherever it exists)", "order" -> 1, "type" -> "centre", "stable" -> Null, "eigenvalues" -> {-Sqrt[-1/4 - 1/2 delta1], Sqrt[-1/4 - 1/2 delta1]}|>
};

frequencyResponse = {
  <|"parameter" -> "delta1", "amplitude" -> "a", "coordinate" -> "u", "amplitude_scale" -> 2 Sqrt[eps], "relation" -> -4/9 eps^2 - 8/3 a^2 delta1 eps + a^4 + 16/9 delta1^2 eps^2, "backbone" -> 3/4 a^2/eps, "peak" -> Null, "folds" -> {}, "at" -> <|"eps" -> 0.040000000000000001|>, "note" -> "no peak: the relation has no positive root on the backbone (an undamped response grows along it)", "order" -> 1|>
};

limitCycles = {};

unsolved = {};

tongues = {
  <|"parameter" -> delta1, "about" -> "trivial state", "lower" -> -1/2, "upper" -> 1/2, "interval" -> -1/2 < delta1 < 1/2, "determinant" -> -1/16 + 1/4 delta1^2, "trace" -> 0, "steps" -> {}|>
};
